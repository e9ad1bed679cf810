"""The measured run: DSMC driven to its steady (shear) or self-similar
(cooling) state, the transient detected, the steady part averaged with
standard errors, and the result packaged.

`run` is four steps, each its own function: the starting state
(:func:`_starting_state`), stepping until steady (:func:`.stepping.run_to_steady`),
the statistics of the steady part (:func:`.reduced.steady_statistics`) and the
packaging (:func:`_package`).
"""

from __future__ import annotations

import math
import os
import time
from collections.abc import Callable
from dataclasses import asdict, dataclass, replace
from dataclasses import fields as dataclass_fields
from typing import Any

import numpy as np

from ..errors import InputError, boolean, fraction, positive_finite, positive_int, writable_file
from ..mixture import Mixture
from ..state import Error, Species, State, species_key, tensor
from ..vocabulary import DSMC_STARTS, MAX_TIME, SPECIES_FIELDS
from .checkpoint import read as read_checkpoint
from .checkpoint import write as write_checkpoint
from .distribution import distribution as velocity_distribution
from .record import LoopState
from ..theory.relaxation import SLOW_QUANTITIES, check_relaxation, relaxation_time
from .reduced import reduced_observables, steady_statistics
from .state import EFFECTS, MEASURE_ENERGY, MEASURE_TENSOR, PAIRS, Simulation, check_composition
from .stepping import run_to_steady
from .units import SimulationUnits

__all__ = ["error_or_bound", "RunSettings", "MeasuredRun", "run", "resume"]

# progress: True for a bar on stderr (as run_scene's progress=True), or a
# callable, progress(reduced_time) after every chunk; None or False: quiet.
Progress = Callable[[float], None] | bool | None
CLUSTER_LIMITS = "replicas on a cluster (client): not with checkpoints, distributions or the NumPy engine"
DEFAULT_COLLISION_STEP = {"shear": 0.01, "cooling": 0.05, "free": 0.05}
STARTS = DSMC_STARTS
# How far the best closure's steady T* can lie from the simulation's: its
# largest error on the committed validity map (docs/validity: 3.2%, at the
# tracer point mu = 10, delta = 0.01), and the Gaussian start's own drift
# while its fourth cumulants build up (about 1% of T, see
# granf.accuracy.sized). The transient waits for this offset to decay
# instead of first Sonine's (1 - alpha_min)/2.
CLOSURE_START_OFFSET = 0.032 + 0.01
_TIME_SERIES_KEYS = ("T_star", "gamma", "P_xx", "P_yy", "P_zz", "P_xy", "a_star", "zeta_star")


_COMPONENTS = ("xx", "yy", "zz", "xy", "xz", "yz")
# A run's checks that are not State values (details["diagnostics"]).
DIAGNOSTICS = ("energy_balance", "energy_balance_1", "energy_balance_2")


def _state(mixture: Mixture, flow: str, values: dict, errors: dict, species: list, counters: dict, settings: dict,
           time_series: dict | None, velocities: np.ndarray | None, units: SimulationUnits,
           distribution: dict | None) -> State:
    """A measured run as a granf.State: each value with its standard error.

    A value the run did not measure is NaN (and left out of the JSON); one
    that is its starting state held (counters["unrelaxed"]) is NaN, and
    details["held"] maps it to the state it held; an error that is only a
    lower bound (counters["too_short_for"]) is not in `errors` but in
    details["error_lower_bounds"]. The shear energy balance, a check of the
    run rather than an observable, is in details["diagnostics"] as name ->
    (value, standard error). details also holds counters, settings,
    time_series, velocities (keep_velocities), units and distribution."""
    held = set(counters.get("unrelaxed", ()))
    short = set(counters.get("too_short_for", ()))
    nan = math.nan
    v = {k: (nan if k in held else x) for k, x in values.items()}
    errs = {k: Error(e, "statistical") for k, e in errors.items()
            if k not in held and k not in short and k not in DIAGNOSTICS}
    records = []
    for i, sp in enumerate(species, 1):
        records.append(Species(sp.get("T_over_T", nan), sp.get("zeta", nan),
                               tensor(*(sp.get(f"P_{c}", nan) for c in _COMPONENTS)), sp.get("a2")))
        errs.update({species_key(i, k[:-4]): Error(e, "statistical") for k, e in sp.items() if k.endswith("_err")})
    shear = flow == "shear"
    details = {"counters": counters, "settings": settings, "time_series": time_series, "velocities": velocities,
               "units": units, "distribution": distribution, "held": {k: values[k] for k in sorted(held)},
               "error_lower_bounds": {k: errors[k] for k in sorted(short) if k not in held},
               "diagnostics": {k: (values[k], errors[k]) for k in DIAGNOSTICS if k in values}}
    return State("dsmc", flow, mixture, v.get("gamma", nan), v.get("zeta_star", nan),
                 tensor(*(v.get(f"P_{c}", nan) for c in _COMPONENTS)), (records[0], records[1]),
                 a_star=v.get("a_star", nan) if shear else None, T_star=v.get("T_star", nan) if shear else None,
                 errors=errs, details=details)


