"""Atomic file writes: write next to the target, then rename over it, so a
reader (or a process killed mid-write) never sees a half-written file. The
file gets the user's normal permissions (umask), unlike mkstemp's 0600.
A write that fails (a full disk, a file-size limit, a folder in the way)
raises WriteError, one line, and leaves the old file as it was."""

from __future__ import annotations

import os
from contextlib import contextmanager

from .errors import WriteError

__all__ = ["atomic_open", "write_atomic"]


@contextmanager
def atomic_open(path, mode: str = "w", **kwargs):
    """A file object on a temporary next to `path`; on a clean exit it
    replaces `path`, on an exception it is removed and `path` is untouched."""
    from pathlib import Path     # here, not at import: a command's start-up
    path = Path(path)
    tmp = path.with_name(f".{path.name}.{os.getpid()}.tmp")
    try:
        with open(tmp, mode, **kwargs) as fh:
            yield fh
            fh.flush()
            os.fsync(fh.fileno())       # on disk before it replaces the old file
        os.replace(tmp, path)
    except OSError as exc:              # a full disk, a file-size limit, a folder where the file belongs
        raise WriteError(f"cannot write {path}: {exc.strerror or exc}") from None
    finally:
        try:
            tmp.unlink()
        except FileNotFoundError:
            pass


def write_atomic(path, data: str | bytes) -> None:
    """`data` (text as UTF-8, newlines as given, or bytes) to `path`, atomically."""
    if isinstance(data, bytes):
        with atomic_open(path, "wb") as fh:
            fh.write(data)
    else:
        with atomic_open(path, "w", encoding="utf-8", newline="") as fh:
            fh.write(data)
