"""The cheapest honest answer to a tolerance: `granf solve`.

Every registered theory is solved (milliseconds each) and carries its
calibrated model errors (granf.accuracy.model_error); the first theory in
the registry's order, which is their order of cost (first Sonine to the
scale mixture's compiled pair integrals, 1 to about 3), whose relative
model error meets the tolerance on every quantity asked, at a mixture
inside its calibration, is the answer. Otherwise DSMC sized to
the tolerance (granf.accuracy.sized: statistical error, and the time-step
bias its step was chosen for, added), refused before it starts when this
machine's budget cannot hold it (granf.limits: the flag that allows it
named).
"""

from __future__ import annotations

import math
import time
from dataclasses import dataclass, field
from typing import Any

from ..errors import InputError, bounded_positive
from ..mixture import Mixture
from ..state import Error, State

__all__ = ["Choice", "choose", "QUANTITIES"]

#: What a tolerance can be asked on, per flow (N2 = P_zz* - P_yy*).
QUANTITIES = {"shear": ("gamma", "a_star", "T_star", "P_xx", "P_yy", "P_zz", "P_xy", "N2", "zeta_star"),
              "cooling": ("gamma", "zeta_star")}
TOLERANCE_RANGE = (1e-4, 0.5)


@dataclass
class Choice:
    """What `choose` decided: the State it answers with, every method it
    considered ({"method", "predicted_errors" (relative, per quantity),
    "predicted_seconds", "calibrated", "meets", "why"}) and why the chosen one."""

    state: State
    method: str
    considered: list = field(default_factory=list)
    reason: str = ""
    seconds: float = 0.0

    def values(self, quantities) -> dict:
        return {q: _value(self.state, q) for q in quantities}

    def errors(self, quantities) -> dict:
        return {q: self.state.errors[q].value for q in quantities if q in self.state.errors}

    def as_dict(self, quantities) -> dict:
        return {"method": self.method, "flow": self.state.flow, "mixture": self.state.mixture.as_dict(),
                "values": self.values(quantities), "errors": self.errors(quantities),
                "error_kinds": {q: self.state.errors[q].kind for q in quantities if q in self.state.errors},
                "calibrated": self.state.calibrated, "considered": self.considered, "reason": self.reason,
                "seconds": self.seconds}


def _value(state: State, q: str) -> float:
    return state.P_zz - state.P_yy if q == "N2" else state.values[q]


def check_quantities(quantities, flow: str) -> tuple[str, ...]:
    if isinstance(quantities, str):
        quantities = [q.strip() for q in quantities.split(",") if q.strip()]
    qs = tuple(dict.fromkeys(quantities))
    if not qs:
        raise InputError.about("{0}: give at least one", "quantities")
    bad = [q for q in qs if q not in QUANTITIES[flow]]
    if bad:
        raise InputError.about(f"{{0}}: {', '.join(bad)} cannot be asked in {flow} flow (choose from "
                               f"{', '.join(QUANTITIES[flow])})", "quantities")
    return qs