def error_or_bound(state: State, name: str) -> float:
    """A run's standard error of `name`, or, where the run was too short for
    it (counters["too_short_for"]), its lower bound; NaN if neither."""
    e = state.errors.get(name)
    return e.value if e is not None else state.details.get("error_lower_bounds", {}).get(name, math.nan)


def _starting_state(mixture: Mixture, flow: str, initial_temperature: float, start: str = "closure"):
    """T(0) in simulation units, the partial pressure tensors to start from
    and how far that start is known to lie from the steady temperature
    (relative; None: as far as first Sonine can be off).

    In shear T(0) is initial_temperature times a theory's steady T, and each
    species an anisotropic Gaussian of that theory's partial pressure
    tensor: start "closure" the best closure's (its T* and stresses within
    about 1% of DSMC, so the transient is short), "sonine" first Sonine's,
    "maxwellian" Maxwellians at one common temperature at first Sonine's T
    (the paper's Eq. 4.2, gamma = 1 at t = 0). In cooling T(0) is
    initial_temperature in simulation units, with "closure" each species a
    Maxwellian at the closure's T_i/T, otherwise one common temperature.
    Where the closure has no state the start falls back to first Sonine's,
    and where that has none to Maxwellians."""
    t_init = positive_finite("initial_temperature", initial_temperature)
    kind, state = start_state(mixture, flow, start)
    if flow != "shear":
        if kind != "closure":
            return t_init, None, None
        return t_init, [np.eye(3) * s["T_over_T"] for s in state.species], None
    if state is None:
        return t_init * mixture.mu12 * mixture.mu21 / (2 * math.pi), None, None
    t_init *= state.T_star * mixture.mu12 * mixture.mu21 / (2 * math.pi)   # T = T* a^2 m1 m2/(2 pi)
    if start == "maxwellian":
        return t_init, None, None
    pressures = [np.array([[s["P_xx"], s["P_xy"], 0.0], [s["P_xy"], s["P_yy"], 0.0], [0.0, 0.0, s["P_zz"]]])
                 for s in state.species]
    return t_init, pressures, (abs(math.log(initial_temperature)) + CLOSURE_START_OFFSET if kind == "closure"
                               else None)


def start_state(mixture: Mixture, flow: str, start: str = "closure") -> tuple[str | None, Any]:
    """("closure", the best closure's state), ("sonine", first Sonine's) or
    (None, None): the theory a start of that name begins from, falling back
    from the closure to first Sonine (shear) where the closure has no
    state. In shear, a run's initial_temperature is relative to its T*."""
    from ..theory import closures
    if start == "closure":
        try:
            return "closure", (closures.steady_shear(mixture, closures.BEST) if flow == "shear"
                               else closures.cooling_state(mixture, closures.BEST))
        except InputError:
            pass
    if flow != "shear":
        return None, None
    from .. import theory
    try:
        return "sonine", theory.solve(mixture)
    except InputError:
        return None, None


def _package(sim: Simulation, flow: str, values: dict, errors: dict, *, tensor: bool, energy_on: bool):
    """The reported values and errors (only what was measured), per species too."""
    public = ["gamma", "a_star", "T_star", "P_xx", "P_yy", "P_zz", "P_xy", "P_xz", "P_yz", "zeta_star",
              "energy_balance"] if flow == "shear" else ["gamma", "zeta_star", "P_xx", "P_yy", "P_zz", "P_xy",
                                                         "P_xz", "P_yz"]
    species = []
    for i in (1, 2):
        d = {}
        for key in SPECIES_FIELDS:
            d[key], d[key + "_err"] = values[f"species{i}.{key}"], errors[f"species{i}.{key}"]
        species.append(d)
    top_values = {k: values[k] for k in public}
    top_errors = {k: errors[k] for k in public}
    for i in (1, 2):
        top_values[f"zeta_{i}"], top_errors[f"zeta_{i}"] = values[f"zeta_{i}"], errors[f"zeta_{i}"]
        if flow == "shear":
            k = f"energy_balance_{i}"
            top_values[k], top_errors[k] = values[k], errors[k]
    unmeasured = (() if tensor else ("P_",)) + (() if energy_on else ("zeta",))
    if not (tensor and energy_on):
        unmeasured += ("energy_balance",)
    for d in (top_values, top_errors, *species):
        for k in [k for k in d if k.startswith(unmeasured)]:
            del d[k]
    return top_values, top_errors, species


