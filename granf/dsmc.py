"""Direct Simulation Monte Carlo of the Boltzmann equation for a binary
granular mixture (Sec. IV of the paper), driving the Fortran kernel.

Arguments are checked here, on the Python side of the f2py boundary, so bad
input raises :class:`granf.InputError` instead of reaching Fortran.

Units of a simulation: sigma_12 = 1, n = n1 + n2 = 1, m1 + m2 = 1 and, in
shear, a = 1. Results are reported in the paper's reduced form: P* = P/p,
a* = a/nu, T* = nu^2/a^2, zeta* = zeta/nu with nu = sqrt(pi) n sigma_12^2 v0,
v0 = sqrt(2 T (m1 + m2)/(m1 m2)). "Reduced time" s = integral of nu dt; one
unit is about two collisions per particle.
"""

from __future__ import annotations

import math
import os
import time as _time
from dataclasses import dataclass, field

import numpy as np

from . import _kernel
from ._stats import batch_means, mser_truncation
from .errors import InputError, fraction, positive_finite, positive_int, restitution as _restitution, seed64
from .mixture import Mixture

__all__ = ["RandomStreams", "Simulation", "DSMCResult", "run", "FLOWS", "ENGINES"]

_api = _kernel.granf_api
_KERNEL_ERRORS = {1: "particle count", 2: "mass", 3: "temperature", 4: "parameter"}
FLOWS = {"free": 0, "shear": 1, "cooling": 2}
MEASURE_TENSOR, MEASURE_ENERGY = 1, 2           # bits of the kernel's `measure` (granf_dsmc.f90)
MEASURE_ALL = MEASURE_TENSOR | MEASURE_ENERGY
_HIST_EDGES = np.linspace(-5.0, 5.0, 81)        # reduced velocity c = V / sqrt(2 T_i / m_i)
ENGINES = ("fortran", "numpy")
PAIRS = ("11", "22", "12")
_COMPONENTS = ("xx", "yy", "zz", "xy", "xz", "yz")


def _check_ierr(ierr: int, where: str) -> None:
    if ierr != 0:  # the Python checks should make this unreachable
        raise InputError(f"{where}: kernel rejected the {_KERNEL_ERRORS.get(int(ierr), 'input')}")


class RandomStreams:
    """Independent xoshiro256** streams, one per replica.

    Stream ``r`` of ``seed`` is the seed's SplitMix64 state advanced by ``r``
    jumps of 2**128 draws, so streams never overlap and a replica's numbers do
    not depend on how many replicas run or on which thread runs them.
    """

    def __init__(self, seed: int, replicas: int = 1):
        self.seed = seed
        self.replicas = positive_int("replicas", replicas)
        self.state = np.asfortranarray(_api.seed_streams(seed64("seed", seed), self.replicas))

    def _column(self, replica: int) -> np.ndarray:
        r = positive_int("replica", replica, minimum=0, maximum=self.replicas - 1)
        return self.state[:, r]  # a contiguous view: the kernel advances it in place

    def uniform(self, n: int, replica: int = 0) -> np.ndarray:
        """n doubles uniform in [0, 1)."""
        n = positive_int("n", n)
        return _api.uniform_draws(self._column(replica), n)

    def unit_vectors(self, n: int, replica: int = 0) -> np.ndarray:
        """n unit vectors uniform on the sphere, shape (n, 3)."""
        n = positive_int("n", n)
        return np.ascontiguousarray(_api.unit_vector_draws(self._column(replica), n).T)

    def scatter_impulses(self, g, n: int, replica: int = 0) -> np.ndarray:
        """n impulses (g.s) s of accepted collisions at relative velocity g, (n, 3)."""
        g = np.ascontiguousarray(g, dtype=float)
        if g.shape != (3,) or not np.all(np.isfinite(g)):
            raise InputError("g must be a finite 3-vector")
        return np.ascontiguousarray(_api.scatter_draws(self._column(replica), g, positive_int("n", n)).T)

    def collide(self, vk, vl, mass_k: float, mass_l: float, restitution: float, replica: int = 0):
        """Apply the kernel's post-collision rule (4.3)-(4.4) once to each pair of
        rows of vk, vl (n, 3). Returns the new velocities and the energies gained."""
        vk = np.asfortranarray(np.asarray(vk, dtype=float).T.copy())
        vl = np.asfortranarray(np.asarray(vl, dtype=float).T.copy())
        if vk.shape != vl.shape or vk.shape[0] != 3:
            raise InputError("vk and vl must both have shape (n, 3)")
        de_k, de_l = _api.collide_pairs(state=self._column(replica), vk=vk, vl=vl,
                                        mass_k=positive_finite("mass", mass_k), mass_l=positive_finite("mass", mass_l),
                                        restitution=_restitution("restitution", restitution))
        return vk.T.copy(), vl.T.copy(), de_k, de_l

    def maxwellian(self, n: int, mass: float, temperature: float, replica: int = 0) -> np.ndarray:
        """Velocities (n, 3) of one species from the Maxwellian (Eq. 4.2),
        with the species' total momentum subtracted."""
        n = positive_int("particles", n)
        mass = positive_finite("mass", mass)
        temperature = positive_finite("temperature", temperature)
        v, ierr = _api.maxwellian_init(self._column(replica), n, mass, temperature)
        _check_ierr(ierr, "maxwellian")
        return np.ascontiguousarray(v.T)


