"""The low-dissipation series of steady shear flow (Appendix C) at run time.

Two routes:

* :func:`leading` evaluates the general closed forms of the order-0
  coefficients (alpha_0, gamma_0, a_0, P^(1), P^(2)), generated from
  theory/series.py into granf/_series.py: NumPy only, any mixture.
* :func:`expand` computes orders 0..K exactly for rational ratios (or in
  floating point with measured digits), running the generated coefficient
  formulas on truncated power series (granf.series.solve): no SymPy.

Order k holds the coefficients of a*^(2k+2) in alpha, gamma, P_i,yy*, P_i,xx*
and of a*^(2k+1) in P_i,xy* (alpha = 1 + alpha_0 a*^2 + alpha_1 a*^4 + ...).
:func:`pade` resums a series in a*^2; :func:`accuracy_map` measures truncated
and resummed series against the numeric solver.
"""

from __future__ import annotations

import math
from collections.abc import Callable
from dataclasses import dataclass, field

import numpy as np
from numpy.typing import ArrayLike

from ..errors import InputError, bounded_positive, positive_finite, positive_int
from ..mixture import RATIO_RANGE, Mixture
from .field import rational
from .solve import exact_series, float_series

__all__ = ["LeadingCoefficients", "SeriesExpansion", "SeriesPoint", "leading", "expand", "evaluate", "pade",
           "accuracy_map", "radius", "at_alpha"]

MAX_ORDER = 12
ARITHMETICS = ("auto", "exact", "float")
# auto: exact arithmetic while it stays small (low orders, ratios with few
# digits), otherwise floating point at `digits` digits with a measured number
# of correct digits. The exact rationals grow with the order and with the
# digits of the inputs (benchmarks/bench_series.py times them).
_EXACT_MAX_ORDER = 4
_EXACT_MAX_BITS = 40
# Beyond this order exact arithmetic is not run without asking (order 8 of
# mu = 10 takes seconds, order 12 of a mixture of many-digit ratios hours).
_EXACT_LONG_ORDER = 8


@dataclass(frozen=True)
class LeadingCoefficients:
    alpha_0: float
    gamma_0: float
    a_0: float
    P1_xy: tuple[float, float]
    P2_yy: tuple[float, float]
    P2_xx: tuple[float, float]


def leading(mass_ratio: float, concentration_ratio: float, size_ratio: float) -> LeadingCoefficients:
    """The general closed forms (generated code), for any positive ratios."""
    from .. import _series
    mu = positive_finite("mass_ratio", mass_ratio)
    delta = positive_finite("concentration_ratio", concentration_ratio)
    w = positive_finite("size_ratio", size_ratio)
    v = _series.leading_coefficients(mu, delta / (1 + delta), 2 * w / (1 + w), 2 / (1 + w))
    a0, g0, a_0, p1, p2, y1, y2, x1, x2 = (float(x) for x in v)
    return LeadingCoefficients(a0, g0, a_0, (p1, p2), (y1, y2), (x1, x2))


