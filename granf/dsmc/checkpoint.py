"""Checkpoint files: a header (JSON) and named arrays in one NumPy .npz
archive, written atomically, read back with the format and the granf
version checked. What goes in is the caller's: Simulation.snapshot() (the
arrays the kernel advances, the counters and clocks) and, for a measured
run, LoopState.snapshot() (the samples so far) and its settings; they come
back through Simulation.restore() and LoopState.restore(). This module
knows the file, not what is in it.

A checkpoint of another granf version, or a file that is not a complete
checkpoint, is refused with one line.
"""

from __future__ import annotations

import json
import os
from typing import TYPE_CHECKING

import numpy as np

from ..atomic import atomic_open
from ..errors import InputError
from ..jsonio import dumps

if TYPE_CHECKING:     # pathlib and zipfile load where a checkpoint is (start-up)
    from pathlib import Path

__all__ = ["write", "read", "FORMAT"]

FORMAT = 5    # the layout of header and arrays (a snapshot's moments: distribution.MOMENTS)


def _version() -> str:
    from importlib.metadata import PackageNotFoundError, version
    try:
        return version("granf")
    except PackageNotFoundError:
        return "0+unknown"


def _checksum(header: dict, arrays: dict) -> str:
    """sha256 over the header (without its checksum) and every array's name,
    dtype, shape and bytes: an edit of either after writing shows."""
    import hashlib
    h = hashlib.sha256(dumps({k: v for k, v in header.items() if k != "checksum"}).encode())
    for name in sorted(arrays):
        a = np.ascontiguousarray(arrays[name])
        h.update(f"\0{name}\0{a.dtype.str}\0{a.shape}\0".encode())
        h.update(a.tobytes())
    return h.hexdigest()


def write(path, header: dict, arrays: dict) -> None:
    """Write `header` (JSON-able; the format, granf version and a checksum
    of header and arrays are added) and `arrays` to `path` atomically: a
    reader sees the old file or the new one, never part of one. A Ctrl-C
    during the write waits for it (the checkpoint is what it asked for)."""
    import signal
    import threading
    header = dict(header, format=FORMAT, granf=_version())
    header["checksum"] = _checksum(header, arrays)
    payload = dict(arrays, header=np.frombuffer(dumps(header).encode(), dtype=np.uint8))
    from pathlib import Path
    path = Path(path)
    main = threading.current_thread() is threading.main_thread()
    if main:
        signal.pthread_sigmask(signal.SIG_BLOCK, {signal.SIGINT})
    try:
        with atomic_open(path, "wb") as fh:
            np.savez(fh, allow_pickle=False, **payload)
    finally:
        if main:
            signal.pthread_sigmask(signal.SIG_UNBLOCK, {signal.SIGINT})
    _remove_stale(path)


def _remove_stale(path: Path) -> None:
    """Temporary files of writers of `path` that were killed mid-write
    (SIGKILL leaves them; the checkpoint itself is whole): removed once a
    later write succeeds. A writer that is still alive keeps its own."""
    for old in path.parent.glob(f".{path.name}.*.tmp"):
        try:
            pid = int(old.name[len(path.name) + 2:-4])
            os.kill(pid, 0)
        except ValueError:
            continue
        except ProcessLookupError:
            old.unlink(missing_ok=True)
        except PermissionError:
            continue


def read(path) -> tuple[dict, dict]:
    """(header, arrays) of a checkpoint written by this granf version."""
    import zipfile
    try:
        with np.load(path, allow_pickle=False) as z:
            arrays = {k: z[k] for k in z.files}
        header = json.loads(bytes(arrays.pop("header")).decode())
        if not isinstance(header, dict):
            raise ValueError("header")
    except FileNotFoundError:
        raise InputError(f"checkpoint {path}: no such file") from None
    except (OSError, EOFError, ValueError, KeyError, zipfile.BadZipFile, UnicodeDecodeError, json.JSONDecodeError):
        raise InputError(f"checkpoint {path}: not a granf checkpoint (damaged or another kind of file)") from None
    if header.get("format") != FORMAT or header.get("granf") != _version():
        raise InputError(f"checkpoint {path}: written by granf {header.get('granf')} (format {header.get('format')}); "
                         f"this is granf {_version()}: rerun it from the start")
    if header.get("checksum") != _checksum(header, arrays):
        raise InputError(f"checkpoint {path}: its header or state was changed after it was written (the checksum "
                         "does not match); rerun it from the start")
    return header, arrays