def _collision_frequency(T, masses):
    """nu = sqrt(pi) n sigma_12^2 v0, v0 = sqrt(2T(m1+m2)/(m1 m2)), in simulation
    units (n = sigma_12 = 1); T may be an array."""
    m1, m2 = masses
    return math.sqrt(math.pi) * np.sqrt(2 * T * (m1 + m2) / (m1 * m2))


def max_threads() -> int:
    return int(_api.max_threads())


@dataclass(frozen=True)
class SimulationUnits:
    """The physical parameters of a simulation in its own units."""

    n1: int
    n2: int
    masses: tuple[float, float]
    densities: tuple[float, float]         # n_i = N_i / N
    diameters: tuple[float, float, float]  # sigma_11, sigma_22, sigma_12
    shear_rate: float

    @property
    def rates(self) -> np.ndarray:
        """pi sigma_ij^2 n_j for pairs 11, 22, 12: collision frequency per unit relative speed."""
        s11, s22, s12 = self.diameters
        return np.array([math.pi * s11**2 * self.densities[0], math.pi * s22**2 * self.densities[1],
                         math.pi * s12**2 * self.densities[1]])

    def collision_frequency(self, temperatures) -> float:
        """nu = sqrt(pi) n sigma_12^2 v0 at the mixture temperature."""
        T = self.densities[0] * temperatures[0] + self.densities[1] * temperatures[1]
        return float(_collision_frequency(T, self.masses))

    def pair_frequencies(self, temperatures) -> np.ndarray:
        """Mean collision frequency of one particle of i with species j,
        pi sigma_ij^2 n_j <g_ij>, <g_ij> = sqrt(8/pi (T_i/m_i + T_j/m_j))."""
        (T1, T2), (m1, m2) = temperatures, self.masses
        speeds = np.sqrt(8 / math.pi * np.array([2 * T1 / m1, 2 * T2 / m2, T1 / m1 + T2 / m2]))
        r = self.rates
        # the unlike pair as seen from species 2 collides at pi sigma_12^2 n_1 <g>
        return np.array([r[0] * speeds[0], r[1] * speeds[1], r[2] * speeds[2],
                         r[2] * self.densities[0] / self.densities[1] * speeds[2]])


