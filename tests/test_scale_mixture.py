"""The scale-mixture-a2 closure (granf/theory/scale_mixture.py) against its
equations solved at 50 digits, and the limits it must reach.

The reference re-implements the closure from its definition, sharing with
granf only the derived integrands of (G1) (theory/gaussian_pairs.py, which
tests/test_gaussian_pairs.py checks against an independent quadrature):
the populations from the inverse-gamma law's moments and its orthogonal
polynomial (not hot_share's closed form), the tilted covariance (G2) by
mpmath's matrix inverse (not the block formulas), the u-integral by a
48-point Gauss-Legendre rule (mpmath's; ~1e-38), and the balances (Q1, Q2)
assembled here.
"""

from __future__ import annotations

import math

import mpmath
import numpy as np
import pytest
import sympy as sp

from granf.mixture import Mixture
from granf.theory import closures as C
from granf.theory import scale_mixture as sm
from granf.theory.equations import Lane

NAME = "scale-mixture-a2"
DIGITS = 50


@pytest.fixture(scope="module")
def integrands():
    """The derived E_u[P] of (G1), lambdified for mpmath (pi an argument, so
    that it is one mpf, not mpmath's lazy constant in every term)."""
    from theory import gaussian_pairs as gp
    PI = sp.Symbol("PI", positive=True)
    args = [gp.LAMBDA[a, b] for a, b in gp.LAMBDA_ENTRIES] + [gp.K, PI]
    d = gp.tilted_integrands()
    exprs = [sp.horner(sp.Poly(d[k].subs(sp.pi, PI), gp.K).as_expr(), wrt=gp.K) for k in gp.KEYS]
    return sp.lambdify(args, exprs, "mpmath", cse=True), gp.LAMBDA_ENTRIES


def _gauss_legendre(degree=5):
    """mpmath's Gauss-Legendre rule (3 2^(degree - 1) points: 48; the error
    falls ~40-fold per two nodes, so 1e-11 at 14 becomes ~1e-38) on [0, pi/2]."""
    from mpmath.calculus.quadrature import GaussLegendre
    rule = GaussLegendre(mpmath.mp).calc_nodes(degree, mpmath.mp.prec)
    return [(x + 1) * mpmath.pi / 4 for x, _ in rule], [w * mpmath.pi / 4 for _, w in rule]


def _two_point_rule(a2):
    """The inverse-gamma law with mean 1, variance a2: its moments
    m_k = prod_j (A - 1)/(A - j), A = 2 + 1/a2, the roots of its degree-2
    orthogonal polynomial, and the weights that match m_0, m_1."""
    A = 2 + 1 / a2
    m = [mpmath.mpf(1)]
    for k in range(1, 4):
        m.append(m[-1] * (A - 1) / (A - k))
    c = mpmath.lu_solve(mpmath.matrix([[m[0], m[1]], [m[1], m[2]]]), mpmath.matrix([-m[2], -m[3]]))
    disc = mpmath.sqrt(c[1] ** 2 - 4 * c[0])
    x = [(-c[1] + disc) / 2, (-c[1] - disc) / 2]                 # hot, cold
    w_hot = (m[1] - x[1]) / (x[0] - x[1])
    return [(w_hot, x[0]), (1 - w_hot, x[1])]


