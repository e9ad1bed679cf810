"""Steady simple shear flow and homogeneous cooling of the binary mixture in
the first-Sonine approximation with two temperatures (Sec. III).

For a temperature ratio gamma = T1/T2 the coefficients zeta_i*, F, G, H
(generated from theory/sonine.py) fix the linear system (2.26). With
K = [[G1, H1], [H2, G2]] (G1 = G11 + G12, H1 = H12, F1 = F11 + F12, ...):

    rows 3-4 of (2.26):  K P_yy = -F          -> P_yy independent of a*
    rows 1-2 of (2.26):  K P_xy = a* P_yy     -> P_xy = a* U, U = K^-1 P_yy
    partial balance (2.19): a* P_i,xy = -(3/2) gamma_i zeta_i

so a*^2 = -(3/2) gamma_i zeta_i / U_i for i = 1, 2, and equating the two is
the closed equation (2.29) for gamma:

    R(gamma) = gamma_1 zeta_1 U_2 - gamma_2 zeta_2 U_1 = 0.

A bracket is proven, not searched for: at gamma_lo where zeta_1 = 0 the total
cooling rate x_2 gamma_2 zeta_2 is positive (collisions dissipate), so
R = -gamma_2 zeta_2 U_1 > 0; at gamma_hi where zeta_2 = 0, R = gamma_1 zeta_1 U_2 < 0
(U_i < 0: shear stresses oppose the flow; checked). Roots are found in log gamma.

Numerically (see README, "Numerical range"): the cooling rates are evaluated
in their small quantities (1 - alpha_ij, 1 - 1/gamma, 1 - gamma), a* from the
total balance (2.28), every root of R in the physical range by a scan, and
the state reached from equipartition is reported; granf.reference checks all
of it at 50 digits.
"""

from __future__ import annotations

import math
from dataclasses import asdict, dataclass, field

import numpy as np

from . import _sonine
from .errors import InputError, bounded_positive
from .mixture import Mixture

__all__ = ["APPROXIMATIONS", "SpeciesState", "SteadyShear", "ShearCurve", "HomogeneousCooling",
           "solve", "solve_curve", "cooling", "sonine_a2", "coefficients"]

APPROXIMATIONS = ("two-temperature", "single-temperature")
_LOG_GAMMA_LIMIT = 60.0  # |log gamma| beyond this is outside double precision work
A_STAR_RANGE = (1e-100, 1e100)  # a prescribed a*: T* = 1/a*^2 and P_xy = a* U stay in double range


def _parameters(m: Mixture, alpha_11=None, alpha_22=None, alpha_12=None):
    """Generated-code arguments other than theta_1, theta_2 (mu_21 and x_2
    given, never formed as 1 - mu_12, 1 - x_1)."""
    return (m.mu12, m.mu21, m.x1, m.x2, m.sigma11_over_sigma12, m.sigma22_over_sigma12,
            m.alpha_11 if alpha_11 is None else alpha_11,
            m.alpha_22 if alpha_22 is None else alpha_22,
            m.alpha_12 if alpha_12 is None else alpha_12)


def _partial_temperatures(gamma, m: Mixture):
    """gamma_i = T_i/T from gamma = T1/T2 (Eq. 2.25)."""
    g2 = 1.0 / (m.x2 + m.x1 * gamma)
    return gamma * g2, g2


def _thetas(gamma, m: Mixture):
    g1, g2 = _partial_temperatures(gamma, m)
    return 1.0 / (g1 * m.mu21), 1.0 / (g2 * m.mu12), g1, g2


def coefficients(mixture: Mixture, gamma: float = 1.0) -> dict[str, float]:
    """zeta_i*, F_ij, G_ij, H_ij at temperature ratio gamma (Appendices A-B)."""
    th1, th2, _, _ = _thetas(gamma, mixture)
    values = _sonine.collision_coefficients_scalar(th1, th2, *_parameters(mixture))
    return dict(zip(_sonine.COEFFICIENT_NAMES, values))


