"""The exact Gaussian-pair integrals (granf/theory/gaussian_pairs.py, Eqs.
G1-G2 of theory/gaussian_pairs.py) against an independent nested
quadrature of the weak form (a3), and against the closures' second-order
pair integrals as the anisotropy goes to zero.

The reference shares nothing with the method under test but (a3) itself:
g = V1 - V2 ~ N(0, Sg) by a product rule over directions and the exact
Gauss rule of each radial line; V1 given g is N(A g, B), A = S1 Sg^-1,
B = S1 - S1 Sg^-1 S1 (where (G1) tilts the joint covariance instead), by
Gauss-Hermite; and the hemisphere by Gauss-Legendre in s.g_hat and the
trapezoid in the azimuth, with h(V1'') - h(V1) evaluated from the collision
rule, not from hemisphere formulas. At fixed direction the integrand is
r^2 exp(-q r^2 / 2) times an odd polynomial in r, in xi and in s of low
degree, so every rule but the one over directions is exact.
"""

from __future__ import annotations

import math

import numpy as np
import pytest
from scipy.special import roots_genlaguerre

from granf._closures import UNLIKE_NAMES, pair_unlike
from granf.theory.gaussian_pairs import KEYS, pair_integrals, shear_covariance

# The heavy species of mu = 10, alpha = 0.6 (C_xx = 0.78, hot population)
# against the light one (theta in the mixture's v0), and the heavy species'
# hot population against its cold one (a like pair: mu = 1/2).
C_HEAVY, C_LIGHT = (0.782, -0.417, -0.590), (0.250, -0.136, -0.368)
PAIRS = {"unlike": ((3.54, C_HEAVY), (1.52, C_LIGHT), 1 / 11, 0.6),
         "like": ((3.54, C_HEAVY), (8.27, C_HEAVY), 1 / 2, 0.6)}


def _sphere(n_cos, n_phi):
    x, w = np.polynomial.legendre.leggauss(n_cos)
    phi = np.arange(n_phi) * 2 * math.pi / n_phi
    ct, ph = np.meshgrid(x, phi, indexing="ij")
    st = np.sqrt(1 - ct**2)
    n = np.stack([st * np.cos(ph), st * np.sin(ph), ct], axis=-1).reshape(-1, 3)
    return n, np.repeat(w, n_phi) * 2 * math.pi / n_phi


def _h(v):
    """h = V_k V_l (xx, yy, zz, xy) and V^4, last axis the components."""
    v2 = np.sum(v * v, axis=-1)
    return np.stack([v[..., 0] ** 2, v[..., 1] ** 2, v[..., 2] ** 2, v[..., 0] * v[..., 1], v2 * v2], axis=-1)


