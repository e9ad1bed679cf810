"""DSMC task results, content-addressed, under a scene's output folder.

A task's result depends only on its specification (the mixture, the flow,
the settings with the task's own seed, the effects) and on the granf version
that computed it; its cache key is the SHA-256 of exactly those, as
canonical JSON. A run writes each task's result as soon as it has it
(atomically), so a run stopped midway keeps every finished task and the same
command, run again, computes only the missing ones.

Entries are JSON: floats round-trip exactly (Python writes the shortest repr
that reads back to the same double).
"""

from __future__ import annotations

import hashlib
import json
from pathlib import Path

from ..atomic import atomic_open
from ..jsonio import dumps

from ..seeds import derived_seed

__all__ = ["task_seed", "spec_hash", "TaskCache", "FOLDER"]

FOLDER = ".granf-cache"


def task_seed(scene_seed: int, key: str) -> int:
    """The 64-bit seed of the task with this key: numpy's SeedSequence of the
    scene's seed, spawned at a child keyed by the task itself (granf.seeds).
    Never the order in which tasks run or finish, and unchanged when other
    points are added to the sweep."""
    return derived_seed(scene_seed, key)


# The layout of a cached DSMC payload (scenes.tasks._payload): a cache of another layout is not read.
PAYLOAD_FORMAT = 2


def spec_hash(spec: dict) -> str:
    from .. import __version__
    canonical = dumps({"granf": __version__, "payload": PAYLOAD_FORMAT, **spec}, sort_keys=True, separators=(",", ":"))
    return hashlib.sha256(canonical.encode()).hexdigest()


# What every cached payload holds (scenes.tasks builds it).
PAYLOAD_KEYS = frozenset({"values", "errors", "error_lower_bounds", "held", "counters", "settings", "time_series",
                          "distribution"})


class TaskCache:
    """Results by specification hash, in `folder`/.granf-cache/."""

    def __init__(self, folder):
        self.root = Path(folder) / FOLDER

    def _path(self, h: str) -> Path:
        return self.root / f"{h}.json"

    def get(self, h: str) -> dict | None:
        """The cached payload of `h`, or None (missing, damaged or of another
        specification: computed again, and the entry rewritten)."""
        try:
            with open(self._path(h), encoding="utf-8") as fh:
                entry = json.load(fh)
        except (OSError, ValueError):
            return None
        if not isinstance(entry, dict) or entry.get("hash") != h or not PAYLOAD_KEYS <= entry.keys():
            return None
        return entry

    def put(self, h: str, payload: dict) -> None:
        """Keep `payload`; a cache that cannot be written (read-only, or
        .granf-cache not a folder) costs a recomputation later, so it is a
        warning, not a failure of the run whose results are at hand."""
        try:
            if self.root.exists() and not self.root.is_dir():
                raise NotADirectoryError(f"{self.root} is not a folder")
            if self._path(h).is_dir():
                raise IsADirectoryError(f"{self._path(h)} is a folder")
            self.root.mkdir(parents=True, exist_ok=True)
            with atomic_open(self._path(h), "w", encoding="utf-8") as fh:
                fh.write(dumps({"hash": h, **payload}))
        except OSError as exc:
            import warnings
            from ..errors import GranfWarning
            warnings.warn(f"result not cached ({exc.strerror or exc}): a rerun computes it again",
                          GranfWarning, stacklevel=2)