def _linear_solution(c):
    """P_yy and U = P_xy/a* per species from the coefficient tuple (2.26-2.27)."""
    z1, z2, F11, G11, F12, G12, H12, F22, G22, F21, G21, H21 = c
    G1, G2, H1, H2, F1, F2 = G11 + G12, G22 + G21, H12, H21, F11 + F12, F22 + F21
    det = G1 * G2 - H1 * H2
    Pyy1 = -(G2 * F1 - H1 * F2) / det
    Pyy2 = -(G1 * F2 - H2 * F1) / det
    U1 = (G2 * Pyy1 - H1 * Pyy2) / det
    U2 = (G1 * Pyy2 - H2 * Pyy1) / det
    return z1, z2, Pyy1, Pyy2, U1, U2


# --- the steady-state functions of log gamma -------------------------------------------
#
# Everything the solvers evaluate goes through _terms. Near alpha = 1 and
# gamma = 1 the cooling rates are small differences of O(1) terms; the
# generated cooling_rates_small takes the small quantities themselves
# (e_ij = 1 - alpha_ij, d_1 = 1 - 1/gamma = -expm1(-lg), d_2 = 1 - gamma =
# -expm1(lg)) so they keep full relative accuracy. a* comes from the total
# energy balance (2.28), a sum of positive terms: the partial balance (2.19)
# of a scarce or light species is ill conditioned.

class _Lane:
    """Mixture parameters prepared once for the generated functions."""

    def __init__(self, m: Mixture, a11, a22, a12):
        self.m = m
        self.coefficient_args = _parameters(m, a11, a22, a12)
        self.small_args = (m.mu12, m.mu21, m.x1, m.x2, m.sigma11_over_sigma12, m.sigma22_over_sigma12,
                           1.0 - a11, 1.0 - a22, 1.0 - a12)


def _kinematics(lane: _Lane, lg, scalar: bool):
    """gamma_1, gamma_2, theta_1, theta_2 and d_1 = 1 - 1/gamma, d_2 = 1 - gamma at lg."""
    m = lane.m
    xp = math if scalar else np
    em, ep, ex = xp.expm1(lg), xp.expm1(-lg), xp.exp(lg)
    g2 = 1.0 / (m.x2 + m.x1 * ex)                 # (2.25): 1 + x_1 (gamma - 1), without cancellation
    g1 = ex * g2
    return g1, g2, 1.0 / (g1 * m.mu21), 1.0 / (g2 * m.mu12), -ep, -em


def _cooling_rates(lane: _Lane, lg, scalar: bool):
    """(zeta_1*, zeta_2*, zeta*) at log gamma = lg, in their small quantities."""
    _, _, th1, th2, d1, d2 = _kinematics(lane, lg, scalar)
    rates = _sonine.cooling_rates_small_scalar if scalar else _sonine.cooling_rates_small
    return rates(th1, th2, *lane.small_args, d1, d2)


def _terms(lane: _Lane, lg, scalar: bool):
    """(g1, g2, zeta_1, zeta_2, zeta, P_yy1, P_yy2, U1, U2) at log gamma = lg."""
    g1, g2, th1, th2, d1, d2 = _kinematics(lane, lg, scalar)
    if scalar:
        coefficients_of, rates_of = _sonine.collision_coefficients_scalar, _sonine.cooling_rates_small_scalar
    else:
        coefficients_of, rates_of = _sonine.collision_coefficients, _sonine.cooling_rates_small
    _, _, Pyy1, Pyy2, U1, U2 = _linear_solution(coefficients_of(th1, th2, *lane.coefficient_args))
    z1, z2, zt = rates_of(th1, th2, *lane.small_args, d1, d2)
    return g1, g2, z1, z2, zt, Pyy1, Pyy2, U1, U2


def _residual(lane: _Lane, lg, scalar: bool):
    """R = gamma_1 zeta_1 U_2 - gamma_2 zeta_2 U_1 of (2.29); R > 0 means that at
    the common a* species 1 gains energy relative to species 2, so gamma grows."""
    g1, g2, z1, z2, _, _, _, U1, U2 = _terms(lane, lg, scalar)
    return g1 * z1 * U2 - g2 * z2 * U1


