"""The next-order trial functions of theory/closures.py's VARIANTS (measured
by benchmarks/closure_next_order.py, never generated) mean what they say:

* cubic-a2 expands the anisotropic Gaussian to third order in C, so its
  sixth moments, cubic polynomials in the covariance (I + C)/(2 theta) by
  Isserlis' theorem, come out exactly; the second-order function of
  quadratic-a2 misses their C^3 part;
* quadratic-a2-metric puts S2 in the Gaussian's own metric, which leaves
  the second moments (I + C)/(2 theta) untouched.

The Maxwellian average here is written out again ((e - 1)!! / (2 theta)^(e/2)
per component), not taken from the derivation.
"""

from __future__ import annotations

import itertools

import pytest

sp = pytest.importorskip("sympy")

from theory import closures as c            # noqa: E402
from theory.sonine import theta_i           # noqa: E402

V = sp.Matrix(sp.symbols("v_x v_y v_z", real=True))
CXX, CYY, CXY = sp.symbols("ci_xx ci_yy ci_xy", real=True)
C = sp.Matrix([[CXX, CXY, 0], [CXY, CYY, 0], [0, 0, -CXX - CYY]])


def maxwell_average(expr):
    out = sp.Integer(0)
    for ex, coeff in sp.Poly(sp.expand(expr), *V).terms():
        if any(e % 2 for e in ex):
            continue
        term = coeff
        for e in ex:
            term *= sp.factorial2(e - 1) / (2 * theta_i) ** sp.Rational(e, 2)
        out += term
    return sp.expand(out)


def trial_average(name, h):
    phi = c.trial_deviation(theta_i, C, sp.Integer(0), V, c.closure_named(name))
    eps = {sp.Symbol("epsilon_C", positive=True): 1, sp.Symbol("epsilon_a", positive=True): 1}
    return maxwell_average((h * (1 + phi)).subs(eps))  # a2 = 0: the Gaussian part alone


def isserlis(indices):
    """<V_i1 ... V_i6> of the Gaussian of covariance (I + C)/(2 theta): the sum over pairings."""
    sigma = (sp.eye(3) + C) / (2 * theta_i)

    def pairings(items):
        if not items:
            yield []
            return
        first, rest = items[0], items[1:]
        for k in range(len(rest)):
            for p in pairings(rest[:k] + rest[k + 1:]):
                yield [(first, rest[k])] + p
    return sp.expand(sum(sp.Mul(*[sigma[a, b] for a, b in p]) for p in pairings(list(indices))))


SIXTH = [(0,) * 6, (0, 0, 0, 1, 1, 1), (0, 0, 1, 1, 2, 2), (0, 0, 0, 0, 1, 1), (2,) * 6]


@pytest.mark.parametrize("indices", SIXTH)
def test_the_cubic_trial_function_has_the_gaussians_sixth_moments(indices):
    h = sp.Mul(*[V[i] for i in indices])
    assert sp.simplify(trial_average("cubic-a2", h) - isserlis(indices)) == 0
    # the second-order function misses the C^3 part, so the check sees the third order
    miss = sp.expand(trial_average("quadratic-a2", h) - isserlis(indices))
    assert miss != 0 and all(sum(m) == 3 for m in sp.Poly(miss, CXX, CYY, CXY).monoms())


def test_s2_in_the_gaussians_metric_keeps_the_second_moments():
    m = c.moments_of_trial("quadratic-a2-metric")
    for (a, b), want in zip(itertools.product(range(3), repeat=2), (sp.eye(3) + C).reshape(9, 1)):
        key = {(0, 0): "xx", (1, 1): "yy", (2, 2): "zz", (0, 1): "xy"}.get((a, b))
        if key is not None:
            assert sp.simplify(m["M_" + key] - want / (2 * theta_i)) == 0
    # and its <V^2 V_x V_y> gains the a2 C_xy term the plain S2 lacks
    plain, metric = c.moments_of_trial("quadratic-a2")["V2VxVy"], m["V2VxVy"]
    assert sp.diff(plain, c.A2_I) == 0 and sp.simplify(sp.diff(metric, c.A2_I) - 7 * CXY / (4 * theta_i**2)) == 0
