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
"""

from __future__ import annotations

import math
from dataclasses import asdict, dataclass, field

import numpy as np

from . import _sonine
from .errors import InputError, positive_finite
from .mixture import Mixture

__all__ = ["APPROXIMATIONS", "SpeciesState", "SteadyShear", "ShearCurve", "HomogeneousCooling",
           "solve", "solve_curve", "cooling", "sonine_a2", "coefficients"]

APPROXIMATIONS = ("two-temperature", "single-temperature")
_LOG_GAMMA_LIMIT = 60.0  # |log gamma| beyond this is outside double precision work


def _parameters(m: Mixture, alpha_11=None, alpha_22=None, alpha_12=None):
    """Generated-code arguments other than theta_1, theta_2."""
    return (m.mu12, m.x1, m.sigma11_over_sigma12, m.sigma22_over_sigma12,
            m.alpha_11 if alpha_11 is None else alpha_11,
            m.alpha_22 if alpha_22 is None else alpha_22,
            m.alpha_12 if alpha_12 is None else alpha_12)


def _partial_temperatures(gamma, x1):
    """gamma_i = T_i/T from gamma = T1/T2 (Eq. 2.25)."""
    g2 = 1.0 / (1.0 + x1 * (gamma - 1.0))
    return gamma * g2, g2


def _thetas(gamma, m: Mixture):
    g1, g2 = _partial_temperatures(gamma, m.x1)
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


# --- scalar path (one mixture) -------------------------------------------------

def _brentq(f, lo, hi):
    from scipy.optimize import brentq  # SciPy loads only when a root is needed
    return brentq(f, lo, hi, xtol=1e-15, rtol=4 * np.finfo(float).eps, maxiter=200)


def _zeta_root(m: Mixture, which: int, args) -> float:
    """log gamma where zeta_which* = 0: zeta_1 < 0 as gamma -> 0 (species 1
    only gains energy) and > 0 as gamma -> infinity; zeta_2 the reverse."""
    def z(lg):
        th1, th2, _, _ = _thetas(math.exp(lg), m)
        return _sonine.cooling_rates_scalar(th1, th2, *args)[which]

    sign = 1.0 if which == 0 else -1.0
    L = 1.0
    while sign * z(-L) >= 0.0 or sign * z(L) <= 0.0:
        L *= 2.0
        if L > _LOG_GAMMA_LIMIT:
            raise InputError(f"no temperature ratio balances the energy of species {which + 1}"
                             " (check alpha_12 and the mass ratio)")
    return _brentq(z, -L, L)


def _no_steady_state(m: Mixture):
    if m.elastic:
        raise InputError("alpha = 1 for every pair: an elastic mixture has no steady shear state "
                         "(viscous heating is never balanced); give alpha < 1, or --a-star to "
                         "evaluate the pressure tensor at a prescribed shear rate")


def _two_temperature_gamma(m: Mixture) -> float:
    if m.elastic:
        return 1.0  # zeta_1 = zeta_2 = 0 only at equipartition
    args = _parameters(m)

    def residual(lg):
        th1, th2, g1, g2 = _thetas(math.exp(lg), m)
        z1, z2, _, _, U1, U2 = _linear_solution(_sonine.collision_coefficients_scalar(th1, th2, *args))
        return g1 * z1 * U2 - g2 * z2 * U1

    lo, hi = _zeta_root(m, 0, args), _zeta_root(m, 1, args)
    r_lo, r_hi = residual(lo), residual(hi)
    if not (r_lo > 0.0 > r_hi):
        raise InputError("the Sonine solution has no steady shear state for this mixture "
                         f"(bracket signs {r_lo:+.3g}, {r_hi:+.3g})")
    return math.exp(_brentq(residual, lo, hi))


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
        return out


def _assemble(m, approximation, gamma, g1, g2, z1, z2, Pyy1, Pyy2, U1, U2, a_star, prescribed):
    x1, x2 = m.x1, m.x2
    Pxy1, Pxy2 = a_star * U1, a_star * U2
    # P_i,xx* + 2 P_i,yy* = 3 gamma_i (trace), P_zz = P_yy (2.21).
    Pxx1, Pxx2 = 3 * g1 - 2 * Pyy1, 3 * g2 - 2 * Pyy2
    species = (SpeciesState(g1, z1, Pxx1, Pyy1, Pyy1, Pxy1), SpeciesState(g2, z2, Pxx2, Pyy2, Pyy2, Pxy2))
    return SteadyShear(
        mixture=m, approximation=approximation, temperature_ratio=gamma, shear_rate=a_star,
        reduced_temperature=1.0 / a_star**2 if a_star > 0 else math.inf,
        cooling_rate=x1 * g1 * z1 + x2 * g2 * z2,
        P_xx=x1 * Pxx1 + x2 * Pxx2, P_yy=x1 * Pyy1 + x2 * Pyy2, P_zz=x1 * Pyy1 + x2 * Pyy2,
        P_xy=x1 * Pxy1 + x2 * Pxy2, species=species, prescribed_shear_rate=prescribed)


def solve(mixture: Mixture, approximation: str = "two-temperature", a_star: float | None = None) -> SteadyShear:
    """The steady shear state of `mixture`.

    approximation: "two-temperature" (the paper's: reference Maxwellians at
    T_1 != T_2, gamma from Eq. 2.29) or "single-temperature" (T_1 = T_2 = T,
    as in earlier work; only the total energy balance 2.28 is imposed).
    a_star: evaluate the pressure tensor at this reduced shear rate instead of
    the steady one (the paper's Discussion compares the two approximations at
    a common a*); gamma, P_yy stay those of the approximation.
    """
    if approximation not in APPROXIMATIONS:
        raise InputError(f"approximation must be one of {', '.join(APPROXIMATIONS)}, got {approximation!r}")
    prescribed = a_star is not None
    if prescribed:
        a_star = positive_finite("a_star", a_star)
    else:
        _no_steady_state(mixture)
    gamma = _two_temperature_gamma(mixture) if approximation == "two-temperature" else 1.0
    th1, th2, g1, g2 = _thetas(gamma, mixture)
    if approximation == "single-temperature":
        th1, th2, g1, g2 = 1.0 / mixture.mu21, 1.0 / mixture.mu12, 1.0, 1.0
    z1, z2, Pyy1, Pyy2, U1, U2 = _linear_solution(
        _sonine.collision_coefficients_scalar(th1, th2, *_parameters(mixture)))
    if not prescribed:
        if approximation == "two-temperature":
            a2 = -1.5 * g1 * z1 / U1                                            # (2.19)
        else:
            a2 = -1.5 * (mixture.x1 * z1 + mixture.x2 * z2) / (mixture.x1 * U1 + mixture.x2 * U2)  # (2.28)
        if not a2 > 0:
            raise InputError("the Sonine solution has no steady shear state for this mixture")
        a_star = math.sqrt(a2)
    return _assemble(mixture, approximation, gamma, g1, g2, z1, z2, Pyy1, Pyy2, U1, U2, a_star, prescribed)


# --- vectorised path (curves over alpha) ------------------------------------------

def _bisect(f, lo, hi, iterations=64):
    """Vectorised bisection with f(lo) and f(hi) of opposite signs elementwise."""
    f_lo = f(lo)
    for _ in range(iterations):
        mid = 0.5 * (lo + hi)
        f_mid = f(mid)
        same = np.sign(f_mid) == np.sign(f_lo)
        lo = np.where(same, mid, lo)
        f_lo = np.where(same, f_mid, f_lo)
        hi = np.where(same, hi, mid)
    return 0.5 * (lo + hi)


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
    `mixture`. Root-finding is bisection in log gamma on the proven bracket,
    64 halvings: the bracket is resolved to the last bit."""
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
    m = mixture
    args = (m.mu12, m.x1, m.sigma11_over_sigma12, m.sigma22_over_sigma12, a11, a22, a12)
    shape = a11.shape

    def thetas(lg):
        g1, g2 = _partial_temperatures(np.exp(lg), m.x1)
        return 1.0 / (g1 * m.mu21), 1.0 / (g2 * m.mu12), g1, g2

    if approximation == "two-temperature":
        def zeta(which, lg):
            th1, th2, _, _ = thetas(lg)
            return _sonine.cooling_rates(th1, th2, *args)[which]

        L = np.full(shape, _LOG_GAMMA_LIMIT)
        lo = _bisect(lambda lg: -zeta(0, lg), -L, L)   # zeta_1 = 0
        hi = _bisect(lambda lg: zeta(1, lg), -L, L)    # zeta_2 = 0

        def residual(lg):
            th1, th2, g1, g2 = thetas(lg)
            z1, z2, _, _, U1, U2 = _linear_solution(_sonine.collision_coefficients(th1, th2, *args))
            return g1 * z1 * U2 - g2 * z2 * U1

        lg = _bisect(residual, lo, hi)
        th1, th2, g1, g2 = thetas(lg)
        gamma = np.exp(lg)
    else:
        th1, th2 = np.full(shape, 1.0 / m.mu21), np.full(shape, 1.0 / m.mu12)
        g1 = g2 = gamma = np.ones(shape)
    z1, z2, Pyy1, Pyy2, U1, U2 = _linear_solution(_sonine.collision_coefficients(th1, th2, *args))
    if approximation == "two-temperature":
        a2 = -1.5 * g1 * z1 / U1
    else:
        a2 = -1.5 * (m.x1 * z1 + m.x2 * z2) / (m.x1 * U1 + m.x2 * U2)
    a_star = np.sqrt(a2)
    Pxy = np.stack([a_star * U1, a_star * U2])
    Pyy = np.stack([Pyy1, Pyy2])
    Pxx = np.stack([3 * g1 - 2 * Pyy1, 3 * g2 - 2 * Pyy2])
    w = np.array([m.x1, m.x2]).reshape((2,) + (1,) * len(shape))
    return ShearCurve(mixture=m, approximation=approximation, alpha_11=a11, alpha_22=a22, alpha_12=a12,
                      temperature_ratio=gamma, shear_rate=a_star, reduced_temperature=1.0 / a2,
                      P_xx=(w * Pxx).sum(0), P_yy=(w * Pyy).sum(0), P_zz=(w * Pyy).sum(0), P_xy=(w * Pxy).sum(0),
                      species_P_yy=Pyy, species_P_xy=Pxy, species_P_xx=Pxx,
                      species_temperature_ratio=np.stack([g1, g2]), species_cooling_rate=np.stack([z1, z2]))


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
    args = _parameters(mixture)

    def difference(lg):
        th1, th2, _, _ = _thetas(math.exp(lg), mixture)
        z1, z2 = _sonine.cooling_rates_scalar(th1, th2, *args)
        return z1 - z2

    lg = _brentq(difference, _zeta_root(mixture, 0, args), _zeta_root(mixture, 1, args))
    gamma = math.exp(lg)
    th1, th2, g1, g2 = _thetas(gamma, mixture)
    z1, _ = _sonine.cooling_rates_scalar(th1, th2, *args)
    return HomogeneousCooling(mixture, gamma, z1, (g1, g2))


def sonine_a2(alpha: float) -> float:
    """Fourth cumulant of the one-component homogeneous cooling state in the
    first Sonine approximation (van Noije & Ernst 1998), d = 3; the cooling
    rate is then zeta = zeta_Maxwell (1 + 3 a2 / 16)."""
    return 16 * (1 - alpha) * (1 - 2 * alpha**2) / (81 - 17 * alpha + 30 * alpha**2 * (1 - alpha))