class Reference:
    """The closure's residuals (the module docstring of scale_mixture) at 50 digits."""

    def __init__(self, mixture, integrands):
        mpmath.mp.dps = DIGITS
        self.m = mixture
        self.f, self.entries = integrands
        self.phi, self.w = _gauss_legendre()
        self.pi = +mpmath.pi
        mp = mpmath.mpf
        self.x = (mp(mixture.x1), mp(mixture.x2))
        self.mu = ((mp(1) / 2, mp(mixture.mu21)), (mp(mixture.mu12), mp(1) / 2))
        self.alpha = ((mp(mixture.alpha_11), mp(mixture.alpha_12)), (mp(mixture.alpha_12), mp(mixture.alpha_22)))
        self.s = ((mp(mixture.sigma11_over_sigma12), mp(1)), (mp(1), mp(mixture.sigma22_over_sigma12)))

    def pair(self, S1, S2, k):
        """I[h] for KEYS of two Gaussians with covariances S1, S2 (3 x 3 lists)."""
        Sg = [[S1[a][b] + S2[a][b] for b in range(3)] for a in range(3)]
        lam = [[(Sg if a >= 3 and b >= 3 else S1)[a % 3][b % 3] for b in range(6)] for a in range(6)]   # cov(V1, g)
        M = [S1[a] for a in range(3)] + [Sg[a] for a in range(3)]          # cov((V1, g), g)
        c = 1 / mpmath.sqrt(2 * (Sg[0][0] + Sg[1][1] + Sg[2][2]) / 3)
        total = [mpmath.mpf(0)] * 5
        for phi, w in zip(self.phi, self.w):
            u2 = 2 * (c * mpmath.tan(phi)) ** 2
            P = mpmath.matrix([[int(a == b) + u2 * Sg[a][b] for b in range(3)] for a in range(3)])
            K = P ** -1
            MK = [[sum(M[a][q] * K[q, b] for q in range(3)) for b in range(3)] for a in range(6)]
            L = {(a, b): lam[a][b] - u2 * sum(MK[a][q] * M[b][q] for q in range(3)) for a, b in self.entries}  # (G2)
            vals = self.f(*[L[e] for e in self.entries], k, self.pi)
            weight = w * c / mpmath.cos(phi) ** 2 / mpmath.sqrt(mpmath.det(P))
            total = [t + weight * v for t, v in zip(total, vals)]
        return [2 / mpmath.sqrt(self.pi) * t for t in total]

    def residuals(self, z):
        m = self.m
        lg, a_star = z[-1], z[-2]
        g2 = 1 / (self.x[1] + self.x[0] * mpmath.exp(lg))
        gam = (mpmath.exp(lg) * g2, g2)
        theta = (1 / (gam[0] * mpmath.mpf(m.mu21)), 1 / (gam[1] * mpmath.mpf(m.mu12)))
        pops = []
        for i in (0, 1):
            cxx, cyy, cxy = z[3 * i:3 * i + 3]
            base = [[1 + cxx, cxy, 0], [cxy, 1 + cyy, 0], [0, 0, 1 - cxx - cyy]]
            pops.append([(w, [[node * v / (2 * theta[i]) for v in row] for row in base])
                         for w, node in _two_point_rule(z[6 + i])])
        out = []
        for i in (0, 1):
            coll = [mpmath.mpf(0)] * 5
            for j in (0, 1):
                k = self.mu[i][j] * (1 + self.alpha[i][j])
                f = self.x[j] * self.s[i][j] ** 2 / mpmath.sqrt(mpmath.pi)
                for wp, Sp in pops[i]:
                    for wq, Sq in pops[j]:
                        coll = [c + f * wp * wq * v for c, v in zip(coll, self.pair(Sp, Sq, k))]
            M = [[sum(w * S[a][b] for w, S in pops[i]) for b in range(3)] for a in range(3)]
            v2vxvy = sum(w * ((S[0][0] + S[1][1] + S[2][2]) * S[0][1] + 2 * (S[0][0] * S[0][1] + S[0][1] * S[1][1]))
                         for w, S in pops[i])                                   # Isserlis, per population
            stream = [2 * M[0][1], 0, 0, M[1][1], 4 * v2vxvy]
            out += [2 * theta[i] * (a_star * stream[q] - coll[q]) for q in range(4)]
            out.append(theta[i] ** 2 * (a_star * stream[4] - coll[4]))
        return out


def _unknowns(state):
    """granf's reported state as the closure's unknowns: the a2 parameter
    from the reported (DSMC-style) fourth cumulant a2 (1 + 4 c.c / 15)."""
    z, a2 = [], []
    for s in state.species:
        cxx, cyy, cxy = s["P_xx"] / s["T_over_T"] - 1, s["P_yy"] / s["T_over_T"] - 1, s["P_xy"] / s["T_over_T"]
        z += [cxx, cyy, cxy]
        a2.append(s["a2"] / (1 + 4 * (cxx * cxx + cxx * cyy + cyy * cyy + cxy * cxy) / 15))
    return np.array(z + a2 + [state.a_star, math.log(state.gamma)])