def nested_reference(S1, S2, k, n_cos=48, n_phi=96, chunk=256):
    """E over the two Gaussians of int ds Theta(s.g)(s.g)[h(V1'') - h(V1)]."""
    Sg = S1 + S2
    Sgi = np.linalg.inv(Sg)
    A, B = S1 @ Sgi, S1 - S1 @ Sgi @ S1
    # xi = L z: Gauss-Hermite, 3 points per axis (exact to degree 5; h is quartic)
    x, wx = np.polynomial.hermite.hermgauss(3)
    z = np.stack(np.meshgrid(x, x, x, indexing="ij"), axis=-1).reshape(-1, 3) * math.sqrt(2)
    wz = np.prod(np.stack(np.meshgrid(wx, wx, wx, indexing="ij"), axis=-1).reshape(-1, 3), axis=1) / math.pi**1.5
    xi = z @ np.linalg.cholesky(B).T
    # radial: int_0^oo t e^-t G dt (generalised Laguerre), r = sqrt(2 t / q)
    t, wt = roots_genlaguerre(4, 1)
    # hemisphere around g_hat: c = s.g_hat in [0, 1], azimuth psi
    c, wc = np.polynomial.legendre.leggauss(5)
    c, wc = (c + 1) / 2, wc / 2
    psi = np.arange(6) * 2 * math.pi / 6
    n, wn = _sphere(n_cos, n_phi)
    total = np.zeros(5)
    for lo in range(0, len(n), chunk):
        nn, ww = n[lo:lo + chunk], wn[lo:lo + chunk]
        q = np.einsum("dk,kl,dl->d", nn, Sgi, nn)
        e1 = np.cross(nn, np.where(np.abs(nn[:, :1]) < 0.9, [[1.0, 0, 0]], [[0, 1.0, 0]]))
        e1 /= np.linalg.norm(e1, axis=1, keepdims=True)
        e2 = np.cross(nn, e1)
        sc, sp_ = np.sqrt(1 - c**2), np.stack([np.cos(psi), np.sin(psi)], axis=-1)
        s = (c[None, :, None, None] * nn[:, None, None, :]
             + sc[None, :, None, None] * (sp_[None, None, :, :1] * e1[:, None, None, :]
                                          + sp_[None, None, :, 1:] * e2[:, None, None, :]))   # (d, c, psi, 3)
        ws = wc[:, None] * np.full(len(psi), 2 * math.pi / len(psi))[None, :]                  # (c, psi)
        r = np.sqrt(2 * t[None, :] / q[:, None])                                                # (d, t)
        g = r[..., None] * nn[:, None, :]                                                       # (d, t, 3)
        v1 = (g @ A.T)[:, :, None, :] + xi[None, None, :, :]                                   # (d, t, z, 3)
        sg = (r[:, :, None, None] * c[None, None, :, None])                                     # (d, t, c, 1): s.g
        vpp = (v1[:, :, :, None, None, :]
               - k * sg[:, :, None, :, :, None] * s[:, None, None, :, :, :])                    # (d, t, z, c, psi, 3)
        dh = (_h(vpp) - _h(v1)[:, :, :, None, None, :]) * sg[:, :, None, :, :, None]
        H = np.einsum("dtzcpk,cp,z->dtk", dh, ws, wz)                                           # E_xi int ds
        radial = np.einsum("dtk,t->dk", H / r[..., None], wt) * ((2 / q) ** 2 / 2)[:, None]
        total += np.einsum("dk,d->k", radial, ww)
    return total / ((2 * math.pi) ** 1.5 * math.sqrt(np.linalg.det(Sg)))


def _covariances(case, scale=1.0):
    (ti, ci), (tj, cj), mu, alpha = PAIRS[case]
    return (shear_covariance(ti, *(scale * np.array(ci))), shear_covariance(tj, *(scale * np.array(cj))),
            mu * (1 + alpha))


@pytest.mark.parametrize("case", sorted(PAIRS))
def test_exact_pairs_match_an_independent_nested_quadrature(case):
    S1, S2, k = _covariances(case)
    ref = nested_reference(S1, S2, k)
    got, fine = pair_integrals(S1, S2, k), pair_integrals(S1, S2, k, nodes=24)
    assert np.max(np.abs(fine / ref - 1)) < 1e-12, dict(zip(KEYS, fine / ref - 1))
    assert np.max(np.abs(got / ref - 1)) < 1e-10, dict(zip(KEYS, got / ref - 1))       # granf's NODES


def _second_order(case, scale):
    """The closures' pair integrals (granf/_closures.py's pair_unlike, to
    second order in C; a2 = 0), in the components of KEYS."""
    (ti, ci), (tj, cj), mu, alpha = PAIRS[case]
    b = dict(zip(UNLIKE_NAMES, pair_unlike(ti, tj, mu, alpha)))

    def tensor(c):
        c = scale * np.asarray(c)
        return np.array([[c[0], c[2], 0], [c[2], c[1], 0], [0, 0, -c[0] - c[1]]])
    Ci, Cj, eye = tensor(ci), tensor(cj), np.eye(3)
    tr = {"trCiCi": np.trace(Ci @ Ci), "trCjCj": np.trace(Cj @ Cj), "trCiCj": np.trace(Ci @ Cj)}
    I2 = (b["I2_one"] * eye + b["I2_Ci"] * Ci + b["I2_Cj"] * Cj + b["I2_CiCi"] * Ci @ Ci + b["I2_CjCj"] * Cj @ Cj
          + b["I2_CiCj"] * (Ci @ Cj + Cj @ Ci) + sum(b["I2_" + n] * v for n, v in tr.items()) * eye)
    I4 = b["I4_one"] + sum(b["I4_" + n] * v for n, v in tr.items())
    return np.array([I2[0, 0], I2[1, 1], I2[2, 2], I2[0, 1], I4])


