"""The state of a DSMC run and its stepping: random streams, simulation
units, and `Simulation`, which owns every array the Fortran kernel advances.

Arguments are checked here, on the Python side of the f2py boundary, so bad
input raises :class:`granf.InputError` instead of reaching Fortran.

Units of a simulation: sigma_12 = 1, n = n1 + n2 = 1, m1 + m2 = 1 and, in
shear, a = 1 (see granf.dsmc).
"""

from __future__ import annotations

import math
import os
import time as _time

import numpy as np
from numpy.typing import ArrayLike

from .. import _kernel
from ..errors import GranfWarning  # noqa: F401 (re-exported)
from ..errors import InputError, positive_finite, positive_int
from ..errors import restitution as _restitution
from ..errors import seed64
from ..mixture import Mixture, check_composition, species_counts  # noqa: F401 (re-exported)
from ..vocabulary import MAX_THREADS
from . import checkpoint
from .units import SimulationUnits, simulation_units  # noqa: F401 (re-exported)

__all__ = ["RandomStreams", "Simulation", "SimulationUnits", "FLOW_CODES", "ENGINES", "PAIRS", "MEASURE_TENSOR",
           "MEASURE_ENERGY", "MEASURE_ALL", "EFFECTS", "KERNEL_ERRORS", "max_threads", "default_threads", "species_counts", "check_composition", "GranfWarning",
           "replica_mean"]

_api = _kernel.granf_api
# Mirrors of fortran/granf_codes.f90 (tests/test_dsmc_kernel.py checks them
# against the kernel's kernel_codes): ierr values, and the names of the
# `effects` counters by position.
KERNEL_ERRORS = {1: "particle count", 2: "mass", 3: "temperature", 4: "parameter"}
EFFECTS = ("shear_updates", "thermostat_rescales", "temperature", "tensor", "energy")
# The kernel's flow codes (granf_dsmc.f90): the flows a Simulation can step,
# "free" (unforced cooling) besides the scenes' flows (granf.vocabulary.FLOWS).
FLOW_CODES = {"free": 0, "shear": 1, "cooling": 2}
MEASURE_TENSOR, MEASURE_ENERGY = 1, 2           # bits of the kernel's `measure` (granf_dsmc.f90)
MEASURE_ALL = MEASURE_TENSOR | MEASURE_ENERGY
ENGINES = ("fortran", "numpy")
PAIRS = ("11", "22", "12")


def _check_ierr(ierr: int, where: str) -> None:
    if ierr != 0:  # the Python checks should make this unreachable
        raise InputError(f"{where}: kernel rejected the {KERNEL_ERRORS.get(int(ierr), 'input')}")


def replica_mean(per_replica: np.ndarray) -> np.ndarray:
    """The mean over replicas (axis 0) in one fixed order, the same for a
    single process and for replica blocks gathered from a cluster."""
    return np.add.reduce(np.ascontiguousarray(per_replica), axis=0) / per_replica.shape[0]


