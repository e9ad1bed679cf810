"""A DSMC task of a plan as data: its specification (what a worker needs),
the function that computes it anywhere, and its result back as a granf.State.

A task travels as its specification (a few numbers) and comes back as its
averages, errors and counters (and a time series or distribution only when
the scene asks for them): large arrays never travel.
"""

from __future__ import annotations

import os
import socket
import sys
import time
from typing import Any

import numpy as np

from ..state import is_value
from .planner import Task, resolve_point, mixture_of

__all__ = ["dsmc_spec", "compute_dsmc", "dsmc_result"]


def dsmc_spec(task: Task, flow: str, allow_coarse: bool) -> dict:
    """Everything the result of a DSMC task depends on (threads excepted:
    results do not depend on them)."""
    st = task.settings
    spec: dict[str, Any] = {"kind": "dsmc", "key": task.key, "flow": flow, "mixture": resolve_point(task.points[0]),
            "settings": {k: st[k] for k in ("particles", "replicas", "seed", "measure_time", "collision_step",
                                            "initial_temperature", "scene_seed")},
            "effects": dict(task.effects), "allow_coarse": bool(allow_coarse)}
    if st.get("start", "theory") != "theory":
        spec["settings"]["start"] = st["start"]
    if st.get("tolerance"):
        spec["settings"]["tolerance"] = st["tolerance"]
        spec["tolerance_observables"] = list(st["observables"])
    return spec


def _this_worker():
    """The Dask worker running this task, or None (a worker has imported
    distributed already; elsewhere it is not imported just to ask)."""
    if "distributed" not in sys.modules:
        return None
    try:
        return sys.modules["distributed"].get_worker()
    except ValueError:
        return None


def _worker_threads() -> int | None:
    """On a Dask worker running k tasks at once, the kernel gets cores/k
    threads, so the machine's cores are used once (GRANF_THREADS overrides)."""
    w = _this_worker()
    if w is None or "GRANF_THREADS" in os.environ:
        return None
    return max(1, (os.cpu_count() or 1) // max(1, int(getattr(w.state, "nthreads", 1))))


def _where() -> str:
    w = _this_worker()
    return w.address if w is not None else f"local:{socket.gethostname()}"


def compute_dsmc(spec: dict, progress=None, client=None, threads: int | None = None) -> dict:
    """Run the DSMC task `spec` here (or, with `client`, its replicas in blocks
    over the cluster) and return its payload: values, errors, species,
    counters, settings, the time series and distribution if asked, the
    seconds it took and where it ran."""
    import warnings

    from ..errors import ResultCaveat
    with warnings.catch_warnings():
        warnings.simplefilter("ignore", ResultCaveat)      # the scene says them, with the task's name
        return _compute_dsmc(spec, progress, client, threads)


def _compute_dsmc(spec: dict, progress, client, threads) -> dict:
    from .. import dsmc
    t0 = time.perf_counter()
    st = spec["settings"]
    mixture = mixture_of(spec["mixture"])
    effects = spec["effects"]
    if st.get("tolerance"):     # sized by a pilot: particles, replicas, measure_time and the step chosen
        from ..accuracy import run_to_tolerance
        from ..accuracy.model import SIZED_REPLICAS
        r = run_to_tolerance(mixture, st["tolerance"], spec["tolerance_observables"], flow=spec["flow"],
                             seed=st["seed"], threads=threads or _worker_threads(),
                             allow_coarse=spec["allow_coarse"], progress=progress, client=client,
                             replicas=max(st["replicas"], SIZED_REPLICAS), distribution=effects["distribution"])
        return _payload(r, t0, client)
    r = dsmc.run(mixture, flow=spec["flow"], particles=st["particles"], replicas=st["replicas"], seed=st["seed"],
                 measure_time=st["measure_time"], collision_step=st["collision_step"],
                 initial_temperature=st["initial_temperature"], start=st.get("start", "theory"),
                 time_series=effects["time_series"],
                 measure=effects, progress=progress, threads=threads or _worker_threads(),
                 allow_coarse=spec["allow_coarse"], client=client)
    return _payload(r, t0, client)


def _payload(r, t0: float, client) -> dict:
    """A run's State as plain mappings (JSON for the cache and the cluster):
    its measured values and their errors by flat name, the diagnostics among
    the values, and the details that say what a number is."""
    d = r.details
    ts = None if d["time_series"] is None else {k: np.asarray(v).tolist() for k, v in d["time_series"].items()}
    values = {k: v for k, v in r.values.items() if is_value(v)}
    errors = {k: e.value for k, e in r.errors.items()}
    for k, (v, e) in d["diagnostics"].items():
        values[k], errors[k] = v, e
    return {"values": values, "errors": errors,
            "error_lower_bounds": d["error_lower_bounds"], "held": d["held"], "counters": d["counters"],
            "settings": d["settings"], "time_series": ts, "distribution": d["distribution"],
            "seconds": time.perf_counter() - t0,
            "ran_on": "replica blocks on the cluster" if client is not None else _where()}


def dsmc_result(spec: dict, payload: dict):
    """The payload as the run's granf.State."""
    from ..dsmc.measured import DIAGNOSTICS
    from ..state import State
    mixture = mixture_of(spec["mixture"])
    ts = None if payload["time_series"] is None else {k: np.asarray(v) for k, v in payload["time_series"].items()}
    settings = dict(payload["settings"], scene_seed=spec["settings"]["scene_seed"])
    diagnostics = {k: (v, payload["errors"][k]) for k, v in payload["values"].items() if k in DIAGNOSTICS}
    details = {"counters": dict(payload["counters"]), "settings": settings, "time_series": ts, "velocities": None,
               "units": None, "distribution": payload["distribution"], "held": dict(payload["held"]),
               "error_lower_bounds": dict(payload["error_lower_bounds"]), "diagnostics": diagnostics}
    errors = {k: e for k, e in payload["errors"].items() if k not in diagnostics}
    return State.from_values("dsmc", spec["flow"], mixture, payload["values"], errors, details=details)
