"""Steady simple shear flow: the reported state (one mixture) and curves
over the restitution coefficients (vectorised)."""

from __future__ import annotations

import math
from dataclasses import asdict, dataclass, field

import numpy as np
from numpy.typing import ArrayLike

from ..errors import InputError, bounded_positive
from ..mixture import Mixture
from ..vocabulary import APPROXIMATIONS
from .equations import A_STAR_RANGE, Lane, residual, steady_terms
from .roots import all_roots, bisect, no_steady_state, scan, selected_bracket, zeta_roots_vectorised

__all__ = ["SteadyStateBranch", "SpeciesState", "SteadyShear", "ShearCurve", "solve", "solve_curve"]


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

class TheoryResult:
    """The result protocol every method shares (granf.dsmc.DSMCResult too):
    `values` (the vocabulary's names), `errors` (empty: a theory has no
    statistical error), `species` (per species, indexable by field name:
    species[0]["P_xy"]), and result[name] for values[name]."""

    def as_dict(self) -> dict:
        raise NotImplementedError

    @property
    def values(self) -> dict[str, float]:
        return {k: v for k, v in self.as_dict().items() if isinstance(v, float)}

    @property
    def errors(self) -> dict[str, float]:
        return {}

    def __getitem__(self, name: str) -> float:
        return self.values[name]


@dataclass(frozen=True)
class SpeciesState:
    """Partial quantities of one species; pressures P_i* = P_i/(x_i p) (Sec. III)."""


    def __getitem__(self, field_name: str) -> float:
        """species[0]["P_xy"], as for a DSMC result's species."""
        return getattr(self, field_name)

    T_over_T: float           # gamma_i = T_i / T
    zeta: float               # zeta_i* = zeta_i / nu
    P_xx: float
    P_yy: float
    P_zz: float
    P_xy: float


@dataclass(frozen=True)
class SteadyShear(TheoryResult):
    """Steady simple shear flow in the first-Sonine approximation.

    Attributes carry the --json names: gamma = T1/T2, a_star = a/nu,
    T_star = nu^2/a^2 (nu = sqrt(pi) n sigma_12^2 v0), zeta_star, and the
    pressures reduced by p = nT. steady_states lists every steady state
    of the equations (usually one); this object is the selected one (`solve`).
    """

    mixture: Mixture
    approximation: str
    gamma: float              # T1/T2
    a_star: float             # a/nu
    T_star: float             # nu^2/a^2
    zeta_star: float          # sum_i x_i gamma_i zeta_i*
    P_xx: float
    P_yy: float
    P_zz: float
    P_xy: float
    species: tuple[SpeciesState, SpeciesState]
    prescribed_a_star: bool = False
    steady_states: tuple[SteadyStateBranch, ...] = ()

    def as_dict(self) -> dict:
        """The stable JSON form (`granf theory --json`)."""
        out = {"approximation": self.approximation, "mixture": self.mixture.as_dict(),
               "gamma": self.gamma, "a_star": self.a_star, "T_star": self.T_star, "P_xx": self.P_xx,
               "P_yy": self.P_yy, "P_zz": self.P_zz, "P_xy": self.P_xy, "zeta_star": self.zeta_star,
               "zeta_1": self.species[0].zeta, "zeta_2": self.species[1].zeta,
               "prescribed_a_star": self.prescribed_a_star,
               "species": [{"T_over_T": s.T_over_T, "zeta": s.zeta, "P_xx": s.P_xx, "P_yy": s.P_yy,
                            "P_zz": s.P_zz, "P_xy": s.P_xy} for s in self.species]}
        if len(self.steady_states) > 1:
            out["steady_states"] = [b.as_dict() for b in self.steady_states]
        return out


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


