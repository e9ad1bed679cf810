"""From a scene to a plan of tasks, and the run that executes it.

A plan is a list of tasks, each of one kind:

* ``theory``: one line of the sweep (the points that differ only in the
  figure's x) for one approximation: a single vectorised
  :func:`granf.theory.solve_curve` call when the line runs over alpha in
  shear flow, otherwise one solve per point;
* ``series``: the low-dissipation series of one mixture (common alpha),
  evaluated along its line;
* ``dsmc``: one simulation per distinct DSMC point, however many
  observables, panels or figures use it, with the *effects* its observables
  need (the kernel runs only those; see granf.dsmc).

Nothing here imports the kernel, SymPy or matplotlib until a task needs it:
a theory-only scene never loads the kernel.
"""

from __future__ import annotations

import itertools
import math
import os
import warnings
from collections.abc import Iterable
from dataclasses import dataclass, field, replace

from ..accuracy.model import SIZED_REPLICAS
from ..accuracy.sized import predicted_work
from ..errors import InputError
from ..mixture import Mixture, check_composition
from ..theory.relaxation import check_relaxation
from ..vocabulary import DISCUSSION_MIXTURE, FLOWS, MAX_TIME, QUICK_MEASURE_TIME, QUICK_PARTICLES
from .cache import task_seed
from .schema import SWEEPABLE, Scene
from .spec import DSMCMethod, SeriesMethod, TheoryMethod

__all__ = ["Task", "Plan", "plan", "dsmc_effects", "dsmc_seconds"]

_ALPHAS = ("alpha_11", "alpha_22", "alpha_12")
# The most points a scene's grid may hold (one sweep may hold as many).
MAX_POINTS = 100_000
_LINE = 12            # a sweep of more points than this is a drawn line, not a list of points
# Kernel throughput used for predictions (measured: benchmarks/bench_dsmc.py,
# about 6e6 accepted collisions per second and core at N = 1e4-1e5) and the
# transient the driver typically needs before measuring (reduced time).
_COLLISIONS_PER_SECOND = 5e6
_TRANSIENT = 30.0
QUICK_TOLERANCE = 0.05
STARTUP_SECONDS = 0.5     # a command's imports and the scene's checks, before the first task
# A sized run: seconds per particle and reduced time on one core (the median
# of the gallery's sized runs, 1.0-2.1e-7 between mixtures), the pilot's and
# the sizing's fixed cost, and the share of a second core a run gets (two
# threaded runs take 1.24x one: benchmarks/bench_floor.py).
_SECONDS_PER_PARTICLE_TIME = 1.35e-7
_SIZED_START = 0.1


def _parallel(cores: int) -> float:
    return 1.0 if cores <= 1 else 1 / 1.24


def dsmc_seconds(particles: int, replicas: int, measure_time: float, cores: int) -> float:
    """Predicted wall seconds of a fixed DSMC run: the transient and the
    averaging at the kernel's throughput, the replicas over `cores` threads."""
    work = particles * replicas * (measure_time + _TRANSIENT)
    return 0.05 + work / _COLLISIONS_PER_SECOND / max(1, min(replicas, cores))


def dsmc_effects(flow: str, quantities: Iterable[str], time_series: Iterable[str], distribution: bool) -> dict:
    """The effects a DSMC run needs for these observables (granf.dsmc.run's
    `measure`): the full pressure tensor only when a P component (total or
    partial) is asked, collisional energy only for cooling rates, the
    velocity distribution for it or for the fourth cumulants a2_i."""
    names = set(quantities) | set(time_series)
    bare = {q.split(".", 1)[-1] for q in names}
    tensor = any(q.startswith("P") for q in bare)
    energy = any(q.startswith("zeta") for q in bare) or "zeta" in bare
    return {"streaming": "shear" if flow == "shear" else "thermostat", "tensor": tensor, "energy": energy,
            "time_series": bool(time_series), "distribution": bool(distribution) or "a2" in bare}