CASES = {"discussion": Mixture.common_alpha(10.0, 1.0, 1.0, 0.75), "w2": Mixture.common_alpha(1.0, 1.0, 2.0, 0.6),
         "near-elastic": Mixture.common_alpha(1.0, 3.0, 0.5, 1 - 1e-5)}   # sm.NEAR_ELASTIC


@pytest.mark.slow
@pytest.mark.parametrize("case", sorted(CASES))
def test_scale_mixture_equals_a_50_digit_solve_of_its_equations(integrands, case):
    mixture = CASES[case]
    state = C.steady_shear(mixture, NAME)
    z0 = _unknowns(state)
    ref = Reference(mixture, integrands)
    lane = Lane(mixture, *mixture.alphas)
    _, jac = C.closure_of(NAME).jacobian(lane, np.asarray(z0, dtype=float))      # only to steer Newton: the root is the reference's residual's
    z = [mpmath.mpf(float(v)) for v in z0]
    for _ in range(6):            # each step gains the float Jacobian's ~8 digits
        R = ref.residuals(z)
        if max(abs(r) for r in R) < mpmath.mpf(10) ** -30:
            break
        step = np.linalg.solve(jac, -np.array([float(r) for r in R]))
        z = [v + mpmath.mpf(float(s)) for v, s in zip(z, step)]
    else:
        raise AssertionError("the 50-digit Newton did not converge")
    # the reported quantities of the 50-digit root against granf's
    g2 = 1 / (mpmath.mpf(mixture.x2) + mpmath.mpf(mixture.x1) * mpmath.exp(z[-1]))
    gam = (mpmath.exp(z[-1]) * g2, g2)
    want = {"gamma": mpmath.exp(z[-1]), "a_star": z[-2], "T_star": 1 / z[-2] ** 2}
    got = {"gamma": state.gamma, "a_star": state.a_star, "T_star": state.T_star}
    for i, s in enumerate(state.species):
        cxx, cyy, cxy = z[3 * i:3 * i + 3]
        want |= {f"{i}.P_xx": gam[i] * (1 + cxx), f"{i}.P_yy": gam[i] * (1 + cyy),
                 f"{i}.P_zz": gam[i] * (1 - cxx - cyy), f"{i}.P_xy": gam[i] * cxy,
                 f"{i}.a2": z[6 + i] * (1 + 4 * (cxx * cxx + cxx * cyy + cyy * cyy + cxy * cxy) / 15)}
        got |= {f"{i}.{k}": s[k] for k in ("P_xx", "P_yy", "P_zz", "P_xy", "a2")}
    for k, w in want.items():
        # the u-rule's 14 nodes: 1.5e-11 at the map's largest anisotropy. Near elastic the
        # balances are O(1 - alpha) sums of O(1) integrals, 1e-16/(1 - alpha) relative
        # (sm.NEAR_ELASTIC), and a2, O(1 - alpha) itself, has the O(1) moments' absolute error
        small = case == "near-elastic" and k.endswith("a2")
        tol = 2e-15 if small else 1e-10 * abs(float(w))
        assert abs(got[k] - float(w)) <= tol, (k, got[k], float(w))


def test_the_two_point_rule_is_the_inverse_gamma_quadrature_on_both_sides_of_zero():
    """two_point_rule's closed form against the rule built here from the law's
    moments (mpmath, 30 digits): the same shares and nodes for a2 > 0; for
    a2 < 0 a complex-conjugate pair whose moments m_0..m_3 are still the
    law's (real)."""
    mpmath.mp.dps = 30
    for a2 in (0.02, 0.15, 0.3):
        (w, e_hot), (_, e_cold) = [(float(w), float(x - 1)) for w, x in _two_point_rule(mpmath.mpf(a2))]
        got = sm.two_point_rule(a2)
        assert np.allclose(got, (w, e_hot, e_cold), rtol=1e-13, atol=0)
    for a2 in (-0.02, -0.15):
        w, ea, eb = (complex(v) for v in sm.two_point_rule(complex(a2)))
        A = 2 + 1 / a2
        for k in range(4):
            law = math.prod((A - 1) / (A - j) for j in range(1, k + 1))
            rule = w * (1 + ea) ** k + (1 - w) * (1 + eb) ** k
            assert abs(rule - law) < 1e-14 and abs(ea.imag) > 0.05, (a2, k, rule, law)
        assert ea == pytest.approx(eb.conjugate(), rel=1e-15)


