"""The low-dissipation series of the steady shear state (Appendix C), to any
order, from the *derived* equations of :mod:`.sonine` (never from the print).

With a common restitution coefficient alpha and eps = a*^2, the steady state
of Sec. III is two equations for two unknown series alpha(eps), gamma(eps):

    E_i = eps U_i(gamma, alpha) + (3/2) gamma_i zeta_i(gamma, alpha) = 0,   i = 1, 2

(U_i = P_i,xy*/a* = -(K^-2 F)_i, Eqs. 2.19 and 2.27), and then
P_i,yy* = -(K^-1 F)_i, P_i,xy* = a* U_i, P_i,xx* = 3 gamma_i - 2 P_i,yy*. At
eps = 0 the state is elastic (alpha = gamma = 1, zeta_i = 0). Writing
alpha = 1 + sum_k alpha_k eps^(k+1), gamma = 1 + sum_k gamma_k eps^(k+1),
order k of E_i is linear in (alpha_k, gamma_k) with the constant Jacobian
(3/2) [d zeta_i/d alpha, d zeta_i/d gamma] at the elastic point, plus terms
of lower orders: the series is solved order by order.

Coefficients live in a field: for rational mass, concentration and size
ratios, Q(sqrt 2, sqrt(1 + mu), sqrt mu), where the square roots of the
Maxwellian widths theta_i at equipartition live; arithmetic there is exact
(SymPy's AlgebraicField). With symbolic parameters the same code runs over
SymPy expressions (low orders only: the expressions grow fast).

Order k of the output holds the coefficients of a*^(2k+2) (alpha, gamma,
P_yy, P_xx) and of a*^(2k+1) (P_xy); order 0 is the paper's alpha_0,
gamma_0, P^(2), P^(1) (Eqs. c1-c5).
"""

from __future__ import annotations

from dataclasses import dataclass
from fractions import Fraction
from functools import lru_cache

import sympy as sp

from . import sonine

__all__ = ["Series", "SeriesOps", "ExactDomain", "FloatDomain", "SymbolicDomain", "float_series", "SeriesSolution", "solve_series",
           "exact_series", "leading_steps", "leading_closed_forms", "coefficient_expansions", "tree_coefficients",
           "LEADING_NAMES", "MIXTURE_PARAMETERS"]

M = sonine.MIXTURE_SYMBOLS
gamma_sym = sp.Symbol("gamma", positive=True)
alpha_sym = sp.Symbol("alpha", positive=True)
MIXTURE_PARAMETERS = (M["mu_12"], M["x_1"], M["s_11"], M["s_22"])


# --- coefficient domains -------------------------------------------------------------

class ExactDomain:
    """Exact arithmetic in Q(sqrt 2, sqrt(1 + mu), sqrt mu) for rational mu."""

    def __init__(self, mass_ratio: sp.Rational):
        gens = [g for g in (sp.sqrt(2), sp.sqrt(1 + mass_ratio), sp.sqrt(mass_ratio)) if not g.is_Rational]
        self.field = sp.QQ.algebraic_field(*gens) if gens else sp.QQ
        self.zero, self.one = self.field.zero, self.field.one
        self._cache: dict = {}

    def convert(self, x: sp.Expr):
        key = sp.sympify(x)
        if key not in self._cache:
            self._cache[key] = self.field.from_sympy(sp.radsimp(key)) if self.field is not sp.QQ \
                else self.field.from_sympy(key)
        return self._cache[key]

    def sqrt(self, x):
        return self.convert(sp.sqrt(self.to_sympy(x)))

    def to_sympy(self, x) -> sp.Expr:
        return sp.expand(self.field.to_sympy(x)) if self.field is not sp.QQ else self.field.to_sympy(x)

    @staticmethod
    def simplify(x):
        return x

    def is_zero(self, x, scale=None) -> bool:
        return x == self.zero