@dataclass
class SeriesExpansion:
    """Coefficients per order k = 0..order (floats), exact ones in `exact`
    when requested (elements of granf.series.field.RadicalField: str() prints
    them, .to_sympy() converts them). arithmetic: "exact" or "float";
    correct_digits: significant digits every coefficient is known to (inf
    for exact arithmetic)."""

    mass_ratio: float
    concentration_ratio: float
    size_ratio: float
    order: int
    alpha: np.ndarray                 # (K+1,)
    gamma: np.ndarray
    P_xy: np.ndarray                  # (2, K+1)
    P_yy: np.ndarray
    P_xx: np.ndarray
    dissipation: dict = field(default_factory=dict, repr=False)   # re-expansion in 1 - alpha^2
    exact: dict | None = field(default=None, repr=False)
    arithmetic: str = "exact"
    correct_digits: float = math.inf

    @property
    def a0(self) -> float:
        return 1.0 / math.sqrt(-2.0 * self.alpha[0])

    def exact_as_sympy(self) -> dict:
        """The exact coefficients (`exact`) as SymPy expressions, in the same
        layout; imports SymPy, for the user who asks."""
        if self.exact is None:
            raise InputError("no exact coefficients: expand(..., exact=True)")
        return {k: [x.to_sympy() for x in v] if k in ("alpha", "gamma") else [[x.to_sympy() for x in per] for per in v]
                for k, v in self.exact.items()}

    def as_dict(self, exact: bool = False) -> dict:
        out: dict[str, object] = {"mixture": {"mass_ratio": self.mass_ratio, "concentration_ratio": self.concentration_ratio,
                           "size_ratio": self.size_ratio},
               "order": self.order, "arithmetic": self.arithmetic,
               "correct_digits": None if math.isinf(self.correct_digits) else round(self.correct_digits, 1),
               "a0": self.a0, "alpha0": float(self.alpha[0]), "gamma0": float(self.gamma[0]),
               }
        orders = []
        for k in range(self.order + 1):
            entry = {"k": k, "alpha": float(self.alpha[k]), "gamma": float(self.gamma[k]),
                     "species": [{"P_xy": float(self.P_xy[i, k]), "P_yy": float(self.P_yy[i, k]),
                                  "P_xx": float(self.P_xx[i, k])} for i in range(2)]}
            if exact and self.exact is not None:
                ex = self.exact
                entry["exact"] = {"alpha": str(ex["alpha"][k]), "gamma": str(ex["gamma"][k]),
                                  "species": [{q: str(ex[q][i][k]) for q in ("P_xy", "P_yy", "P_xx")}
                                              for i in range(2)]}
            orders.append(entry)
        out["orders"] = orders
        if self.dissipation:
            out["in_dissipation"] = {k: np.asarray(v).tolist() for k, v in self.dissipation.items()}
            r = radius(self)
            out["radius_in_dissipation"] = r if math.isfinite(r) else None
        return out


def _bits(x) -> int:
    f = rational(x)
    return f.numerator.bit_length() + f.denominator.bit_length()


def _exact_watch(order: int):
    """A watch for solve_series: after each order, the remaining ones'
    time extrapolated from the last two (each order costs at least 1.5
    times the one before: the rationals grow); past the budget, refused."""
    import time
    from ..limits import human_seconds, long_seconds
    start = time.perf_counter()
    marks: list[float] = []

    def watch(k: int, n: int) -> None:
        marks.append(time.perf_counter())
        if len(marks) < 2 or k >= n:
            return
        last = marks[-1] - marks[-2]
        growth = max(1.5, last / max(marks[-2] - (marks[-3] if len(marks) > 2 else start), 1e-9))
        remaining = sum(last * growth ** j for j in range(1, n - k + 1))
        elapsed = marks[-1] - start
        if elapsed + remaining > long_seconds():
            raise InputError.about(f"{{0}} {order} in exact arithmetic ({{1}} exact) is predicted to take {human_seconds(elapsed + remaining)} "
                             f"(orders 0..{k - 1} took {human_seconds(elapsed)}), beyond the "
                                   f"{human_seconds(long_seconds())} granf runs without asking: give {{2}}, or "
                                   "{1} float (its correct digits measured)", "order", "arithmetic", "allow_long")
    return watch


