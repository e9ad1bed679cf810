"""Input validation shared by the library, the CLI and scenes.

Every check raises :class:`InputError` (a ``ValueError``) whose message is one
line naming the offending parameter; the CLI prints it and exits with status 2.
"""

from __future__ import annotations

import math
import numbers
import os
from pathlib import Path

__all__ = ["InputError", "ClusterLost", "GranfWarning", "ResultCaveat", "writable_folder", "positive_finite", "bounded_positive", "positive_int", "restitution", "seed64",
           "fraction"]


class InputError(ValueError):
    """Invalid user input; the message names the parameter."""


class ClusterLost(RuntimeError):
    """A Dask cluster failed midway through a scene (granf.scenes.distributed)."""


class GranfWarning(UserWarning):
    """Something the user should know about a run (the CLI prints it as one line)."""


class ResultCaveat(GranfWarning):
    """A number of a result that is not what it says (an error bar that is a
    lower bound, a value that is the starting state held); the result's
    counters list them, and whoever presents the result says so again."""


def _real(name: str, value) -> float:
    if isinstance(value, bool) or not isinstance(value, numbers.Real):
        raise InputError(f"{name} must be a real number, got {value!r}")
    x = float(value)
    if not math.isfinite(x):
        raise InputError(f"{name} must be finite, got {value!r}")
    return x


def positive_finite(name: str, value) -> float:
    x = _real(name, value)
    if not x > 0.0:
        raise InputError(f"{name} must be positive, got {value!r}")
    return x


def bounded_positive(name: str, value, bounds: tuple[float, float]) -> float:
    """A positive number within [lo, hi]: the range where double precision
    keeps the computation meaningful (documented with each use)."""
    x = positive_finite(name, value)
    lo, hi = bounds
    if not lo <= x <= hi:
        raise InputError(f"{name} must lie in [{lo:g}, {hi:g}], got {value!r}")
    return x


def fraction(name: str, value) -> float:
    """A number in (0, 1)."""
    x = _real(name, value)
    if not 0.0 < x < 1.0:
        raise InputError(f"{name} must lie in (0, 1), got {value!r}")
    return x


def restitution(name: str, value) -> float:
    """A coefficient of normal restitution, in (0, 1]."""
    x = _real(name, value)
    if not 0.0 < x <= 1.0:
        raise InputError(f"{name} must lie in (0, 1], got {value!r}")
    return x


def positive_int(name: str, value, *, minimum: int = 1, maximum: int = 2**31 - 1) -> int:
    if isinstance(value, bool) or not isinstance(value, numbers.Integral):
        if isinstance(value, float) and value.is_integer():
            value = int(value)
        else:
            raise InputError(f"{name} must be an integer, got {value!r}")
    n = int(value)
    if n < minimum or n > maximum:
        raise InputError(f"{name} must be an integer in [{minimum}, {maximum}], got {n}")
    return n


def seed64(name: str, value) -> int:
    """A seed in [0, 2**64), returned as the signed int64 with the same bits."""
    if isinstance(value, bool) or not isinstance(value, numbers.Integral):
        raise InputError(f"{name} must be an integer in [0, 2**64), got {value!r}")
    s = int(value)
    if not 0 <= s < 2**64:
        raise InputError(f"{name} must be an integer in [0, 2**64), got {s}")
    return s - 2**64 if s >= 2**63 else s


def writable_folder(name: str, folder) -> Path:
    """A folder that is, or can be created as, a writable directory: the
    nearest existing ancestor must be a writable directory. Checked before
    anything runs; nothing is created."""
    p = Path(folder)
    probe = p
    while not probe.exists() and probe.parent != probe:
        probe = probe.parent
    if not probe.is_dir():
        raise InputError(f"{name} {folder}: {probe} is not a directory")
    if not os.access(probe, os.W_OK | os.X_OK):
        raise InputError(f"{name} {folder}: {probe} is not writable")
    return p