# --- finding every steady state ----------------------------------------------------------

def _brentq(f, lo, hi):
    from scipy.optimize import brentq  # SciPy loads only when a root is needed
    return brentq(f, lo, hi, xtol=1e-15, rtol=4 * np.finfo(float).eps, maxiter=200)


def _bisect(f, lo, hi, iterations=64, max_iterations=1100):
    """Vectorised bisection with f(lo) and f(hi) of opposite signs elementwise:
    at least `iterations` halvings, then on until every bracket is resolved to
    the last bit (a root near 0 in a wide bracket needs more than 64)."""
    f_lo = f(lo)
    for done in range(max_iterations):
        if done >= iterations and np.all(np.abs(hi - lo) <= 4 * np.finfo(float).eps * np.maximum(np.abs(lo), np.abs(hi))):
            break
        mid = 0.5 * (lo + hi)
        f_mid = f(mid)
        same = np.sign(f_mid) == np.sign(f_lo)
        lo = np.where(same, mid, lo)
        f_lo = np.where(same, f_mid, f_lo)
        hi = np.where(same, hi, mid)
    return 0.5 * (lo + hi)


def _zeta_root(lane: _Lane, which: int) -> float:
    """log gamma where zeta_which* = 0: zeta_1 < 0 as gamma -> 0 (species 1
    only gains energy) and > 0 as gamma -> infinity; zeta_2 the reverse."""
    def z(lg):
        return _cooling_rates(lane, lg, True)[which]

    sign = 1.0 if which == 0 else -1.0
    L = 1.0
    while sign * z(-L) >= 0.0 or sign * z(L) <= 0.0:
        L *= 2.0
        if L > _LOG_GAMMA_LIMIT:
            raise InputError(f"no temperature ratio balances the energy of species {which + 1}")
    return _brentq(z, -L, L)


def _zeta_roots_vectorised(lane: _Lane, shape):
    """The same roots for arrays of restitution coefficients (bisection)."""
    L = np.full(shape, _LOG_GAMMA_LIMIT)
    lo = _bisect(lambda lg: -_cooling_rates(lane, lg, False)[0], -L, L)   # zeta_1 = 0
    hi = _bisect(lambda lg: _cooling_rates(lane, lg, False)[1], -L, L)    # zeta_2 = 0
    return lo, hi


def _no_steady_state(m: Mixture):
    if m.elastic:
        raise InputError("alpha = 1 for every pair: an elastic mixture has no steady shear state "
                         "(viscous heating is never balanced); give alpha < 1, or --a-star to "
                         "evaluate the pressure tensor at a prescribed shear rate")


SCAN_POINTS = 128  # grid points in log gamma on which every steady state is sought


def _scan(lane: _Lane, lo, hi):
    """R on SCAN_POINTS points spaced evenly over the physical range [lo, hi]
    (zeta_1 >= 0 and zeta_2 >= 0, so a*^2 >= 0), grid shape (P,) + lo.shape."""
    lo, hi = np.asarray(lo, dtype=float), np.asarray(hi, dtype=float)
    t = np.linspace(0.0, 1.0, SCAN_POINTS).reshape((SCAN_POINTS,) + (1,) * lo.ndim)
    grid = lo + (hi - lo) * t
    r = _residual(lane, grid, False)
    r[0], r[-1] = 1.0, -1.0   # the proven signs at the zeta roots
    return grid, r


