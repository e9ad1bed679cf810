"""DSMC runs sized to a requested tolerance: a short pilot measures the
constants of the error model (granf.accuracy.model), the model picks the
particles, replicas and averaging time, and the run reports the achieved
error beside the requested one."""

from __future__ import annotations

import math
from collections.abc import Callable, Iterable
from typing import TYPE_CHECKING, Any

from ..errors import InputError, boolean, bounded_positive, fraction, positive_int
from ..mixture import Mixture, particles_for_composition
from ..seeds import derived_seed
from ..vocabulary import FLOWS, MAX_REPLICAS
from .model import SIZED_REPLICAS, Budget, ErrorModel, time_step_bias_floor

if TYPE_CHECKING:                  # the DSMC package loads only where a run is made
    from ..state import State

__all__ = ["run_to_tolerance", "OBSERVABLES", "check_observables", "measure_for", "predicted_work"]

OBSERVABLES = {name: flow.sizable for name, flow in FLOWS.items()}   # what a run can be sized for
TOLERANCE_RANGE = (1e-5, 0.5)
# The pilot: long enough for the slow observables' correlation times (T*,
# a*, gamma: 2-20 reduced times at mu = 10) when they are asked for.
class _Pilot:             # a plain class: a dataclass would slow every command's start-up
    particles = 2000
    replicas = 4
    measure_time = 60.0
    slow_measure_time = 240.0


_PILOT = _Pilot()
# Particles x replicas a pilot may simulate (0.5 GiB of velocities, about a
# second here): beyond, the composition the tolerance asks for is refused up
# front instead of a silent multi-gigabyte pilot.
PILOT_LIMIT = 20_000_000
_SLOW = ("T_star", "a_star", "gamma", "zeta_star")
# The main run starts from the pilot's steady temperature, so its transient is
# shorter than the pilot's (measured over the tolerance tests: about 20 reduced times).
_TRANSIENT_AFTER_PILOT = 20.0
_FIRST_SHARE = 0.6        # of the predicted averaging time, before extending
# Each extension adds at least a quarter of what was averaged: the error
# estimate scatters by ~15% between nested windows (T*'s, tau ~ 6), and a
# step of a few percent would only sample that scatter again.
_MIN_EXTENSION = 1.25
_MAX_EXTENSIONS = 6


# A start at the pilot's temperature is off the steady one by the pilot's
# error, and by what the Gaussian start's missing fourth cumulant does to the
# cooling rate while it builds up (about 1% of T over the first 5 reduced
# times at mu = 10, alpha = 0.75, averaged over 64 replicas). Waiting for
# that instead of the theory's error shortens the transient from 35 to about
# 23 reduced times there, with the same error bars and values (24 fixed runs
# and 40 sized ones, each way).
_GAUSSIAN_START_OFFSET = 0.01


def _start_offset(pilot) -> float | None:
    """How far a start at the pilot's T* can be from the steady T: three of
    the pilot's standard errors plus the Gaussian start's own drift; None
    (the theory's error) where the pilot has no error bar on T*."""
    from ..dsmc import error_or_bound
    err = error_or_bound(pilot, "T_star") / abs(pilot.values["T_star"])
    if not math.isfinite(err) or err <= 0:
        return None
    return 3 * err + _GAUSSIAN_START_OFFSET


def check_observables(observables, flow: str) -> tuple[str, ...]:
    known = OBSERVABLES[flow]
    obs = tuple(observables)
    if not obs:
        raise InputError.about("{0}: give at least one", "observables")
    bad = [o for o in obs if o not in known]
    if bad:
        raise InputError.about(f"{{0}}: {', '.join(bad)} cannot be sized in {flow} flow (choose from "
                               f"{', '.join(known)})", "observables")
    return obs


def measure_for(observables) -> dict:
    """The effects (dsmc.run's `measure`) these observables need."""
    return {"tensor": any(o.startswith("P") for o in observables) or "zeta_star" in observables,
            "energy": "zeta_star" in observables}


