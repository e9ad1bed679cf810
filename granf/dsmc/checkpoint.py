"""Checkpoints: a Simulation (and, for a measured run, where it stands) in
one file, written atomically, from which the run continues to exactly the
values and errors of the uninterrupted run with the same seed.

The file is a NumPy .npz archive: the arrays the kernel advances (velocities,
generator states, bounds, carries), the counters and clocks, the samples
taken so far, and a JSON header with the format, the granf version, the
mixture and the settings. A checkpoint of another granf version, or a file
that is not a complete checkpoint, is refused with one line.
"""

from __future__ import annotations

import json
import os
import zipfile
from pathlib import Path

import numpy as np

from ..errors import InputError
from ..mixture import Mixture

__all__ = ["save", "load", "FORMAT"]

FORMAT = 1


def _version() -> str:
    from .. import __version__
    return __version__


def save(path, sim, loop=None, run_settings: dict | None = None) -> None:
    """Write `sim` (and a measured run's loop and settings) to `path` atomically."""
    u = sim.units
    header = {"format": FORMAT, "granf": _version(), "mixture": sim.mixture.as_dict(), "flow": sim.flow,
              "engine": sim.engine, "seed": int(sim.seed), "replicas": sim.replicas, "threads": sim.threads,
              "first_replica": sim.first_replica, "steps": int(sim.steps), "time": sim.time, "kernel_seconds": sim.kernel_seconds,
              "units": {"n1": u.n1, "n2": u.n2, "masses": list(u.masses), "densities": list(u.densities),
                        "diameters": list(u.diameters), "shear_rate": u.shear_rate},
              "run": run_settings, "loop": None}
    arrays = {"velocities": sim.velocities, "state": sim.state, "g_max": sim.g_max, "carry": sim.carry,
              "counters": sim.counters, "effects": sim.effects}
    if loop is not None:
        r = loop.record
        header["loop"] = {"reduced_time": loop.reduced_time, "t_ref": loop.t_ref, "samples": r.n,
                          "histograms": len(loop.histograms)}
        if r.n:
            arrays.update(moments=r.moments, energy=r.energy, intervals=r.intervals, sample_steps=r.steps,
                          reduced_times=r.reduced_times, times=r.times)
        for k, (t, counts, sums) in enumerate(loop.histograms):
            arrays[f"hist_{k}_time"] = np.array(t)
            arrays[f"hist_{k}_counts"] = counts
            arrays[f"hist_{k}_sums"] = sums
    arrays["header"] = np.frombuffer(json.dumps(header).encode(), dtype=np.uint8)
    path = Path(path)
    tmp = path.with_name(f".{path.name}.{os.getpid()}.tmp")
    try:
        with open(tmp, "wb") as fh:
            np.savez(fh, **arrays)
        os.replace(tmp, path)
    finally:
        if tmp.exists():
            tmp.unlink()


def load(path):
    """(Simulation, loop or None, run settings or None) from a checkpoint."""
    from .stepping import _Loop, _Record
    from .state import Simulation, SimulationUnits
    try:
        with np.load(path, allow_pickle=False) as z:
            data = {k: z[k] for k in z.files}
        header = json.loads(bytes(data.pop("header")).decode())
    except FileNotFoundError:
        raise InputError(f"checkpoint {path}: no such file") from None
    except (OSError, ValueError, KeyError, zipfile.BadZipFile, UnicodeDecodeError, json.JSONDecodeError):
        raise InputError(f"checkpoint {path}: not a granf checkpoint (damaged or another kind of file)") from None
    if header.get("format") != FORMAT or header.get("granf") != _version():
        raise InputError(f"checkpoint {path}: written by granf {header.get('granf')} (format {header.get('format')}); "
                         f"this is granf {_version()}: rerun it from the start")
    try:
        sim = Simulation.__new__(Simulation)
        sim.mixture = Mixture(**header["mixture"])
        sim.flow, sim.engine, sim.seed = header["flow"], header["engine"], header["seed"]
        sim.replicas, sim.threads = header["replicas"], header["threads"]
        sim.first_replica = header["first_replica"]
        uu = header["units"]
        sim.units = SimulationUnits(uu["n1"], uu["n2"], tuple(uu["masses"]), tuple(uu["densities"]),
                                    tuple(uu["diameters"]), uu["shear_rate"])
        sim.restitution = np.array(sim.mixture.alphas, dtype=float)
        sim.velocities = np.asfortranarray(data["velocities"])
        sim.state = np.asfortranarray(data["state"])
        sim.g_max = np.asfortranarray(data["g_max"])
        sim.carry = np.asfortranarray(data["carry"])
        sim.counters, sim.effects = data["counters"].copy(), data["effects"].copy()
        sim.steps, sim.time, sim.kernel_seconds = header["steps"], header["time"], header["kernel_seconds"]
        if sim.velocities.shape != (3, uu["n1"] + uu["n2"], sim.replicas) or sim.state.shape != (4, sim.replicas):
            raise ValueError("shapes")
        loop = None
        if header["loop"] is not None:
            lh = header["loop"]
            record = _Record()
            if lh["samples"]:
                record.append(data["moments"], data["energy"], 0.0, 0, data["reduced_times"], data["times"])
                record._dt, record._steps = list(data["intervals"]), list(data["sample_steps"])
            histograms = [(float(data[f"hist_{k}_time"]), data[f"hist_{k}_counts"], data[f"hist_{k}_sums"])
                          for k in range(lh["histograms"])]
            loop = _Loop(record, lh["reduced_time"], lh["t_ref"], histograms)
    except (KeyError, ValueError, TypeError, InputError):
        raise InputError(f"checkpoint {path}: incomplete or inconsistent (damaged?)") from None
    return sim, loop, header["run"]