def expand(mass_ratio: float | Mixture, concentration_ratio: float | None = None, size_ratio: float | None = None,
           order: int = 4, exact: bool = False, arithmetic: str = "auto", digits: int = 50,
           allow_long: bool = True) -> SeriesExpansion:
    """Orders 0..order for a Mixture (expand(m, order=6): its mass,
    concentration and size ratios; the coefficients do not depend on alpha)
    or for the three ratios. Decimal inputs are read as the rationals they spell
    (0.1 is 1/10). arithmetic: "exact" (the number field, exact coefficients),
    "float" (`digits` significant digits, the correct ones measured), or
    "auto": exact while it stays cheap (order <= 4 and ratios of at most 40
    bits in all), floating point otherwise, so any order up to 12 takes
    about a second. exact=True also returns the exact expressions (and
    needs exact arithmetic). allow_long=False (the CLI's default): exact
    arithmetic predicted, from the orders done so far, to run past the
    budget of granf.limits is stopped with InputError saying so."""
    if isinstance(mass_ratio, Mixture):
        mixture = mass_ratio
        if concentration_ratio is not None or size_ratio is not None:
            raise InputError("expand(mixture, ...): the ratios come from the mixture; give no others")
        mass_ratio, concentration_ratio, size_ratio = (mixture.mass_ratio, mixture.concentration_ratio,
                                                       mixture.size_ratio)
    if concentration_ratio is None or size_ratio is None:
        raise InputError("expand: give a Mixture, or mass_ratio, concentration_ratio and size_ratio")
    mu = bounded_positive("mass_ratio", mass_ratio, RATIO_RANGE)
    delta = bounded_positive("concentration_ratio", concentration_ratio, RATIO_RANGE)
    w = bounded_positive("size_ratio", size_ratio, RATIO_RANGE)
    order = positive_int("order", order, minimum=0, maximum=MAX_ORDER)
    digits = positive_int("digits", digits, minimum=20, maximum=1000)
    if arithmetic not in ARITHMETICS:
        raise InputError.about(f"{{0}} must be one of {', '.join(ARITHMETICS)}, got {arithmetic!r}", "arithmetic")
    if exact and arithmetic == "float":
        raise InputError.about("{0} must be 'exact' or 'auto' for exact coefficients, got 'float'", "arithmetic")
    if arithmetic == "auto":
        small = order <= _EXACT_MAX_ORDER and sum(_bits(v) for v in (mass_ratio, concentration_ratio, size_ratio)) \
            <= _EXACT_MAX_BITS
        arithmetic = "exact" if (small or exact) else "float"
    if arithmetic == "exact":
        bits = sum(_bits(v) for v in (mass_ratio, concentration_ratio, size_ratio))
        if not allow_long and (order > _EXACT_LONG_ORDER or (order > _EXACT_MAX_ORDER and bits > _EXACT_MAX_BITS)):
            raise InputError.about(f"{{0}} {order} in exact arithmetic ({{1}} exact) with ratios of {bits} bits can take minutes to "
                                   "hours (the rationals grow without bound: order 12 of mu = 1e-3, delta = 1e-6, "
                                   "w = 0.1 runs past 25 minutes); give {2}, or {1} float (its correct "
                                   "digits measured)", "order", "arithmetic", "allow_long")
        sol = exact_series(mass_ratio, concentration_ratio, size_ratio, order,
                           watch=None if allow_long else _exact_watch(order))
        correct = math.inf
    else:
        sol, correct = float_series(mass_ratio, concentration_ratio, size_ratio, order, digits=digits)
    to_f = sol.dom.to_float
    diss = sol.in_dissipation()
    dissipation = {"a_star_squared": [to_f(x) for x in diss["a_star_squared"]],
                   "gamma": [to_f(x) for x in diss["gamma"]],
                   "P_yy": [[to_f(x) for x in s] for s in diss["P_yy"]],
                   "P_xx": [[to_f(x) for x in s] for s in diss["P_xx"]],
                   "P_xy_over_a0": [[to_f(x) for x in s] for s in diss["P_xy"]]}
    out = SeriesExpansion(
        mu, delta, w, order,
        alpha=np.array([to_f(x) for x in sol.alpha]), gamma=np.array([to_f(x) for x in sol.gamma]),
        P_xy=np.array([[to_f(x) for x in s] for s in sol.P_xy]),
        P_yy=np.array([[to_f(x) for x in s] for s in sol.P_yy]),
        P_xx=np.array([[to_f(x) for x in s] for s in sol.P_xx]),
        dissipation=dissipation, exact=sol.coefficients() if exact else None, arithmetic=arithmetic,
        correct_digits=correct)
    values = np.concatenate([out.alpha, out.gamma, out.P_xy.ravel(), out.P_yy.ravel(), out.P_xx.ravel()])
    if not np.all(np.isfinite(values)):
        raise InputError("the series coefficients of this mixture overflow double precision at this order; "
                         "lower --order")
    return out