class Simulation:
    """The state of R replicas of one DSMC run, advanced in chunks of steps.

    Every array (velocities, generator states, bounds) lives here and is handed
    to the kernel, which keeps nothing between calls. Serves notebooks and
    tests directly; :func:`run` drives it to a measured steady state.
    """

    def __init__(self, mixture: Mixture, flow: str = "shear", particles: int = 10_000, replicas: int = 4,
                 seed: int = 1, initial_temperature: float = 1.0, engine: str = "fortran",
                 threads: int | None = None):
        if flow not in FLOWS:
            raise InputError(f"flow must be one of {', '.join(FLOWS)}, got {flow!r}")
        if engine not in ENGINES:
            raise InputError(f"engine must be one of {', '.join(ENGINES)}, got {engine!r}")
        n = positive_int("particles", particles, minimum=4)
        self.replicas = positive_int("replicas", replicas)
        self.threads = positive_int("threads", threads if threads is not None else
                                    int(os.environ.get("GRANF_THREADS", max_threads())))
        t0 = positive_finite("initial_temperature", initial_temperature)
        self.mixture, self.flow, self.engine, self.seed = mixture, flow, engine, seed
        n1 = int(round(n * mixture.x1))
        n1 = min(max(n1, 2), n - 2)
        n2 = n - n1
        m1, m2 = mixture.mu12, mixture.mu21
        w = mixture.size_ratio
        self.units = SimulationUnits(n1, n2, (m1, m2), (n1 / n, n2 / n), (2 * w / (1 + w), 2 / (1 + w), 1.0),
                                     1.0 if flow == "shear" else 0.0)
        self.restitution = np.array(mixture.alphas, dtype=float)
        streams = RandomStreams(seed, self.replicas)
        self._streams = streams
        v = np.empty((3, n, self.replicas), order="F")
        for r in range(self.replicas):
            v[:, :n1, r] = streams.maxwellian(n1, m1, t0, r).T
            v[:, n1:, r] = streams.maxwellian(n2, m2, t0, r).T
        self.velocities = v
        self.state = streams.state
        # Bounds on |g| start at five thermal widths; the kernel raises them when exceeded.
        width = np.sqrt(t0 * np.array([2 / m1, 2 / m2, 1 / m1 + 1 / m2]))
        self.g_max = np.asfortranarray(np.repeat(5 * width[:, None], self.replicas, axis=1))
        self.carry = np.zeros((3, self.replicas), order="F")
        self.counters = np.zeros((3, 3), dtype=np.int64)  # (candidates, collisions, exceeded) x pair
        # shear updates, thermostat rescales, accumulations: temperature, tensor, energy (see granf_dsmc.f90)
        self.effects = np.zeros(5, dtype=np.int64)
        self.steps = 0
        self.time = 0.0           # in simulation units
        self.kernel_seconds = 0.0
        if engine == "numpy":
            from .dsmc_numpy import NumpyEngine
            self._numpy = NumpyEngine(seed, self.replicas)

    # -- observation ------------------------------------------------------------------

    def temperatures(self) -> np.ndarray:
        """Replica-averaged partial temperatures T_1, T_2."""
        u, v = self.units, self.velocities
        t1 = u.masses[0] * np.mean(np.sum(v[:, : u.n1, :] ** 2, axis=0)) / 3
        t2 = u.masses[1] * np.mean(np.sum(v[:, u.n1:, :] ** 2, axis=0)) / 3
        return np.array([t1, t2])

    def momentum(self) -> np.ndarray:
        """Total momentum of each species, per replica: shape (R, 2, 3)."""
        u, v = self.units, self.velocities
        return np.stack([u.masses[0] * v[:, : u.n1, :].sum(axis=1).T,
                         u.masses[1] * v[:, u.n1:, :].sum(axis=1).T], axis=1)

    def time_step(self, collision_fraction: float, shear_fraction: float) -> float:
        """dt from the fastest collision frequency of any species pair at the
        current temperatures and from the shear rate (both as fractions)."""
        nu_max = float(np.max(self.units.pair_frequencies(self.temperatures())))
        dt = collision_fraction / nu_max
        if self.units.shear_rate > 0:
            dt = min(dt, shear_fraction / self.units.shear_rate)
        return dt

    # -- evolution --------------------------------------------------------------------

    def advance(self, nsteps: int, dt: float, sample_every: int = 1, measure: int = MEASURE_ALL):
        """Advance every replica by nsteps steps of dt. Returns the samples
        taken every `sample_every` steps: moments (R, S, 2, 6) of m V_k V_l per
        species and energy gained in collisions per particle (R, S, 2).
        measure: bits MEASURE_TENSOR (else only m <V.V>/3 on the diagonal)
        and MEASURE_ENERGY (else no collisional energy: zeros)."""
        nsteps = positive_int("nsteps", nsteps, minimum=0)
        sample_every = positive_int("sample_every", sample_every)
        dt = positive_finite("dt", dt)
        nsamples = nsteps // sample_every
        u = self.units
        args = (np.array(u.masses), self.restitution, u.rates, u.shear_rate, dt, nsteps, sample_every,
                FLOWS[self.flow])
        t0 = _time.perf_counter()
        if self.engine == "fortran":
            moments, energy, counters, effects, ierr = _api.dsmc_advance(
                n1=u.n1, n2=u.n2, v=self.velocities, state=self.state, g_max=self.g_max, carry=self.carry,
                mass=args[0], restitution=args[1], rate=args[2], shear_rate=args[3], dt=dt, nsteps=nsteps,
                sample_every=sample_every, flow=args[7], measure=measure, nsamples=nsamples, threads=self.threads)
            _check_ierr(ierr, "dsmc")
            self.effects += effects.sum(axis=1)
        else:   # the reference engine always measures everything and counts no effects
            moments, energy, counters = self._numpy.advance(u.n1, u.n2, self.velocities, self.g_max,
                                                            self.carry, *args, nsamples)
        self.kernel_seconds += _time.perf_counter() - t0
        self.counters += counters.sum(axis=2)
        self.steps += nsteps
        self.time += nsteps * dt
        # (6, 2, S, R) -> (R, S, 2, 6)
        return np.transpose(moments, (3, 2, 1, 0)), np.transpose(energy, (2, 1, 0))