@dataclass
class Task:
    kind: str                   # theory | series | dsmc
    key: str                    # unique, stable: what the task computes
    points: list[dict]          # mixture parameters of each point it serves
    settings: dict
    effects: dict = field(default_factory=dict)
    predicted_seconds: float = 0.0   # wall
    cores: int = 1                   # busy while it runs: its CPU seconds are about cores x wall
    counters: dict | None = None
    seconds: float | None = None
    ran_on: str | None = None   # a worker's address, "local", or replica blocks on a cluster
    cached: bool = False        # the result came from the output folder's cache


    def as_dict(self) -> dict:
        out = {"kind": self.kind, "key": self.key, "mixtures": self.points, "settings": self.settings,
               "effects": self.effects, "predicted_seconds": round(self.predicted_seconds, 4),
               "predicted_cpu_seconds": round(self.predicted_seconds * self.cores, 4)}
        if self.counters is not None:
            out["counters"] = self.counters
            out["seconds"] = self.seconds
            out["ran_on"] = self.ran_on
            out["cached"] = self.cached
        return out


@dataclass
class Plan:
    scene: Scene
    points: list[dict]
    tasks: list[Task]
    checked: int | None = None     # DSMC points checked, when only a sample was (plan(check_sample=...))

    @property
    def predicted_seconds(self) -> float:
        """Wall seconds of `granf run`, run serially: its start-up and every task."""
        return STARTUP_SECONDS + sum(t.predicted_seconds for t in self.tasks)

    @property
    def predicted_cpu_seconds(self) -> float:
        return STARTUP_SECONDS + sum(t.predicted_seconds * t.cores for t in self.tasks)

    def as_dict(self) -> dict:
        return {"scene": self.scene.name, "flow": self.scene.flow, "points": len(self.points),
                "predicted_seconds": round(self.predicted_seconds, 3),
                "predicted_cpu_seconds": round(self.predicted_cpu_seconds, 3),
                "tasks": [t.as_dict() for t in self.tasks]}


def _sweep(values: dict, zipped: bool) -> list[dict]:
    """Grid (or zip) of the swept parameters; fixed ones are lists of one."""
    keys = list(values)
    if zipped:
        lengths = {len(values[k]) for k in keys if len(values[k]) > 1}
        if len(lengths) > 1:
            raise InputError("mixture.zip: the zipped sweeps have different lengths "
                             f"({', '.join(f'{k}: {len(values[k])}' for k in keys if len(values[k]) > 1)})")
        n = lengths.pop() if lengths else 1
        return [{k: (values[k][i] if len(values[k]) > 1 else values[k][0]) for k in keys} for i in range(n)]
    total = math.prod(len(values[k]) for k in keys)
    if total > MAX_POINTS:      # refused before the grid is built: 1e10 points would not fit in memory
        raise InputError(f"mixture: the sweeps make a grid of {total:.3g} points ("
                         f"{' x '.join(f'{k}: {len(values[k])}' for k in keys if len(values[k]) > 1)}), more than "
                         f"the {MAX_POINTS:,} a scene may hold; sweep fewer values or zip them (mixture.zip = true)")
    return [dict(zip(keys, combo)) for combo in itertools.product(*(values[k] for k in keys))]


def _mixture_values(values: dict, override: dict | None = None) -> dict:
    vals = {k: list(v) for k, v in values.items() if k in SWEEPABLE}
    if override:
        vals.update({k: list(v) for k, v in override.items() if k in SWEEPABLE})
    return vals


def resolve_point(point: dict) -> dict:
    """Mixture parameters of a point: alpha sets all three pairs, alpha_ij override."""
    d = DISCUSSION_MIXTURE
    a = point.get("alpha", d["alpha"])
    out = {"mass_ratio": point.get("mass_ratio", d["mass_ratio"]),
           "concentration_ratio": point.get("concentration_ratio", d["concentration_ratio"]),
           "size_ratio": point.get("size_ratio", d["size_ratio"])}
    for k in _ALPHAS:
        out[k] = point.get(k, a)
    return out


def mixture_of(point: dict) -> Mixture:
    p = resolve_point(point)
    return Mixture(p["mass_ratio"], p["concentration_ratio"], p["size_ratio"], p["alpha_11"], p["alpha_22"],
                   p["alpha_12"])


def _x_key(scene: Scene, swept: list[str]) -> str | None:
    fig = scene.output.figure
    if fig and fig.x in SWEEPABLE:
        return fig.x
    if fig and fig.x == "dissipation_inverse":
        return "alpha"
    return swept[0] if swept else None


def _lines(points: list[dict], x: str | None) -> list[list[dict]]:
    """Group points into lines: equal in every parameter but x."""
    groups: dict[tuple, list[dict]] = {}
    for p in points:
        key = tuple(sorted((k, v) for k, v in p.items() if k != x))
        groups.setdefault(key, []).append(p)
    return list(groups.values())