def evaluate(s: SeriesExpansion, a_star: ArrayLike, terms: int | None = None) -> dict[str, np.ndarray]:
    """The truncated series at reduced shear rates a_star, keeping orders
    0..terms-1 (all by default)."""
    a = np.asarray(a_star, dtype=float)
    K = s.order + 1 if terms is None else terms
    eps = a**2
    powers = np.stack([eps ** (k + 1) for k in range(K)])          # (K, ...)
    odd = np.stack([a ** (2 * k + 1) for k in range(K)])

    def dot(c, p):
        return np.tensordot(c[:K], p, axes=(0, 0))

    return {"alpha": 1 + dot(s.alpha, powers), "gamma": 1 + dot(s.gamma, powers),
            "P_xy": np.stack([dot(s.P_xy[i], odd) for i in range(2)]),
            "P_yy": np.stack([1 + dot(s.P_yy[i], powers) for i in range(2)]),
            "P_xx": np.stack([1 + dot(s.P_xx[i], powers) for i in range(2)])}


def pade(coefficients: ArrayLike, numerator: int, denominator: int) -> Callable[[ArrayLike], np.ndarray]:
    """Pade approximant [numerator/denominator] in eps = a*^2 of
    1 + sum_k c_k eps^(k+1); returns a callable of eps."""
    from scipy.interpolate import pade as _pade
    c = np.concatenate([[1.0], np.asarray(coefficients, dtype=float)])
    if numerator + denominator + 1 > len(c):
        raise InputError(f"Pade [{numerator}/{denominator}] needs {numerator + denominator} orders, "
                         f"the series has {len(c) - 1}")
    p, q = _pade(c, denominator, numerator)
    return lambda eps: p(eps) / q(eps)


def radius(s: SeriesExpansion, terms: int | None = None) -> float:
    """The estimated radius of convergence in e = 1 - alpha^2 of the series
    re-expanded in the dissipation: the ratio test |c_(n-1) / c_n| on the
    last two coefficients kept, the smallest over gamma, a*^2 and every
    P_i (D'Alembert; with orders 0..10 of mu = 10 the ratios settle at
    0.30, alpha = 0.84, for all of them). inf with fewer than two terms,
    where there is nothing to test."""
    d = s.dissipation
    n = len(d["gamma"]) if terms is None else terms
    if n < 2:
        return math.inf
    lists = [d["gamma"], d["a_star_squared"], *d["P_yy"], *d["P_xx"], *d["P_xy_over_a0"]]
    ratios = [abs(c[n - 2] / c[n - 1]) for c in lists if c[n - 1] != 0]
    return min(ratios, default=math.inf)


@dataclass(frozen=True)
class SeriesPoint:
    """The series at one alpha: values (the vocabulary's names, species i
    as species<i>.<field>), or problem saying why there are none (beyond
    the radius of convergence, a Pade pole, an unrealizable state)."""

    alpha: float
    values: dict[str, float]
    problem: str | None = None