def test_the_equations_are_analytic_through_a2_zero():
    """The a2 < 0 continuation joins a2 > 0 smoothly: second differences of
    every residual in a2_1 across 0 are the same at two steps (a wrong branch,
    which flips the third moment's sign, makes them grow like 1/d: tried)."""
    m = Mixture(10, 1, 1, 0.6, 0.7, 0.8)
    lane = Lane(m, *m.alphas)
    z = np.array([0.3, -0.2, -0.25, 0.2, -0.1, -0.2, 0.0, 0.05, 0.5, 0.8])

    def R(a2):
        return sm.residuals(lane, list(np.r_[z[:6], a2, z[7:]]))
    second = [(R(-d) - 2 * R(0.0) + R(d)) / d**2 for d in (1e-2, 2e-3)]
    assert np.max(np.abs(second[0])) > 1
    np.testing.assert_allclose(second[1], second[0], rtol=1e-3, atol=1e-3 * np.max(np.abs(second[0])))


@pytest.mark.parametrize("alpha", [0.75, 0.9, 0.99])
def test_one_species_cooling_a2_agrees_with_van_noije_ernst_to_first_order(alpha):
    """To first order in a2 the scale mixture is the Sonine trial function
    (sum_p w_p f_M(T_p) = f_M [1 + a2 S2] + O(a2^2)), so its cooling a2 is
    van Noije & Ernst's up to O(a2^2): measured, |a2/a2_vNE - 1| = 1.01-1.24
    |a2| at alpha = 0.99-0.75."""
    from granf.theory import sonine_a2
    state = C.cooling_state(Mixture.common_alpha(1.0, 1.0, 1.0, alpha), NAME)
    vne = sonine_a2(alpha)
    for s in state.species:
        assert 0.5 * abs(vne) < abs(s["a2"] / vne - 1) < 1.5 * abs(vne)    # second order: not the linear theory
    assert state.species[0]["zeta"] == pytest.approx(state.species[1]["zeta"], rel=1e-13)


def test_mixture_cooling_state_balances_and_differs_from_linear_at_second_order():
    m = Mixture.common_alpha(10.0, 1.0, 1.0, 0.75)
    state, linear = C.cooling_state(m, NAME), C.cooling_state(m, "quadratic-a2")
    lane = Lane(m, *m.alphas)
    a1, a2 = (s["a2"] for s in state.species)
    z1, z2, r1, r2 = sm.cooling_balances(lane, math.log(state.gamma), a1, a2)
    assert z1 == pytest.approx(z2, rel=1e-12) and max(abs(r1), abs(r2)) < 1e-13
    assert a1 > 0 > a2
    for s, t in zip(state.species, linear.species):
        assert 0 < abs(s["a2"] / t["a2"] - 1) < 0.05