class RandomStreams:
    """Independent xoshiro256** streams, one per replica.

    Stream ``r`` of ``seed`` is the seed's SplitMix64 state advanced by ``r``
    jumps of 2**128 draws, so streams never overlap and a replica's numbers do
    not depend on how many replicas run or on which thread runs them.
    """

    def __init__(self, seed: int, replicas: int = 1, first: int = 0):
        self.seed = seed
        self.replicas = positive_int("replicas", replicas)
        first = positive_int("first replica", first, minimum=0)
        # replicas first .. first + replicas - 1 of the seed: a block of a larger run
        self.state = np.asfortranarray(_api.seed_streams(seed64("seed", seed), first + self.replicas)[:, first:])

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

    def candidate_pairs(self, n_i: int, n_j: int | None = None, n: int = 1, replica: int = 0) -> np.ndarray:
        """n candidate pairs (k, l), 0-based, drawn as a collision stage draws
        them: k among n_i particles and l among the n_j that follow them, or,
        for a like pair (n_j None), among the other n_i - 1. Shape (n, 2)."""
        n_i = positive_int("n_i", n_i, minimum=2 if n_j is None else 1)
        n = positive_int("n", n)
        same = n_j is None
        n_j = n_i if same else positive_int("n_j", n_j)
        picks = _api.candidate_draws(self._column(replica), 1, n_i, 1 if same else n_i + 1, n_j, int(same), n)
        return np.ascontiguousarray(picks.T) - 1

    def scatter_impulses(self, g: ArrayLike, n: int, replica: int = 0) -> np.ndarray:
        """n impulses (g.s) s of accepted collisions at relative velocity g, (n, 3)."""
        g = np.ascontiguousarray(g, dtype=float)
        if g.shape != (3,) or not np.all(np.isfinite(g)):
            raise InputError("g must be a finite 3-vector")
        return np.ascontiguousarray(_api.scatter_draws(self._column(replica), g, positive_int("n", n)).T)

    def collide(self, vk: ArrayLike, vl: ArrayLike, mass_k: float, mass_l: float, restitution: float,
                replica: int = 0) -> tuple[np.ndarray, np.ndarray, np.ndarray, np.ndarray]:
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




def _check_memory(particles: int, replicas: int) -> None:
    """Refuse, before allocating, a run granf.limits says the machine cannot
    hold (its velocities and their copy: more than half of its memory)."""
    from ..limits import dsmc_bytes, machine_memory
    need, total = 24 * particles * replicas, machine_memory()
    if dsmc_bytes(particles, replicas) > total:
        raise InputError.about(f"{{0}} x {{1}} = {particles:,} x {replicas:,} needs {need / 2**30:.1f} GiB of "
                               f"velocities, more than half of this machine's {total / 2**30:.0f} GiB",
                               "particles", "replicas")


def _initial_pressures(value) -> np.ndarray:
    """Two reduced partial pressure tensors, (2, 3, 3): finite, symmetric and
    positive definite, as a velocity distribution's second moments are."""
    try:
        p = np.array(value, dtype=float)
    except (TypeError, ValueError):
        raise InputError("initial_pressures must be two 3x3 arrays of numbers") from None
    if p.shape != (2, 3, 3):
        raise InputError(f"initial_pressures must be two 3x3 arrays, got shape {p.shape}")
    if not np.all(np.isfinite(p)) or not np.allclose(p, np.swapaxes(p, 1, 2), rtol=1e-12, atol=0):
        raise InputError("initial_pressures must be finite and symmetric")
    if np.any(np.linalg.eigvalsh(p) <= 0):
        raise InputError("initial_pressures must be positive definite (no distribution has these second moments)")
    return p


def max_threads() -> int:
    return int(_api.max_threads())


def default_threads() -> int:
    """The threads of a run that names none: GRANF_THREADS when set (a whole
    number in [1, MAX_THREADS]; anything else is refused naming the
    variable), otherwise the threads OpenMP would use, at most MAX_THREADS
    (OMP_NUM_THREADS=2000 asks for more: threads decide speed, never results)."""
    raw = os.environ.get("GRANF_THREADS", "").strip()
    if not raw:
        return min(max_threads(), MAX_THREADS)
    try:
        n = int(raw)
    except ValueError:
        n = 0
    if not 1 <= n <= MAX_THREADS:
        raise InputError(f"GRANF_THREADS must be a whole number in [1, {MAX_THREADS}], got {raw!r}")
    return n