def at_alpha(s: SeriesExpansion, alpha: float, x1: float, *, terms: int | None = None,
             pade: bool = False) -> SeriesPoint:
    """Every quantity the series gives at a common restitution coefficient
    alpha, keeping `terms` coefficients (1..order+1, default all) of each
    series in e = 1 - alpha^2: gamma, T_i/T, a*, T*, the total and partial
    P (P_zz = P_yy at every order), and the cooling rates from the steady
    balances (2.19) and (2.28), exact wherever the series is. pade: gamma and
    the diagonal P_i as their [L/M] Pade approximants in e (L + M = terms -
    1), which may be used beyond the radius up to their first pole.

    Nothing is returned beyond the estimated radius (truncated series), past
    a pole of a Pade approximant, or where the state is not realizable
    (a*^2, T_i or a diagonal P not positive, or P_xy^2 > P_xx P_yy); problem
    says which."""
    d = s.dissipation
    K = len(d["gamma"]) if terms is None else positive_int("terms", terms, maximum=len(d["gamma"]))
    e = 1.0 - alpha * alpha
    x = (x1, 1.0 - x1)
    use_pade = pade and K >= 3
    r = radius(s, K)
    if not use_pade and e >= r:
        return SeriesPoint(alpha, {}, f"beyond the series' estimated radius of convergence, 1 - alpha^2 < {r:.3g} "
                                      f"(alpha > {math.sqrt(max(0.0, 1 - r)):.3g})")

    def one_plus(coeffs):
        c = list(coeffs[:K - 1]) if use_pade else list(coeffs[:K])
        if use_pade:
            from scipy.interpolate import pade as scipy_pade
            L = (K - 1) // 2
            p, q = scipy_pade([1.0, *c], K - 1 - L, L)
            if any(0 < z.real <= e and abs(z.imag) < 1e-12 for z in np.atleast_1d(q.roots)):
                raise ArithmeticError("a pole of the Pade approximant lies between alpha = 1 and here")
            return float(p(e) / q(e))
        return 1.0 + sum(ci * e ** (j + 1) for j, ci in enumerate(c))

    try:
        a2 = sum(c * e ** (k + 1) for k, c in enumerate(d["a_star_squared"][:K]))
        v = {"gamma": one_plus(d["gamma"])}
        for i in range(2):
            v[f"species{i + 1}.P_yy"] = one_plus(d["P_yy"][i])
            v[f"species{i + 1}.P_xx"] = one_plus(d["P_xx"][i])
    except ArithmeticError as exc:
        return SeriesPoint(alpha, {}, str(exc))
    if not (a2 > 0 and v["gamma"] > 0):
        return SeriesPoint(alpha, {}, "not realizable: a*^2 or T1/T2 is not positive")
    v.update(a_star=math.sqrt(a2), T_star=1.0 / a2)
    for i in range(2):
        v[f"species{i + 1}.P_zz"] = v[f"species{i + 1}.P_yy"]
        v[f"species{i + 1}.P_xy"] = s.a0 * sum(c * e ** (k + 0.5) for k, c in enumerate(d["P_xy_over_a0"][i][:K]))
    for comp in ("P_xx", "P_yy", "P_zz", "P_xy"):
        v[comp] = x[0] * v[f"species1.{comp}"] + x[1] * v[f"species2.{comp}"]
    for i in (1, 2):
        if not (v[f"species{i}.P_xx"] > 0 and v[f"species{i}.P_yy"] > 0
                and v[f"species{i}.P_xy"] ** 2 < v[f"species{i}.P_xx"] * v[f"species{i}.P_yy"]):
            return SeriesPoint(alpha, {}, f"not realizable: P_{i}* of the series is not a pressure tensor here")
    # a* P_i,xy* + (3/2) gamma_i zeta_i* = 0 (2.19), gamma_i = T_i/T; their sum is (2.28)
    T_over_T = (v["gamma"] / (x[0] * v["gamma"] + x[1]), 1.0 / (x[0] * v["gamma"] + x[1]))
    for i in (1, 2):
        v[f"species{i}.T_over_T"] = T_over_T[i - 1]
        v[f"species{i}.zeta"] = v[f"zeta_{i}"] = -2.0 / 3.0 * v["a_star"] * v[f"species{i}.P_xy"] / T_over_T[i - 1]
    v["zeta_star"] = -2.0 / 3.0 * v["a_star"] * v["P_xy"]
    return SeriesPoint(alpha, v)


def accuracy_map(mass_ratio: float, concentration_ratio: float, size_ratio: float, alphas: ArrayLike, order: int = 4,
                 pade_orders: tuple[int, int] = (2, 2)) -> dict:
    """Relative errors of gamma from the truncated series (1..order+1 terms)
    and from a Pade approximant, against the numeric two-temperature solver,
    over common restitution coefficients `alphas`: how far from the elastic
    limit each is useful."""
    from .. import theory
    s = expand(mass_ratio, concentration_ratio, size_ratio, order)
    m = Mixture.common_alpha(mass_ratio, concentration_ratio, size_ratio, 0.5)
    curve = theory.solve_curve(m, np.asarray(alphas, dtype=float))
    a = np.array([s.a_star for s in curve])
    exact_gamma = np.array([s.gamma for s in curve])
    truncated = {terms: np.abs(evaluate(s, a, terms)["gamma"] / exact_gamma - 1) for terms in range(1, order + 2)}
    out: dict[str, object] = {"alpha": np.asarray(alphas, dtype=float), "a_star": a, "gamma": exact_gamma,
                              "truncated": truncated}
    L, Mq = pade_orders
    out["pade"] = np.abs(pade(s.gamma, L, Mq)(a**2) / exact_gamma - 1)
    out["pade_orders"] = pade_orders
    return out
