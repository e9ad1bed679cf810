"""The next-order trial functions of theory/closures.py's VARIANTS (measured
by research/closure_next_order.py, never generated) mean what they say:

* cubic-a2 expands the anisotropic Gaussian to third order in C, so its
  sixth moments, cubic polynomials in the covariance (I + C)/(2 theta) by
  Isserlis' theorem, come out exactly; the second-order function of
  quadratic-a2 misses their C^3 part;
* quadratic-a2-metric puts S2 in the Gaussian's own metric, which leaves
  the second moments (I + C)/(2 theta) untouched;
* quadratic-a2-b's tensor b is the traceless fourth moment and nothing else,
  and the rank-3 hemisphere integrals its <V^2 V V> balance needs agree with
  a quadrature about a direction off every axis and add up, over the trace,
  to the <V^4> balance's.

The Maxwellian average here is written out again ((e - 1)!! / (2 theta)^(e/2)
per component), not taken from the derivation.
"""

from __future__ import annotations

import itertools

import pytest

sp = pytest.importorskip("sympy")

from theory import closures as c            # noqa: E402
from theory.sonine import theta_i           # noqa: E402
from variants import closure_named          # noqa: E402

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
    phi = c.trial_deviation(theta_i, C, sp.Integer(0), V, closure_named(name))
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
    m = c.moments_of_trial(closure_named("quadratic-a2-metric"))
    for (a, b), want in zip(itertools.product(range(3), repeat=2), (sp.eye(3) + C).reshape(9, 1)):
        key = {(0, 0): "xx", (1, 1): "yy", (2, 2): "zz", (0, 1): "xy"}.get((a, b))
        if key is not None:
            assert sp.simplify(m["M_" + key] - want / (2 * theta_i)) == 0
    # and its <V^2 V_x V_y> gains the a2 C_xy term the plain S2 lacks
    plain, metric = c.moments_of_trial(closure_named("quadratic-a2"))["V2VxVy"], m["V2VxVy"]
    assert sp.diff(plain, c.A2_I) == 0 and sp.simplify(sp.diff(metric, c.A2_I) - 7 * CXY / (4 * theta_i**2)) == 0


# --- quadratic-a2-b: the traceless fourth-moment tensor b and the <V^2 V V> balance ---

BXX, BYY, BXY = sp.symbols("b_xx b_yy b_xy", real=True)
B = sp.Matrix([[BXX, BXY, 0], [BXY, BYY, 0], [0, 0, -BXX - BYY]])


def test_b_is_the_traceless_fourth_moment_and_leaves_the_lower_moments():
    """b:psi adds 7 b/(4 theta^2) to <V^2 V V> and nothing to <V V> or <V^4>."""
    phi = c.trial_deviation(theta_i, sp.zeros(3), sp.Integer(0), V, closure_named("quadratic-a2-b"), B)
    phi = phi.subs({sp.Symbol(n, positive=True): 1 for n in ("epsilon_C", "epsilon_a", "epsilon_b")})
    w2 = (V.T * V)[0]
    for a, b in itertools.product(range(3), repeat=2):
        assert maxwell_average(phi * V[a] * V[b]) == 0
        assert sp.simplify(maxwell_average(phi * w2 * V[a] * V[b]) - 7 * B[a, b] / (4 * theta_i**2)) == 0
    assert maxwell_average(phi * w2**2) == 0


def _hemisphere(f, g):
    """int ds Theta(s.g) f(s) by quadrature, in the frame whose pole is the unit vector g."""
    import numpy as np
    from scipy.integrate import dblquad
    g = np.asarray(g, float)
    e1 = np.cross(g, [1.0, 0.0, 0.0] if abs(g[0]) < 0.9 else [0.0, 1.0, 0.0])
    e1 /= np.linalg.norm(e1)
    e2 = np.cross(g, e1)

    def integrand(ph, th):
        s = np.sin(th) * np.cos(ph) * e1 + np.sin(th) * np.sin(ph) * e2 + np.cos(th) * g
        return f(s) * np.sin(th)
    return dblquad(integrand, 0, np.pi / 2, 0, 2 * np.pi, epsabs=1e-13, epsrel=1e-12)[0]