def test_refused_near_elastic_and_the_reported_a2_is_the_measured_cumulant():
    from granf.errors import InputError
    with pytest.raises(InputError, match="not evaluated within"):
        C.steady_shear(Mixture.common_alpha(10.0, 1.0, 1.0, 1 - 1e-6), NAME)
    curve = C.shear_curve(Mixture.common_alpha(10.0, 1.0, 1.0, 0.7), np.array([0.7, 1 - 1e-6]), closure=NAME)
    assert curve[0] is not None and curve[0].method == NAME and curve[1] is None
    # a2 as DSMC measures it: <V^4>/(15 s^2) - 1 - 2 tr(C.C)/15 of the populations' Gaussians
    state = C.steady_shear(Mixture.common_alpha(1.0, 1.0, 2.0, 0.6), NAME)
    z = _unknowns(state)
    for i, s in enumerate(state.species):
        cxx, cyy, cxy = z[3 * i:3 * i + 3]
        Cm = np.array([[cxx, cxy, 0], [cxy, cyy, 0], [0, 0, -cxx - cyy]])
        w, ea, eb = sm.two_point_rule(z[6 + i])
        S = [(p, (1 + e) * (np.eye(3) + Cm) / 2) for p, e in ((w, ea), (1 - w, eb))]      # theta = 1
        v4 = sum(p * (np.trace(M) ** 2 + 2 * np.sum(M * M)) for p, M in S)
        s2 = sum(p * np.trace(M) for p, M in S) / 3
        assert s["a2"] == pytest.approx(v4 / (15 * s2**2) - 1 - 2 * np.sum(Cm * Cm) / 15, rel=1e-12)


@pytest.mark.parametrize("curve", [False, True])
def test_the_compiled_residuals_are_numpys(curve):
    """residuals' compiled path (every a2 >= 0; fortran/granf_gaussian_pairs.f90)
    against its NumPy one at random unknowns: one mixture, and a curve's
    alphas along the last axis of a 2-d batch (as the curve's Newton has them)."""
    rng = np.random.default_rng(5)
    shape = (3, 7)
    z = [rng.uniform(-0.4, 0.6, shape), rng.uniform(-0.3, 0.2, shape), rng.uniform(-0.6, 0.0, shape),
         rng.uniform(-0.4, 0.6, shape), rng.uniform(-0.3, 0.2, shape), rng.uniform(-0.6, 0.0, shape),
         rng.uniform(0, 0.4, shape), rng.uniform(0, 0.4, shape), rng.uniform(0.2, 1.5, shape),
         rng.uniform(-2, 2, shape)]
    m = Mixture(4.0, 0.5, 2.0, 0.7, 0.8, 0.9)
    alphas = np.linspace(0.5, 0.95, shape[-1])
    lane = Lane(m, alphas, alphas[::-1], 0.6 + 0 * alphas) if curve else Lane(m, *m.alphas)
    want = sm.residuals(lane, z, compiled=False)
    got = sm.residuals(lane, z)
    assert got.shape == want.shape == (10,) + shape
    assert np.max(np.abs(got - want)) < 1e-14 * np.max(np.abs(want))
    # a float and arrays mixed broadcast as in NumPy
    z[8] = 0.7
    assert np.max(np.abs(sm.residuals(lane, z) - sm.residuals(lane, z, compiled=False))) < 1e-14 * np.max(np.abs(want))


@pytest.mark.parametrize("curve", [False, True])
def test_the_compiled_jacobian_is_numpys(curve):
    """residuals_and_jacobian's compiled chain rule (fortran/granf_gaussian_pairs.f90)
    against its NumPy one at random unknowns with both a2 >= 1e-3 (below, the
    two take the rule's derivatives at the same shifted a2 but cancel differently)."""
    rng = np.random.default_rng(7)
    shape = (2, 5)
    lo, hi = (-0.4, -0.3, -0.6), (0.6, 0.2, 0.0)
    z = [rng.uniform(lo[k % 3], hi[k % 3], shape) for k in range(6)]
    z += [rng.uniform(1e-3, 0.4, shape), rng.uniform(1e-3, 0.4, shape), rng.uniform(0.2, 1.5, shape),
          rng.uniform(-2, 2, shape)]
    m = Mixture(4.0, 0.5, 2.0, 0.7, 0.8, 0.9)
    alphas = np.linspace(0.5, 0.95, shape[-1])
    lane = Lane(m, alphas, alphas[::-1], 0.6 + 0 * alphas) if curve else Lane(m, *m.alphas)
    R, J = sm.residuals_and_jacobian(lane, z, log_gamma=True)
    Rn, Jn = sm.residuals_and_jacobian(lane, z, log_gamma=True, compiled=False)
    assert J.shape == Jn.shape == (10, 10) + shape
    assert np.max(np.abs(R - Rn)) < 1e-14 * np.max(np.abs(Rn))
    assert np.max(np.abs(J - Jn)) < 1e-13 * np.max(np.abs(Jn))