@dataclass(frozen=True)
class RunSettings:
    """How a measured run steps, samples and averages; validated on creation
    (a bad value raises InputError naming the field, an unknown field
    TypeError). Times are reduced times nu t (about two collisions per
    particle per unit).

    collision_step, shear_step: dt as fractions of the fastest pair's mean
    free time and of 1/a (collision_step None: the flow's default,
    DEFAULT_COLLISION_STEP). measure_time: reduced time averaged after the
    transient; max_time: the most stepped in all before giving up;
    sample_interval between samples, chunk_time per kernel call.
    initial_temperature: T(0) relative to the start's steady temperature in
    shear (any value converges to the same state: Fig. 1), in simulation
    units otherwise. start: "closure" (each species an anisotropic Gaussian
    of the best closure's partial pressure tensor at its T*: the shortest
    transient), "sonine" (the same from first Sonine) or "maxwellian"
    (Maxwellians at one common temperature, the paper's Eq. 4.2); see
    _starting_state. start_offset: in shear, how far the start is known to
    lie from the steady temperature, relative (a start measured by a pilot
    run); None: what the start says (CLOSURE_START_OFFSET from the closure,
    else as far as first Sonine can be off), so that the transient waits
    for that (granf.theory.relaxation.shortest_transient).
    time_series: keep the per-sample series.
    tensor, energy, distribution: the effects to simulate and measure (the
    pressure tensor; the collisional energy, hence the cooling rates;
    velocity histograms and the fourth cumulants a2_i)."""

    collision_step: float | None = None
    shear_step: float = 0.02
    measure_time: float = 100.0
    max_time: float = MAX_TIME
    sample_interval: float = 0.25
    chunk_time: float = 5.0
    initial_temperature: float = 1.0
    start: str = "closure"
    start_offset: float | None = None
    time_series: bool = False
    tensor: bool = True
    energy: bool = True
    distribution: bool = False

    def __post_init__(self):
        check = object.__setattr__
        if self.collision_step is not None:
            check(self, "collision_step", fraction("collision_step", self.collision_step))
        check(self, "shear_step", fraction("shear_step", self.shear_step))
        for name in ("measure_time", "max_time", "sample_interval", "chunk_time", "initial_temperature"):
            check(self, name, positive_finite(name, getattr(self, name)))
        if self.start_offset is not None:
            check(self, "start_offset", positive_finite("start_offset", self.start_offset))
        for name in ("time_series", "tensor", "energy", "distribution"):
            check(self, name, boolean(name, getattr(self, name)))
        if self.start not in STARTS:
            raise InputError(f"start must be one of {', '.join(STARTS)}, got {self.start!r}")

    @classmethod
    def from_measure(cls, measure: dict | None, **fields) -> "RunSettings":
        """With the effects as a scene's planner gives them ({"tensor": bool,
        "energy": bool, "distribution": bool}; None: tensor and energy)."""
        if measure is not None:
            if not isinstance(measure, dict):
                raise InputError(f"measure must be a dict of the effects tensor, energy and distribution, got {measure!r}")
            fields.update({k: measure.get(k, False) for k in ("tensor", "energy", "distribution")})
        return cls(**fields)

    def for_flow(self, flow: str) -> "RunSettings":
        """The same with the flow's default collision step filled in. 0.01 in
        shear keeps the first-order time-step bias near 1e-4 (granf cost); in
        cooling the thermostat is an O(N) pass every step, so 0.05 there."""
        if self.collision_step is not None:
            return self
        return replace(self, collision_step=DEFAULT_COLLISION_STEP.get(flow, 0.05))

    @property
    def bits(self) -> int:
        """The kernel's `measure` bits."""
        return (MEASURE_TENSOR if self.tensor else 0) | (MEASURE_ENERGY if self.energy else 0)

    def as_dict(self) -> dict:
        return asdict(self)


