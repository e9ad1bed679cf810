"""Exact collision integrals of two anisotropic Gaussians (Eqs. G1-G2 of
theory/gaussian_pairs.py), batched.

For particles 1, 2 with velocity covariances S1, S2 (no xz, yz entries, as
in simple shear), this gives, for h = V_k V_l (xx, yy, zz, xy) and h = V^4,

    I[h] = E int ds Theta(s.g)(s.g)[h(V1'') - h(V1)],  V1'' = V1 - k (s.g) s,  (a3)

at every order in the anisotropy: the closures of granf.theory.closures
expand the same integrals to second order. The u-integral of (G1) runs
over phi = atan(u sqrt(2 tr(Sg)/3)) in [0, pi/2], where its integrand is
analytic, by Gauss-Legendre (NODES points; checked against an independent
nested quadrature in tests/test_gaussian_pairs.py).
"""

from __future__ import annotations

import math
from functools import lru_cache

import numpy as np
from numpy.typing import ArrayLike, NDArray

from .._gaussian_pairs import KEYS, LAMBDA_ENTRIES, tilted_integrands

__all__ = ["KEYS", "NODES", "pair_integrals", "shear_covariance"]

NODES = 16      # 1e-13 relative at C_xx = 0.78 (the validity map's largest anisotropy)


@lru_cache(maxsize=8)
def _rule(nodes: int) -> tuple[NDArray[np.float64], NDArray[np.float64]]:
    x, w = np.polynomial.legendre.leggauss(nodes)
    return (x + 1) * math.pi / 4, w * math.pi / 4


def shear_covariance(theta: ArrayLike, C_xx: ArrayLike, C_yy: ArrayLike, C_xy: ArrayLike) -> NDArray[np.float64]:
    """<V V> = (I + C)/(2 theta) of an anisotropic Gaussian in simple shear
    (C traceless: C_zz = -C_xx - C_yy), shape (..., 3, 3)."""
    theta, cxx, cyy, cxy = np.broadcast_arrays(*(np.asarray(v, dtype=float) for v in (theta, C_xx, C_yy, C_xy)))
    S = np.zeros(theta.shape + (3, 3))
    S[..., 0, 0], S[..., 1, 1], S[..., 2, 2] = 1 + cxx, 1 + cyy, 1 - cxx - cyy
    S[..., 0, 1] = S[..., 1, 0] = cxy
    return S / (2 * theta[..., None, None])


def pair_integrals(S1: ArrayLike, S2: ArrayLike, k: ArrayLike, nodes: int = NODES) -> NDArray[np.float64]:
    """I[h] for h in KEYS, shape (5, ...): S1, S2 covariances (..., 3, 3),
    k = mu_ji (1 + alpha_ij) (...), all broadcast together."""
    S1, S2 = np.asarray(S1, dtype=float), np.asarray(S2, dtype=float)
    k = np.asarray(k, dtype=float)
    S1, S2 = np.broadcast_arrays(S1, S2)
    if np.any(S1[..., :2, 2] != 0) or np.any(S2[..., :2, 2] != 0):
        raise ValueError("pair_integrals: covariances with xz or yz entries (not simple shear)")
    Sg = S1 + S2
    phi, w = _rule(nodes)
    c = 1 / np.sqrt(2 * np.trace(Sg, axis1=-2, axis2=-1) / 3)
    u2 = 2 * (c[..., None] * np.tan(phi)) ** 2                     # (..., n): 2 u^2
    du = c[..., None] / np.cos(phi) ** 2 * w
    Mi = np.eye(3) + u2[..., None, None] * Sg[..., None, :, :]     # I + 2u^2 Sg
    Kt = u2[..., None, None] * np.linalg.inv(Mi)
    M = np.concatenate([S1, Sg], axis=-2)                          # cov((V1, g), g)
    lam = np.concatenate([np.concatenate([S1, S1], -1), np.concatenate([S1, Sg], -1)], -2)
    L = lam[..., None, :, :] - M[..., None, :, :] @ Kt @ np.swapaxes(M, -1, -2)[..., None, :, :]   # (G2)
    weight = du / np.sqrt(np.linalg.det(Mi))
    entries = [L[..., a, b] for a, b in LAMBDA_ENTRIES] + [k[..., None]]
    vals = tilted_integrands(*entries)
    return 2 / math.sqrt(math.pi) * np.array([np.sum(np.broadcast_to(v, weight.shape) * weight, axis=-1)
                                              for v in vals])