def plan(scene: Scene, *, quick: bool = False, check_sample: int | None = None) -> Plan:
    """The tasks of `scene`, with their predicted cost. quick: a smoke version
    (small DSMC runs at the two ends of each DSMC sweep, short curves).
    Four steps: the points of the sweep, then each method's tasks.
    check_sample: check only this many DSMC points, evenly spread over the
    sweep and its two ends (each check solves the theory; `granf plan` of a
    large sweep answers in seconds, `granf run` checks every point)."""
    points, swept = _points(scene, quick)
    x = _x_key(scene, swept)
    methods = scene.methods
    tasks: list[Task] = []
    if methods.theory is not None:
        tasks += _theory_tasks(scene, methods.theory, _lines(points, x), x)
    if methods.series is not None:
        tasks += _series_tasks(methods.series, _lines(points, x), x)
    checked = None
    if methods.dsmc is not None:
        dsmc_tasks, checked = _dsmc_tasks(scene, methods.dsmc, quick, check_sample)
        tasks += dsmc_tasks
    return Plan(scene, points, tasks, checked)


def _points(scene: Scene, quick: bool) -> tuple[list[dict], list[str]]:
    """The sweep's points (each a valid mixture, checked before anything
    runs) and the swept parameters."""
    values = _mixture_values(scene.mixture.values)
    swept = [k for k, v in values.items() if len(v) > 1]
    ds, x = scene.methods.dsmc, _x_key(scene, swept)
    line = len(values.get(x, ())) > _LINE
    if quick:
        values = {k: (v if len(v) <= 12 else [v[i * (len(v) - 1) // 11] for i in range(12)]) for k, v in values.items()}
    try:
        points = _sweep(values, scene.mixture.zip)
        if ds is not None and not scene.mixture.zip and x in ds.sweeps and line:
            # a drawn theory line passes through its DSMC points: the residuals and
            # the captions compare the theory there, not an interpolation of it
            values[x] = sorted(set(values[x]) | {p[x] for p in _dsmc_points(scene, ds, quick)})
            points = _sweep(values, False)
    except InputError as exc:
        raise InputError(f"{scene.source}: {exc}") from None
    for p in points:
        try:
            mixture_of(p)
        except InputError as exc:
            raise InputError(f"{scene.source}: mixture: {exc}") from None
    return points, swept


def _theory_tasks(scene: Scene, theory: TheoryMethod, lines: list[list[dict]], x: str | None) -> list[Task]:
    flow = scene.flow
    quantities = [q for q in scene.observe.quantities
                  if q.split(".", 1)[-1] in FLOWS[flow].theory or q.startswith("species.")]
    tasks = []
    for closure in theory.closures:
        if closure == "sonine":
            continue
        for line in lines:
            tasks.append(Task("theory", f"theory/{closure}/{_line_key(line, x)}", line,
                              {"approximation": "two-temperature", "closure": closure, "vectorised": False,
                               "quantities": quantities, "at_two_temperature_a_star": False},
                              predicted_seconds=0.005 + 4e-3 * len(line)))
    for approx in theory.approximations if "sonine" in theory.closures else ():
        if flow == "cooling" and approx != "two-temperature":
            continue
        for line in lines:
            at_two_t = approx == "single-temperature" and theory.same_a_star
            vectorised = flow == "shear" and x in ("alpha", *_ALPHAS) and len(line) > 1 and not at_two_t
            per = 2e-4 if vectorised else 1e-3
            tasks.append(Task("theory", f"theory/{approx}/{_line_key(line, x)}", line,
                              {"approximation": approx, "vectorised": vectorised, "quantities": quantities,
                               "at_two_temperature_a_star": at_two_t},
                              predicted_seconds=0.002 + per * len(line)))
    return tasks


def _series_tasks(series: SeriesMethod, lines: list[list[dict]], x: str | None) -> list[Task]:
    return [Task("series", f"series/order{series.order}/{_line_key(line, x)}", line,
                 {"order": series.order, "pade": series.pade}, predicted_seconds=0.5 + 1e-5 * len(line))
            for line in lines]


def _dsmc_points(scene: Scene, ds: DSMCMethod, quick: bool) -> list[dict]:
    """The DSMC points: the mixture's sweep, or methods.dsmc's own sweeps."""
    values = _mixture_values(scene.mixture.values, ds.sweeps)
    if quick:
        values = {k: (v if len(v) <= 2 else [v[0], v[-1]]) for k, v in values.items()}
    zipped = scene.mixture.zip and not ds.sweeps
    return _sweep(values, zipped)


def _check_dsmc_point(scene: Scene, point: dict, ds: DSMCMethod, t0: float) -> None:
    """Refused before anything runs: a composition the particle count cannot
    meet, a start the temperature cannot relax from (granf.theory.relaxation)."""
    mixture = mixture_of(point)
    try:
        with warnings.catch_warnings():   # warned once, when the run starts
            warnings.simplefilter("ignore")
            if not ds.tolerance:          # a sized run chooses a particle number that meets it
                check_composition(mixture, ds.particles, ds.allow_coarse)
    except InputError as exc:
        raise InputError(f"{scene.source}: methods.dsmc.particles: {exc}") from None
    try:
        check_relaxation(mixture, scene.flow, t0, ds.measure_time, MAX_TIME)
    except InputError as exc:
        raise InputError(f"{scene.source}: methods.dsmc.{exc}") from None


def _dsmc_tasks(scene: Scene, ds: DSMCMethod, quick: bool, check_sample: int | None) -> tuple[list[Task], int | None]:
    if quick:      # a smoke run: small and short; a sized one to 5% at most (0.2% takes seconds a point)
        ds = replace(ds, particles=min(ds.particles, QUICK_PARTICLES), replicas=1,
                     measure_time=min(ds.measure_time, QUICK_MEASURE_TIME),
                     tolerance=max(ds.tolerance, QUICK_TOLERANCE) if ds.tolerance else 0.0)
    flow, obs = scene.flow, scene.observe
    effects = dsmc_effects(flow, obs.quantities, obs.time_series, obs.distribution)
    threads = ds.threads or None      # not part of the key: results do not depend on it
    seen: dict[str, Task] = {}
    tasks = []
    points = _dsmc_points(scene, ds, quick)
    checked = None
    check = set(range(len(points)))
    if check_sample is not None and len(points) > check_sample:
        check = {round(i * (len(points) - 1) / (check_sample - 1)) for i in range(check_sample)}
        checked = len(check)
    for index, p in enumerate(points):
        for t0 in ds.initial_temperature:
            if index in check:
                _check_dsmc_point(scene, p, ds, t0)
            resolved = resolve_point(p)
            settings: dict = {"particles": ds.particles, "replicas": ds.replicas, "seed": ds.seed,
                              "measure_time": ds.measure_time, "collision_step": ds.collision_step}
            settings["start"] = ds.start
            if ds.tolerance:     # the run is sized for these; they are part of what it computes
                settings["tolerance"] = ds.tolerance
                settings["observables"] = [q for q in obs.quantities if q in FLOWS[flow].sizable]
            settings["initial_temperature"] = t0
            key = "dsmc/" + "/".join(f"{k}={resolved[k]!r}" for k in sorted(resolved)) + \
                  "/" + "/".join(f"{k}={settings[k]!r}" for k in sorted(settings))
            if key in seen:
                seen[key].points.append(p)
                continue
            # The task's own streams: keyed by what it computes, not by when it runs.
            settings["scene_seed"] = settings["seed"]
            if ds.seed_per_task:
                settings["seed"] = task_seed(settings["seed"], key)
            machine = threads or os.cpu_count() or 1
            if ds.tolerance:   # the pilot decides; predicted from the first-Sonine state's error constants
                main, pilot, replicas = predicted_work(mixture_of(p), flow, settings["observables"], ds.tolerance,
                                                       max(ds.replicas, SIZED_REPLICAS))
                cores = min(replicas, machine)
                seconds = _SIZED_START + _SECONDS_PER_PARTICLE_TIME * (
                    main / cores / _parallel(cores) + pilot / min(SIZED_REPLICAS, machine) / _parallel(machine))
            else:
                work = settings["particles"] * settings["replicas"] * (settings["measure_time"] + _TRANSIENT)
                cores = min(settings["replicas"], machine)
                seconds = 0.05 + work / _COLLISIONS_PER_SECOND / cores
            task = Task("dsmc", key, [p], dict(settings, threads=threads), effects, predicted_seconds=seconds,
                        cores=cores)
            seen[key] = task
            tasks.append(task)
    return tasks, checked


def _line_key(line: list[dict], x: str | None) -> str:
    fixed = {k: v for k, v in line[0].items() if k != x}
    return ",".join(f"{k}={v:g}" for k, v in sorted(fixed.items())) or "all"