def paper_time_unit(sim) -> float:
    """lambda_11 / V_01(0): the paper's unit of time (Fig. 1), in simulation units."""
    units = sim.units
    t0 = sim.temperatures()
    lam11 = 1 / (math.sqrt(2) * math.pi * units.densities[0] * units.diameters[0] ** 2)
    return lam11 / math.sqrt(2 * t0[0] / units.masses[0])


class MeasuredRun:
    """A measured run: a Simulation (or replica blocks on a cluster), its
    RunSettings and where stepping stands. measure() steps it to the steady
    state and measures it; extend(T) continues it until T reduced times have
    been averaged and measures it again; save(path) checkpoints it and
    MeasuredRun.load(path) takes it up again, to exactly the uninterrupted
    result."""

    def __init__(self, sim, settings: RunSettings, loop: LoopState | None = None, time_unit: float | None = None):
        self.sim, self.settings = sim, settings.for_flow(sim.flow)
        self.loop = loop if loop is not None else LoopState()
        self.time_unit = paper_time_unit(sim) if time_unit is None else time_unit
        self._started = time.perf_counter()

    @classmethod
    def start(cls, mixture: Mixture, flow: str = "shear", particles: int = 10_000, replicas: int = 4, seed: int = 1,
              settings: RunSettings | None = None, *, engine: str = "fortran", threads: int | None = None,
              allow_coarse: bool = False, client: Any = None, blocks: int | None = None) -> "MeasuredRun":
        """A new run from its starting state (see run for the arguments)."""
        settings = (settings or RunSettings()).for_flow(flow)
        if flow == "shear" and mixture.elastic:
            raise InputError.about("{0} = 1 for every pair: an elastic mixture has no steady shear state", "alpha")
        if flow == "cooling" and mixture.elastic:
            raise InputError("alpha = 1 for every pair: an elastic mixture does not cool (use flow 'free')")
        check_composition(mixture, positive_int("particles", particles, minimum=4), allow_coarse)
        t_start, pressures, offset = _starting_state(mixture, flow, settings.initial_temperature, settings.start)
        if settings.start_offset is None and offset is not None:
            settings = replace(settings, start_offset=offset)
        check_relaxation(mixture, flow, settings.initial_temperature, settings.measure_time, settings.max_time,
                         settings.start_offset)
        sim: Any
        if client is not None:
            if settings.distribution or engine != "fortran":
                raise InputError(CLUSTER_LIMITS)
            from .blocks import ReplicaBlocks
            positive_int("replicas", replicas)
            sim = ReplicaBlocks(client, mixture, flow, particles, replicas, seed, t_start, pressures,
                                blocks=None if blocks is None else positive_int("blocks", blocks))
        else:
            sim = Simulation(mixture, flow, particles, replicas, seed, t_start, engine, threads,
                             initial_pressures=pressures)
        return cls(sim, settings)

    @property
    def distributed(self) -> bool:
        return not isinstance(self.sim, Simulation)

    def measure(self, *, progress: Progress = None, keep_velocities: bool = False,
                checkpoint: str | os.PathLike | None = None, checkpoint_every: float = 5.0) -> State:
        """Step to the steady state, measure it, and return the result
        (counters["wall_seconds"]: since the run was started or last measured)."""
        if checkpoint is not None and (self.distributed or self.sim.engine != "fortran"):
            raise InputError(CLUSTER_LIMITS if self.distributed else "checkpoints need the Fortran engine")
        bar, report = _progress_of(progress, self.settings.measure_time)
        try:
            result = _measure(self, progress=report, keep_velocities=keep_velocities, checkpoint=checkpoint,
                              checkpoint_every=checkpoint_every)
        finally:
            if bar is not None:
                bar.close()
        result.details["counters"]["wall_seconds"] = time.perf_counter() - self._started
        self._started = time.perf_counter()
        return result

    def extend(self, measure_time: float, *, progress: Progress = None) -> State:
        """Continue until `measure_time` reduced times have been averaged after
        the transient, and measure again: the same result as a run asked for
        that measure_time from the start, up to where the transient is detected."""
        self.settings = replace(self.settings, measure_time=measure_time)
        self._started = time.perf_counter()
        return self.measure(progress=progress)

    def save(self, path: str | os.PathLike) -> None:
        """The whole run in one checkpoint file, written atomically."""
        if self.distributed:
            raise InputError(CLUSTER_LIMITS)
        header, arrays = self.sim.snapshot()
        loop_header, loop_arrays = self.loop.snapshot()
        write_checkpoint(path, dict(header, run=self.settings.as_dict(), time_unit=self.time_unit,
                                    loop=loop_header), {**arrays, **loop_arrays})

    @classmethod
    def load(cls, path: str | os.PathLike) -> "MeasuredRun":
        """The measured run saved in `path`, ready to measure() on."""
        header, arrays = read_checkpoint(path)
        if header.get("run") is None or header.get("loop") is None:
            raise InputError(f"checkpoint {path}: holds a Simulation, not a measured run (use Simulation.load)")
        try:
            sim, loop = Simulation.restore(header, arrays), LoopState.restore(header["loop"], arrays)
            return cls(sim, RunSettings(**header["run"]), loop, float(header["time_unit"]))
        except (KeyError, ValueError, TypeError, InputError):
            raise InputError(f"checkpoint {path}: incomplete or inconsistent (damaged?)") from None

    def close(self) -> None:
        """Release a cluster's replica blocks (nothing to do in one process)."""
        if self.distributed:
            self.sim.close()


