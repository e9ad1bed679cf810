"""The low-dissipation series of the steady shear state (Appendix C), solved
order by order on exact or floating-point coefficients, from the generated
coefficient formulas of granf/_sonine.py (derived in theory/sonine.py).

With a common restitution coefficient alpha and eps = a*^2, the steady state
of Sec. III is two equations for two unknown series alpha(eps), gamma(eps):

    E_i = eps U_i(gamma, alpha) + (3/2) gamma_i zeta_i(gamma, alpha) = 0,   i = 1, 2

(U_i = P_i,xy*/a* = -(K^-2 F)_i, Eqs. 2.19 and 2.27), and then
P_i,yy* = -(K^-1 F)_i, P_i,xy* = a* U_i, P_i,xx* = 3 gamma_i - 2 P_i,yy*. At
eps = 0 the state is elastic (alpha = gamma = 1, zeta_i = 0). Writing
alpha = 1 + sum_k alpha_k eps^(k+1), gamma = 1 + sum_k gamma_k eps^(k+1),
order k of E_i is linear in (alpha_k, gamma_k) with the constant Jacobian
(3/2) [d zeta_i/d alpha, d zeta_i/d gamma] at the elastic point, plus terms
of lower orders.

Order k of a solution holds the coefficients of a*^(2k+2) (alpha, gamma,
P_yy, P_xx) and of a*^(2k+1) (P_xy); order 0 is the paper's alpha_0,
gamma_0, P^(2), P^(1) (Eqs. c1-c5). The derivation (theory/series.py) runs
the same solve on SymPy's domains, for closed forms and as the reference.
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from fractions import Fraction
from typing import Any

from .. import _sonine
from .field import FloatDomain, RadicalField, rational
from .power import Series, compose, lift

__all__ = ["SeriesOps", "SeriesSolution", "generated_coefficients", "steady_functions", "solve_series",
           "mixture_parameters", "exact_series", "float_series"]


class SeriesOps:
    """The `ops` of generated 'generic' code (theory/codegen.py) for series:
    constants become constant series of the domain."""

    def __init__(self, dom, n):
        self.dom, self.n = dom, n

    def rat(self, p, q):
        return Series.constant(self.dom.convert(Fraction(p, q)), self.n, self.dom)

    def sqrt(self, x):
        if isinstance(x, Series):
            return x.sqrt()
        return Series.constant(self.dom.sqrt(self.dom.convert(x)), self.n, self.dom)

    def halfpow(self, x, p):
        return lift(x, self.n, self.dom) ** Fraction(p, 2)


def generated_coefficients(th1, th2, alpha, params, n, dom) -> dict:
    """The twelve coefficients zeta_i, F, G, H of the generated generic code
    (granf/_sonine.py), run on series."""
    ops = SeriesOps(dom, n)
    mu12, x1, s11, s22 = (Series.constant(p, n, dom) for p in params)
    values = _sonine.collision_coefficients_generic(th1, th2, mu12, x1, s11, s22, alpha, alpha, alpha, ops)
    return dict(zip(_sonine.COEFFICIENT_NAMES, values))


def steady_functions(gamma, alpha, params, n, dom, coefficients=generated_coefficients):
    """Series of zeta_i, P_yy_i, U_i, gamma_i for series gamma, alpha.
    coefficients(th1, th2, alpha, params, n, dom) -> dict of the twelve
    coefficients."""
    mu12, x1, s11, s22 = params
    mu21 = 1 - mu12
    g2 = (1 + (gamma - 1) * x1).inverse()
    g1 = gamma * g2
    th1 = (g1 * mu21).inverse()
    th2 = (g2 * mu12).inverse()
    v = coefficients(th1, th2, alpha, params, n, dom)
    G1, G2 = v["G_11"] + v["G_12"], v["G_22"] + v["G_21"]
    H1, H2 = v["H_12"], v["H_21"]
    F1, F2 = v["F_11"] + v["F_12"], v["F_22"] + v["F_21"]
    det_inv = (G1 * G2 - H1 * H2).inverse()
    Pyy1 = -(G2 * F1 - H1 * F2) * det_inv
    Pyy2 = -(G1 * F2 - H2 * F1) * det_inv
    U1 = (G2 * Pyy1 - H1 * Pyy2) * det_inv
    U2 = (G1 * Pyy2 - H2 * Pyy1) * det_inv
    return (v["zeta_1"], v["zeta_2"]), (Pyy1, Pyy2), (U1, U2), (g1, g2)


@dataclass
class SeriesSolution:
    """Coefficients per order k = 0..K (see the module docstring), in `dom`."""

    order: int
    dom: Any              # a coefficient domain (granf.series.field, or the derivation's SymPy ones)
    alpha: list           # alpha_k: coefficient of a*^(2k+2) in alpha
    gamma: list
    P_yy: list            # [species 1 list, species 2 list]
    P_xx: list
    P_xy: list            # coefficient of a*^(2k+1)
    gamma_i: list         # T_i/T

    def coefficients(self) -> dict:
        """{"alpha": [...], "gamma": [...], "P_yy"/"P_xx"/"P_xy": [[species 1], [species 2]]}."""
        return {"alpha": list(self.alpha), "gamma": list(self.gamma), "P_yy": [list(s) for s in self.P_yy],
                "P_xx": [list(s) for s in self.P_xx], "P_xy": [list(s) for s in self.P_xy]}

    def in_dissipation(self):
        """Re-expansion in e = 1 - alpha^2 (Eqs. 2.34-2.38): coefficients of e^(k+1)
        for gamma, P_yy, P_xx and of a0 e^(k+1/2) for P_xy, k = 0..K."""
        dom, n = self.dom, self.order + 2
        z = dom.zero
        alpha = Series([dom.one] + list(self.alpha), dom)
        e_of_eps = 1 - alpha * alpha                          # e = -2 alpha_0 eps + ...
        e1 = e_of_eps.c[1]
        # Revert e(eps): eps(e) = e/e1 + ..., one order gained per pass.
        eps = Series([z, dom.one / e1] + [z] * (n - 2), dom)
        for _ in range(n):
            f = compose(e_of_eps, eps)
            eps = eps + (Series([z, dom.one] + [z] * (n - 2), dom) - f) * (dom.one / e1)
        a0_sq = dom.one / e1                                  # a0^2 = 1/(-2 alpha_0)
        g = compose(Series([dom.one] + list(self.gamma), dom), eps)
        out = {"gamma": g.c[1:], "a_star_squared": eps.c[1:]}
        for key in ("P_yy", "P_xx"):
            out[key] = [compose(Series([dom.one] + list(s), dom), eps).c[1:] for s in getattr(self, key)]
        # a* = a0 e^(1/2) sqrt(eps/(a0^2 e)); the root has constant term 1.
        ratio = Series(eps.c[1:] + [z], dom) * (dom.one / a0_sq)
        root = ratio.sqrt()
        out["P_xy"] = [(root * compose(Series(list(s) + [z], dom), eps)).c[: n - 1] for s in self.P_xy]
        return out


def solve_series(params, order: int, dom, coefficients=generated_coefficients, watch=None) -> SeriesSolution:
    """Orders k = 0..order of the steady shear series for mixture parameters
    (mu_12, x_1, s_11, s_22) given in the domain's terms; `coefficients` as
    in steady_functions. watch(k, n): called after each order k of n (it
    may raise to stop a computation that would take too long)."""
    n = order + 2  # eps^0 .. eps^(order+1)
    z, one = dom.zero, dom.one
    params = tuple(dom.convert(p) for p in params)

    def funcs(a_coeffs, g_coeffs, length):
        alpha = Series([one] + a_coeffs[: length - 1], dom).truncate(length)
        gamma = Series([one] + g_coeffs[: length - 1], dom).truncate(length)
        return steady_functions(gamma, alpha, params, length, dom, coefficients)

    three_halves = dom.convert(Fraction(3, 2))
    # Jacobian (3/2)[d zeta_i/d alpha, d zeta_i/d gamma] at the elastic point.
    za = funcs([one], [z], 2)[0]
    zg = funcs([z], [one], 2)[0]
    J = [[three_halves * za[i].c[1], three_halves * zg[i].c[1]] for i in range(2)]
    det = dom.simplify(J[0][0] * J[1][1] - J[0][1] * J[1][0])
    a_coeffs: list = []
    g_coeffs: list = []
    for k in range(1, n):
        zeta, _, U, gi = funcs(a_coeffs + [z], g_coeffs + [z], k + 1)
        r = [(U[i].shift() + gi[i] * zeta[i] * three_halves).c[k] for i in range(2)]
        a_k = dom.simplify((-r[0] * J[1][1] + r[1] * J[0][1]) / det)
        g_k = dom.simplify((-r[1] * J[0][0] + r[0] * J[1][0]) / det)
        a_coeffs.append(a_k)
        g_coeffs.append(g_k)
        if watch is not None:
            watch(k, n - 1)
    zeta, Pyy, U, gi = funcs(a_coeffs, g_coeffs, n)
    for i in range(2):  # the balance holds at every order
        heating = U[i].shift()
        res = (heating + gi[i] * zeta[i] * three_halves).c
        if not all(dom.is_zero(x, scale) for x, scale in zip(res, heating.c)):
            raise ArithmeticError("the order-by-order series solution does not satisfy the balance")
    two, three = dom.convert(2), dom.convert(3)
    return SeriesSolution(order=order, dom=dom, alpha=a_coeffs, gamma=g_coeffs,
                          P_yy=[p.c[1:] for p in Pyy],
                          P_xx=[[dom.simplify(three * g.c[k] - two * p.c[k]) for k in range(1, n)]
                                for g, p in zip(gi, Pyy)],
                          P_xy=[u.c[: n - 1] for u in U],
                          gamma_i=[g.c[1:] for g in gi])


def mixture_parameters(mass_ratio, concentration_ratio, size_ratio) -> tuple[Fraction, ...]:
    """(mu_12, x_1, s_11, s_22) as exact rationals; decimal inputs are read as
    the rationals they spell."""
    mu, delta, w = (rational(v) for v in (mass_ratio, concentration_ratio, size_ratio))
    return mu / (1 + mu), delta / (1 + delta), 2 * w / (1 + w), 2 / (1 + w)


def exact_series(mass_ratio, concentration_ratio, size_ratio, order: int,
                 coefficients=generated_coefficients, watch=None) -> SeriesSolution:
    """Exact series in Q(sqrt 2, sqrt(1 + mu), sqrt mu) (a RadicalField)."""
    return solve_series(mixture_parameters(mass_ratio, concentration_ratio, size_ratio), order, RadicalField(),
                        coefficients, watch)


def float_series(mass_ratio, concentration_ratio, size_ratio, order: int, coefficients=generated_coefficients,
                 digits: int = 50) -> tuple[SeriesSolution, float]:
    """The same series in floating point at `digits` digits, and the number of
    correct significant digits of its coefficients: the smallest agreement
    between this run and one with 20 more digits."""
    params = mixture_parameters(mass_ratio, concentration_ratio, size_ratio)
    sol = solve_series(params, order, FloatDomain(digits), coefficients)
    check = solve_series(params, order, FloatDomain(digits + 20), coefficients)
    worst = 0.0
    for a_list, b_list in ((sol.alpha, check.alpha), (sol.gamma, check.gamma),
                           *((x, y) for key in ("P_xy", "P_yy", "P_xx")
                             for x, y in zip(getattr(sol, key), getattr(check, key)))):
        for a, b in zip(a_list, b_list):
            if b != 0:
                worst = max(worst, float(abs(a - b) / abs(b)))
    correct = float(digits) if worst == 0 else min(float(digits), -math.log10(worst))
    return sol, correct