class Simulation:
    """The state of R replicas of one DSMC run, advanced in chunks of steps.

    Every array (velocities, generator states, bounds) lives here and is handed
    to the kernel, which keeps nothing between calls. Serves notebooks and
    tests directly; :func:`run` drives it to a measured steady state.
    """

    def __init__(self, mixture: Mixture, flow: str = "shear", particles: int = 10_000, replicas: int = 4,
                 seed: int = 1, initial_temperature: float = 1.0, engine: str = "fortran",
                 threads: int | None = None, first_replica: int = 0, initial_pressures=None):
        """first_replica: this Simulation holds replicas first_replica ..
        first_replica + replicas - 1 of the run with this seed, each exactly as
        that run has it (the block of a run spread over a cluster).

        initial_pressures: None for Maxwellians at initial_temperature, or the
        reduced partial pressure tensors P_i* = m_i <V V>_i / T of a state to
        start from, two 3x3 arrays (the theory's steady state: each species
        an anisotropic Gaussian, T = initial_temperature)."""
        if flow not in FLOW_CODES:
            raise InputError(f"flow must be one of {', '.join(FLOW_CODES)}, got {flow!r}")
        if engine not in ENGINES:
            raise InputError(f"engine must be one of {', '.join(ENGINES)}, got {engine!r}")
        n = positive_int("particles", particles, minimum=4)
        self.replicas = positive_int("replicas", replicas)
        _check_memory(n, self.replicas)
        # A replica is the unit of parallel work: more threads than replicas would idle.
        self.threads = min(self.replicas, positive_int("threads", threads, maximum=MAX_THREADS)
                           if threads is not None else default_threads())
        t0 = positive_finite("initial_temperature", initial_temperature)
        self.mixture, self.flow, self.engine, self.seed = mixture, flow, engine, seed
        self.units = simulation_units(mixture, flow, n)
        n1, n2 = self.units.n1, self.units.n2
        m1, m2 = self.units.masses
        self.restitution = np.array(mixture.alphas, dtype=float)
        if first_replica and engine != "fortran":
            raise InputError("replica blocks need the Fortran engine")
        self.first_replica = first_replica
        streams = RandomStreams(seed, self.replicas, first_replica)
        v = np.empty((3, n, self.replicas), order="F")
        for r in range(self.replicas):
            v[:, :n1, r] = streams.maxwellian(n1, m1, t0, r).T
            v[:, n1:, r] = streams.maxwellian(n2, m2, t0, r).T
        if initial_pressures is not None:
            pressures = _initial_pressures(initial_pressures)
            # V = L z with L L^T = <V V>_i = T P_i*/m_i, z the unit Gaussians drawn above
            for i, (sl, mass) in enumerate(((slice(0, n1), m1), (slice(n1, n), m2))):
                cov = t0 * pressures[i] / mass
                L = np.linalg.cholesky(cov) / math.sqrt(t0 / mass)
                for r in range(self.replicas):
                    v[:, sl, r] = L @ v[:, sl, r]
        self.velocities = v
        self.state = streams.state
        # Bounds on |g| start at five thermal widths; the kernel raises them when exceeded.
        width = np.sqrt(t0 * np.array([2 / m1, 2 / m2, 1 / m1 + 1 / m2]))
        self.g_max = np.asfortranarray(np.repeat(5 * width[:, None], self.replicas, axis=1))
        self.carry = np.zeros((3, self.replicas), order="F")
        # The cooling thermostat's total kinetic energy per replica, set by
        # the kernel's first call and kept here (0: not yet set).
        self.thermostat = np.zeros(self.replicas)
        self.counters = np.zeros((3, 3), dtype=np.int64)  # (candidates, collisions, exceeded) x pair
        # shear updates, thermostat rescales, accumulations: temperature, tensor, energy (see granf_dsmc.f90)
        self.effects = np.zeros(len(EFFECTS), dtype=np.int64)
        self.steps = 0
        self.time = 0.0           # in simulation units
        self.kernel_seconds = 0.0
        if engine == "numpy":
            from .numpy_engine import NumpyEngine
            self._numpy = NumpyEngine(seed, self.replicas)

    def snapshot(self) -> tuple[dict, dict]:
        """(header, arrays): the whole state, for a checkpoint
        (granf.dsmc.checkpoint.write); Simulation.restore reverses it."""
        if self.engine != "fortran":
            raise InputError("only the Fortran engine's state can be saved")
        u = self.units
        header = {"mixture": self.mixture.as_dict(), "flow": self.flow, "engine": self.engine,
                  "seed": int(self.seed), "replicas": self.replicas, "threads": self.threads,
                  "first_replica": self.first_replica, "steps": int(self.steps), "time": self.time,
                  "kernel_seconds": self.kernel_seconds,
                  "units": {"n1": u.n1, "n2": u.n2, "masses": list(u.masses), "densities": list(u.densities),
                            "diameters": list(u.diameters), "shear_rate": u.shear_rate}}
        arrays = {"velocities": self.velocities, "state": self.state, "g_max": self.g_max, "carry": self.carry,
                  "thermostat": self.thermostat, "counters": self.counters, "effects": self.effects}
        return header, arrays

    @classmethod
    def restore(cls, header: dict, arrays: dict) -> "Simulation":
        """The Simulation of a snapshot, continuing exactly where it stopped:
        the one way back from a checkpoint (raises KeyError, ValueError or
        TypeError when the snapshot is incomplete or inconsistent)."""
        sim = cls.__new__(cls)
        sim.mixture = Mixture(**header["mixture"])
        sim.flow, sim.engine, sim.seed = header["flow"], header["engine"], header["seed"]
        sim.replicas, sim.threads = header["replicas"], header["threads"]
        sim.first_replica = header["first_replica"]
        uu = header["units"]
        sim.units = SimulationUnits(uu["n1"], uu["n2"], tuple(uu["masses"]), tuple(uu["densities"]),
                                    tuple(uu["diameters"]), uu["shear_rate"])
        sim.restitution = np.array(sim.mixture.alphas, dtype=float)
        sim.velocities = np.asfortranarray(arrays["velocities"])
        sim.state = np.asfortranarray(arrays["state"])
        sim.g_max = np.asfortranarray(arrays["g_max"])
        sim.carry = np.asfortranarray(arrays["carry"])
        sim.thermostat = np.array(arrays["thermostat"], dtype=float)
        sim.counters, sim.effects = arrays["counters"].copy(), arrays["effects"].copy()
        sim.steps, sim.time, sim.kernel_seconds = header["steps"], header["time"], header["kernel_seconds"]
        if sim.velocities.shape != (3, uu["n1"] + uu["n2"], sim.replicas) or sim.state.shape != (4, sim.replicas):
            raise ValueError("shapes")
        if sim.thermostat.shape != (sim.replicas,):
            raise ValueError("shapes")
        # the header's mixture must be the one the state was simulated with
        if sim.units != simulation_units(sim.mixture, sim.flow, uu["n1"] + uu["n2"]):
            raise ValueError("the header's mixture is not the state's (masses, sizes or composition)")
        if not all(np.all(np.isfinite(a)) for a in (sim.velocities, sim.g_max, sim.carry, sim.thermostat)) or \
                not np.all(sim.g_max > 0) or np.any(sim.thermostat < 0):
            raise ValueError("a non-finite velocity, bound or carry")
        return sim

    def save(self, path: str | os.PathLike) -> None:
        """Write the whole state to `path` atomically (granf.dsmc.checkpoint)."""
        checkpoint.write(path, *self.snapshot())

    @classmethod
    def load(cls, path: str | os.PathLike) -> "Simulation":
        """The Simulation saved in `path`; it continues exactly where it stopped."""
        header, arrays = checkpoint.read(path)
        try:
            return cls.restore(header, arrays)
        except (KeyError, ValueError, TypeError, InputError):
            raise InputError(f"checkpoint {path}: incomplete or inconsistent (damaged?)") from None

    def as_dict(self) -> dict:
        """Where the run stands: its settings, composition, clock and counters."""
        u = self.units
        return {"mixture": self.mixture.as_dict(), "flow": self.flow, "engine": self.engine, "seed": self.seed,
                "particles": u.n1 + u.n2, "N1": u.n1, "N2": u.n2, "replicas": self.replicas, "threads": self.threads,
                "steps": int(self.steps), "time": self.time, "kernel_seconds": self.kernel_seconds,
                "collisions": {p: int(self.counters[1, k]) for k, p in enumerate(PAIRS)}}

    def __repr__(self) -> str:
        m, u = self.mixture, self.units
        return (f"Simulation({self.flow}, mu={m.mass_ratio:g}, delta={m.concentration_ratio:g}, w={m.size_ratio:g}, "
                f"alpha=({m.alpha_11:g}, {m.alpha_22:g}, {m.alpha_12:g}), N1={u.n1}, N2={u.n2}, "
                f"replicas={self.replicas}, seed={self.seed}, steps={self.steps}, time={self.time:.4g})")

    # -- observation ------------------------------------------------------------------

    def replica_temperatures(self) -> np.ndarray:
        """Partial temperatures T_1, T_2 of each replica, shape (R, 2). Each
        row is computed from its own replica alone, so it is the same bits
        whichever block of replicas holds it."""
        u, v = self.units, self.velocities
        out = np.empty((self.replicas, 2))
        for r in range(self.replicas):
            out[r, 0] = u.masses[0] * np.sum(v[:, : u.n1, r] ** 2) / (3 * u.n1)
            out[r, 1] = u.masses[1] * np.sum(v[:, u.n1:, r] ** 2) / (3 * u.n2)
        return out

    def temperatures(self) -> np.ndarray:
        """Replica-averaged partial temperatures T_1, T_2."""
        return replica_mean(self.replica_temperatures())

    def momentum(self) -> np.ndarray:
        """Total momentum of each species, per replica: shape (R, 2, 3)."""
        u, v = self.units, self.velocities
        return np.stack([u.masses[0] * v[:, : u.n1, :].sum(axis=1).T,
                         u.masses[1] * v[:, u.n1:, :].sum(axis=1).T], axis=1)

    def time_step(self, collision_fraction: float, shear_fraction: float,
                  temperatures: np.ndarray | None = None) -> float:
        """dt from the fastest collision frequency of any species pair at the
        current temperatures (computed unless given) and from the shear rate
        (both as fractions)."""
        if temperatures is None:
            temperatures = self.temperatures()
        nu_max = float(np.max(self.units.pair_frequencies(temperatures)))
        dt = collision_fraction / nu_max
        if self.units.shear_rate > 0:
            dt = min(dt, shear_fraction / self.units.shear_rate)
        return dt

    # -- evolution --------------------------------------------------------------------

    def advance(self, nsteps: int, dt: float, sample_every: int = 1,
                measure: int = MEASURE_ALL) -> tuple[np.ndarray, np.ndarray]:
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
                FLOW_CODES[self.flow])
        t0 = _time.perf_counter()
        if self.engine == "fortran":
            # the kernel's groups (fortran/granf_api.f90, dsmc_advance): sizes, physics, each replica's carried state
            r = self.replicas
            sizes = np.array([u.n1, u.n2, nsteps, sample_every, args[7], measure, self.threads], dtype=np.int32)
            physics = np.array([*args[0], *args[1], *args[2], args[3], dt], dtype=np.float64)
            replica = np.asfortranarray(np.vstack([self.g_max, self.carry, self.thermostat[None, :]]))
            moments = np.zeros((6, 2, nsamples, r), order="F")
            energy = np.zeros((2, nsamples, r), order="F")
            tallies = np.zeros((9 + len(EFFECTS), r), dtype=np.int64, order="F")
            ierr = _api.dsmc_advance(sizes, physics, self.velocities, self.state, replica, moments, energy, tallies)
            _check_ierr(ierr, "dsmc")
            self.g_max[...], self.carry[...], self.thermostat[...] = replica[0:3], replica[3:6], replica[6]
            counters = tallies[:9].reshape(3, 3, r, order="F")
            self.effects += tallies[9:].sum(axis=1)
        else:   # the reference engine always measures everything and counts no effects
            moments, energy, counters = self._numpy.advance(u.n1, u.n2, self.velocities, self.g_max,
                                                            self.carry, *args, nsamples)
        self.kernel_seconds += _time.perf_counter() - t0
        self.counters += counters.sum(axis=2)
        self.steps += nsteps
        self.time += nsteps * dt
        # (6, 2, S, R) -> (R, S, 2, 6)
        return np.transpose(moments, (3, 2, 1, 0)), np.transpose(energy, (2, 1, 0))


