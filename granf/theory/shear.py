"""Steady simple shear flow: the reported state (one mixture) and curves
over the restitution coefficients (vectorised)."""

from __future__ import annotations

import math
from dataclasses import asdict, dataclass, replace

import numpy as np
from numpy.typing import ArrayLike

from ..errors import InputError, bounded_positive
from ..mixture import Mixture
from ..state import Species, State, tensor
from ..vocabulary import APPROXIMATIONS
from .equations import A_STAR_RANGE, Lane, residual, steady_terms
from .roots import all_roots, bisect, no_steady_state, scan, selected_bracket, zeta_roots_vectorised

__all__ = ["SteadyStateBranch", "solve", "solve_curve", "curve_alphas", "points_of", "realizable_a_star_limit"]


@dataclass(frozen=True)
class SteadyStateBranch:
    """One steady state of the Sonine equations (several can coexist)."""

    gamma: float
    a_star: float
    T_star: float
    P_xx: float
    P_yy: float
    P_xy: float
    stable: bool      # R crosses from + to -: gamma relaxes back to it
    selected: bool    # the one `solve` reports (reached from equipartition)

    def as_dict(self) -> dict:
        return asdict(self)


# --- the reported state ------------------------------------------------------------------

def _method(approximation: str) -> str:
    """The registry's name of an approximation (granf.methods)."""
    return "sonine" if approximation == "two-temperature" else approximation


def _shear_state(mixture: Mixture, approximation: str, q, **details) -> State:
    """The State of the quantities `q` (_state_arrays at one point, floats)."""
    f = float
    species = tuple(Species(f(s["g"]), f(s["z"]), tensor(f(s["Pxx"]), f(s["Pyy"]), f(s["Pyy"]), f(s["Pxy"])))
                    for s in q["species"])
    return State(_method(approximation), "shear", mixture, f(q["gamma"]), f(q["zeta"]),
                 tensor(f(q["Pxx"]), f(q["Pyy"]), f(q["Pyy"]), f(q["Pxy"])), species,  # type: ignore[arg-type]
                 a_star=f(q["a_star"]), T_star=1.0 / f(q["a2"]), details={"approximation": approximation, **details})


def _state_arrays(lane: Lane, lg, a_star=None, single_temperature=False, scalar=False):
    """Every reported quantity at log gamma `lg` of the lane (arrays or floats),
    mapped back to the user's labels. a*^2 from the total balance (2.28)
    unless a_star is prescribed."""
    g1, g2, z1, z2, zt, Pyy1, Pyy2, U1, U2 = steady_terms(lane, lg, scalar)
    m = lane.m
    if single_temperature:
        g1 = g2 = 1.0
    if a_star is None:
        a2 = -1.5 * zt / (m.x1 * U1 + m.x2 * U2)                    # (2.28)
        a_star = np.sqrt(a2) if not scalar else (math.sqrt(a2) if a2 > 0 else math.nan)
        if not single_temperature:
            # At the steady state each partial balance (2.19) holds: zeta_i* from
            # it keeps its digits where the formula cancels (scarce species).
            z1, z2 = -a2 * U1 / (1.5 * g1), -a2 * U2 / (1.5 * g2)
    else:
        a2 = a_star * a_star
    sp_ = [dict(g=g1, z=z1, Pyy=Pyy1, Pxy=a_star * U1, Pxx=3 * g1 - 2 * Pyy1, x=m.x1),
           dict(g=g2, z=z2, Pyy=Pyy2, Pxy=a_star * U2, Pxx=3 * g2 - 2 * Pyy2, x=m.x2)]
    tot = {k: sp_[0]["x"] * sp_[0][k] + sp_[1]["x"] * sp_[1][k] for k in ("Pyy", "Pxy", "Pxx")}
    gamma = np.exp(lg) if not scalar else math.exp(lg)
    return dict(gamma=gamma, a_star=a_star, a2=a2, zeta=zt, species=sp_, **tot)


def _check_physical(q, where: str):
    """Never return a non-finite or unphysical state silently."""
    values = [q["gamma"], q["a_star"], q["a2"], q["Pyy"], q["Pxx"], q["Pxy"]]
    values += [s[k] for s in q["species"] for k in ("g", "Pyy", "Pxx", "Pxy")]
    finite = np.all([np.all(np.isfinite(v)) for v in values])
    positive = (np.all(q["a2"] > 0) and np.all(q["gamma"] > 0) and np.all(q["Pyy"] > 0) and np.all(q["Pxx"] > 0)
                and all(np.all(s[k] > 0) for s in q["species"] for k in ("g", "Pyy", "Pxx")))
    if not (finite and positive):
        raise InputError(f"the first-Sonine steady state of this mixture{where} is not representable in double "
                         "precision (a non-finite or unphysical value would result)")


