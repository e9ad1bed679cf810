"""Model errors of the theories: for each theory and observable, an
estimated bound on the relative departure |X_theory / X - 1| from the
Boltzmann equation's answer (DSMC's), meant to hold at 90% of mixtures.

The estimate is a posteriori, as in adaptive numerics, plus a dissipation
floor:

    E = k I + c (1 - alpha_min) + f,

with I the indicator: for a theory other than the best closure, its
relative distance from the best closure's answer (the best closure is
about ten times closer to DSMC, so this is nearly the theory's own error);
for the best closure, its distance from the next richer-but-one closure
(quadratic-a2-strict), which alone is a poor indicator, hence the floor.
(k, c, f) are calibrated per theory and observable against the validity
maps (granf.accuracy.calibrate: the smallest median E that covers 95% of
the calibration points, DSMC's own two standard errors allowed) and
committed in model_errors.json with the coverage and sharpness measured on
families the fit did not see.

In shear, P_zz - P_yy is calibrated as its own observable (N2, absolute
in units of p); a* = T*^(-1/2) carries half of T*'s relative error,
zeta* = -(2/3) a* P_xy* the sum of a*'s and P_xy*'s, P_xx* = 3 - P_yy* -
P_zz* the sum of their absolute errors. In cooling, gamma and zeta*
(= zeta_1* = zeta_2*) are calibrated on the cooling map. In both flows the
fourth cumulants a2_i of the closures that carry them are calibrated as
absolute errors (a2 passes through zero). Outside the calibrated range
(mixtures beyond the maps' ratios and alphas) an estimate is still given,
but marked: `calibrated` False and the reason.
"""

from __future__ import annotations

import json
import math
from dataclasses import dataclass
from functools import lru_cache
from importlib import resources

from ..mixture import Mixture

__all__ = ["ModelErrors", "estimate", "indicators", "value", "CALIBRATED", "ABSOLUTE", "REFERENCE", "load"]

#: The observables calibrated directly in each flow (N2 = P_zz* - P_yy* and
#: a2_i, species i's fourth cumulant: absolute; the others relative).
CALIBRATED = {"shear": ("gamma", "T_star", "P_xy", "P_yy", "P_zz", "N2", "a2_1", "a2_2"),
              "cooling": ("gamma", "zeta_star", "a2_1", "a2_2")}
ABSOLUTE = ("N2", "a2_1", "a2_2")
#: The best closure, and the closure its own indicator is measured against.
BEST, REFERENCE = "scale-mixture-a2", "quadratic-a2-strict"


@dataclass(frozen=True)
class ModelErrors:
    """A theory's estimated model errors at one mixture: `errors` maps an
    observable (the State's flat names) to an absolute error in its own
    units; calibrated says whether the mixture lies where the calibration
    was made, `why` (when not) in words."""

    errors: dict
    calibrated: bool
    why: str = ""


@lru_cache(maxsize=1)
def load() -> dict:
    """The committed calibration (granf/accuracy/model_errors.json)."""
    text = resources.files("granf.accuracy").joinpath("model_errors.json").read_text(encoding="utf-8")
    return json.loads(text)


def value(state, obs: str) -> float:
    """A calibrated observable of a State (NaN for an a2 the method has not)."""
    if obs == "N2":
        return state.P_zz - state.P_yy
    if obs in ("a2_1", "a2_2"):
        a2 = state.species[int(obs[-1]) - 1].a2
        return math.nan if a2 is None else a2
    return state.values[obs]


def indicators(state, best, reference, observables=None) -> dict:
    """I per observable of `state` (a State; default: its flow's calibrated
    ones) from the best closure's state and the reference closure's at the
    same mixture and flow (None where it has no state: then the indicator
    is NaN)."""
    other = reference if state.method == BEST else best
    out = {}
    for obs in observables or CALIBRATED[state.flow]:
        if other is None:
            out[obs] = math.nan
            continue
        x, y = value(state, obs), value(other, obs)
        if obs in ABSOLUTE:
            out[obs] = abs(x - y)
        else:
            out[obs] = abs(x - y) / abs(y) if y != 0 else math.nan
    return out


#: A scarce heavy species: the tracer limit, where the closures' gamma is
#: 5-18% high (docs/guide/closures.md) and the indicator does not see it.
HEAVY_TRACER_SHARE = 0.05


def heavy_tracer(mixture: Mixture) -> bool:
    """The heavier species is less than HEAVY_TRACER_SHARE of the particles."""
    heavy_share = mixture.x1 if mixture.mass_ratio > 1 else mixture.x2
    return mixture.mass_ratio != 1 and heavy_share < HEAVY_TRACER_SHARE


def _outside(mixture: Mixture, flow: str, domain: dict) -> str:
    checks = (("alpha_min", min(mixture.alphas)), ("mass_ratio", mixture.mass_ratio),
              ("concentration_ratio", mixture.concentration_ratio), ("size_ratio", mixture.size_ratio))
    for name, v in checks:
        lo, hi = domain[name]
        if not lo * (1 - 1e-9) <= v <= hi * (1 + 1e-9):
            return f"{name} = {v:g} lies outside the calibrated [{lo:g}, {hi:g}] ({flow} flow)"
    return ""


def _bound(p: dict, i: float, eps: float) -> float:
    """E of one calibrated model; without an indicator (the reference has no
    state), the largest error seen in calibration."""
    return p["largest"] if not math.isfinite(i) else p["k"] * i + p["c"] * eps + p["f"]


def estimate(state, best=None, reference=None) -> ModelErrors:
    """The model errors of a theory's State (see the module's docstring);
    best and reference: the best closure's and quadratic-a2-strict's States
    at the same mixture and flow (None where they have none)."""
    cal = load()["flows"].get(state.flow)
    model = None if cal is None else cal["models"].get(state.method)
    if model is None:
        return ModelErrors({}, False, f"no calibration for {state.method} in {state.flow} flow")
    why = _outside(state.mixture, state.flow, cal["domain"])
    eps = 1.0 - min(state.mixture.alphas)
    ind = indicators(state, best, reference, tuple(model))
    bound = {obs: _bound(model[obs], ind[obs], eps) for obs in model}
    if heavy_tracer(state.mixture) and model["gamma"].get("heavy_tracer_points", 0) > 0:
        # at least the largest error measured at such mixtures
        bound = {obs: max(b, model[obs]["heavy_tracer_largest"]) for obs, b in bound.items()}
        why = why or (f"a scarce heavy species (share {min(state.mixture.x1, state.mixture.x2):.3g}): "
                      "the bound is the largest error measured at such mixtures, "
                      f"{model['gamma'].get('heavy_tracer_points', 0)} of them")
    errors = {}
    for obs, b in bound.items():
        if obs in ("a2_1", "a2_2"):
            if math.isfinite(value(state, obs)):
                errors[f"species{obs[-1]}.a2"] = b
        elif obs == "N2":
            errors[obs] = b
        else:
            errors[obs] = abs(value(state, obs)) * b
    if state.flow == "shear":
        errors["a_star"] = abs(state.a_star) * bound["T_star"] / 2
        errors["zeta_star"] = abs(state.zeta_star) * (bound["T_star"] / 2 + bound["P_xy"])
        errors["P_xx"] = errors["P_yy"] + errors["P_zz"]
    else:       # zeta_1* = zeta_2* = zeta* in the cooling state
        errors["zeta_1"] = errors["zeta_2"] = errors["zeta_star"]
    return ModelErrors(errors, not why, why)