def _selected_bracket(lane: _Lane, grid, r):
    """The bracket (lo, hi) of the selected steady state: the one the mixture
    reaches from equipartition (gamma = 1, where a DSMC run starts). R > 0
    makes gamma grow, so from gamma = 1 (clipped to the physical range) the
    state reached is the first sign change of R in the direction of sign R,
    always a crossing from R > 0 to R < 0 with growing gamma (stable for the
    relaxation of gamma). For an ordinary mixture it is the only root."""
    P = grid.shape[0]
    lg0 = np.clip(0.0, grid[0], grid[-1])
    r0 = _residual(lane, lg0, False)
    r0 = np.where(lg0 == grid[0], 1.0, np.where(lg0 == grid[-1], -1.0, r0))
    j0 = np.asarray((grid[1:-1] <= lg0).sum(axis=0))          # cell [j0, j0 + 1] holds lg0
    k = np.arange(P - 1).reshape((P - 1,) + (1,) * (grid.ndim - 1))
    down = (r[:-1] > 0) & (r[1:] <= 0)
    above, below = down & (k > j0), down & (k < j0)
    first_above = above.argmax(axis=0)
    last_below = (P - 2) - below[::-1].argmax(axis=0)
    take = lambda idx: np.take_along_axis(grid, np.asarray(idx)[None, ...], axis=0)[0]  # noqa: E731
    r_next = np.take_along_axis(r, (j0 + 1)[None, ...], axis=0)[0]
    r_here = np.take_along_axis(r, j0[None, ...], axis=0)[0]
    upward = r0 > 0
    lo = np.where(upward, np.where(r_next <= 0, lg0, take(first_above)),
                  np.where(r_here > 0, take(j0), take(last_below)))
    hi = np.where(upward, np.where(r_next <= 0, take(j0 + 1), take(first_above + 1)),
                  np.where(r_here > 0, lg0, take(last_below + 1)))
    exact = r0 == 0
    return np.where(exact, lg0, lo), np.where(exact, lg0, hi)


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

@dataclass(frozen=True)
class SpeciesState:
    """Partial quantities of one species; pressures P_i* = P_i/(x_i p) (Sec. III)."""

    temperature_ratio: float  # gamma_i = T_i / T
    cooling_rate: float       # zeta_i* = zeta_i / nu
    P_xx: float
    P_yy: float
    P_zz: float
    P_xy: float


@dataclass(frozen=True)
class SteadyShear:
    """Steady simple shear flow in the first-Sonine approximation.

    Pressures are reduced by p = nT; shear_rate is a* = a/nu and
    reduced_temperature T* = nu^2/a^2, nu = sqrt(pi) n sigma_12^2 v0.
    steady_states lists every steady state of the equations (usually one);
    this object is the selected one (see `solve`).
    """

    mixture: Mixture
    approximation: str
    temperature_ratio: float  # gamma = T1/T2
    shear_rate: float         # a*
    reduced_temperature: float
    cooling_rate: float       # zeta* = sum_i x_i gamma_i zeta_i*
    P_xx: float
    P_yy: float
    P_zz: float
    P_xy: float
    species: tuple[SpeciesState, SpeciesState]
    prescribed_shear_rate: bool = False
    steady_states: tuple[SteadyStateBranch, ...] = ()

    def as_dict(self) -> dict:
        """The stable JSON form (`granf theory --json`)."""
        out = {"approximation": self.approximation, "mixture": self.mixture.as_dict(),
               "gamma": self.temperature_ratio, "a_star": self.shear_rate,
               "T_star": self.reduced_temperature, "P_xx": self.P_xx, "P_yy": self.P_yy,
               "P_zz": self.P_zz, "P_xy": self.P_xy, "zeta_star": self.cooling_rate,
               "zeta_1": self.species[0].cooling_rate, "zeta_2": self.species[1].cooling_rate,
               "prescribed_a_star": self.prescribed_shear_rate, "species": []}
        for s in self.species:
            out["species"].append({"T_over_T": s.temperature_ratio, "zeta": s.cooling_rate,
                                   "P_xx": s.P_xx, "P_yy": s.P_yy, "P_zz": s.P_zz, "P_xy": s.P_xy})
        if len(self.steady_states) > 1:
            out["steady_states"] = [b.as_dict() for b in self.steady_states]
        return out