def _richardson_columns(f, z):
    """Every column of df/dz by central differences at h and h/2, extrapolated
    (their own error about 1e-9 relative here)."""
    cols = []
    for k in range(z.size):
        h = 1e-4 * max(abs(z[k]), 1e-2)

        def at(x):
            zz = z.copy()
            zz[k] += x
            return f(zz)
        cols.append((4 * (at(h / 2) - at(-h / 2)) / h - (at(h) - at(-h)) / (2 * h)) / 3)
    return np.array(cols).T


@pytest.mark.parametrize("mixture", [Mixture.common_alpha(10, 1, 1, 0.75), Mixture(4.0, 0.3, 2.0, 0.6, 0.8, 0.7),
                                     Mixture.common_alpha(0.01, 100, 0.5, 0.9)])
def test_the_jacobian_is_the_derivative_on_both_sides_of_a2_zero(mixture):
    """Every column of the exact Jacobian, the shear closure's and the cooling
    state's, against Richardson-extrapolated differences: at the steady state
    and with the a2's moved to (-, +), (-, -) (NumPy's complex continuation)
    and to 1e-13 and 0 (the rule's derivatives taken at the shifted a2)."""
    lane = Lane(mixture, *mixture.alphas)
    root = np.array([*C._selected(mixture, NAME)[1]])
    for a2 in (None, (-0.02, 0.01), (-0.01, -0.03), (1e-13, 0.02), (0.0, 0.05)):
        z = root.copy()
        if a2 is not None:
            z[6], z[7] = a2
        J = sm.residuals_and_jacobian(lane, z, log_gamma=True)[1]
        want = _richardson_columns(lambda v: sm.residuals(lane, list(v)), z)
        assert np.max(np.abs(J - want)) < 2e-8 * np.max(np.abs(want)), a2
    for u in ((0.3, 0.05, 0.02), (0.1, -0.02, 0.03), (-0.2, -0.01, -0.04), (0.2, 0.0, 1e-13)):
        u = np.array(u)
        J = sm.cooling_jacobian(lane, *u)[1]
        want = _richardson_columns(lambda v: np.array(sm.cooling_balances(lane, *v)) @ np.array(
            [[1, 0, 0], [-1, 0, 0], [0, 1, 0], [0, 0, 1]]), u)
        assert np.max(np.abs(J - want)) < 2e-8 * np.max(np.abs(want)), u


def test_the_growth_rate_is_the_exact_jacobians(monkeypatch):
    """At the tracer point of the validity map (mu = 10, x_1 = 0.01, alpha =
    0.75) the growth rate from the exact Jacobian agrees with one from
    Richardson-extrapolated differences at a 20-fold smaller step to 1e-10;
    central differences with steps of 1e-3 were 5e-7 off there."""
    m = Mixture(10.0, 0.01, 1.0, 0.75, 0.75, 0.75)
    lane = Lane(m, *m.alphas)
    z = np.array([*C._selected(m, NAME)[1]])
    exact = C.growth_rate(lane, NAME, z)
    steps = 2.5e-4 * np.maximum(np.abs(z), 1e-3)
    steps[9] = 2.5e-4 * (1 + abs(z[9]))

    def central(scale):
        J = np.empty((10, 10))
        for k in range(10):
            a, b = z.copy(), z.copy()
            a[k] += scale * steps[k]
            b[k] -= scale * steps[k]
            J[:, k] = (sm.residuals(lane, list(a)) - sm.residuals(lane, list(b))) / (2 * scale * steps[k])
        return J
    reference = (4 * central(1.0) - central(2.0)) / 3
    monkeypatch.setattr(sm, "stability_jacobian", lambda lane, z: reference)    # the same eigenvalues of it
    want = C.growth_rate(lane, NAME, z)
    assert exact == pytest.approx(want, rel=1e-10) and want < 0
