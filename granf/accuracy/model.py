"""What a DSMC answer costs: the statistical error of each observable as a
function of the budget, and the budget a tolerance needs.

For a steady average over R replicas of N particles, each averaged over a
reduced time T after its transient, the standard error of an observable X is

    se_X^2 = sigma_X^2 / N * 2 tau_X / (R T),                               (1)

sigma_X^2 / N the variance of one instantaneous sample (sigma_X^2, per
particle, is intensive) and tau_X the integrated autocorrelation time
(Sokal's convention, tau = 1/2 + sum of the autocorrelations, in reduced
time): R T / (2 tau_X) independent samples. Hadjiconstantinou, Garcia, Bazant
and He (J. Comput. Phys. 187 (2003) 274) give sigma_X^2 from equilibrium
fluctuations; for a Gaussian of each species' pressure tensor (the first
Sonine state, to which the DSMC is close) the same argument gives

    P_xy*: sum_i x_i (P_i,xx* P_i,yy* + P_i,xy*^2)
    P_kk*: sum_i x_i 2 P_i,kk*^2
    T (and T*, relative): sum_i x_i (2/9) sum_kl P_i,kl*^2
    gamma (relative): sum_i (2/9) sum_kl P_i,kl*^2 / (x_i gamma_i^2)

(prior_variance). A run measures both: sigma_X from the uncorrelated
(level-0) error of the reblocking and tau_X from its ratio to the reported
error. Everything a prediction needs is the constant K_X = 2 tau_X
sigma_X^2 / X^2 of the *relative* error, se_X/|X| = sqrt(K_X / (N R T)).

Biases are separate: the time-step bias is first order in the collision
step here (measured: granf cost), and TIME_STEP_BIAS holds its relative
coefficients for the paper's mu = 10, alpha = 0.75 mixture.
"""

from __future__ import annotations

import math
from collections.abc import Iterable
from dataclasses import dataclass, field
from typing import TYPE_CHECKING

from ..theory.relaxation import SLOW_QUANTITIES

if TYPE_CHECKING:
    from ..state import State

__all__ = ["ErrorModel", "Budget", "prior_variance", "TIME_STEP_BIAS", "time_step_bias_floor"]

# Relative time-step bias per unit collision_step, |X(step) / X(0) - 1| / step,
# fitted to a ladder of collision_step 0.0125 ... 0.2 at mu = 10, delta = w = 1,
# alpha = 0.75, N = 2e4, R = 4, 1600 reduced times each (shear_step 0.99 so
# that the collision step sets dt); `granf cost` measures them for any mixture.
TIME_STEP_BIAS = {"gamma": 0.031, "T_star": 0.018, "a_star": 0.009, "P_xy": 0.0075, "P_yy": 0.010,
                  "P_xx": 0.010, "P_zz": 0.010, "zeta_star": 0.02}
_DEFAULT_BIAS = 0.031   # an observable not in the table: the largest measured
# A sized run's replicas: 4, for error bars from replica means with 3 degrees
# of freedom; fixed, never taken from the machine, so the same inputs give the
# same run anywhere. More replicas cost more per candidate for the same
# N R T: the per-candidate cost grows with the replicas' total memory.
SIZED_REPLICAS = 4
_MIN_MEASURE_TIME = 100.0


def time_step_bias_floor(observable: str, collision_step: float) -> float:
    """The relative bias of `observable` at this collision step (an estimate)."""
    return TIME_STEP_BIAS.get(observable.split(".")[-1], _DEFAULT_BIAS) * collision_step


def _or_zero(v: float) -> float:
    return 0.0 if math.isnan(v) else v