def _branch(lane: Lane, lg: float, stable: bool, selected: bool) -> SteadyStateBranch:
    q = _state_arrays(lane, lg, scalar=True)
    return SteadyStateBranch(gamma=q["gamma"], a_star=q["a_star"], T_star=1.0 / q["a2"], P_xx=q["Pxx"],
                             P_yy=q["Pyy"], P_xy=q["Pxy"], stable=stable, selected=selected)


def solve(mixture: Mixture, approximation: str = "two-temperature", a_star: float | None = None) -> State:
    """The steady shear state of `mixture`.

    approximation: "two-temperature" (the paper's: reference Maxwellians at
    T_1 != T_2, gamma from Eq. 2.29) or "single-temperature" (T_1 = T_2 = T,
    as in earlier work; only the total energy balance 2.28 is imposed).
    a_star: evaluate the pressure tensor at this reduced shear rate instead of
    the steady one (the paper's Discussion compares the two approximations at
    a common a*); gamma, P_yy stay those of the approximation.

    Returns a :class:`granf.state.State` (method "sonine" or
    "single-temperature"); its details carry the approximation,
    prescribed_a_star and steady_states.

    The equations can have several steady states (e.g. mu = 1000,
    delta = 1e-6, alpha = (0.1, 0.9999, 0.5) has three). All of them are
    found by scanning R(gamma) over the physical range and listed in
    details["steady_states"]; the one returned is the state reached from
    equipartition T_1 = T_2 (see selected_bracket), which for an ordinary
    mixture is the only one.
    """
    _check_mixture(mixture)
    if approximation not in APPROXIMATIONS:
        raise InputError(f"approximation must be one of {', '.join(APPROXIMATIONS)}, got {approximation!r}")
    prescribed = a_star is not None
    if prescribed:
        a_star = bounded_positive("a_star", a_star, A_STAR_RANGE)
    else:
        no_steady_state(mixture)
    lane = Lane(mixture, *mixture.alphas)
    branches: tuple[SteadyStateBranch, ...] = ()
    if approximation == "single-temperature" or mixture.elastic:
        lg = 0.0   # elastic: zeta_1 = zeta_2 = 0 only at equipartition
    else:
        roots, lg = all_roots(lane)
        branches = tuple(sorted((_branch(lane, x, stable, x == lg) for x, stable in roots), key=lambda b: b.gamma))
    q = _state_arrays(lane, lg, a_star, approximation == "single-temperature", scalar=True)
    _check_physical(q, "")
    if prescribed:
        _check_realizable(q)
    return _shear_state(mixture, approximation, q, prescribed_a_star=prescribed, steady_states=branches)


def _check_mixture(mixture) -> None:
    if not isinstance(mixture, Mixture):
        raise InputError(f"mixture must be a granf.Mixture, got {type(mixture).__name__}")


def realizable_a_star_limit(q) -> float:
    """The largest prescribed a* whose pressure tensor some distribution has:
    P = <m V V> is a second moment, so P_xy^2 <= P_xx P_yy (Cauchy-Schwarz),
    for the mixture and for each species. P_xx and P_yy do not depend on a
    prescribed a* and P_xy = a* U is linear in it, so the limit is
    min sqrt(P_xx P_yy) / |U| over the three tensors."""
    parts = [(q["Pxx"], q["Pyy"], q["Pxy"])] + [(s["Pxx"], s["Pyy"], s["Pxy"]) for s in q["species"]]
    return min(math.sqrt(xx * yy) * q["a_star"] / abs(xy) for xx, yy, xy in parts if xy != 0)


def _check_realizable(q) -> None:
    limit = realizable_a_star_limit(q)
    if q["a_star"] > limit:
        raise InputError(f"a_star = {q['a_star']:.6g} gives a pressure tensor no distribution has "
                         f"(P_xy*^2 > P_xx* P_yy*); for this mixture it must be at most {limit:.6g}")


# --- vectorised path (curves over alpha) ------------------------------------------

