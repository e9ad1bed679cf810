"""The low-dissipation series of the steady shear state (Appendix C), to any
order, from the *derived* equations of :mod:`.sonine` (never from the print).

The steady shear state in eps = a*^2, solved order by order (the equations
and their numbers: granf.series.solve, which runs the same solve at run time).

Coefficients live in a field: for rational mass, concentration and size
ratios, Q(sqrt 2, sqrt(1 + mu), sqrt mu), where the square roots of the
Maxwellian widths theta_i at equipartition live; arithmetic there is exact
(SymPy's AlgebraicField). With symbolic parameters the same code runs over
SymPy expressions (low orders only: the expressions grow fast).

Order k of the output holds the coefficients of a*^(2k+2) (alpha, gamma,
P_yy, P_xx) and of a*^(2k+1) (P_xy); order 0 is the paper's alpha_0,
gamma_0, P^(2), P^(1) (Eqs. c1-c5).

The engine (truncated power series, the order-by-order solve, the
re-expansion) lives in granf.series, which runs it at run time without
SymPy on the generated formulas; this module runs it on SymPy's domains and
on the derived expression trees themselves: the closed forms of Appendix C,
and the independent reference the run-time path is tested against.
"""

from __future__ import annotations

from fractions import Fraction
from functools import lru_cache

import sympy as sp

from granf.series.power import Series, lift
from granf.series.solve import SeriesSolution, solve_series

from . import sonine

__all__ = ["ExactDomain", "SymbolicDomain", "exact_series", "as_sympy", "leading_steps", "leading_closed_forms",
           "coefficient_expansions", "tree_coefficients", "LEADING_NAMES", "MIXTURE_PARAMETERS"]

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


# --- SymPy expression trees evaluated on series ----------------------------------------

def _combine(x, y, op, n, dom):
    """x op y where either may be a plain domain element."""
    if isinstance(x, Series) or isinstance(y, Series):
        x, y = lift(x, n, dom), lift(y, n, dom)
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
        value = lift(_evaluate(expr.base, env, n, dom, cache), n, dom) ** expr.exp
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
    return {k: lift(_evaluate(e, env, n, dom, cache), n, dom) for k, e in zip(names, reduced)}


def as_sympy(sol: SeriesSolution) -> dict:
    """The coefficients of a solution on ExactDomain as SymPy expressions."""
    t = sol.dom.to_sympy
    return {k: [t(x) for x in v] if k in ("alpha", "gamma") else [[t(x) for x in s] for s in v]
            for k, v in sol.coefficients().items()}


def _rational(x) -> sp.Rational:
    return sp.Rational(Fraction(str(x))) if not isinstance(x, (sp.Rational, int, Fraction)) else sp.Rational(x)


def exact_series(mass_ratio, concentration_ratio, size_ratio, order: int, coefficients=None) -> SeriesSolution:
    """Exact series for rational (or decimal, read as exact rationals) ratios,
    in SymPy's algebraic field, from the derived expression trees by default."""
    mu, delta, w = (_rational(v) for v in (mass_ratio, concentration_ratio, size_ratio))
    params = (mu / (1 + mu), delta / (1 + delta), 2 * w / (1 + w), 2 / (1 + w))
    return solve_series(params, order, ExactDomain(mu), coefficients or tree_coefficients)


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
    alone (unsimplified: simplifying the composites is slow). The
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
        v = lift(_evaluate(e, env, 2, dom, cache), 2, dom)
        out[k] = (sp.simplify(v.c[0]), sp.simplify(v.c[1]))
    return out