def prior_variance(observable: str, result: State) -> float | None:
    """sigma_X^2 / X^2 per particle of the equilibrium-fluctuation estimate
    (Hadjiconstantinou et al. 2003), with each species a Gaussian of its
    own pressure tensor P_i* (the run's); None where it gives none."""
    m = result.mixture
    x = (m.x1, m.x2)
    sp = result.species
    if any(math.isnan(sp[0][k]) for k in ("P_xx", "P_yy", "P_zz", "P_xy")):     # the tensor was not measured
        return None

    def tensor(i):
        s = sp[i]
        return {"xx": s.P_xx, "yy": s.P_yy, "zz": s.P_zz, "xy": s.P_xy, "xz": _or_zero(s.P_xz),
                "yz": _or_zero(s.P_yz)}

    def sum_sq(t):   # sum over k, l of P_kl^2 (off-diagonals twice)
        return t["xx"] ** 2 + t["yy"] ** 2 + t["zz"] ** 2 + 2 * (t["xy"] ** 2 + t["xz"] ** 2 + t["yz"] ** 2)

    ts = [tensor(0), tensor(1)]
    v = result.values
    if observable == "P_xy":
        return sum(x[i] * (ts[i]["xx"] * ts[i]["yy"] + ts[i]["xy"] ** 2) for i in range(2)) / v["P_xy"] ** 2
    if observable in ("P_xx", "P_yy", "P_zz"):
        c = observable[2:]
        return sum(x[i] * 2 * ts[i][c] ** 2 for i in range(2)) / v[observable] ** 2
    if observable in ("T_star", "a_star"):
        rel_t = sum(x[i] * 2 / 9 * sum_sq(ts[i]) for i in range(2))   # Var(T)/T^2 per particle
        return rel_t if observable == "T_star" else rel_t / 4      # a* ~ T^-1/2
    if observable == "gamma":
        g = [sp[i].T_over_T for i in range(2)]
        return sum(2 / 9 * sum_sq(ts[i]) / (x[i] * g[i] ** 2) for i in range(2))
    return None


@dataclass
class Budget:
    """Particles, replicas and averaging time for a tolerance, with the
    predicted relative errors and seconds."""

    particles: int
    replicas: int
    measure_time: float
    collision_step: float
    predicted_errors: dict[str, float]
    predicted_seconds: float
    transient: float

    def as_dict(self) -> dict:
        return {"particles": self.particles, "replicas": self.replicas, "measure_time": self.measure_time,
                "collision_step": self.collision_step, "predicted_errors": self.predicted_errors,
                "predicted_seconds": self.predicted_seconds, "transient_reduced_time": self.transient}

    def line(self) -> str:
        errs = ", ".join(f"{k} {v:.2%}" for k, v in self.predicted_errors.items())
        return (f"{self.particles} particles x {self.replicas} replicas x {self.measure_time:.0f} reduced times "
                f"(collision step {self.collision_step:g}): predicted relative errors {errs}, "
                f"about {self.predicted_seconds:.2g} s")


# T* (and a*) decorrelate 1.0-2.1 times more slowly than the theory's
# relaxation time 1/zeta* says (Sokal tau over 2/zeta*, one run of 3000
# reduced times each at twelve mixtures); a pilot cannot see that, so the
# budget takes 2.1/zeta* (in this model's half convention) as their tau.
SLOW_TAU_FACTOR = 2.1