def run_to_tolerance(mixture: Mixture, tolerance: float, observables: Iterable[str] = ("P_xy",), *,
                     flow: str = "shear", seed: int = 1, collision_step: float | None = None,
                     threads: int | None = None, on_prediction: Callable[[Budget], None] | None = None,
                     allow_coarse: bool = False, progress: Callable[[float], None] | None = None,
                     client: Any = None, replicas: int | None = None, distribution: bool = False) -> State:
    """Run DSMC until the relative standard error of every observable is
    about `tolerance`, and return its State with
    details["counters"]["tolerance"]: requested, achieved, the prediction, the pilot.

    collision_step: None chooses it so that its time-step bias (model.
    TIME_STEP_BIAS) stays below a third of the tolerance; given, a tolerance
    below twice its bias floor is refused. on_prediction(budget) is called
    before the long run (the CLI prints it on stderr). replicas: of the sized
    run (default model.SIZED_REPLICAS); more make the error bars themselves
    surer (their relative uncertainty is about 1/sqrt(2 (R - 1))).
    distribution: also measure the velocity distribution and the fourth
    cumulants a2_i (granf.dsmc.run's distribution effect), pilot included,
    so that a run which continues the pilot keeps its snapshots too."""
    from .. import dsmc
    from ..dsmc import error_or_bound, max_threads
    tol = bounded_positive("tolerance", tolerance, TOLERANCE_RANGE)
    obs = check_observables(observables, flow)
    floors = {k: time_step_bias_floor(k, 1.0) for k in obs}
    worst = max(floors, key=lambda k: floors[k])
    if collision_step is None:
        step = min(0.01, tol / (3 * floors[worst]))
    else:
        step = fraction("collision_step", collision_step)
        floor = floors[worst] * step
        if floor > tol / 2:
            raise InputError.about(f"{{0}} {tol:g} is below the time-step bias of {worst} at {{1}} "
                                   f"{step:g} (about {floor:.2g}): reduce {{1}} to "
                                   f"{tol / (3 * floors[worst]):.2g} or less, or leave it out to have it chosen",
                                   "tolerance", "collision_step")
    n_replicas = SIZED_REPLICAS if replicas is None else positive_int("replicas", replicas, maximum=MAX_REPLICAS)
    cores = threads or max_threads()          # for the predicted seconds only: never for what runs
    need = particles_for_composition(mixture)
    # With --allow-coarse the composition may be coarse, so the pilot stays small.
    min_n = _PILOT.particles if allow_coarse else int(max(_PILOT.particles, need))
    if min_n * _PILOT.replicas > PILOT_LIMIT:      # refused before anything is allocated or run
        raise InputError.about(f"{{0}} {mixture.concentration_ratio:g}: meeting it within 1% takes "
                               f"N = {need:,}, so the pilot alone would simulate N R = {min_n * _PILOT.replicas:,} "
                               f"({24 * min_n * _PILOT.replicas / 2**30:.1f} GiB of velocities) before the run is "
                               "sized; give a larger ratio, or {1} for a coarser composition",
                               "concentration_ratio", "allow_coarse")
    measure = {**measure_for(obs), "distribution": boolean("distribution", distribution)}
    pilot_time = _PILOT.slow_measure_time if any(o in _SLOW for o in obs) else _PILOT.measure_time
    pilot_settings = dsmc.RunSettings.from_measure(measure, measure_time=pilot_time, collision_step=step)
    pilot_run = dsmc.MeasuredRun.start(mixture, flow, min_n, _PILOT.replicas, derived_seed(seed, "pilot"),
                                       pilot_settings, threads=threads, allow_coarse=allow_coarse)
    pilot = pilot_run.measure()
    pilot_info = {"particles": min_n, "replicas": pilot.details["settings"]["replicas"], "measure_time": pilot_time,
                  "wall_seconds": pilot.details["counters"]["wall_seconds"],
                  "transient_reduced_time": pilot.details["counters"]["transient_reduced_time"]}
    model = ErrorModel.from_run(pilot, obs)
    budget = model.budget(tol, obs, cores=cores, collision_step=step, min_particles=min_n,
                          transient=_TRANSIENT_AFTER_PILOT, replicas=n_replicas)
    if on_prediction is not None:
        on_prediction(budget)
    # Where the budget is the pilot's own particles and replicas, the pilot is
    # the run: it is continued (its transient and samples kept), not repeated.
    reused = client is None and budget.particles <= min_n and budget.replicas == _PILOT.replicas
    first = round(_FIRST_SHARE * budget.measure_time, 1)
    if reused:
        measured, result, wall = pilot_run, pilot, float(pilot.details["counters"]["wall_seconds"])
        if pilot.details["counters"]["measured_reduced_time"] < first:
            result = measured.extend(first, progress=progress)
            wall += result.details["counters"]["wall_seconds"]
    else:
        start, offset = 1.0, None
        if flow == "shear":   # from the pilot's steady temperature, relative to the start's theory
            _, state = dsmc.start_state(mixture, flow)
            try:
                start = pilot.values["T_star"] / state.T_star
                offset = _start_offset(pilot)
            except (AttributeError, KeyError):
                start, offset = 1.0, None
        # The pilot's constants are uncertain (a short run; tau of T* is ~20 reduced
        # times), so the run is asked for a little less than predicted and then
        # extended, from its own better estimate, until the tolerance is met.
        settings = dsmc.RunSettings.from_measure(measure, measure_time=first, collision_step=step,
                                                 initial_temperature=start, start_offset=offset)
        measured = dsmc.MeasuredRun.start(mixture, flow, budget.particles, budget.replicas, seed, settings,
                                          threads=threads, allow_coarse=allow_coarse, client=client)
    try:
        if not reused:
            result = measured.measure(progress=progress)
            wall = result.details["counters"]["wall_seconds"]
        extensions = 0
        while extensions < _MAX_EXTENSIONS:
            worst_ratio = max(error_or_bound(result, k) / abs(result.values[k]) / tol for k in obs)
            if worst_ratio <= 1.0:
                break
            measured_time = result.details["counters"]["measured_reduced_time"]
            # the work still needed, from K learned so far: the run's own (its
            # samples include the pilot's when it continues it), else pooled
            # with the pilot's, so that one over-reported error does not
            # quadruple the run (T* at mu = 10: K 3x the pilot's, once in ten seeds)
            current = ErrorModel.from_run(result, obs)
            learned = current if reused else model.pooled(current)
            needed = learned.measure_time(tol, obs, result.details["settings"]["particles"], result.details["settings"]["replicas"])
            factor = min(max(needed / measured_time, _MIN_EXTENSION), 4.0)
            result = measured.extend(round(measured_time * factor, 1), progress=progress)
            wall += result.details["counters"]["wall_seconds"]
            extensions += 1
    finally:
        measured.close()
    result.details["counters"]["wall_seconds"] = wall
    achieved = {k: error_or_bound(result, k) / abs(result.values[k]) for k in obs}
    result.details["counters"]["tolerance"] = {
        "requested": tol, "observables": list(obs), "achieved": achieved,
        "prediction": budget.as_dict(), "model": model.as_dict(),
        "pilot": dict(pilot_info, reused=reused),
        "time_step_bias": {k: floors[k] * step for k in obs}, "extensions": extensions,
        "seconds": wall if reused else wall + pilot_info["wall_seconds"]}
    result.details["settings"]["tolerance"] = tol
    missed = {k: v for k, v in achieved.items() if v > tol}
    result.details["counters"]["tolerance"]["met"] = not missed
    if missed:
        import warnings

        from ..errors import ResultCaveat
        warnings.warn(f"tolerance {tol:g} not met after {extensions} extensions: "
                      + ", ".join(f"{k} {v:.3%}" for k, v in missed.items())
                      + " (the error bars are right; ask for a smaller tolerance to run longer)",
                      ResultCaveat, stacklevel=2)
    return result


