"""Input validation shared by the library, the CLI and scenes.

Every check raises :class:`InputError` (a ``ValueError``) whose message is one
line naming the offending parameter; the CLI prints it and exits with status 2.
"""

from __future__ import annotations

import math
import numbers
import os
from collections.abc import Callable
from typing import TYPE_CHECKING

if TYPE_CHECKING:           # pathlib loads where a path is checked (start-up)
    from pathlib import Path

__all__ = ["InputError", "WriteError", "ClusterLost", "GranfWarning", "ResultCaveat", "writable_folder", "writable_file", "positive_finite", "bounded_positive", "positive_int", "restitution", "seed64",
           "fraction", "boolean", "finite_real"]


class InputError(ValueError):
    """Invalid user input; the message names the parameter.

    A message about named parameters carries them (`params`) and a template
    with {0}, {1}, ... where they stand, so each interface spells them its
    own way: str() gives the Python names, shown(spell) another spelling
    (the CLI's flags). Nothing is renamed by searching the text."""

    def __init__(self, message: str, *, params: tuple[str, ...] = (), template: str | None = None):
        super().__init__(message)
        self.params = params
        self.template = template

    @classmethod
    def about(cls, template: str, *params: str) -> "InputError":
        """The message `template` with {0}, {1}, ... the names of `params`."""
        return cls(_fill(template, params), params=params, template=template)

    def prefixed(self, prefix: str) -> "InputError":
        """The same error after `prefix` (where it came from), its parameters kept."""
        template = None if self.template is None else prefix + self.template
        return type(self)(prefix + str(self), params=self.params, template=template)

    def shown(self, spell: Callable[[str], str]) -> str:
        """The message with each parameter spelled by spell(name)."""
        if self.template is None:
            return str(self)
        return _fill(self.template, [spell(p) for p in self.params])


def _fill(template: str, names) -> str:
    """{0}, {1}, ... of `template` replaced by `names` (not str.format: the
    rest of the message may hold braces of its own, a dict's repr say)."""
    for i, name in enumerate(names):
        template = template.replace("{" + str(i) + "}", name)
    return template


class WriteError(OSError):
    """An output could not be written (disk full, file-size limit, permission,
    a folder where the file belongs); the message is one line naming the file,
    and the file that was there before is left as it was."""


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
        raise InputError.about(f"{{0}} must be a real number, got {_shown(value)}", name)
    try:
        x = float(value)
    except OverflowError:           # an int beyond double precision (10**400)
        raise InputError.about(f"{{0}} must be finite in double precision, got {_shown(value)}", name) from None
    if not math.isfinite(x):
        raise InputError.about(f"{{0}} must be finite, got {value!r}", name)
    return x


def _shown(value) -> str:
    """A value as a message shows it: repr, cut short (10**400 has 401 digits)."""
    text = repr(value)
    return text if len(text) <= 40 else text[:20] + "..." + text[-8:]


def boolean(name: str, value) -> bool:
    """True or False, and nothing read as one ("false" is not False)."""
    if isinstance(value, bool):
        return value
    if type(value).__name__ == "bool_":            # numpy's bool
        return bool(value)
    raise InputError.about(f"{{0}} must be True or False, got {_shown(value)}", name)


def finite_real(name: str, value) -> float:
    """A real number, finite in double precision."""
    return _real(name, value)


def positive_finite(name: str, value) -> float:
    x = _real(name, value)
    if not x > 0.0:
        raise InputError.about(f"{{0}} must be positive, got {value!r}", name)
    return x


def bounded_positive(name: str, value, bounds: tuple[float, float]) -> float:
    """A positive number within [lo, hi]: the range where double precision
    keeps the computation meaningful (documented with each use)."""
    x = positive_finite(name, value)
    lo, hi = bounds
    if not lo <= x <= hi:
        raise InputError.about(f"{{0}} must lie in [{lo:g}, {hi:g}], got {value!r}", name)
    return x


def fraction(name: str, value) -> float:
    """A number in (0, 1)."""
    x = _real(name, value)
    if not 0.0 < x < 1.0:
        raise InputError.about(f"{{0}} must lie in (0, 1), got {value!r}", name)
    return x


