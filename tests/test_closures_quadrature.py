"""Every pair coefficient of the closures beyond first Sonine
(granf/_closures.py, derived in theory/closures.py), checked by deterministic
quadrature of the collision integrals in floating point. Shares no code with
the derivation: only the weak form

    int dV1 h(V1) J_ij = sigma_ij^2 int dV1 dV2 f_i f_j int ds Theta(s.g) (s.g) [h(V1'') - h(V1)],
    V1'' = V1 - mu_ji (1 + alpha_ij) (s.g) s                                  (a3)

and the trial functions, written out here again:

    f = f_M (1 + p1 + p2 + a2 S2(theta V^2)),  p1 = q = theta V.C.V,
    p2 = q^2/2 - theta V.C^2.V + tr(C^2)/4,  S2(x) = x^2/2 - 5x/2 + 15/8,

with the product f_i f_j kept to C^2, a2 and a2 C (p1 p1', p1 a2', a2 p1').

How: at the nodes of a product rule in (g, Y) (V1 = Y + a g, V2 = Y - (1-a) g,
a = theta_j/(theta_i + theta_j): Gauss-Legendre in |g| and on the sphere,
Gauss-Hermite in Y, 5 points: exact, the Y-polynomial has degree 9 at most), the hemisphere integral of t [h(V1'') - h(V1)] is done
once by Gauss-Legendre in s.g and the trapezoid in the azimuth (exact: the
integrand is a polynomial in s of degree 5). Each state (C_i, C_j, a2_i, a2_j)
then costs one weighted sum. The isotropic form

    I2 = sum_k b_k B_k,  B_k in {I, C_i, C_j, C_i^2, C_j^2, C_iC_j + C_jC_i, I tr C_i^2,
                                 I tr C_j^2, I tr C_iC_j, a2_i I, a2_j I, a2_i C_i, a2_j C_i, a2_i C_j, a2_j C_j}
    I4 = d_1 + d_2 tr C_i^2 + d_3 tr C_j^2 + d_4 tr C_iC_j + d_5 a2_i + d_6 a2_j

is fitted by least squares to the quadratures at 40 random states (general
traceless C's, not only the shear-symmetric ones the derivation used), and
every fitted coefficient is compared with the generated one to 1e-9
relative (tried: X1_I2_CiCj of the generated code times 1.01 fails; so does
dropping the p1_i p1_j product from the derivation). The fit's residual is
the check of the isotropic form itself.
"""

from __future__ import annotations

import numpy as np
import pytest

from granf import _closures
from test_collision_integrals_quadrature import _gauss_legendre as _gl, _sphere   # the same product rules

RTOL = 1e-9


def _frames(g):
    r = np.linalg.norm(g, axis=1)
    gh = g / r[:, None]
    helper = np.where(np.abs(gh[:, [0]]) < 0.9, [[1.0, 0, 0]], [[0, 1.0, 0]])
    e1 = np.cross(gh, helper)
    e1 /= np.linalg.norm(e1, axis=1, keepdims=True)
    return r, gh, e1, np.cross(gh, e1)