# K_X / (2 sigma_X^2), the integrated autocorrelation time behind each
# observable's error constant against the equilibrium-fluctuation variance
# of the first-Sonine state (model.prior_variance): medians over the 91 sized
# runs of the gallery's scenes (alpha 0.5 ... 0.95, mu 1 ... 10; a spread of
# 3-10x either way per run), in units of the slow mode's relaxation time 1/zeta*
# for the slow observables and of reduced time for the others.
# `python benchmarks/bench_plan.py` checks the predictions they make.
_PRIOR_TAU = {"T_star": 2.7, "a_star": 2.1, "gamma": 0.32, "zeta_star": 0.32, "P_xy": 0.32, "P_xx": 0.28,
              "P_yy": 0.51, "P_zz": 0.77}
_PRIOR_K = 25.0         # where the theory gives no prior: K of gamma at mu = 10
# A scarce species costs more than its prior says (its pilot sees few
# particles, the run is extended): x 2.2-3.8 at x_1 = 0.09 and x 14 at
# x_1 = 0.01 in the validity scene's sized runs, none at x_1 = 0.25 (figs. 5
# and 6), hence (0.25 / x_min)^0.85 below a quarter.
_SCARCE_SHARE, _SCARCE = 0.25, 0.85


_TENSOR = ("P_xx", "P_yy", "P_zz", "P_xy")


def predicted_work(mixture: Mixture, flow: str, observables: Iterable[str], tolerance: float,
                   replicas: int = SIZED_REPLICAS) -> tuple[float, float, int]:
    """Before any run: the particle x reduced-time of a run sized to
    `tolerance` (its main run with its transient, and its pilot) and the
    main run's replicas, from the error constants K_X = 2 tau_X sigma_X^2
    that the first-Sonine state predicts (a plan's estimate; the pilot then
    measures them)."""
    from .. import theory
    from ..theory.relaxation import relaxation_time
    from .model import prior_variance
    obs = tuple(observables)
    ks = []
    try:
        prior = theory.solve(mixture) if flow == "shear" else theory.cooling(mixture)
    except InputError:
        prior = None
    slow = relaxation_time(mixture, flow) or 1.0
    for k in obs:
        var = prior_variance(k, prior) if prior is not None else None
        if var:
            ks.append(2 * _PRIOR_TAU.get(k, 0.5) * (slow if k in _SLOW else 1.0) * var)
    x_min = min(mixture.x1, mixture.x2)
    work = max(ks, default=_PRIOR_K) / tolerance ** 2 * max(1.0, _SCARCE_SHARE / x_min) ** _SCARCE
    need = max(_PILOT.particles, particles_for_composition(mixture))
    n = max(need, math.ceil(work / (replicas * 100.0)))
    t = max(100.0, work / (n * replicas))
    pilot_time = _PILOT.slow_measure_time if any(o in _SLOW for o in obs) else _PILOT.measure_time
    pilot = need * _PILOT.replicas * (_TRANSIENT_AFTER_PILOT + pilot_time)
    return n * replicas * (t + _TRANSIENT_AFTER_PILOT), pilot, replicas