def _state_arrays(lane: _Lane, lg, a_star=None, single_temperature=False, scalar=False):
    """Every reported quantity at log gamma `lg` of the lane (arrays or floats),
    mapped back to the user's labels. a*^2 from the total balance (2.28)
    unless a_star is prescribed."""
    g1, g2, z1, z2, zt, Pyy1, Pyy2, U1, U2 = _terms(lane, lg, scalar)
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


def _physical_range(lane: _Lane):
    lo, hi = _zeta_root(lane, 0), _zeta_root(lane, 1)
    if not lo < hi:
        raise InputError("the Sonine solution has no steady shear state for this mixture "
                         "(no temperature ratio keeps both cooling rates positive)")
    return lo, hi


def _all_roots(lane: _Lane) -> tuple[list[tuple[float, bool]], float]:
    """Every root of R in the physical range as (log gamma of the lane, stable),
    and the selected one."""
    lo, hi = _physical_range(lane)
    grid, r = _scan(lane, lo, hi)
    s_lo, s_hi = _selected_bracket(lane, grid, r)
    selected = float(s_lo) if s_lo == s_hi else _refine(lane, float(s_lo), float(s_hi))
    roots = [(_refine(lane, float(grid[k]), float(grid[k + 1])), bool(r[k] > 0))
             for k in range(len(grid) - 1) if (r[k] > 0) != (r[k + 1] > 0)]
    # The selected root is the same root as one of these, found from a
    # sub-bracket; keep one copy (two roots inside one cell are both kept).
    roots = [(lg, st) for lg, st in roots if abs(lg - selected) > 1e-9 * max(1.0, abs(selected))]
    roots.append((selected, True))
    return sorted(roots), selected


def _refine(lane: _Lane, a: float, b: float) -> float:
    """The root of R in a bracket of the scan: Brent on the scalar residual; where
    its rounding differs in sign from the scan's at an end (R within a few ulps
    of zero), bisection on the scan's own (NumPy) residual."""
    try:
        return _brentq(lambda lg: _residual(lane, lg, True), a, b)
    except ValueError:
        return float(_bisect(lambda lg: _residual(lane, lg, False), np.float64(a), np.float64(b)))