def solve(mixture: Mixture, approximation: str = "two-temperature", a_star: float | None = None) -> SteadyShear:
    """The steady shear state of `mixture`.

    approximation: "two-temperature" (the paper's: reference Maxwellians at
    T_1 != T_2, gamma from Eq. 2.29) or "single-temperature" (T_1 = T_2 = T,
    as in earlier work; only the total energy balance 2.28 is imposed).
    a_star: evaluate the pressure tensor at this reduced shear rate instead of
    the steady one (the paper's Discussion compares the two approximations at
    a common a*); gamma, P_yy stay those of the approximation.

    The equations can have several steady states (e.g. mu = 1000,
    delta = 1e-6, alpha = (0.1, 0.9999, 0.5) has three). All of them are
    found by scanning R(gamma) over the physical range and listed in
    `steady_states`; the one returned is the state reached from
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
    s1, s2 = (SpeciesState(s["g"], s["z"], s["Pxx"], s["Pyy"], s["Pyy"], s["Pxy"]) for s in q["species"])
    return SteadyShear(
        mixture=mixture, approximation=approximation, gamma=q["gamma"], a_star=q["a_star"],
        T_star=1.0 / q["a2"], zeta_star=q["zeta"], P_xx=q["Pxx"], P_yy=q["Pyy"], P_zz=q["Pyy"],
        P_xy=q["Pxy"], species=(s1, s2), prescribed_a_star=prescribed, steady_states=branches)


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

@dataclass(frozen=True)
class ShearCurve:
    """SteadyShear over an array of common restitution coefficients alpha (or
    of per-pair arrays); every field is an array of the broadcast shape."""

    mixture: Mixture
    approximation: str
    alpha_11: np.ndarray
    alpha_22: np.ndarray
    alpha_12: np.ndarray
    gamma: np.ndarray
    a_star: np.ndarray
    T_star: np.ndarray
    P_xx: np.ndarray
    P_yy: np.ndarray
    P_zz: np.ndarray
    P_xy: np.ndarray
    species_P_yy: np.ndarray = field(repr=False)  # shape (2, ...)
    species_P_xy: np.ndarray = field(repr=False)
    species_P_xx: np.ndarray = field(repr=False)
    species_T_over_T: np.ndarray = field(repr=False)
    species_zeta: np.ndarray = field(repr=False)

    def as_dict(self) -> dict:
        out = {k: (v.tolist() if isinstance(v, np.ndarray) else v) for k, v in asdict(self).items()
               if k != "mixture"}
        out["mixture"] = self.mixture.as_dict()
        return out


def solve_curve(mixture: Mixture, alpha: ArrayLike | None = None, *, alpha_11: ArrayLike | None = None,
                alpha_22: ArrayLike | None = None, alpha_12: ArrayLike | None = None,
                approximation: str = "two-temperature") -> ShearCurve:
    """Vectorised `solve` over restitution coefficients. `alpha` sets all three
    (arrays broadcast); per-pair arrays override it; omitted ones come from
    `mixture`. The same scan and selection as `solve`, then 64 bisections in
    log gamma: the bracket is resolved to the last bit. Raises InputError
    (naming the first offending point) rather than return a non-finite or
    unphysical value."""
    _check_mixture(mixture)
    if approximation not in APPROXIMATIONS:
        raise InputError(f"approximation must be one of {', '.join(APPROXIMATIONS)}, got {approximation!r}")
    a = [np.asarray(v if v is not None else (alpha if alpha is not None else d), dtype=float)
         for v, d in ((alpha_11, mixture.alpha_11), (alpha_22, mixture.alpha_22), (alpha_12, mixture.alpha_12))]
    a11, a22, a12 = np.broadcast_arrays(*a)
    for name, arr in (("alpha_11", a11), ("alpha_22", a22), ("alpha_12", a12)):
        if not np.all((arr > 0) & (arr <= 1)):
            raise InputError(f"{name} must lie in (0, 1]")
    if np.any((a11 == 1) & (a22 == 1) & (a12 == 1)):
        raise InputError("alpha = 1 for every pair has no steady shear state")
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
    sp_ = q["species"]
    st = lambda k: np.stack([np.broadcast_to(sp_[0][k], shape), np.broadcast_to(sp_[1][k], shape)])  # noqa: E731
    return ShearCurve(mixture=mixture, approximation=approximation, alpha_11=a11, alpha_22=a22, alpha_12=a12,
                      gamma=np.broadcast_to(q["gamma"], shape).copy(), a_star=q["a_star"],
                      T_star=1.0 / q["a2"], P_xx=q["Pxx"], P_yy=q["Pyy"], P_zz=q["Pyy"],
                      P_xy=q["Pxy"], species_P_yy=st("Pyy"), species_P_xy=st("Pxy"), species_P_xx=st("Pxx"),
                      species_T_over_T=st("g"), species_zeta=st("z"))


