"""The built-in methods: first Sonine with two temperatures (the paper's) and
with one, the closures beyond it, and DSMC. Each is a small function that
checks its options and calls its solver, which answers with a
:class:`granf.state.State`; the solvers are imported when first called."""

from __future__ import annotations

from ..errors import InputError
from ..mixture import Mixture
from ..state import State
from . import Method, register

__all__ = ["BEST"]

BEST = "scale-mixture-a2"                 # the closest to DSMC over the validity map (docs/validity/)


def _sonine(m: Mixture, flow: str, *, a_star: float | None = None) -> State:
    from .. import theory
    if flow == "cooling":
        if a_star is not None:
            raise InputError("a_star: only for the shear flow")
        return theory.cooling(m)
    return theory.solve(m, "two-temperature", a_star=a_star)


def _single_temperature(m: Mixture, flow: str, *, a_star: float | None = None) -> State:
    from .. import theory
    return theory.solve(m, "single-temperature", a_star=a_star)


def _closure(name: str):
    def solve(m: Mixture, flow: str, *, every_state: bool = False) -> State:
        from ..theory import closures
        if flow == "cooling":
            if every_state:
                raise InputError("every_state: only for the shear flow")
            return closures.cooling_state(m, name)
        if not isinstance(every_state, bool):
            raise InputError(f"every_state must be True or False, got {every_state!r}")
        return closures.steady_shear(m, name, every_state=every_state)
    return solve


def _dsmc_options() -> tuple[str, ...]:
    """granf.dsmc.run's options (its parameters and RunSettings' fields), and
    the two of a run sized to a tolerance."""
    import dataclasses
    import inspect
    from ..dsmc.measured import RunSettings, run
    params = [p.name for p in list(inspect.signature(run).parameters.values())[2:] if p.kind is not p.VAR_KEYWORD]
    return tuple(params) + tuple(f.name for f in dataclasses.fields(RunSettings)) + ("tolerance", "quantities")


def _dsmc(m: Mixture, flow: str, **options) -> State:
    from .. import dsmc
    tolerance = options.pop("tolerance", None)
    if tolerance is not None:
        from ..accuracy.sized import run_to_tolerance
        quantities = options.pop("quantities", ("P_xy",) if flow == "shear" else ("gamma",))
        return run_to_tolerance(m, tolerance, quantities, flow=flow, **options)
    if "quantities" in options:
        raise InputError("quantities: only with tolerance (the quantities a run is sized for)")
    return dsmc.run(m, flow, **options)


register(Method("sonine", ("shear", "cooling"), "first Sonine with two temperatures (the paper's, Sec. III)",
                _sonine, label="first Sonine"))
register(Method("single-temperature", ("shear",), "first Sonine with one temperature, T_1 = T_2 (earlier work)",
                _single_temperature, label="single temperature"))
register(Method("quadratic", ("shear", "cooling"),
                "anisotropic Gaussians to second order in the anisotropy (P_zz != P_yy)",
                _closure("quadratic"), label="quadratic"))
register(Method("quadratic-a2", ("shear", "cooling"),
                "quadratic with each species' fourth cumulant a2 and its <V^4> balance",
                _closure("quadratic-a2"), label="quadratic-a2"))
register(Method("quadratic-a2-strict", ("shear", "cooling"), "quadratic-a2 to one order throughout",
                _closure("quadratic-a2-strict"), label="quadratic-a2-strict"))
register(Method(BEST, ("shear", "cooling"),
                "each species two anisotropic Gaussians from a2, the pair integrals exact (the best)",
                _closure(BEST), label="scale-mixture-a2", aliases=("best",)))
register(Method("dsmc", ("shear", "cooling"), "Direct Simulation Monte Carlo of the Boltzmann equation (Sec. IV)",
                _dsmc, kind="simulation", label="DSMC", options=_dsmc_options))
