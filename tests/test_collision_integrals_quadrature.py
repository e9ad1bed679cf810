"""A sharp, independent check of every derived collision coefficient: the
collision integrals (a1)/(b1) for the Sonine trial functions (a4.1), done by
deterministic quadrature in floating point. Shares no code with the SymPy
derivation; its only common ground is the weak form of the collision operator

    int dV1 h(V1) J_ij = sigma_ij^2 int dV1 dV2 f_i f_j int ds Theta(s.g) (s.g) [h(V1'') - h(V1)],
    V1'' = V1 - mu_ji (1 + alpha_ij) (s.g) s                                 (a3)

and the reduced-unit prefactors of (2.8.1) and (2.18).

The integrand is smooth (a polynomial times a Gaussian), so Gauss rules
converge to round-off: the coefficients come out to ~1e-13, and the test
compares each of them, one by one, to 1e-9 relative, so a 1% error in any
single coefficient fails it (tried: H_12 of the generated code times 1.01
fails all four cases).

How the 8-dimensional integral is laid out, and why each step is exact:
- For h(V) = V_k V_l, h(V1'') - h(V1) = -k t (s_k V1_l + V1_k s_l) + k^2 t^2 s_k s_l
  with k = mu_ji (1 + alpha), t = s.g: linear in V1 at fixed g and s. So the
  s-integral needs only S1(g) = int Theta t^2 s and S3(g) = int Theta t^3 s s,
  and the V-integral at fixed g only W0(g) = int f_i f_j and W1(g) = int f_i f_j V1.
- V1 = Y + a g, V2 = Y - (1 - a) g with a = theta_j/(theta_i + theta_j)
  (unit Jacobian) separates the Gaussian exponent into
  (theta_i + theta_j) Y^2 + theta_i theta_j/(theta_i + theta_j) g^2; the
  integrand is evaluated from f_i(V1) f_j(V2) themselves, divided by the
  weights of the rules, so a wrong separation would show, not cancel.
- Y: Gauss-Hermite, 4 points per axis (exact to degree 7; the Y-polynomial has degree 3);
  g: Gauss-Legendre in |g| on [0, 14/sqrt(b)] (the Gaussian is below 1e-80
  there), Gauss-Legendre in cos(theta) and the trapezoid in phi on the sphere;
  s: Gauss-Legendre in s.g_hat over the hemisphere and the trapezoid in the
  azimuth around g_hat.
"""

from __future__ import annotations

import numpy as np
import pytest

from granf import _sonine

RTOL = 1e-9


def _gauss_legendre(n, lo, hi):
    x, w = np.polynomial.legendre.leggauss(n)
    return 0.5 * (hi - lo) * x + 0.5 * (hi + lo), 0.5 * (hi - lo) * w


def _sphere(n_cos, n_phi):
    """Nodes (unit vectors) and weights of a product rule on the unit sphere."""
    c, wc = _gauss_legendre(n_cos, -1.0, 1.0)
    phi = 2 * np.pi * np.arange(n_phi) / n_phi
    sn = np.sqrt(1 - c**2)
    nodes = np.stack([np.outer(sn, np.cos(phi)), np.outer(sn, np.sin(phi)), np.outer(c, np.ones(n_phi))], -1)
    return nodes.reshape(-1, 3), np.outer(wc, np.full(n_phi, 2 * np.pi / n_phi)).ravel()


def _hemisphere_moments(g, n_cos=10, n_psi=12):
    """S1 = int ds Theta(s.g) (s.g)^2 s and S3 = int ds Theta(s.g) (s.g)^3 s s
    for each row of g, by quadrature on the hemisphere around g_hat."""
    r = np.linalg.norm(g, axis=1)
    gh = g / r[:, None]
    # an orthonormal frame (gh, e1, e2) for each g
    helper = np.where(np.abs(gh[:, [0]]) < 0.9, [[1.0, 0, 0]], [[0, 1.0, 0]])
    e1 = np.cross(gh, helper)
    e1 /= np.linalg.norm(e1, axis=1, keepdims=True)
    e2 = np.cross(gh, e1)
    c, wc = _gauss_legendre(n_cos, 0.0, 1.0)
    psi = 2 * np.pi * np.arange(n_psi) / n_psi
    wpsi = np.full(n_psi, 2 * np.pi / n_psi)
    sn = np.sqrt(1 - c**2)
    # s[n, a, b, :] for g n, polar node a, azimuth node b
    s = (c[None, :, None, None] * gh[:, None, None, :]
         + (sn[:, None] * np.cos(psi))[None, :, :, None] * e1[:, None, None, :]
         + (sn[:, None] * np.sin(psi))[None, :, :, None] * e2[:, None, None, :])
    t = r[:, None, None] * c[None, :, None]                     # s.g
    w = wc[None, :, None] * wpsi[None, None, :]
    S1 = np.einsum("nab,nabk->nk", w * t**2, s)
    S3 = np.einsum("nab,nabk,nabl->nkl", w * t**3, s, s)
    return S1, S3


