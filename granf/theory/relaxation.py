"""How long the shear flow's temperature takes to forget where it started.

In steady shear the temperature is the slow mode: linearising the energy
balance dT/dt = -(2/3n) a P_xy - zeta T about the steady state, with
P_xy* a function of a* = a/nu and nu, zeta proportional to sqrt(T), gives
a relaxation rate zeta* nu, so the reduced relaxation time is 1/zeta*
(about 6 at alpha = 0.75, 1e6 at alpha = 0.999999): a start 14% above
the steady T at mu = 10 decays with 6.9 reduced times there, where 1/zeta*
is 6.3. T*'s fluctuations in the steady state decorrelate more slowly, 1.0
to 2.1 times what a mode relaxing at zeta* would give
(benchmarks/slow_mode.py), which is what granf.accuracy.model's
SLOW_TAU_FACTOR takes into sized runs. The anisotropy and
T1/T2 relax at the collision rate itself. MSER, which looks only at the
noise, cannot tell a transient this slow from a steady state: a run
started at 1/5 of the steady temperature near alpha = 1 drifts by less than
its noise over the whole averaging window. So the transient of a shear run
is at least the time the theory says it needs (:func:`shortest_transient`),
a run that cannot get there within max_time is refused before it starts,
and a run whose averaging window is shorter than the relaxation time says
that its T* is the starting state held, not a measurement
(:data:`SLOW_QUANTITIES`). DSMC's driver and the scene planner use it.
"""

from __future__ import annotations

import math
from functools import lru_cache

from ..errors import InputError
from ..mixture import Mixture

__all__ = ["relaxation_time", "shortest_transient", "check_relaxation", "SLOW_QUANTITIES", "RESIDUAL"]

# What the slow mode carries: T* and a* = 1/sqrt(T*) are set by it.
SLOW_QUANTITIES = ("T_star", "a_star")
# The relative offset of T left at the end of the transient.
RESIDUAL = 1e-3


@lru_cache(maxsize=256)    # a run asks four times (its check, stepping, errors, report); a sweep once a point
def relaxation_time(mixture: Mixture, flow: str) -> float | None:
    """1/zeta* of the first-Sonine steady shear state (reduced time nu t), or
    None where there is no slow mode to wait for (cooling, free) or no
    steady state to relax to."""
    if flow != "shear":
        return None
    from .shear import solve
    try:
        zeta = solve(mixture).zeta_star
    except InputError:
        return None
    return 1.0 / zeta if zeta > 0 else None


def shortest_transient(mixture: Mixture, flow: str, initial_temperature: float,
                       offset: float | None = None) -> float:
    """The reduced time after which the starting temperature's offset has
    decayed below RESIDUAL: tau ln(offset / RESIDUAL), the offset being
    |ln T(0)/T_theory| plus the theory's own error in T*, taken as
    (1 - alpha_min)/2 (22% at alpha = 0.5, 0.7% at alpha = 0.99 against
    DSMC: granf compare); or `offset` where the start's distance from the
    steady temperature is known (a start measured by a pilot run). 0
    without a slow mode."""
    tau = relaxation_time(mixture, flow)
    if tau is None:
        return 0.0
    if offset is None:
        offset = abs(math.log(initial_temperature)) + 0.5 * (1.0 - min(mixture.alphas))
    return tau * math.log(offset / RESIDUAL) if offset > RESIDUAL else 0.0


def check_relaxation(mixture: Mixture, flow: str, initial_temperature: float, measure_time: float,
                     max_time: float, offset: float | None = None) -> None:
    """Refuse, before anything is simulated, a shear run whose temperature
    cannot relax from its start and be averaged within max_time."""
    need = shortest_transient(mixture, flow, initial_temperature, offset)
    if need + measure_time > max_time:
        raise InputError(
            f"initial_temperature = {initial_temperature:g}: the temperature relaxes over 1/zeta* = "
            f"{relaxation_time(mixture, flow):.3g} reduced times and reaches the steady state after about "
            f"{need:.3g}, beyond max_time = {max_time:g}; start at the theory's state (initial_temperature = 1) "
            "or raise max_time")