class PairQuadrature:
    """The (g, Y) rule and, at each node, the hemisphere integrals of
    t [h(V1'') - h(V1)] for h = V_k V_l (3x3) and V^4."""

    def __init__(self, th_i, th_j, mu_ji, alpha, n_r=48, n_cos=8, n_phi=10, n_y=5, n_s=6, n_psi=8):
        k = mu_ji * (1 + alpha)
        T = th_i + th_j
        b = th_i * th_j / T
        a = th_j / T
        r, wr = _gl(n_r, 0.0, 10.0 / np.sqrt(b))   # exp(-b g^2) g^18 < 1e-20 of its peak beyond
        u, wu = _sphere(n_cos, n_phi)
        g = (r[:, None, None] * u[None, :, :]).reshape(-1, 3)
        wg = (wr[:, None] * r[:, None] ** 2 * wu[None, :]).ravel()
        h, wh = np.polynomial.hermite.hermgauss(n_y)
        h, wh = h / np.sqrt(T), wh / np.sqrt(T)
        Y = np.stack(np.meshgrid(h, h, h, indexing="ij"), -1).reshape(-1, 3)
        wY = np.einsum("i,j,k->ijk", wh, wh, wh).ravel()
        self.V1 = Y[None, :, :] + a * g[:, None, :]
        self.V2 = Y[None, :, :] - (1 - a) * g[:, None, :]
        self.th_i, self.th_j = th_i, th_j
        maxw = ((th_i / np.pi) ** 1.5 * np.exp(-th_i * (self.V1**2).sum(-1))
                * (th_j / np.pi) ** 1.5 * np.exp(-th_j * (self.V2**2).sum(-1)))
        self.weight = maxw / np.exp(-T * (Y**2).sum(1))[None, :] * wY[None, :] * wg[:, None]
        # hemisphere around each g: s = c gh + sqrt(1-c^2)(cos psi e1 + sin psi e2)
        rr, gh, e1, e2 = _frames(g)
        c, wc = _gl(n_s, 0.0, 1.0)
        psi = 2 * np.pi * np.arange(n_psi) / n_psi
        sn = np.sqrt(1 - c**2)
        self.A2 = np.zeros(self.V1.shape[:2] + (3, 3))
        self.A4 = np.zeros(self.V1.shape[:2])
        v2 = (self.V1**2).sum(-1)
        for ci, wci, sni in zip(c, wc, sn):
            for p in psi:
                s = ci * gh + sni * (np.cos(p) * e1 + np.sin(p) * e2)        # (n_g, 3)
                t = rr * ci                                                 # s.g
                w = (wci * 2 * np.pi / n_psi) * t                           # Theta (s.g) ds weight
                vpp = self.V1 - (k * t)[:, None, None] * s[:, None, :]
                self.A2 += w[:, None, None, None] * (vpp[..., :, None] * vpp[..., None, :]
                                                     - self.V1[..., :, None] * self.V1[..., None, :])
                self.A4 += w[:, None] * ((vpp**2).sum(-1) ** 2 - v2**2)

    @staticmethod
    def _parts(theta, C, a2, V):
        q = theta * np.einsum("...k,kl,...l->...", V, C, V)
        p2 = q**2 / 2 - theta * np.einsum("...k,kl,...l->...", V, C @ C, V) + np.trace(C @ C) / 4
        x = theta * (V**2).sum(-1)
        return q, p2, a2 * (x**2 / 2 - 2.5 * x + 15 / 8)

    def integrals(self, C_i, C_j, a2_i, a2_j):
        """(I2 3x3, I4) for the truncated product of the trial functions."""
        p1i, p2i, ai = self._parts(self.th_i, C_i, a2_i, self.V1)
        p1j, p2j, aj = self._parts(self.th_j, C_j, a2_j, self.V2)
        w = self.weight * (1 + p1i + p2i + ai + p1j + p2j + aj + p1i * p1j + p1i * aj + ai * p1j)
        return np.einsum("ny,nykl->kl", w, self.A2), float(np.sum(w * self.A4))


TERMS = ("one", "Ci", "Cj", "CiCi", "CjCj", "CiCj", "trCiCi", "trCjCj", "trCiCj", "a2i", "a2j", "a2iCi",
         "a2jCi", "a2iCj", "a2jCj")
SCALARS = ("one", "trCiCi", "trCjCj", "trCiCj", "a2i", "a2j")


def _basis(Ci, Cj, ai, aj):
    eye = np.eye(3)
    return {"one": eye, "Ci": Ci, "Cj": Cj, "CiCi": Ci @ Ci, "CjCj": Cj @ Cj, "CiCj": Ci @ Cj + Cj @ Ci,
            "trCiCi": np.trace(Ci @ Ci) * eye, "trCjCj": np.trace(Cj @ Cj) * eye,
            "trCiCj": np.trace(Ci @ Cj) * eye, "a2i": ai * eye, "a2j": aj * eye, "a2iCi": ai * Ci,
            "a2jCi": aj * Ci, "a2iCj": ai * Cj, "a2jCj": aj * Cj}


