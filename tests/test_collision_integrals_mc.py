"""An independent check of the derived coefficients: Monte Carlo evaluation of
the collision integrals (a1)/(b1) for the Sonine trial functions, with the
paper's own collision kernel (sigma uniform on the sphere, weight
Theta(s.g)(s.g)). Shares no code with the derivation. Coarse (about 1% on
the larger integrals): it checks the kernel and the collision rule with no
choice of coordinates at all; test_collision_integrals_quadrature is the
sharp check of each coefficient."""

import numpy as np
import pytest

from granf import _sonine

N = 1_500_000


def _sym_traceless(rng, scale):
    c = rng.normal(scale=scale, size=(3, 3))
    c = 0.5 * (c + c.T)
    return c - np.trace(c) / 3 * np.eye(3)


def mc_pair(rng, th_i, th_j, mu_ji, alpha, c_i, c_j):
    """Means and standard errors of the energy and moment integrands."""
    v1 = rng.normal(scale=np.sqrt(0.5 / th_i), size=(N, 3))  # (theta/pi)^3/2 exp(-theta V^2)
    v2 = rng.normal(scale=np.sqrt(0.5 / th_j), size=(N, 3))
    # Linearised Sonine weights (a4.1); the products C_i C_j are dropped, as in the theory.
    w = 1 + th_i * np.einsum("nk,kl,nl->n", v1, c_i, v1) + th_j * np.einsum("nk,kl,nl->n", v2, c_j, v2)
    s = rng.normal(size=(N, 3))
    s /= np.linalg.norm(s, axis=1, keepdims=True)
    g = v1 - v2
    sg = np.einsum("nk,nk->n", s, g)
    kernel = 4 * np.pi * np.where(sg > 0, sg, 0.0) * w  # 4 pi: sphere measure of uniform s
    v1pp = v1 - (mu_ji * (1 + alpha) * sg)[:, None] * s   # (a3)
    energy = kernel * ((v1pp**2).sum(1) - (v1**2).sum(1))
    moment = kernel[:, None, None] * (v1pp[:, :, None] * v1pp[:, None, :] - v1[:, :, None] * v1[:, None, :])
    return (energy.mean(), energy.std() / np.sqrt(N), moment.mean(0), moment.std(0) / np.sqrt(N))


@pytest.mark.parametrize("mu,delta,w,alphas,gamma", [
    (4.0, 0.5, 1.7, (0.6, 0.9, 0.75), 1.8),
    (0.2, 3.0, 0.6, (0.95, 0.5, 0.7), 0.7),
    (10.0, 1.0, 1.0, (0.75, 0.75, 0.75), 2.9),
])
@pytest.mark.slow
def test_monte_carlo_collision_integrals_agree_with_derived_coefficients(rng, mu, delta, w, alphas, gamma):
    x1 = delta / (1 + delta)
    x = (x1, 1 - x1)
    mu12 = mu / (1 + mu)
    M = (mu12, 1 - mu12)                         # m_i/(m1+m2)
    g2 = 1 / (1 + x1 * (gamma - 1))
    gam = (gamma * g2, g2)
    th = (1 / (gam[0] * M[1]), 1 / (gam[1] * M[0]))
    s = (2 * w / (1 + w), 2 / (1 + w))
    a11, a22, a12 = alphas
    coeff = dict(zip(_sonine.COEFFICIENT_NAMES,
                     _sonine.collision_coefficients_scalar(th[0], th[1], mu12, M[1], x1, x[1], s[0], s[1],
                                                                         a11, a22, a12)))
    C = (_sym_traceless(rng, 0.3), _sym_traceless(rng, 0.3))
    P = [gam[i] * (C[i] + np.eye(3)) for i in range(2)]  # C_i = P_i*/gamma_i - I
    for i, j in ((0, 1), (1, 0)):
        pre_z = -2 / 3 / np.sqrt(np.pi) * th[i]
        pre_A = 2 / M[j] / np.sqrt(np.pi)            # m_i v0^2/T = 2/mu_ji
        aii = (a11, a22)[i]
        # like pair: collision mass fraction 1/2, same distribution for both
        e_s, de_s, m_s, dm_s = mc_pair(rng, th[i], th[i], 0.5, aii, C[i], C[i])
        e_x, de_x, m_x, dm_x = mc_pair(rng, th[i], th[j], M[j], a12, C[i], C[j])
        zeta_mc = pre_z * (x[i] * s[i] ** 2 * e_s + x[j] * e_x)
        zeta_se = abs(pre_z) * np.hypot(x[i] * s[i] ** 2 * de_s, x[j] * de_x)
        n = str(i + 1)
        o = str(j + 1)
        assert abs(zeta_mc - coeff["zeta_" + n]) < 5 * zeta_se, (n, zeta_mc, coeff["zeta_" + n], zeta_se)
        A_self = coeff[f"F_{n}{n}"] * np.eye(3) + coeff[f"G_{n}{n}"] * P[i]
        A_cross = coeff[f"F_{n}{o}"] * np.eye(3) + coeff[f"G_{n}{o}"] * P[i] + coeff[f"H_{n}{o}"] * P[j]
        A_mc = pre_A * x[i] * s[i] ** 2 * m_s, pre_A * x[j] * m_x
        A_se = pre_A * x[i] * s[i] ** 2 * dm_s, pre_A * x[j] * dm_x
        for want, got, se in ((A_self, A_mc[0], A_se[0]), (A_cross, A_mc[1], A_se[1])):
            assert np.all(np.abs(got - want) < 5 * se + 1e-12), (n, got - want, se)