@pytest.mark.parametrize("p", [1, 2, 3])
def test_rank_three_angular_integrals_against_quadrature(p):
    """The rank-3 hemisphere moments the <V^2 V V> balance needs, assembled by
    angular_integral for a direction off every axis, against a quadrature
    over the hemisphere about that direction."""
    from theory import sonine
    t, s = sp.Symbol("t", real=True), sp.symbols("s1:4", real=True)
    g = (0.36, -0.48, 0.8)
    r = 1.7
    point = {sonine.r: r, **{x: r * gk for x, gk in zip(sonine.X, g)}}
    for idx in [(0, 0, 2), (0, 1, 2), (2, 2, 2), (1, 1, 0), (0, 0, 0)]:
        expr = t**p * s[idx[0]] * s[idx[1]] * s[idx[2]]
        got = float(sonine.angular_integral(expr, t, s).subs(point))
        want = r**p * _hemisphere(lambda v: (v @ g) ** p * v[idx[0]] * v[idx[1]] * v[idx[2]], g)
        assert got == pytest.approx(want, rel=1e-9, abs=1e-12)


@pytest.mark.parametrize("same_species", [True, False])
def test_the_trace_of_the_b_balance_is_the_v4_balance(same_species):
    """sum_k h_kk for h = V^2 V_k V_l is h = V^4: the rank-3 angular integrals
    of the B keys must add up to V4's, which needs no rank 3."""
    from theory import sonine
    ang = c._angular(same_species, True)
    on_shell = {sonine.r: sp.sqrt(sum(x**2 for x in sonine.X))}   # r = |g|, which the results keep apart
    assert sp.expand((ang["B_xx"] + ang["B_yy"] + ang["B_zz"] - ang["V4"]).subs(on_shell)) == 0


def test_s3_is_the_sixth_cumulant_and_leaves_the_lower_moments():
    """a3 S3 adds -(105/8) a3 / theta^3 to <V^6> (the convention <V^6> ~ 1 + 3 a2 - a3)
    and nothing to <V V> or <V^4>."""
    a3 = sp.Symbol("a3", real=True)
    phi = c.trial_deviation(theta_i, sp.zeros(3), sp.Integer(0), V, closure_named("quadratic-a2-a3"), a3=a3)
    phi = phi.subs({sp.Symbol(n, positive=True): 1 for n in ("epsilon_C", "epsilon_a", "epsilon_3")})
    w2 = (V.T * V)[0]
    for a, b in itertools.product(range(3), repeat=2):
        assert maxwell_average(phi * V[a] * V[b]) == 0
    assert maxwell_average(phi * w2**2) == 0
    assert sp.simplify(maxwell_average(phi * w2**3) + sp.Rational(105, 8) * a3 / theta_i**3) == 0


@pytest.mark.parametrize("same_species", [True, False])
def test_the_v6_angular_integral_against_quadrature(same_species):
    """The hemisphere integral of t [V1''^6 - V1^6] the <V^6> balance of the a3
    variants needs (rank 3 in s), at a V1 and g off every axis, against a
    quadrature of the collision rule (a3) itself."""
    import numpy as np

    from theory import sonine
    mu, al = (0.5 if same_species else 0.3), 0.7
    ang = c._angular(same_species, False, True)["V6"]
    g, r, v1 = np.array([0.36, -0.48, 0.8]), 1.7, np.array([0.4, 1.1, -0.6])
    point = {sonine.r: r, sonine.alpha: al, sonine.mu_ji: mu, **{x: r * gk for x, gk in zip(sonine.X, g)},
             **dict(zip(sonine.V1_SYMBOLS, v1))}
    got = float(ang.subs(point))

    def h(s):
        t = r * (s @ g)
        vpp = v1 - mu * (1 + al) * t * s
        return t * ((vpp @ vpp) ** 3 - (v1 @ v1) ** 3)
    assert got == pytest.approx(_hemisphere(h, g), rel=1e-9)