def _traceless(rng, scale=0.3):
    c = rng.normal(scale=scale, size=(3, 3))
    c = 0.5 * (c + c.T)
    return c - np.trace(c) / 3 * np.eye(3)


def fitted_coefficients(th_i, th_j, mu_ji, alpha, same: bool, rng, states=40):
    """The isotropic-form coefficients fitted to quadratures at random states,
    and the largest residual of the fit relative to the largest integral."""
    quad = PairQuadrature(th_i, th_i if same else th_j, 0.5 if same else mu_ji, alpha)
    terms = [t for t in TERMS if not same or ("j" not in t and "Cj" not in t)]
    scalars = [t for t in SCALARS if t in terms]
    rows2, rhs2, rows4, rhs4 = [], [], [], []
    for _ in range(states):
        Ci = _traceless(rng)
        Cj = Ci if same else _traceless(rng)
        ai = rng.normal(scale=0.1)
        aj = ai if same else rng.normal(scale=0.1)
        I2, I4 = quad.integrals(Ci, Cj, ai, aj)
        B = _basis(Ci, Cj, ai, aj)
        if same:   # one species on both particles: the j-terms merge into the i-terms
            B = {t: B[t] for t in terms}
        for k, l in ((0, 0), (1, 1), (2, 2), (0, 1), (0, 2), (1, 2)):
            rows2.append([B[t][k, l] for t in terms])
            rhs2.append(I2[k, l])
        rows4.append([B[t][0, 0] if t in ("one", "a2i", "a2j") else B[t][0, 0] for t in scalars])
        rhs4.append(I4)
    A2, A4 = np.array(rows2), np.array(rows4)
    b, *_ = np.linalg.lstsq(A2, np.array(rhs2), rcond=None)
    d, *_ = np.linalg.lstsq(A4, np.array(rhs4), rcond=None)
    resid = max(np.max(np.abs(A2 @ b - rhs2)) / np.max(np.abs(rhs2)),
                np.max(np.abs(A4 @ d - rhs4)) / np.max(np.abs(rhs4)))
    fitted = {f"I2_{t}": v for t, v in zip(terms, b)} | {f"I4_{t}": v for t, v in zip(scalars, d)}
    return fitted, resid


CASES = [  # theta_i, theta_j, mu_ji, alpha
    (1.3, 0.7, 0.3, 0.75),
    (0.4, 2.5, 0.85, 0.55),
]


def _generated(th_i, th_j, mu_ji, alpha, same):
    if same:
        return dict(zip(_closures.LIKE_NAMES, _closures.pair_like_scalar(th_i, alpha)))
    return dict(zip(_closures.UNLIKE_NAMES, _closures.pair_unlike_scalar(th_i, th_j, mu_ji, alpha)))


@pytest.mark.slow
@pytest.mark.parametrize("case,same", [(CASES[0], True), (CASES[0], False), (CASES[1], False)],
                         ids=lambda c: ("like" if c else "unlike") if isinstance(c, bool) else
                         f"theta=({c[0]},{c[1]}),mu={c[2]},alpha={c[3]}")
def test_every_pair_coefficient_equals_the_quadrature(case, same):
    fitted, resid = fitted_coefficients(*case, same, np.random.default_rng(11))
    assert resid < 1e-11, "the collisional moments are not of the isotropic form"
    generated = _generated(*case, same)
    scale = max(abs(v) for v in generated.values())
    for name, value in fitted.items():
        want = generated[name]
        if want == 0:   # a2_i C_i has no unlike-pair term (no product of one particle's own terms)
            assert abs(value) < 1e-11 * scale, name
        else:
            assert value == pytest.approx(want, rel=RTOL, abs=0), name