def run(mixture: Mixture, flow: str = "shear", particles: int = 10_000, replicas: int = 4, seed: int = 1,
        *, settings: RunSettings | None = None, engine: str = "fortran", threads: int | None = None,
        keep_velocities: bool = False, progress: Progress = None, measure: dict | None = None,
        allow_coarse: bool = False, checkpoint: str | os.PathLike | None = None, checkpoint_every: float = 5.0,
        client: Any = None, blocks: int | None = None, **fields: Any) -> State:
    """Run DSMC to its steady (shear) or self-similar (cooling) state and measure it.

    The answer is a granf.State (method "dsmc") whose errors are standard
    errors; what the run did, its settings, time series and velocities are
    in its details (see _state), and counters below means details["counters"].

    settings: a RunSettings (how the run steps, samples and averages); its
    fields may also be given here as keywords (measure_time=200, ...), and
    `measure` as a scene's planner gives the effects. The transient is
    detected by MSER-5 on the replica-averaged T* (shear) or gamma and zeta*
    (cooling), and in shear not before the temperature has relaxed from its
    start (granf.theory.relaxation; a start it cannot relax from within
    max_time is refused), then measure_time is averaged. Standard errors
    follow each observable's integrated autocorrelation time (Sokal's
    window; see reduced.steady_statistics); where a run is too short for
    it, the spread of the R replica means (R >= 2). With one replica and a
    run too short, the observable is listed in counters["too_short_for"] and
    a ResultCaveat warning says its error bar is a lower bound; a run that
    stepped less than the relaxation time 1/zeta* in all lists T* and a* in
    counters["unrelaxed"] (the starting state held). counters["error_estimate"]
    gives each correlation time.
    Without the tensor effect no P component is reported, without the
    energy effect no cooling rate; with the distribution effect the result
    carries per-species marginal histograms of the reduced peculiar
    velocity and the fourth cumulants a2_i. What the kernel did is in
    counters: shear_updates, thermostat_rescales, accumulations.

    The simulated composition is reported in settings (N1, N2, x1_simulated
    beside x1_requested); a particle count that cannot meet the concentration
    ratio within 1% is refused unless allow_coarse (see check_composition).

    checkpoint: a file to which the whole state is written atomically every
    `checkpoint_every` seconds of wall time and, under Ctrl-C, at the next
    chunk boundary (then KeyboardInterrupt); resume(file) continues to exactly
    the uninterrupted result.

    client: a dask.distributed Client; the replicas are then spread over its
    workers in `blocks` blocks (default: one per worker; see granf.dsmc.blocks)
    and the result is bit for bit the one-process result. Not with
    checkpoints or distributions.

    progress: True draws a bar on stderr, a callable is called with the
    reduced time after every chunk (see Progress).

    MeasuredRun.start(...) and .measure() are the same in two steps, for a
    run that is to be extended or saved afterwards.
    """
    if not isinstance(mixture, Mixture):
        raise InputError(f"mixture must be a granf.Mixture, got {type(mixture).__name__}")
    keep_velocities = boolean("keep_velocities", keep_velocities)
    allow_coarse = boolean("allow_coarse", allow_coarse)
    if checkpoint is not None:          # before the run, not after it
        writable_file("checkpoint", checkpoint)
    if settings is not None and (fields or measure is not None):
        raise InputError("give the run's settings either as settings=RunSettings(...) or as keywords, not both")
    if settings is None:
        unknown = sorted(set(fields) - {f.name for f in dataclass_fields(RunSettings)})
        if unknown:
            raise TypeError(f"run() got unexpected keyword argument(s) {', '.join(map(repr, unknown))}")
        settings = RunSettings.from_measure(measure, **fields)
    if checkpoint is not None and (client is not None or engine != "fortran"):
        raise InputError("checkpoints need the Fortran engine" if client is None else
                         CLUSTER_LIMITS)
    measured = MeasuredRun.start(mixture, flow, particles, replicas, seed, settings, engine=engine, threads=threads,
                                 allow_coarse=allow_coarse, client=client, blocks=blocks)
    try:
        return measured.measure(progress=progress, keep_velocities=keep_velocities, checkpoint=checkpoint,
                                checkpoint_every=checkpoint_every)
    finally:
        measured.close()