def _branch(lane: _Lane, lg: float, stable: bool, selected: bool) -> SteadyStateBranch:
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
    equipartition T_1 = T_2 (see _selected_bracket), which for an ordinary
    mixture is the only one.
    """
    if approximation not in APPROXIMATIONS:
        raise InputError(f"approximation must be one of {', '.join(APPROXIMATIONS)}, got {approximation!r}")
    prescribed = a_star is not None
    if prescribed:
        a_star = bounded_positive("a_star", a_star, A_STAR_RANGE)
    else:
        _no_steady_state(mixture)
    lane = _Lane(mixture, *mixture.alphas)
    branches: tuple[SteadyStateBranch, ...] = ()
    if approximation == "single-temperature" or mixture.elastic:
        lg = 0.0   # elastic: zeta_1 = zeta_2 = 0 only at equipartition
    else:
        roots, lg = _all_roots(lane)
        branches = tuple(sorted((_branch(lane, x, stable, x == lg) for x, stable in roots), key=lambda b: b.gamma))
    q = _state_arrays(lane, lg, a_star, approximation == "single-temperature", scalar=True)
    _check_physical(q, "")
    s1, s2 = (SpeciesState(s["g"], s["z"], s["Pxx"], s["Pyy"], s["Pyy"], s["Pxy"]) for s in q["species"])
    return SteadyShear(
        mixture=mixture, approximation=approximation, temperature_ratio=q["gamma"], shear_rate=q["a_star"],
        reduced_temperature=1.0 / q["a2"], cooling_rate=q["zeta"], P_xx=q["Pxx"], P_yy=q["Pyy"], P_zz=q["Pyy"],
        P_xy=q["Pxy"], species=(s1, s2), prescribed_shear_rate=prescribed, steady_states=branches)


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
    temperature_ratio: np.ndarray
    shear_rate: np.ndarray
    reduced_temperature: np.ndarray
    P_xx: np.ndarray
    P_yy: np.ndarray
    P_zz: np.ndarray
    P_xy: np.ndarray
    species_P_yy: np.ndarray = field(repr=False)  # shape (2, ...)
    species_P_xy: np.ndarray = field(repr=False)
    species_P_xx: np.ndarray = field(repr=False)
    species_temperature_ratio: np.ndarray = field(repr=False)
    species_cooling_rate: np.ndarray = field(repr=False)

    def as_dict(self) -> dict:
        return {k: (v.tolist() if isinstance(v, np.ndarray) else v) for k, v in asdict(self).items()
                if k != "mixture"}


def solve_curve(mixture: Mixture, alpha=None, *, alpha_11=None, alpha_22=None, alpha_12=None,
                approximation: str = "two-temperature") -> ShearCurve:
    """Vectorised `solve` over restitution coefficients. `alpha` sets all three
    (arrays broadcast); per-pair arrays override it; omitted ones come from
    `mixture`. The same scan and selection as `solve`, then 64 bisections in
    log gamma: the bracket is resolved to the last bit. Raises InputError
    (naming the first offending point) rather than return a non-finite or
    unphysical value."""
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
    lane = _Lane(mixture, a11, a22, a12)
    if approximation == "two-temperature":
        lo, hi = _zeta_roots_vectorised(lane, shape)
        if not np.all(lo < hi):
            bad = np.flatnonzero(~(lo < hi).ravel())[0]
            raise InputError(f"the Sonine solution has no steady shear state at point {bad} of the curve")
        grid, r = _scan(lane, lo, hi)
        s_lo, s_hi = _selected_bracket(lane, grid, r)
        lg = _bisect(lambda x: _residual(lane, x, False), s_lo, s_hi)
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
                      temperature_ratio=np.broadcast_to(q["gamma"], shape).copy(), shear_rate=q["a_star"],
                      reduced_temperature=1.0 / q["a2"], P_xx=q["Pxx"], P_yy=q["Pyy"], P_zz=q["Pyy"],
                      P_xy=q["Pxy"], species_P_yy=st("Pyy"), species_P_xy=st("Pxy"), species_P_xx=st("Pxx"),
                      species_temperature_ratio=st("g"), species_cooling_rate=st("z"))


# --- homogeneous cooling -------------------------------------------------------------

@dataclass(frozen=True)
class HomogeneousCooling:
    """Homogeneous cooling state with Maxwellian reference distributions
    (Garzo & Dufty 1999): zeta_1* = zeta_2* fixes gamma."""

    mixture: Mixture
    temperature_ratio: float
    cooling_rate: float  # zeta* = zeta_1* = zeta_2*
    species_temperature_ratios: tuple[float, float]


def cooling(mixture: Mixture) -> HomogeneousCooling:
    """The cooling state. The bracket is proven as for shear: zeta_1 - zeta_2 is
    -zeta_2 < 0 where zeta_1 = 0 and zeta_1 > 0 where zeta_2 = 0."""
    if mixture.elastic:
        raise InputError("alpha = 1 for every pair: an elastic mixture does not cool")
    lane = _Lane(mixture, *mixture.alphas)

    def difference(lg):
        z1, z2, _ = _cooling_rates(lane, lg, True)
        return z1 - z2

    lg = _brentq(difference, _zeta_root(lane, 0), _zeta_root(lane, 1))
    g1, g2, z1, *_ = _terms(lane, lg, True)
    return HomogeneousCooling(mixture, math.exp(lg), z1, (g1, g2))


def sonine_a2(alpha: float) -> float:
    """Fourth cumulant of the one-component homogeneous cooling state in the
    first Sonine approximation (van Noije & Ernst 1998), d = 3; the cooling
    rate is then zeta = zeta_Maxwell (1 + 3 a2 / 16)."""
    return 16 * (1 - alpha) * (1 - 2 * alpha**2) / (81 - 17 * alpha + 30 * alpha**2 * (1 - alpha))