@pytest.mark.parametrize("case", sorted(PAIRS))
def test_exact_pairs_agree_with_the_closures_through_second_order(case):
    """Isotropic: the same to round-off. Then the difference is third order:
    it falls eightfold each time the anisotropy halves."""
    S1, S2, k = _covariances(case, 0.0)
    iso, ref = pair_integrals(S1, S2, k), _second_order(case, 0.0)
    assert np.max(np.abs(iso - ref)) < 1e-14 * np.max(np.abs(ref))
    misses = []
    for scale in (0.04, 0.02, 0.01):
        S1, S2, k = _covariances(case, scale)
        misses.append((pair_integrals(S1, S2, k) - _second_order(case, scale)) / np.max(np.abs(ref)))
    misses = np.array(misses)
    big = np.abs(misses[0]) > 1e-7                   # xy's third-order term can vanish
    ratios = misses[:-1, big] / misses[1:, big]
    assert big.sum() >= 3 and np.all(np.abs(ratios / 8 - 1) < 0.05), ratios


def test_the_default_rule_is_converged_and_batches():
    S1, S2, k = _covariances("unlike")
    base = pair_integrals(S1, S2, k)
    assert np.max(np.abs(pair_integrals(S1, S2, k, nodes=40) / base - 1)) < 1e-12
    assert np.max(np.abs(pair_integrals(S1, S2, k, nodes=8) / base - 1)) > 1e-8     # the check can see a coarse rule
    batch = pair_integrals(np.stack([S1, S2]), S2, np.array([k, 0.5 * 1.6]))
    assert np.array_equal(batch[:, 0], base)
    assert np.allclose(batch[:, 1], pair_integrals(S2, S2, 0.8), rtol=1e-15, atol=0)


def test_covariances_outside_simple_shear_are_refused():
    S = shear_covariance(1.0, 0.1, 0.0, 0.05)
    S[0, 2] = S[2, 0] = 0.01
    with pytest.raises(ValueError, match="xz or yz"):
        pair_integrals(S, S, 0.8)


def test_the_compiled_pairs_are_numpys():
    """fortran/granf_gaussian_pairs.f90 (the solvers' path where every a2 >= 0)
    against pair_integrals_of_components, checked above against the nested
    quadrature: every case here and a random batch, to round-off."""
    from granf._theory_kernel import granf_theory_api as api
    from granf.theory.gaussian_pairs import pair_integrals_of_components, tangent_rule
    rng = np.random.default_rng(3)
    n = 40
    theta, cxx, cyy, cxy = rng.uniform(0.2, 5, (2, n)), rng.uniform(-0.5, 0.8, (2, n)), \
        rng.uniform(-0.4, 0.3, (2, n)), rng.uniform(-0.6, 0.1, (2, n))
    s1, s2 = (np.array([1 + cxx[i], 1 + cyy[i], 1 - cxx[i] - cyy[i], cxy[i]]) / (2 * theta[i]) for i in (0, 1))
    cases = [_covariances(c) for c in sorted(PAIRS)]
    s1 = np.column_stack([s1] + [[S[0, 0], S[1, 1], S[2, 2], S[0, 1]] for S, _, _ in cases])
    s2 = np.column_stack([s2] + [[S[0, 0], S[1, 1], S[2, 2], S[0, 1]] for _, S, _ in cases])
    k = np.r_[rng.uniform(0.05, 1.95, n), [k for _, _, k in cases]]
    want = pair_integrals_of_components(tuple(s1), tuple(s2), k)
    got = api.pair_integrals(s1, s2, k, *tangent_rule())
    assert np.max(np.abs(got - want) / np.max(np.abs(want), axis=0)) < 1e-14