def resume(path: str | os.PathLike, *, progress: Progress = None, checkpoint: str | os.PathLike | None = None,
           checkpoint_every: float = 5.0, keep_velocities: bool = False) -> State:
    """Continue the measured run saved in `path` (by run(..., checkpoint=path))
    to exactly the values and errors the uninterrupted run gives. It keeps
    checkpointing to `checkpoint` (default: the same file)."""
    return MeasuredRun.load(path).measure(progress=progress, keep_velocities=keep_velocities,
                                          checkpoint=checkpoint or path, checkpoint_every=checkpoint_every)


def _progress_of(progress: Progress, measure_time: float):
    """(bar or None, the callable run_to_steady calls) for a Progress."""
    if progress is True:
        import sys

        from tqdm import tqdm
        bar = tqdm(desc="DSMC reduced time", unit="", file=sys.stderr, total=round(measure_time + 30.0),
                   bar_format="{desc}: {n:.0f}/{total:.0f} [{elapsed}]")

        def report(t):
            bar.total = max(bar.total, round(t + 1))
            bar.n = round(t)
            bar.refresh()
        return bar, report
    return None, (progress or None)


def _measure(measured: MeasuredRun, *, progress, keep_velocities, checkpoint, checkpoint_every):
    """Step to the steady state (checkpointing if asked), then the statistics
    and the packaging: the part of a run a checkpoint can resume."""
    import signal
    import threading
    sim, st, loop = measured.sim, measured.settings, measured.loop
    flow, units, mixture = sim.flow, sim.units, sim.mixture
    stop = {"asked": False, "saved": time.monotonic()}
    after_chunk = previous = None
    if checkpoint is not None:
        def save_or_stop(lp):
            if stop["asked"] or time.monotonic() - stop["saved"] >= checkpoint_every:
                measured.save(checkpoint)
                stop["saved"] = time.monotonic()
            if stop["asked"]:
                raise KeyboardInterrupt(f"checkpoint written to {checkpoint}")

        after_chunk = save_or_stop

        if threading.current_thread() is threading.main_thread():
            # Ctrl-C asks for a stop at the next chunk boundary, where the
            # state is whole; a second Ctrl-C interrupts at once.
            def ask(signum, frame):
                if stop["asked"]:
                    import os
                    kept = (f"; {checkpoint} holds the last one, whole" if os.path.exists(checkpoint)
                            else "; no checkpoint had been written yet")
                    raise KeyboardInterrupt(f"a second Ctrl-C stopped the run before its checkpoint{kept}")
                stop["asked"] = True
            previous = signal.signal(signal.SIGINT, ask)
    try:
        record, transient, series, histograms = run_to_steady(sim, st, loop, progress=progress,
                                                              after_chunk=after_chunk)
    finally:
        if previous is not None:
            signal.signal(signal.SIGINT, previous)
    tau = relaxation_time(mixture, flow)
    slow = {k: 2.0 * tau for k in SLOW_QUANTITIES} if tau is not None else {}
    values, errors, estimate = steady_statistics(units, flow, record, transient, slow)
    top_values, top_errors, species = _package(sim, flow, values, errors, tensor=st.tensor, energy_on=st.energy)
    rt = record.reduced_times
    kept = [h for h in histograms if h[0] >= rt[transient]]
    lower_bounds = sorted(k for k in top_values if k in estimate and not estimate[k][2])
    if lower_bounds:
        import warnings

        from ..errors import ResultCaveat
        warnings.warn(f"one replica and a run too short for its correlation times: the error bars of "
                      f"{', '.join(lower_bounds)} are lower bounds (use two or more replicas, or measure longer)",
                      ResultCaveat, stacklevel=3)
    # A run that stepped, in all, less than the relaxation time cannot have
    # moved T from where it started: its T* is the starting state held.
    stepped = float(rt[-1])
    unrelaxed = [k for k in SLOW_QUANTITIES if k in top_values] if tau is not None and stepped < tau else []
    if unrelaxed:
        import warnings

        from ..errors import ResultCaveat
        warnings.warn(f"the temperature relaxes over 1/zeta* = {tau:.3g} reduced times and this run stepped "
                      f"{stepped:.3g}: {', '.join(unrelaxed)} are the starting state held, not measured "
                      f"(raise measure_time above {tau:.3g})", ResultCaveat, stacklevel=3)
    c, fx = sim.counters, dict(zip(EFFECTS, (int(x) for x in sim.effects)))
    n_total = units.n1 + units.n2
    counters = {"steps": int(sim.steps), "candidates": {p: int(c[0, k]) for k, p in enumerate(PAIRS)},
                "collisions": {p: int(c[1, k]) for k, p in enumerate(PAIRS)},
                "bound_exceeded": {p: int(c[2, k]) for k, p in enumerate(PAIRS)},
                "kernel_seconds": sim.kernel_seconds, "threads": sim.threads,
                "transient_reduced_time": float(rt[transient]), "measured_reduced_time": float(rt[-1] - rt[transient]),
                "shear_updates": fx["shear_updates"],
                "thermostat_rescales": fx["thermostat_rescales"],
                "error_estimate": {k: {"uncorrelated_error": estimate[k][0], "correlation_time": estimate[k][1],
                                       "reliable": estimate[k][2]}
                                   for k in top_values if k in estimate},
                "sample_interval": float(np.mean(np.diff(rt[transient:]))) if rt.size - transient > 1 else math.nan,
                "too_short_for": lower_bounds, "unrelaxed": unrelaxed,
                "relaxation_reduced_time": tau,
                "accumulations": {"temperature": fx["temperature"], "tensor": fx["tensor"], "energy": fx["energy"],
                                  "time_series": n_total * sim.replicas * record.n if st.time_series else 0,
                                  "histogram": n_total * sim.replicas * len(kept)}}
    settings = {"particles": n_total, "N1": units.n1, "N2": units.n2, "x1_requested": mixture.x1,
                "x1_simulated": units.n1 / n_total, "replicas": sim.replicas,
                "seed": sim.seed, "engine": sim.engine, "collision_step": st.collision_step,
                "shear_step": st.shear_step, "measure_time": st.measure_time,
                "initial_temperature": st.initial_temperature, "start": st.start, "start_offset": st.start_offset}
    ts = None
    if st.time_series:
        ts = {"reduced_time": rt, "time_paper_units": record.times / measured.time_unit}
        # only what was measured: without the tensor effect the kernel's P is
        # the trace alone (P_xy = 0, P_xx = 1), without the energy no zeta*
        measured_keys = [k for k in _TIME_SERIES_KEYS
                         if not (k.startswith("P_") and not st.tensor) and not (k == "zeta_star" and not st.energy)]
        ts.update({k: v for k, v in series.items() if k in measured_keys})
        if loop.initial_moments is not None:
            # the first row: the starting state itself, t = 0 (its moments; no
            # collision has happened yet, so no cooling rate: NaN, written empty)
            start = reduced_observables(units, loop.initial_moments.mean(axis=0), np.zeros(2))
            start["zeta_star"] = np.array(math.nan)
            ts = {k: np.concatenate([[0.0 if k in ("reduced_time", "time_paper_units") else start[k]],
                                     np.asarray(v, dtype=float)]) for k, v in ts.items()}
    dist = velocity_distribution(kept) if st.distribution else None
    if dist is not None:             # a2_i beside each species' other fields, with its standard error
        for sp, a2, err in zip(species, dist["a2"], dist["a2_err"]):
            sp["a2"], sp["a2_err"] = a2, err
    return _state(mixture, flow, top_values, top_errors, species, counters, settings, ts,
                  sim.velocities.copy() if keep_velocities else None, units, dist)