def solve_curve(mixture: Mixture, alpha: ArrayLike | None = None, *, alpha_11: ArrayLike | None = None,
                alpha_22: ArrayLike | None = None, alpha_12: ArrayLike | None = None,
                approximation: str = "two-temperature") -> tuple[State, ...]:
    """Vectorised `solve` over restitution coefficients: a State per point of
    the broadcast arrays (in C order). `alpha` sets all three (arrays
    broadcast); per-pair arrays override it; omitted ones come from
    `mixture`. The same scan and selection as `solve`, then 64 bisections in
    log gamma: the bracket is resolved to the last bit. Raises InputError
    (naming the first offending point) rather than return a non-finite or
    unphysical value."""
    _check_mixture(mixture)
    if approximation not in APPROXIMATIONS:
        raise InputError(f"approximation must be one of {', '.join(APPROXIMATIONS)}, got {approximation!r}")
    a11, a22, a12 = curve_alphas(mixture, alpha, alpha_11, alpha_22, alpha_12)
    shape = a11.shape
    lane = Lane(mixture, a11, a22, a12)
    if approximation == "two-temperature":
        lo, hi = zeta_roots_vectorised(lane, shape)
        if not np.all(lo < hi):
            bad = np.flatnonzero(~(lo < hi).ravel())[0]
            raise InputError(f"the Sonine solution has no steady shear state at point {bad} of the curve")
        grid, r = scan(lane, lo, hi)
        s_lo, s_hi = selected_bracket(lane, grid, r)
        lg = bisect(lambda x: residual(lane, x, False), s_lo, s_hi)
        lg = np.where(s_lo == s_hi, s_lo, lg)
    else:
        lg = np.zeros(shape)
    q = _state_arrays(lane, lg, single_temperature=approximation == "single-temperature")
    try:
        with np.errstate(all="ignore"):
            _check_physical(q, "")
    except InputError:
        bad = [np.asarray(v) for v in (q["a2"], q["Pyy"], q["Pxx"])]
        ok = np.isfinite(bad[0]) & (bad[0] > 0) & (bad[1] > 0) & (bad[2] > 0)
        idx = np.flatnonzero(~np.broadcast_to(ok, shape).ravel())
        where = f" at point {idx[0]} of the curve" if idx.size else ""
        _check_physical(q, where)
        raise
    points = points_of(q, shape)
    return tuple(_shear_state(replace(mixture, alpha_11=x11, alpha_22=x22, alpha_12=x12), approximation, point,
                              prescribed_a_star=False)
                 for x11, x22, x12, point in zip(a11.ravel().tolist(), a22.ravel().tolist(), a12.ravel().tolist(),
                                                 points))


def points_of(q, shape) -> list[dict]:
    """The arrays of one vectorised evaluation (dicts of arrays, "species" a
    list of them) as one dict of floats per point, in C order."""
    flat = lambda v: np.broadcast_to(v, shape).ravel().tolist()  # noqa: E731
    tops = {k: flat(v) for k, v in q.items() if k != "species"}
    species = [{k: flat(v) for k, v in s.items()} for s in q["species"]]
    n = int(np.prod(shape))
    return [{**{k: v[i] for k, v in tops.items()}, "species": [{k: v[i] for k, v in s.items()} for s in species]}
            for i in range(n)]


def curve_alphas(mixture: Mixture, alpha: ArrayLike | None = None, alpha_11: ArrayLike | None = None,
                 alpha_22: ArrayLike | None = None, alpha_12: ArrayLike | None = None):
    """The broadcast arrays (alpha_11, alpha_22, alpha_12) of a curve:
    `alpha` sets all three, per-pair arrays override it, omitted ones come
    from `mixture`; each in (0, 1] and not all three 1 at a point."""
    a = [np.asarray(v if v is not None else (alpha if alpha is not None else d), dtype=float)
         for v, d in ((alpha_11, mixture.alpha_11), (alpha_22, mixture.alpha_22), (alpha_12, mixture.alpha_12))]
    a11, a22, a12 = np.broadcast_arrays(*a)
    for name, arr in (("alpha_11", a11), ("alpha_22", a22), ("alpha_12", a12)):
        if not np.all((arr > 0) & (arr <= 1)):
            raise InputError(f"{name} must lie in (0, 1]")
    if np.any((a11 == 1) & (a22 == 1) & (a12 == 1)):
        raise InputError("alpha = 1 for every pair has no steady shear state")
    return a11, a22, a12