def restitution(name: str, value) -> float:
    """A coefficient of normal restitution, in (0, 1]."""
    x = _real(name, value)
    if not 0.0 < x <= 1.0:
        raise InputError.about(f"{{0}} must lie in (0, 1], got {value!r}", name)
    return x


def positive_int(name: str, value, *, minimum: int = 1, maximum: int = 2**31 - 1) -> int:
    if isinstance(value, bool) or not isinstance(value, numbers.Integral):
        if isinstance(value, float) and value.is_integer():
            value = int(value)
        else:
            raise InputError.about(f"{{0}} must be an integer, got {value!r}", name)
    n = int(value)
    if n < minimum or n > maximum:
        raise InputError.about(f"{{0}} must be an integer in [{minimum}, {maximum}], got {n}", name)
    return n


def seed64(name: str, value) -> int:
    """A seed in [0, 2**64), returned as the signed int64 with the same bits."""
    if isinstance(value, bool) or not isinstance(value, numbers.Integral):
        raise InputError.about(f"{{0}} must be an integer in [0, 2**64), got {value!r}", name)
    s = int(value)
    if not 0 <= s < 2**64:
        raise InputError.about(f"{{0}} must be an integer in [0, 2**64), got {s}", name)
    return s - 2**64 if s >= 2**63 else s


def _nearest_existing(p: Path) -> Path:
    probe = p
    while not os.path.lexists(probe) and probe.parent != probe:
        probe = probe.parent
    return probe


def _check_path_text(name: str, path) -> Path:
    """The path's spelling: not empty, no NUL byte, each name within the
    file system's limit (255 bytes) and the whole within PATH_MAX."""
    if not isinstance(path, (str, bytes, os.PathLike)):
        raise InputError.about(f"{{0}} must be a path (a str or os.PathLike), got {type(path).__name__}", name)
    text = os.fspath(path)
    if not str(text).strip():
        raise InputError(f"{name}: give a path, not an empty one")
    if "\0" in str(text):
        raise InputError(f"{name}: a path cannot hold a NUL byte")
    raw = os.fsencode(text)
    if len(raw) >= 4096 or any(len(part) > 255 for part in raw.split(b"/")):
        raise InputError.about(f"{{0}} {str(text)[:60]}...: a name longer than 255 bytes (or a path beyond 4096)", name)
    from pathlib import Path
    return Path(os.fsdecode(text))


def _probe_writable(name: str, shown, folder: Path) -> None:
    """Create and remove a temporary file in `folder`: the only test that
    /proc, /sys, read-only mounts and odd permissions all answer truly."""
    import tempfile
    try:
        fd, tmp = tempfile.mkstemp(dir=folder, prefix=".granf-probe-")
    except OSError as exc:
        raise InputError.about(f"{{0}} {shown}: cannot write in {folder} ({exc.strerror or exc})", name) from None
    os.close(fd)
    os.unlink(tmp)


def writable_folder(name: str, folder) -> Path:
    """A folder that is, or can be created as, a writable directory: the
    nearest existing ancestor must be a directory we can write in (probed
    with a temporary file). Checked before anything runs; nothing is left."""
    p = _check_path_text(name, folder)
    if os.path.islink(p) and not p.exists():
        raise InputError.about(f"{{0}} {folder}: a symbolic link to nothing ({os.readlink(p)})", name)
    probe = _nearest_existing(p)
    if os.path.islink(probe) and not probe.exists():
        raise InputError.about(f"{{0}} {folder}: {probe} is a symbolic link to nothing", name)
    if not probe.is_dir():
        raise InputError.about(f"{{0}} {folder}: {probe} is not a directory", name)
    _probe_writable(name, folder, probe)
    return p


def writable_file(name: str, path) -> Path:
    """A file that can be written atomically: not a folder, not a link to
    nothing, in an existing folder we can write in (probed). Checked before
    anything runs; nothing is left."""
    p = _check_path_text(name, path)
    if p.is_dir():
        raise InputError.about(f"{{0}} {path}: is a folder", name)
    if os.path.islink(p) and not p.exists():
        raise InputError.about(f"{{0}} {path}: a symbolic link to nothing ({os.readlink(p)})", name)
    folder = p.absolute().parent
    if not folder.is_dir():
        raise InputError.about(f"{{0}} {path}: folder {folder} does not exist", name)
    _probe_writable(name, path, folder)
    return p
