"""What a request may cost on this machine before granf refuses it.

Every command that can start a long computation predicts its seconds and
bytes first (the DSMC cost model, a scene's plan) and passes them here:
beyond LONG_SECONDS it is refused in one line that gives the prediction and
names --allow-long; beyond the machine's memory it is refused whatever the
flag, since it could not run. The limit is GRANF_LONG_SECONDS when that is
set (CI and tests lower it).
"""

from __future__ import annotations

import os

from .errors import InputError

__all__ = ["LONG_SECONDS", "long_seconds", "machine_memory", "check_budget", "dsmc_bytes", "human_seconds",
           "human_bytes"]

LONG_SECONDS = 300.0


def long_seconds() -> float:
    value = os.environ.get("GRANF_LONG_SECONDS")
    try:
        return float(value) if value else LONG_SECONDS
    except ValueError:
        raise InputError(f"GRANF_LONG_SECONDS must be a number of seconds, got {value!r}") from None


def machine_memory() -> int:
    """Physical memory in bytes (what a run may use at most)."""
    try:
        return os.sysconf("SC_PAGE_SIZE") * os.sysconf("SC_PHYS_PAGES")
    except (ValueError, OSError, AttributeError):     # not POSIX: no limit known
        return 2**62


def dsmc_bytes(particles: int, replicas: int, samples: int = 0) -> int:
    """A DSMC run's memory: the velocities (3 doubles a particle) and the
    kernel's copy of them at a checkpoint or a measurement, and per sample
    the moments of both species (6 + 2 doubles) of every replica."""
    return 2 * 24 * particles * replicas + 8 * 8 * samples * replicas


def human_seconds(s: float) -> str:
    if s < 120:
        return f"{s:.3g} s"
    if s < 7200:
        return f"{s / 60:.3g} min"
    return f"{s / 3600:.3g} h"


def human_bytes(b: float) -> str:
    for unit, size in (("GB", 1e9), ("MB", 1e6), ("kB", 1e3)):
        if b >= size:
            return f"{b / size:.3g} {unit}"
    return f"{b:.0f} B"


def check_budget(what: str, seconds: float, nbytes: float, allow_long: bool, flag: str = "--allow-long") -> None:
    """Refuse `what` when its predicted memory exceeds the machine's, or its
    predicted seconds LONG_SECONDS (unless allow_long); InputError, one line."""
    memory = machine_memory()
    if nbytes > memory:
        raise InputError(f"{what} would need about {human_bytes(nbytes)} of memory (predicted; "
                         f"{human_seconds(seconds)}), more than this machine's {human_bytes(memory)}")
    limit = long_seconds()
    if seconds > limit and not allow_long:
        raise InputError(f"{what} is predicted to take {human_seconds(seconds)} and {human_bytes(nbytes)} of memory, "
                         f"beyond the {human_seconds(limit)} granf runs without asking: give {flag} to run it")