@dataclass
class ErrorModel:
    """The constants of Eq. (1) for each observable, from one measured run."""

    K: dict[str, float]                    # 2 tau sigma^2 / X^2: se/|X| = sqrt(K / (N R T))
    tau_int: dict[str, float]              # integrated autocorrelation time (reduced time)
    variance: dict[str, float]             # sigma_X^2 / X^2 per particle, measured
    prior: dict[str, float | None]         # the same from equilibrium fluctuations
    seconds_per_particle_time: float       # kernel seconds per particle and reduced time, one thread
    driver_fraction: float                 # wall / kernel - 1 of the run (the driver's share)
    transient: float                       # reduced time
    plateau: dict[str, bool] = field(default_factory=dict)
    weight: float = 0.0                    # replicas x averaged reduced time behind K (pooled())

    @classmethod
    def from_run(cls, result: State, observables: Iterable[str]) -> "ErrorModel":
        from ..dsmc import error_or_bound
        c, st = result.details["counters"], result.details["settings"]
        N, R = st["particles"], st["replicas"]
        T = c["measured_reduced_time"]
        dt = c["sample_interval"]
        K, tau, var, prior, plateau = {}, {}, {}, {}, {}
        relax = c.get("relaxation_reduced_time")
        for k in observables:
            x, se = result.values[k], error_or_bound(result, k)
            est = c["error_estimate"][k]
            se0 = est["uncorrelated_error"]
            rel = se / abs(x)
            K[k] = rel * rel * N * R * T
            tau[k] = 0.5 * dt * (se / se0) ** 2 if se0 > 0 else math.nan
            if k in SLOW_QUANTITIES and relax and SLOW_TAU_FACTOR:
                tau[k] = max(tau[k], SLOW_TAU_FACTOR * relax) if math.isfinite(tau[k]) else SLOW_TAU_FACTOR * relax
            var[k] = K[k] / (2 * tau[k]) if tau[k] > 0 else math.nan
            prior[k] = prior_variance(k, result)
            plateau[k] = bool(est["reliable"])
        total_time = c["transient_reduced_time"] + T
        threads_busy = max(1, min(R, c["threads"]))
        sppt = c["kernel_seconds"] * threads_busy / (N * R * total_time)
        wall = c.get("wall_seconds")
        driver = (wall / c["kernel_seconds"] - 1) if wall and c["kernel_seconds"] > 0 else 0.1
        return cls(K, tau, var, prior, sppt, max(0.0, driver), c["transient_reduced_time"], plateau, R * T)

    def pooled(self, other: "ErrorModel") -> "ErrorModel":
        """K pooled with another run's estimate: geometrically, in proportion
        to the samples behind each (replicas x averaged time), since an
        estimate's scatter is that of its correlation time, which falls with
        the length of series, not the particles. The rest is `other`'s (the
        later run). A K that is not positive and finite is left out."""
        K = {}
        for k, mine in self.K.items():
            theirs = other.K.get(k, math.nan)
            pairs = [(w, v) for w, v in ((self.weight, mine), (other.weight, theirs))
                     if w > 0 and math.isfinite(v) and v > 0]
            total = sum(w for w, _ in pairs)
            K[k] = math.exp(sum(w * math.log(v) for w, v in pairs) / total) if pairs else theirs
        return ErrorModel(K, other.tau_int, other.variance, other.prior, other.seconds_per_particle_time,
                          other.driver_fraction, other.transient, other.plateau, self.weight + other.weight)

    def measure_time(self, tolerance: float, observables: Iterable[str], particles: int, replicas: int) -> float:
        """The averaging time Eq. (1) needs for `tolerance` on every observable."""
        return max(self.K[k] for k in observables) / (tolerance ** 2 * particles * replicas)

    def relative_error(self, observable: str, particles: int, replicas: int, measure_time: float) -> float:
        return math.sqrt(self.K[observable] / (particles * replicas * measure_time))

    def seconds(self, particles: int, replicas: int, measure_time: float, transient: float, cores: int) -> float:
        """Predicted wall seconds of dsmc.run: the kernel over the transient and
        the averaging, spread over min(replicas, cores) threads, plus the driver."""
        kernel = self.seconds_per_particle_time * particles * replicas * (transient + measure_time) / \
            max(1, min(replicas, cores))
        return kernel * (1 + self.driver_fraction)

    def budget(self, tolerance: float, observables: Iterable[str], *, cores: int, collision_step: float,
               min_particles: int = 2000, transient: float | None = None, replicas: int = SIZED_REPLICAS) -> Budget:
        """The budget this model gives for relative error `tolerance` on every
        observable: `replicas` replicas (fixed, not chosen from the core
        count, so that a sized run's result depends only on its inputs), the
        averaging time at least 100 reduced times (the transient, about 20,
        is paid per particle: long runs of fewer particles waste less of it)
        and 40 tau of the slowest observable (so the reblocking reaches its
        plateau), N from the required work N R T. `cores` enters the
        predicted seconds only."""
        work = max(self.K[k] for k in observables) / tolerance ** 2       # N R T
        slowest = max((self.tau_int[k] for k in observables if math.isfinite(self.tau_int[k])), default=1.0)
        t_tr = self.transient if transient is None else transient
        t_min = max(_MIN_MEASURE_TIME, 40 * slowest)
        n = max(min_particles, math.ceil(work / (replicas * t_min)))
        t = max(t_min, work / (n * replicas))
        sec = self.seconds(n, replicas, t, t_tr, cores)
        errs = {k: self.relative_error(k, n, replicas, t) for k in observables}
        return Budget(n, replicas, round(t, 1), collision_step, errs, sec, t_tr)

    def as_dict(self) -> dict:
        return {"K": self.K, "tau_int": self.tau_int, "variance": self.variance, "prior_variance": self.prior,
                "plateau": self.plateau, "seconds_per_particle_time": self.seconds_per_particle_time,
                "driver_fraction": self.driver_fraction, "transient_reduced_time": self.transient}