class SymbolicDomain:
    """SymPy expressions in the mixture symbols (positive), for closed forms."""

    zero, one = sp.Integer(0), sp.Integer(1)

    @staticmethod
    def convert(x):
        return sp.sympify(x)

    @staticmethod
    def sqrt(x):
        return sp.sqrt(x)

    @staticmethod
    def to_sympy(x):
        return x

    @staticmethod
    def simplify(x):
        return x  # simplified once, at the end: per operation it is ruinously slow

    @staticmethod
    def is_zero(x, scale=None) -> bool:
        """Numerically, at an arbitrary rational point of the mixture parameters."""
        point = {M["mu_12"]: sp.Rational(7, 19), M["x_1"]: sp.Rational(3, 11),
                 M["s_11"]: sp.Rational(13, 10), M["s_22"]: sp.Rational(7, 10)}
        return abs(sp.N(x.subs(point), 30)) < 1e-20


class FloatDomain:
    """Floating point at `digits` significant digits (an mpmath context of its
    own), for orders and mixtures whose exact coefficients grow too large:
    the rationals of Q(sqrt 2, sqrt(1 + mu), sqrt mu) grow without bound with
    the order when mu, delta, w have many digits. The number of correct
    digits is measured by running twice, at two precisions (float_series)."""

    def __init__(self, digits: int):
        import mpmath
        self.digits = digits
        self.ctx = mpmath.MPContext()
        self.ctx.dps = digits
        self.zero, self.one = self.ctx.mpf(0), self.ctx.mpf(1)
        self._tolerance = self.ctx.mpf(10) ** (-(digits // 2))

    def convert(self, x):
        x = sp.sympify(x)
        if x.is_Rational:
            return self.ctx.mpf(int(x.p)) / int(x.q)
        return self.ctx.mpf(str(sp.N(x, self.digits + 10)))

    def sqrt(self, x):
        return self.ctx.sqrt(x)

    def to_sympy(self, x) -> sp.Expr:
        return sp.Float(self.ctx.nstr(x, self.digits), self.digits)

    @staticmethod
    def simplify(x):
        return x

    def is_zero(self, x, scale=1) -> bool:
        """Zero to about half the working digits, relative to `scale` (the
        residual check of the order-by-order solve; the accuracy itself is
        measured separately)."""
        return abs(x) <= self._tolerance * max(self.one, abs(scale))


# --- truncated power series ------------------------------------------------------------

class Series:
    """c[0] + c[1] eps + ... + c[n-1] eps^(n-1), truncated at n terms."""

    __slots__ = ("c", "dom")

    def __init__(self, coeffs, dom):
        self.c = list(coeffs)
        self.dom = dom

    @property
    def n(self):
        return len(self.c)

    @classmethod
    def constant(cls, value, n, dom):
        return cls([value] + [dom.zero] * (n - 1), dom)

    def _lift(self, other):
        return other if isinstance(other, Series) else Series.constant(other, self.n, self.dom)

    def __add__(self, other):
        o = self._lift(other)
        return Series([a + b for a, b in zip(self.c, o.c)], self.dom)

    __radd__ = __add__

    def __neg__(self):
        return Series([-a for a in self.c], self.dom)

    def __sub__(self, other):
        return self + (-self._lift(other))

    def __rsub__(self, other):
        return self._lift(other) - self

    def __mul__(self, other):
        if not isinstance(other, Series):
            return Series([a * other for a in self.c], self.dom)
        z = self.dom.zero
        if all(x == z for x in other.c[1:]):   # a constant: n products, not n^2
            return Series([a * other.c[0] for a in self.c], self.dom)
        if all(x == z for x in self.c[1:]):
            return Series([self.c[0] * b for b in other.c], self.dom)
        n, a, b = self.n, self.c, other.c
        out = []
        for k in range(n):
            s = z
            for i in range(k + 1):
                if a[i] != z and b[k - i] != z:
                    s = s + a[i] * b[k - i]
            out.append(self.dom.simplify(s))
        return Series(out, self.dom)

    __rmul__ = __mul__

    def inverse(self):
        a, n, z = self.c, self.n, self.dom.zero
        inv0 = self.dom.one / a[0]
        out = [inv0]
        for k in range(1, n):
            s = z
            for i in range(1, k + 1):
                s = s + a[i] * out[k - i]
            out.append(self.dom.simplify(-s * inv0))
        return Series(out, self.dom)

    def __truediv__(self, other):
        if not isinstance(other, Series):
            return self * (self.dom.one / other)
        return self * other.inverse()

    def __rtruediv__(self, other):
        return self._lift(other) * self.inverse()

    def sqrt(self):
        a, n, z = self.c, self.n, self.dom.zero
        s0 = self.dom.sqrt(a[0])
        half_inv = self.dom.one / (2 * s0)
        out = [s0]
        for k in range(1, n):
            s = a[k]
            for i in range(1, k):
                s = s - out[i] * out[k - i]
            out.append(self.dom.simplify(s * half_inv))
        return Series(out, self.dom)

    def __pow__(self, p):
        p = sp.Rational(p)
        if p.q == 2:
            return self.sqrt() ** int(p.p)
        if p.q != 1:
            raise ValueError(f"exponent {p} not supported")
        k = int(p)
        base = self if k >= 0 else self.inverse()
        result = Series.constant(self.dom.one, self.n, self.dom)
        for _ in range(abs(k)):
            result = result * base
        return result

    def shift(self):
        """eps * self (truncated)."""
        return Series([self.dom.zero] + self.c[:-1], self.dom)

    def truncate(self, n):
        return Series(self.c[:n] + [self.dom.zero] * max(0, n - len(self.c)), self.dom)


def _combine(x, y, op, n, dom):
    """x op y where either may be a plain domain element."""
    if isinstance(x, Series) or isinstance(y, Series):
        x, y = _lift(x, n, dom), _lift(y, n, dom)
    return x + y if op == "+" else x * y


def _evaluate(expr: sp.Expr, env: dict, n: int, dom, cache: dict):
    """Value of a SymPy expression tree with Series (or domain constants) for
    the symbols in env."""
    if expr in env:
        return env[expr]
    if expr in cache:
        return cache[expr]
    if not expr.free_symbols:
        value = dom.convert(expr)
    elif expr.is_Add or expr.is_Mul:
        op = "+" if expr.is_Add else "*"
        value = None
        for a in expr.args:
            term = _evaluate(a, env, n, dom, cache)
            value = term if value is None else _combine(value, term, op, n, dom)
    elif expr.is_Pow:
        value = _lift(_evaluate(expr.base, env, n, dom, cache), n, dom) ** expr.exp
    else:
        raise ValueError(f"cannot expand {expr.func}")
    cache[expr] = value
    return value


@lru_cache(maxsize=None)
def _common_alpha_coefficients():
    """The derived coefficients with alpha_ij = alpha, in theta_1, theta_2, alpha
    and the mixture parameters, common subexpressions eliminated."""
    c = sonine.mixture_coefficients()
    names = list(c)
    sub = {M["alpha_11"]: alpha_sym, M["alpha_22"]: alpha_sym, M["alpha_12"]: alpha_sym}
    replacements, reduced = sp.cse([c[k].subs(sub) for k in names], symbols=sp.numbered_symbols("c"),
                                   order="canonical")
    return names, replacements, reduced


def tree_coefficients(th1, th2, alpha, params, n, dom) -> dict:
    """The derived coefficients (sonine.mixture_coefficients) evaluated on
    series by walking their expression trees."""
    mu12, x1, s11, s22 = params
    names, replacements, reduced = _common_alpha_coefficients()
    env = {M["theta_1"]: th1, M["theta_2"]: th2, alpha_sym: alpha,
           M["mu_12"]: mu12, M["x_1"]: x1, M["s_11"]: s11, M["s_22"]: s22}
    cache: dict = {}
    for sym, e in replacements:
        env[sym] = _evaluate(e, env, n, dom, cache)
    return {k: _lift(_evaluate(e, env, n, dom, cache), n, dom) for k, e in zip(names, reduced)}


class SeriesOps:
    """The `ops` of generated 'generic' code (theory/codegen.py) for series:
    constants become constant series of the domain."""

    def __init__(self, dom, n):
        self.dom, self.n = dom, n

    def rat(self, p, q):
        return Series.constant(self.dom.convert(sp.Rational(p, q)), self.n, self.dom)

    def sqrt(self, x):
        if isinstance(x, Series):
            return x.sqrt()
        return Series.constant(self.dom.sqrt(self.dom.convert(x)), self.n, self.dom)

    def halfpow(self, x, p):
        return _lift(x, self.n, self.dom) ** sp.Rational(p, 2)


def _steady_functions(gamma, alpha, params, n, dom, coefficients=None):
    """Series of zeta_i, P_yy_i, U_i, gamma_i for series gamma, alpha.
    coefficients(th1, th2, alpha, params, n, dom) -> dict of the twelve
    coefficients (default: the SymPy expression trees)."""
    mu12, x1, s11, s22 = params
    mu21 = 1 - mu12
    g2 = (1 + (gamma - 1) * x1).inverse()
    g1 = gamma * g2
    th1 = (g1 * mu21).inverse()
    th2 = (g2 * mu12).inverse()
    v = (coefficients or tree_coefficients)(th1, th2, alpha, params, n, dom)
    G1, G2 = v["G_11"] + v["G_12"], v["G_22"] + v["G_21"]
    H1, H2 = v["H_12"], v["H_21"]
    F1, F2 = v["F_11"] + v["F_12"], v["F_22"] + v["F_21"]
    det_inv = (G1 * G2 - H1 * H2).inverse()
    Pyy1 = -(G2 * F1 - H1 * F2) * det_inv
    Pyy2 = -(G1 * F2 - H2 * F1) * det_inv
    U1 = (G2 * Pyy1 - H1 * Pyy2) * det_inv
    U2 = (G1 * Pyy2 - H2 * Pyy1) * det_inv
    return (v["zeta_1"], v["zeta_2"]), (Pyy1, Pyy2), (U1, U2), (g1, g2)


def _lift(x, n, dom):
    return x if isinstance(x, Series) else Series.constant(x, n, dom)


@dataclass
class SeriesSolution:
    """Coefficients per order k = 0..K (see the module docstring), in `dom`."""

    order: int
    dom: object
    alpha: list           # alpha_k: coefficient of a*^(2k+2) in alpha
    gamma: list
    P_yy: list            # [species 1 list, species 2 list]
    P_xx: list
    P_xy: list            # coefficient of a*^(2k+1)
    gamma_i: list         # T_i/T

    def as_sympy(self):
        t = self.dom.to_sympy
        return {"alpha": [t(x) for x in self.alpha], "gamma": [t(x) for x in self.gamma],
                "P_yy": [[t(x) for x in s] for s in self.P_yy], "P_xx": [[t(x) for x in s] for s in self.P_xx],
                "P_xy": [[t(x) for x in s] for s in self.P_xy]}

    def leading(self):
        """a0 = 1/sqrt(-2 alpha_0) (Eq. c6), as a SymPy expression."""
        return 1 / sp.sqrt(-2 * self.dom.to_sympy(self.alpha[0]))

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
            f = _compose(e_of_eps, eps)
            eps = eps + (Series([z, dom.one] + [z] * (n - 2), dom) - f) * (dom.one / e1)
        a0_sq = dom.one / e1                                  # a0^2 = 1/(-2 alpha_0)
        g = _compose(Series([dom.one] + list(self.gamma), dom), eps)
        out = {"gamma": g.c[1:], "a_star_squared": eps.c[1:]}
        for key in ("P_yy", "P_xx"):
            out[key] = [_compose(Series([dom.one] + list(s), dom), eps).c[1:] for s in getattr(self, key)]
        # a* = a0 e^(1/2) sqrt(eps/(a0^2 e)); the root has constant term 1.
        ratio = Series(eps.c[1:] + [z], dom) * (dom.one / a0_sq)
        root = ratio.sqrt()
        out["P_xy"] = [(root * _compose(Series(list(s) + [z], dom), eps)).c[: n - 1] for s in self.P_xy]
        return out


def _compose(f: Series, g: Series) -> Series:
    """f(g(e)) for g with zero constant term (Horner)."""
    n, dom = g.n, g.dom
    out = Series.constant(f.c[-1] if len(f.c) else dom.zero, n, dom)
    for c in reversed(f.c[:-1]):
        out = out * g + c
    return out


def solve_series(params, order: int, dom, coefficients=None) -> SeriesSolution:
    """Orders k = 0..order of the steady shear series for mixture parameters
    (mu_12, x_1, s_11, s_22) given in the domain's terms; `coefficients` as
    in _steady_functions."""
    n = order + 2  # eps^0 .. eps^(order+1)
    z, one = dom.zero, dom.one
    params = tuple(dom.convert(p) for p in params)

    def funcs(a_coeffs, g_coeffs, length):
        alpha = Series([one] + a_coeffs[: length - 1], dom).truncate(length)
        gamma = Series([one] + g_coeffs[: length - 1], dom).truncate(length)
        return _steady_functions(gamma, alpha, params, length, dom, coefficients)

    three_halves = dom.convert(sp.Rational(3, 2))
    # Jacobian (3/2)[d zeta_i/d alpha, d zeta_i/d gamma] at the elastic point.
    za = funcs([one], [z], 2)[0]
    zg = funcs([z], [one], 2)[0]
    J = [[three_halves * za[i].c[1], three_halves * zg[i].c[1]] for i in range(2)]
    det = dom.simplify(J[0][0] * J[1][1] - J[0][1] * J[1][0])
    a_coeffs, g_coeffs = [], []
    for k in range(1, n):
        zeta, _, U, gi = funcs(a_coeffs + [z], g_coeffs + [z], k + 1)
        r = [(U[i].shift() + gi[i] * zeta[i] * three_halves).c[k] for i in range(2)]
        a_k = dom.simplify((-r[0] * J[1][1] + r[1] * J[0][1]) / det)
        g_k = dom.simplify((-r[1] * J[0][0] + r[0] * J[1][0]) / det)
        a_coeffs.append(a_k)
        g_coeffs.append(g_k)
    zeta, Pyy, U, gi = funcs(a_coeffs, g_coeffs, n)
    for i in range(2):  # the balance holds at every order
        heating = U[i].shift()
        res = (heating + gi[i] * zeta[i] * three_halves).c
        assert all(dom.is_zero(x, scale) for x, scale in zip(res, heating.c)), "series solution failed"
    two, three = dom.convert(2), dom.convert(3)
    return SeriesSolution(order=order, dom=dom, alpha=a_coeffs, gamma=g_coeffs,
                          P_yy=[p.c[1:] for p in Pyy],
                          P_xx=[[dom.simplify(three * g.c[k] - two * p.c[k]) for k in range(1, n)] for g, p in zip(gi, Pyy)],
                          P_xy=[u.c[: n - 1] for u in U],
                          gamma_i=[g.c[1:] for g in gi])


def _rational(x) -> sp.Rational:
    return sp.Rational(Fraction(str(x))) if not isinstance(x, (sp.Rational, int, Fraction)) else sp.Rational(x)


def exact_series(mass_ratio, concentration_ratio, size_ratio, order: int, coefficients=None) -> SeriesSolution:
    """Exact series for rational (or decimal, read as exact rationals) ratios."""
    mu, delta, w = (_rational(v) for v in (mass_ratio, concentration_ratio, size_ratio))
    params = (mu / (1 + mu), delta / (1 + delta), 2 * w / (1 + w), 2 / (1 + w))
    return solve_series(params, order, ExactDomain(mu), coefficients)


def float_series(mass_ratio, concentration_ratio, size_ratio, order: int, coefficients=None,
                 digits: int = 50) -> tuple[SeriesSolution, float]:
    """The same series in floating point at `digits` digits, and the number of
    correct significant digits of its coefficients: the smallest agreement
    between this run and one with 20 more digits."""
    mu, delta, w = (_rational(v) for v in (mass_ratio, concentration_ratio, size_ratio))
    params = (mu / (1 + mu), delta / (1 + delta), 2 * w / (1 + w), 2 / (1 + w))
    sol = solve_series(params, order, FloatDomain(digits), coefficients)
    check = solve_series(params, order, FloatDomain(digits + 20), coefficients)
    worst = 0.0
    for a_list, b_list in ((sol.alpha, check.alpha), (sol.gamma, check.gamma),
                           *((x, y) for key in ("P_xy", "P_yy", "P_xx")
                             for x, y in zip(getattr(sol, key), getattr(check, key)))):
        for a, b in zip(a_list, b_list):
            if b != 0:
                worst = max(worst, float(abs(a - b) / abs(b)))
    correct = float(digits) if worst == 0 else min(float(digits), -__import__("math").log10(worst))
    return sol, correct


mass_ratio_sym = sp.Symbol("mu", positive=True)   # m1/m2: every square root then has a positive argument


def _in_mass_ratio(e: sp.Expr) -> sp.Expr:
    return sp.simplify(e.subs(M["mu_12"], mass_ratio_sym / (1 + mass_ratio_sym)))


@lru_cache(maxsize=None)
def leading_steps() -> list[tuple[sp.Symbol, sp.Expr]]:
    """The order-0 coefficients as Appendix C builds them, one named step at a
    time, each in terms of the mixture symbols (mu = m1/m2, x_1, s_11, s_22)
    and of earlier steps:

    * building blocks: the elastic values and first-order terms of F, G, H and
      zeta_i at alpha = 1 + alpha_0 a*^2, gamma = 1 + gamma_0 a*^2 (Eqs. c7-c13
      derived; the first-order terms are linear in alpha_0, gamma_0), and
      A_i, B_i of zeta_i* = (A_i alpha_0 + B_i gamma_0) a*^2 (c12-c13);
    * P_yy^(0) = -K0^-1 F0 (= 1), P^(1) = K0^-1 P_yy^(0) (c17);
    * alpha_0, gamma_0 from (3/2)(A_i alpha_0 + B_i gamma_0) = -P^(1)_i (c14-c16), a_0 (c6);
    * P^(2)_yy = -K0^-1 (dK P_yy^(0) + dF), P^(2)_xx = 3 d gamma_i - 2 P^(2)_yy.
    """
    ex = coefficient_expansions()
    x1 = M["x_1"]
    steps: list[tuple[sp.Symbol, sp.Expr]] = []
    sym = {}

    def define(name, expr):
        sym[name] = sp.Symbol(name, real=True)
        steps.append((sym[name], expr))
        return sym[name]

    for k, (c0, c1) in ex.items():
        if k.startswith("zeta"):
            c1 = sp.expand(_in_mass_ratio(c1))
            i = k[-1]
            define(f"A_{i}", sp.simplify(c1.coeff(alpha_0_sym)))
            define(f"B_{i}", sp.simplify(c1.coeff(gamma_0_sym)))
        else:
            define(k.replace("_", "0_", 1), _in_mass_ratio(c0))
    F0 = sp.Matrix([sym["F0_11"] + sym["F0_12"], sym["F0_22"] + sym["F0_21"]])
    K0 = sp.Matrix([[sym["G0_11"] + sym["G0_12"], sym["H0_12"]], [sym["H0_21"], sym["G0_22"] + sym["G0_21"]]])
    det0 = define("det_0", K0[0, 0] * K0[1, 1] - K0[0, 1] * K0[1, 0])
    K0inv = sp.Matrix([[K0[1, 1], -K0[0, 1]], [-K0[1, 0], K0[0, 0]]]) / det0
    Pyy0 = [define(f"P0_yy_{i + 1}", e) for i, e in enumerate(-K0inv * F0)]
    P1 = [define(f"P1_xy_{i + 1}", e) for i, e in enumerate(K0inv * sp.Matrix(Pyy0))]
    A, B = (sym["A_1"], sym["A_2"]), (sym["B_1"], sym["B_2"])
    D = define("D_AB", A[0] * B[1] - A[1] * B[0])
    a0 = define("alpha_0", sp.Rational(2, 3) * (B[0] * P1[1] - B[1] * P1[0]) / D)      # (c15)
    g0 = define("gamma_0", sp.Rational(2, 3) * (A[1] * P1[0] - A[0] * P1[1]) / D)      # (c16)
    define("a_0", 1 / sp.sqrt(-2 * a0))                                                # (c6)
    first = {alpha_0_sym: a0, gamma_0_sym: g0}
    for k, (c0, c1) in ex.items():
        if not k.startswith("zeta"):
            define(k.replace("_", "2_", 1), _in_mass_ratio(c1).subs(first))
    dF = sp.Matrix([sym["F2_11"] + sym["F2_12"], sym["F2_22"] + sym["F2_21"]])
    dK = sp.Matrix([[sym["G2_11"] + sym["G2_12"], sym["H2_12"]], [sym["H2_21"], sym["G2_22"] + sym["G2_21"]]])
    P2yy = -K0inv * (dK * sp.Matrix(Pyy0) + dF)
    dgamma = (1 - x1, -x1)
    for i in range(2):
        p2 = define(f"P2_yy_{i + 1}", P2yy[i])
        define(f"P2_xx_{i + 1}", 3 * dgamma[i] * g0 - 2 * p2)
    return steps


@lru_cache(maxsize=None)
def leading_closed_forms() -> dict[str, sp.Expr]:
    """Every step of :func:`leading_steps` written out in the mixture symbols
    alone (unsimplified: simplifying the composites takes minutes). The
    building blocks F0_ij, F2_ij (first-order terms with alpha_0, gamma_0 kept
    as symbols), A_i, B_i are small; alpha_0, gamma_0, P1_xy_i, ... are large."""
    out, env = {}, {}
    for s, e in leading_steps():
        out[s.name] = e.xreplace(env)
        env[s] = out[s.name]
    ex = coefficient_expansions()
    for k, (_, c1) in ex.items():  # first-order terms with symbolic alpha_0, gamma_0, for display
        if not k.startswith("zeta"):
            out["d" + k.replace("_", "2_", 1)] = _in_mass_ratio(c1)
    point = {mass_ratio_sym: sp.Rational(7, 3), M["x_1"]: sp.Rational(2, 7), M["s_11"]: sp.Rational(6, 5),
             M["s_22"]: sp.Rational(4, 5)}
    assert all(abs(sp.N(out[f"P0_yy_{i}"].subs(point), 30) - 1) < 1e-25 for i in (1, 2)), "elastic P_yy must be 1"
    return out


LEADING_NAMES = ("alpha_0", "gamma_0", "a_0", "P1_xy_1", "P1_xy_2", "P2_yy_1", "P2_yy_2", "P2_xx_1", "P2_xx_2")


alpha_0_sym, gamma_0_sym = sp.symbols("alpha_0 gamma_0", real=True)


@lru_cache(maxsize=None)
def coefficient_expansions() -> dict[str, tuple[sp.Expr, sp.Expr]]:
    """zeta_i and every F, G, H at alpha = 1 + alpha_0 a*^2, gamma = 1 + gamma_0 a*^2,
    to first order: name -> (value at a* = 0, coefficient of a*^2), in the
    mixture symbols. The derived counterpart of Eqs. (c7)-(c13)."""
    dom = SymbolicDomain
    alpha = Series([dom.one, alpha_0_sym], dom)
    gamma = Series([dom.one, gamma_0_sym], dom)
    mu12, x1, s11, s22 = MIXTURE_PARAMETERS
    g2 = (1 + (gamma - 1) * x1).inverse()
    g1 = gamma * g2
    th1, th2 = (g1 * (1 - mu12)).inverse(), (g2 * mu12).inverse()
    names, replacements, reduced = _common_alpha_coefficients()
    env = {M["theta_1"]: th1, M["theta_2"]: th2, alpha_sym: alpha,
           M["mu_12"]: mu12, M["x_1"]: x1, M["s_11"]: s11, M["s_22"]: s22}
    cache: dict = {}
    for sym, e in replacements:
        env[sym] = _evaluate(e, env, 2, dom, cache)
    out = {}
    for k, e in zip(names, reduced):
        v = _lift(_evaluate(e, env, 2, dom, cache), 2, dom)
        out[k] = (sp.simplify(v.c[0]), sp.simplify(v.c[1]))
    return out