def choose(mixture: Mixture, flow: str = "shear", tolerance: float = 0.01, quantities=("T_star",), *,
           seed: int = 1, threads: int | None = None, allow_long: bool = False, on_prediction=None,
           simulate: bool = True) -> Choice:
    """The cheapest method whose error meets `tolerance` (relative) on every
    one of `quantities`; see the module's docstring. on_prediction(budget)
    is called before a DSMC run starts (its predicted size and seconds).
    simulate False: where no theory meets the tolerance, the Choice has no
    state (method "dsmc", not run)."""
    from . import get, theories, with_model_errors
    if not isinstance(mixture, Mixture):
        raise InputError(f"mixture must be a granf.Mixture, got {type(mixture).__name__}")
    if flow not in QUANTITIES:
        raise InputError(f"flow must be one of {', '.join(QUANTITIES)}, got {flow!r}")
    tol = bounded_positive("tolerance", tolerance, TOLERANCE_RANGE)
    qs = check_quantities(quantities, flow)
    t_start = time.perf_counter()
    considered: list[dict[str, Any]] = []
    candidates: list[tuple[float, str, State]] = []
    # every theory solved once; their model errors read the best closure's
    # and the reference closure's states from these same solves
    solved: dict[str, Any] = {}
    for m in theories(flow):
        t0 = time.perf_counter()
        try:
            solved[m.name] = (m.solve(mixture, flow), time.perf_counter() - t0)
        except InputError as exc:
            solved[m.name] = (exc, None)
    refs = {name: s for name, (s, _) in solved.items() if isinstance(s, State)}
    for m in theories(flow):
        raw, seconds = solved[m.name]
        if not isinstance(raw, State):
            considered.append({"method": m.name, "predicted_errors": None, "predicted_seconds": None,
                               "calibrated": None, "meets": False, "why": str(raw)})
            continue
        state = with_model_errors(raw, refs)
        rel = {}
        for q in qs:
            e = state.errors.get(q)
            v = _value(state, q)
            rel[q] = e.value / abs(v) if e is not None and v != 0 else math.inf
        meets = bool(state.calibrated) and all(r <= tol for r in rel.values())
        if not state.calibrated:
            why = f"not calibrated here: {state.details.get('calibration', '')}"
        elif meets:
            why = "meets the tolerance"
        else:
            worst = max(rel, key=lambda q: rel[q])
            why = f"{worst} model error {rel[worst]:.2%} > {tol:.2%}"
        considered.append({"method": m.name, "predicted_errors": rel, "predicted_seconds": seconds,
                           "calibrated": state.calibrated, "meets": meets, "why": why})
        if meets:
            candidates.append((seconds, m.name, state))
    if candidates:
        seconds, name, state = candidates[0]
        return Choice(state, name, considered, f"{name}: the cheapest theory whose calibrated model error "
                      f"meets {tol:.2%} on {', '.join(qs)}", time.perf_counter() - t_start)
    if not simulate:
        return Choice(None, "dsmc", considered, "no theory meets the tolerance (DSMC not run)",  # type: ignore[arg-type]
                      time.perf_counter() - t_start)
    sized = [q for q in qs if q != "N2"]
    if len(sized) < len(qs):
        raise InputError.about(f"{{0}}: N2 (P_zz* - P_yy*) to {tol:.2%} needs DSMC sized on it, which granf "
                               "does not size runs for; ask P_yy and P_zz", "quantities")
    budget_seen = []

    def announce(budget):      # refused before it is announced: one line either way
        from ..limits import check_budget, dsmc_bytes
        check_budget(f"DSMC sized to {tol:g} (N = {budget.particles}, R = {budget.replicas}, "
                     f"T = {budget.measure_time:.0f})", budget.predicted_seconds,
                     dsmc_bytes(budget.particles, budget.replicas), allow_long)
        budget_seen.append(budget)
        if on_prediction is not None:
            on_prediction(budget)

    state = get("dsmc").solve(mixture, flow, tolerance=tol, quantities=sized, seed=seed, threads=threads,
                              on_prediction=announce)
    bias = state.details["counters"].get("tolerance", {}).get("time_step_bias", {})
    errors = dict(state.errors)
    for q in sized:    # the time-step bias its step was chosen for, added to the statistical error
        if q in errors:
            errors[q] = Error(errors[q].value + abs(_value(state, q)) * bias.get(q, 0.0), "statistical")
    from dataclasses import replace
    state = replace(state, errors=errors)
    predicted = budget_seen[0].predicted_seconds if budget_seen else None
    considered.append({"method": "dsmc", "predicted_errors": {q: tol for q in sized}, "predicted_seconds": predicted,
                       "calibrated": None, "meets": True, "why": "sized to the tolerance"})
    return Choice(state, "dsmc", considered, f"no theory meets {tol:.2%} on {', '.join(qs)} here: DSMC sized to it",
                  time.perf_counter() - t_start)