def _sonine_product(th_i, C_i, V1, th_j, C_j, V2):
    """f_i(V1) f_j(V2) for the first-Sonine trial functions (a4.1) in reduced
    units, (theta/pi)^3/2 exp(-theta V^2) (1 + theta V.C.V) with C traceless,
    linearised in the C's as the theory is (the product C_i C_j dropped)."""
    def maxwell(theta, V):
        return (theta / np.pi) ** 1.5 * np.exp(-theta * np.einsum("...k,...k->...", V, V))

    def deviation(theta, C, V):
        return theta * np.einsum("...k,kl,...l->...", V, C, V)

    return maxwell(th_i, V1) * maxwell(th_j, V2) * (1 + deviation(th_i, C_i, V1) + deviation(th_j, C_j, V2))


def pair_integrals(th_i, th_j, mu_ji, alpha, C_i, C_j, n_r=48, n_cos=14, n_phi=16):
    """(energy, moment) = int dV1 dV2 f_i f_j int ds Theta (s.g) [h(V1'') - h(V1)]
    for h = V1^2 and h = V1 V1 (a 3x3 matrix)."""
    k = mu_ji * (1 + alpha)
    T = th_i + th_j
    b = th_i * th_j / T
    a = th_j / T
    # g nodes
    r, wr = _gauss_legendre(n_r, 0.0, 14.0 / np.sqrt(b))
    u, wu = _sphere(n_cos, n_phi)
    g = (r[:, None, None] * u[None, :, :]).reshape(-1, 3)
    wg = (wr[:, None] * r[:, None] ** 2 * wu[None, :]).ravel()
    # Y nodes: Gauss-Hermite for exp(-T Y^2)
    h, wh = np.polynomial.hermite.hermgauss(4)
    h, wh = h / np.sqrt(T), wh / np.sqrt(T)
    Y = np.stack(np.meshgrid(h, h, h, indexing="ij"), -1).reshape(-1, 3)
    wY = np.einsum("i,j,k->ijk", wh, wh, wh).ravel()
    V1 = Y[None, :, :] + a * g[:, None, :]
    V2 = Y[None, :, :] - (1 - a) * g[:, None, :]
    # the Hermite rule carries exp(-T Y^2); divide it out (the g rules carry no weight)
    ff = _sonine_product(th_i, C_i, V1, th_j, C_j, V2) / np.exp(-T * (Y**2).sum(1))
    W0 = ff @ wY
    W1 = np.einsum("ny,nyk->nk", ff * wY, V1)
    S1, S3 = _hemisphere_moments(g)
    cross = np.einsum("nk,nl->nkl", S1, W1)
    moment = np.einsum("n,nkl->kl", wg, -k * (cross + cross.transpose(0, 2, 1)) + k**2 * S3 * W0[:, None, None])
    return np.trace(moment), moment


def _random_traceless(rng, scale=0.3):
    c = rng.normal(scale=scale, size=(3, 3))
    c = 0.5 * (c + c.T)
    return c - np.trace(c) / 3 * np.eye(3)