# --- the measured run -------------------------------------------------------------------

@dataclass
class DSMCResult:
    """Steady-state averages with standard errors, counters and time series."""

    mixture: Mixture
    flow: str
    values: dict[str, float]
    errors: dict[str, float]
    species: list[dict[str, float]]
    counters: dict
    settings: dict
    time_series: dict[str, np.ndarray] | None = field(default=None, repr=False)
    velocities: np.ndarray | None = field(default=None, repr=False)
    units: SimulationUnits | None = field(default=None, repr=False)
    distribution: dict | None = field(default=None, repr=False)

    def __getitem__(self, key):
        return self.values[key]

    def as_dict(self) -> dict:
        """The JSON form: every value X with its standard error X_err."""
        out = {"flow": self.flow, "mixture": self.mixture.as_dict()}
        for k, v in self.values.items():
            out[k] = v
            out[k + "_err"] = self.errors[k]
        out["species"] = self.species
        out["counters"] = self.counters
        out["settings"] = self.settings
        if self.time_series is not None:
            out["time_series"] = {k: np.asarray(v).tolist() for k, v in self.time_series.items()}
        if self.distribution is not None:
            out["distribution"] = self.distribution
        return out


def _reduced(units: SimulationUnits, moments: np.ndarray, energy_rate: np.ndarray,
             rate_temperatures: np.ndarray | None = None) -> dict[str, np.ndarray]:
    """Reduced quantities from (..., 2, 6) averaged moments and (..., 2)
    collisional energy change per particle per unit time. rate_temperatures:
    the partial temperatures the energy was lost at (default: the sampled ones)."""
    x = np.array(units.densities)
    Ti = moments[..., :3].sum(axis=-1) / 3                      # (..., 2)
    T = (x * Ti).sum(axis=-1)
    P = (x[:, None] * moments).sum(axis=-2) / T[..., None]      # (..., 6): P/p
    Tr = Ti if rate_temperatures is None else rate_temperatures
    Tr_mix = (x * Tr).sum(axis=-1)
    nu_r = _collision_frequency(Tr_mix, units.masses)
    nu = _collision_frequency(T, units.masses)
    zeta_i = -(2.0 / 3.0) * energy_rate / Tr / nu_r[..., None]  # (2.8.1), reduced
    gam_i = Ti / T[..., None]
    out = {f"P_{c}": P[..., k] for k, c in enumerate(_COMPONENTS)}
    out["gamma"] = Ti[..., 0] / Ti[..., 1]
    out["zeta_star"] = (x * gam_i * zeta_i).sum(axis=-1)
    if units.shear_rate > 0:
        out["a_star"] = units.shear_rate / nu
        out["T_star"] = (nu / units.shear_rate) ** 2
        # Energy balance (2.14): a* P_xy* + (3/2) zeta* = 0 in the steady state.
        out["energy_balance"] = out["a_star"] * out["P_xy"] + 1.5 * out["zeta_star"]
    for i in range(2):
        out[f"T{i + 1}_over_T"] = gam_i[..., i]
        out[f"zeta_{i + 1}"] = zeta_i[..., i]
        for k, c in enumerate(_COMPONENTS):
            out[f"P{i + 1}_{c}"] = moments[..., i, k] / T          # P_i* = P_i/(x_i p)
        if units.shear_rate > 0:  # partial balance (2.19): a* P_i,xy* + (3/2) gamma_i zeta_i* = 0
            out[f"energy_balance_{i + 1}"] = out["a_star"] * out[f"P{i + 1}_xy"] + 1.5 * gam_i[..., i] * zeta_i[..., i]
    return out