def coefficients_by_quadrature(mu, delta, w, alphas, gamma, rng, **rules):
    """zeta_i, F_ij, G_ij, H_ij identified from quadratures at C = 0 and at
    one random C_i (and C_j) at a time, as a dict keyed like _sonine.COEFFICIENT_NAMES."""
    x1 = delta / (1 + delta)
    x = (x1, 1 - x1)
    M = (mu / (1 + mu), 1 / (1 + mu))             # m_i/(m1+m2)
    g2 = 1 / (1 + x1 * (gamma - 1))
    gam = (gamma * g2, g2)
    th = (1 / (gam[0] * M[1]), 1 / (gam[1] * M[0]))  # theta_i = 1/(gamma_i mu_ji)
    s = (2 * w / (1 + w), 2 / (1 + w))
    a11, a22, a12 = alphas
    zero = np.zeros((3, 3))
    Cr = _random_traceless(rng)
    out, checks = {}, []
    for i, j in ((0, 1), (1, 0)):
        n, o = str(i + 1), str(j + 1)
        pre_z = -2 / 3 / np.sqrt(np.pi) * th[i]           # (2.8.1)
        pre_A = 2 / M[j] / np.sqrt(np.pi)                 # (2.18), m_i v0^2/T = 2/mu_ji
        like = lambda C: pair_integrals(th[i], th[i], 0.5, (a11, a22)[i], C, C, **rules)
        unlike = lambda Ci, Cj: pair_integrals(th[i], th[j], M[j], a12, Ci, Cj, **rules)
        e_s0, m_s0 = like(zero)
        e_s1, m_s1 = like(Cr)
        e_x0, m_x0 = unlike(zero, zero)
        e_xi, m_xi = unlike(Cr, zero)
        e_xj, m_xj = unlike(zero, Cr)
        out["zeta_" + n] = pre_z * (x[i] * s[i] ** 2 * e_s0 + x[j] * e_x0)
        # zeta does not depend on C (isotropy): the integrals say so themselves
        checks += [(e_s1, e_s0), (e_xi, e_x0), (e_xj, e_x0)]
        A_s0, A_s1 = (pre_A * x[i] * s[i] ** 2 * m for m in (m_s0, m_s1))
        A_x0, A_xi, A_xj = (pre_A * x[j] * m for m in (m_x0, m_xi, m_xj))
        # A = F I + G P_i + H P_j with P = gamma (C + I) (2.24): read G, H off the
        # C-parts, F off the isotropic part, and check the structure holds.
        G_s = np.vdot(A_s1 - A_s0, Cr) / (gam[i] * np.vdot(Cr, Cr))
        G_x = np.vdot(A_xi - A_x0, Cr) / (gam[i] * np.vdot(Cr, Cr))
        H_x = np.vdot(A_xj - A_x0, Cr) / (gam[j] * np.vdot(Cr, Cr))
        out[f"G_{n}{n}"], out[f"G_{n}{o}"], out[f"H_{n}{o}"] = G_s, G_x, H_x
        out[f"F_{n}{n}"] = A_s0[0, 0] - G_s * gam[i]
        out[f"F_{n}{o}"] = A_x0[0, 0] - G_x * gam[i] - H_x * gam[j]
        checks += [(A_s1, (out[f"F_{n}{n}"] + G_s * gam[i]) * np.eye(3) + G_s * gam[i] * Cr),
                   (A_xi, (A_x0[0, 0]) * np.eye(3) + G_x * gam[i] * Cr),
                   (A_xj, (A_x0[0, 0]) * np.eye(3) + H_x * gam[j] * Cr)]
    derived = dict(zip(_sonine.COEFFICIENT_NAMES, _sonine.collision_coefficients_scalar(
        th[0], th[1], M[0], M[1], x[0], x[1], s[0], s[1], a11, a22, a12)))
    return out, derived, checks


CASES = [
    (4.0, 0.5, 1.7, (0.6, 0.9, 0.75), 1.8),
    (0.2, 3.0, 0.6, (0.95, 0.5, 0.7), 0.7),
    (10.0, 1.0, 1.0, (0.75, 0.75, 0.75), 2.9),
    (0.05, 0.1, 3.0, (0.3, 0.99, 0.1), 0.2),
]


@pytest.fixture(scope="module", params=CASES, ids=lambda c: f"mu={c[0]},delta={c[1]}")
def computed(request):
    return coefficients_by_quadrature(*request.param, rng=np.random.default_rng(7))


def test_quadrature_reproduces_every_derived_coefficient(computed):
    quad, derived, _ = computed
    for name in _sonine.COEFFICIENT_NAMES:
        assert quad[name] == pytest.approx(derived[name], rel=RTOL, abs=0), name


def test_the_collisional_moment_has_the_isotropic_structure(computed):
    """A = F I + G P_i + H P_j in every component, and zeta independent of C:
    the form the derivation identifies, seen here without assuming it."""
    *_, checks = computed
    for got, want in checks:
        scale = np.max(np.abs(want))
        assert np.max(np.abs(np.asarray(got) - want)) < 1e-10 * scale


def test_the_quadrature_has_converged():
    """A coarser rule already agrees to 1e-10: the reference is not limited by
    its own discretisation."""
    fine, _, _ = coefficients_by_quadrature(*CASES[0], rng=np.random.default_rng(7))
    coarse, _, _ = coefficients_by_quadrature(*CASES[0], rng=np.random.default_rng(7), n_r=36, n_cos=12, n_phi=14)
    for name, value in fine.items():
        assert coarse[name] == pytest.approx(value, rel=1e-10), name