def _rate_temperatures(flow: str, moments: np.ndarray, energy: np.ndarray, steps: np.ndarray) -> np.ndarray:
    """Partial temperatures at which the sampled collisional energy was lost,
    to second order in dt (midpoint rule; Delta T_i = (2/3) Delta e_i).
    cooling: every step starts at the sampled (rescaled) T_i and loses
    energy/steps; free: T_i falls through the whole interval to the sample;
    shear: heating and cooling balance within the Strang-split step."""
    Ti = moments[..., :3].sum(axis=-1) / 3          # (R, S, 2)
    if flow == "cooling":
        return Ti + energy / steps[None, :, None] / 3
    if flow == "free":
        return Ti - energy / 3
    return Ti


def run(mixture: Mixture, flow: str = "shear", particles: int = 10_000, replicas: int = 4, seed: int = 1,
        *, collision_step: float = 0.05, shear_step: float = 0.02, measure_time: float = 100.0,
        max_time: float = 5000.0, sample_interval: float = 0.25, chunk_time: float = 5.0,
        initial_temperature: float = 1.0, batches: int = 8, engine: str = "fortran",
        threads: int | None = None, time_series: bool = False, keep_velocities: bool = False,
        progress=None, measure: dict | None = None) -> DSMCResult:
    """Run DSMC to its steady (shear) or self-similar (cooling) state and measure it.

    Times are reduced times nu t (about two collisions per particle per unit).
    collision_step, shear_step: dt as fractions of the fastest pair's mean free
    time and of 1/a. initial_temperature: T(0) relative to the theory's steady
    temperature in shear (any value converges to the same state: Fig. 1), in
    simulation units otherwise. The transient is detected by MSER-5 on the
    replica-averaged T* (shear) or gamma and zeta* (cooling), then
    `measure_time` is averaged. Errors are batch means: `batches` blocks per
    replica, standard error over all R x batches block values.

    measure: the effects to simulate and measure, as a scene's planner gives
    them ({"tensor": bool, "energy": bool, "distribution": bool}); None
    measures everything. Without "tensor" the kernel accumulates only the
    temperatures and no P component is reported; without "energy" it skips
    the collisional-energy accounting and no cooling rate is reported. With
    "distribution" the result carries per-species marginal histograms of the
    reduced peculiar velocity and the fourth cumulants a2_i. What the kernel
    did is in counters: shear_updates, thermostat_rescales, accumulations.
    """
    collision_step = fraction("collision_step", collision_step)
    shear_step = fraction("shear_step", shear_step)
    measure_time = positive_finite("measure_time", measure_time)
    max_time = positive_finite("max_time", max_time)
    sample_interval = positive_finite("sample_interval", sample_interval)
    chunk_time = positive_finite("chunk_time", chunk_time)
    batches = positive_int("batches", batches, minimum=2)
    if flow == "shear" and mixture.elastic:
        raise InputError("alpha = 1 for every pair: an elastic mixture has no steady shear state")
    if flow == "cooling" and mixture.elastic:
        raise InputError("alpha = 1 for every pair: an elastic mixture does not cool (use flow 'free')")
    t_init = positive_finite("initial_temperature", initial_temperature)
    if flow == "shear":
        from . import theory  # a good starting temperature shortens the transient
        try:
            t_star = theory.solve(mixture).reduced_temperature
        except InputError:
            t_star = 1.0
        t_init *= t_star * mixture.mu12 * mixture.mu21 / (2 * math.pi)  # T = T* a^2 m1 m2/(2 pi)
    tensor = measure is None or bool(measure.get("tensor"))
    energy_on = measure is None or bool(measure.get("energy"))
    distribution = measure is not None and bool(measure.get("distribution"))
    bits = (MEASURE_TENSOR if tensor else 0) | (MEASURE_ENERGY if energy_on else 0)
    sim = Simulation(mixture, flow, particles, replicas, seed, t_init, engine, threads)
    units = sim.units
    histograms = []   # per chunk: (reduced time at its end, counts (2, 3, bins), V^2 and V^4 sums (2, 2))
    t0_temps = sim.temperatures()
    lam11 = 1 / (math.sqrt(2) * math.pi * units.densities[0] * units.diameters[0] ** 2)
    paper_time_unit = lam11 / math.sqrt(2 * t0_temps[0] / units.masses[0])   # lambda_11 / V_01(0)

    moments, energy, intervals, reduced_t, times, per_sample_steps = [], [], [], [], [], []
    reduced_time = 0.0
    transient = None
    t_ref = float(t0_temps.max())
    while True:
        temps = sim.temperatures()
        nu = units.collision_frequency(temps)
        dt = sim.time_step(collision_step, shear_step)
        every = max(1, int(round(sample_interval / (nu * dt))))
        nsteps = every * max(1, int(math.ceil(chunk_time / (nu * dt * every))))
        m, e = sim.advance(nsteps, dt, every, bits)
        # Bounds follow the thermal speed through a transient, so they (and the
        # rejection rate) do not stay at their initial height; within 25% of
        # the last reference they are left to the kernel's own raising.
        t_now = float(sim.temperatures().max())
        if not 0.8 < t_now / t_ref < 1.25:
            sim.g_max *= math.sqrt(t_now / t_ref)
            t_ref = t_now
        moments.append(m)
        energy.append(e)
        S = m.shape[1]
        intervals.append(np.full(S, every * dt))
        per_sample_steps.append(np.full(S, every))
        for s_ in range(S):
            times.append(sim.time - (S - 1 - s_) * every * dt)
        reduced_time += nsteps * dt * nu
        reduced_t.append(reduced_time - (np.arange(S)[::-1]) * every * dt * nu)
        if progress is not None:
            progress(reduced_time)
        if distribution:
            histograms.append((reduced_time, *_velocity_histograms(sim)))
        all_m = np.concatenate(moments, axis=1)
        all_e = np.concatenate(energy, axis=1)
        all_dt = np.concatenate(intervals)
        all_tr = _rate_temperatures(flow, all_m, all_e, np.concatenate(per_sample_steps))
        series = _reduced(units, all_m.mean(axis=0), (all_e / all_dt[None, :, None]).mean(axis=0), all_tr.mean(axis=0))
        watch = [series["T_star"]] if flow == "shear" else \
            ([series["gamma"], series["zeta_star"]] if energy_on else [series["gamma"]])
        cuts = [mser_truncation(w) for w in watch]
        if all(c is not None for c in cuts):
            transient = max(cuts)
            rt = np.concatenate(reduced_t)
            if rt[-1] - rt[transient] >= measure_time:
                break
        if reduced_time > max_time:
            raise InputError(f"no steady state detected within max_time = {max_time:g} reduced times; "
                             "raise max_time or check the parameters")

    # Averages over the steady part, batch means for the errors.
    post_m = all_m[:, transient:]            # (R, S, 2, 6)
    post_e = all_e[:, transient:]            # (R, S, 2)
    post_dt = all_dt[transient:]
    bm = batch_means(np.moveaxis(post_m, 1, -1), batches)                 # (R, 2, 6, B)
    be = batch_means(np.moveaxis(post_e, 1, -1), batches)                 # (R, 2, B) mean energy per sample
    bdt = batch_means(post_dt, batches)                                   # (B,) mean interval
    post_tr = all_tr[:, transient:]
    btr = batch_means(np.moveaxis(post_tr, 1, -1), batches)                # (R, 2, B)
    block = _reduced(units, np.moveaxis(bm, -1, 1), np.moveaxis(be / bdt, -1, 1), np.moveaxis(btr, -1, 1))
    whole = _reduced(units, post_m.mean(axis=(0, 1)), (post_e / post_dt[None, :, None]).mean(axis=(0, 1)),
                     post_tr.mean(axis=(0, 1)))
    nblocks = block["gamma"].size
    values, errors = {}, {}
    for k, arr in block.items():
        values[k] = float(whole[k])
        errors[k] = float(np.std(arr, ddof=1) / math.sqrt(nblocks))
    public = ["gamma", "a_star", "T_star", "P_xx", "P_yy", "P_zz", "P_xy", "P_xz", "P_yz", "zeta_star",
              "energy_balance"] if flow == "shear" else ["gamma", "zeta_star", "P_xx", "P_yy", "P_zz", "P_xy",
                                                         "P_xz", "P_yz"]
    species = []
    for i in (1, 2):
        d = {}
        for key in ("T_over_T", "zeta", "P_xx", "P_yy", "P_zz", "P_xy", "P_xz", "P_yz"):
            src = f"T{i}_over_T" if key == "T_over_T" else (f"zeta_{i}" if key == "zeta" else f"P{i}_{key[2:]}")
            d[key], d[key + "_err"] = values[src], errors[src]
        species.append(d)
    top_values = {k: values[k] for k in public}
    top_errors = {k: errors[k] for k in public}
    for i in (1, 2):
        top_values[f"zeta_{i}"], top_errors[f"zeta_{i}"] = values[f"zeta_{i}"], errors[f"zeta_{i}"]
        if flow == "shear":
            k = f"energy_balance_{i}"
            top_values[k], top_errors[k] = values[k], errors[k]
    # Report only what was measured.
    unmeasured = (() if tensor else ("P_",)) + (() if energy_on else ("zeta", "energy_balance"))
    if not (tensor and energy_on):
        unmeasured += ("energy_balance",)
    for d_ in (top_values, top_errors, *species):
        for k in [k for k in d_ if k.startswith(unmeasured)]:
            del d_[k]
    c = sim.counters
    counters = {"steps": int(sim.steps), "candidates": {p: int(c[0, k]) for k, p in enumerate(PAIRS)},
                "collisions": {p: int(c[1, k]) for k, p in enumerate(PAIRS)},
                "bound_exceeded": {p: int(c[2, k]) for k, p in enumerate(PAIRS)},
                "kernel_seconds": sim.kernel_seconds, "threads": sim.threads,
                "transient_reduced_time": float(np.concatenate(reduced_t)[transient]),
                "measured_reduced_time": float(np.concatenate(reduced_t)[-1] - np.concatenate(reduced_t)[transient]),
                "blocks": nblocks}
    fx = [int(x) for x in sim.effects]
    n_total = units.n1 + units.n2
    transient_time = float(np.concatenate(reduced_t)[transient])
    kept = [h for h in histograms if h[0] >= transient_time]
    counters.update({"shear_updates": fx[0], "thermostat_rescales": fx[1],
                     "accumulations": {"temperature": fx[2], "tensor": fx[3], "energy": fx[4],
                                       "time_series": n_total * sim.replicas * len(times) if time_series else 0,
                                       "histogram": n_total * sim.replicas * len(kept)}})
    dist = _distribution(kept) if distribution else None
    settings = {"particles": units.n1 + units.n2, "N1": units.n1, "N2": units.n2, "replicas": sim.replicas,
                "seed": seed, "engine": engine, "collision_step": collision_step, "shear_step": shear_step,
                "measure_time": measure_time, "initial_temperature": initial_temperature}
    ts = None
    if time_series:
        ts = {"reduced_time": np.concatenate(reduced_t), "time_paper_units": np.array(times) / paper_time_unit}
        ts.update({k: v for k, v in series.items() if k in ("T_star", "gamma", "P_xx", "P_yy", "P_zz", "P_xy",
                                                            "a_star", "zeta_star")})
    result = DSMCResult(mixture, flow, top_values, top_errors, species, counters, settings, ts,
                        sim.velocities.copy() if keep_velocities else None, units)
    result.distribution = dist
    return result


def _velocity_histograms(sim: Simulation):
    """Counts of the reduced peculiar velocity components c = V/sqrt(2 T_i/m_i)
    of each species (2, 3, bins) over all replicas, and sums of V^2, V^4 (2, 2)."""
    u, v = sim.units, sim.velocities
    counts = np.empty((2, 3, len(_HIST_EDGES) - 1))
    sums = np.empty((2, 2))
    for i, sl in enumerate((slice(0, u.n1), slice(u.n1, u.n1 + u.n2))):
        vi = v[:, sl, :]
        v2 = np.sum(vi**2, axis=0)                     # (N_i, R)
        T = u.masses[i] * v2.mean() / 3
        c = vi / math.sqrt(2 * T / u.masses[i])
        for k in range(3):
            counts[i, k] = np.histogram(c[k], bins=_HIST_EDGES)[0]
        sums[i] = (v2.mean(), (v2**2).mean())
    return counts, sums


def _distribution(kept) -> dict:
    """Marginal densities of c_x, c_y, c_z per species and the fourth cumulant
    a2_i = (3/5) <V^4>/<V^2>^2 - 1 (zero for a Maxwellian; the first Sonine
    approximation assumes it small), over the steady snapshots."""
    if not kept:
        return {"edges": _HIST_EDGES.tolist(), "density": [], "a2": [math.nan, math.nan], "snapshots": 0}
    counts = sum(h[1] for h in kept)
    sums = np.mean([h[2] for h in kept], axis=0)
    width = np.diff(_HIST_EDGES)
    density = counts / (counts.sum(axis=-1, keepdims=True) * width)
    a2 = [float(0.6 * sums[i, 1] / sums[i, 0] ** 2 - 1) for i in range(2)]
    return {"edges": _HIST_EDGES.tolist(), "density": density.tolist(), "a2": a2, "snapshots": len(kept)}
