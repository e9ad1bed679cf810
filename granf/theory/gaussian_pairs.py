"""Exact collision integrals of two anisotropic Gaussians (Eqs. G1-G2 of
theory/gaussian_pairs.py), batched.

For particles 1, 2 with velocity covariances S1, S2 (no xz, yz entries, as
in simple shear), this gives, for h = V_k V_l (xx, yy, zz, xy) and h = V^4,

    I[h] = E int ds Theta(s.g)(s.g)[h(V1'') - h(V1)],  V1'' = V1 - k (s.g) s,  (a3)

at every order in the anisotropy: the closures of granf.theory.closures
expand the same integrals to second order. The u-integral of (G1) runs
over phi = atan(u sqrt(2 tr(Sg)/3)) in [0, pi/2], where its integrand is
analytic, by Gauss-Legendre (NODES points; checked against an independent
nested quadrature in tests/test_gaussian_pairs.py). The error falls about
40-fold per two nodes.
"""

from __future__ import annotations

import math
from functools import lru_cache

import numpy as np
from numpy.typing import ArrayLike, NDArray

from .._gaussian_pairs import KEYS, LAMBDA_ENTRIES, tilted_covariance, tilted_integrands

__all__ = ["KEYS", "NODES", "pair_integrals", "pair_integrals_of_components", "shear_covariance", "tangent_rule"]

NODES = 14      # 1.5e-11 relative at C_xx = 0.78, the validity map's largest anisotropy (16: 3e-13)


@lru_cache(maxsize=8)
def _rule(nodes: int) -> tuple[NDArray[np.float64], NDArray[np.float64]]:
    x, w = np.polynomial.legendre.leggauss(nodes)
    return (x + 1) * math.pi / 4, w * math.pi / 4


@lru_cache(maxsize=8)
def tangent_rule(nodes: int = NODES) -> tuple[NDArray[np.float64], NDArray[np.float64]]:
    """The u-rule as the compiled path (fortran/granf_gaussian_pairs.f90)
    takes it: t = tan(phi)^2 at the nodes and the weights times 1 + t."""
    phi, w = _rule(nodes)
    t = np.tan(phi) ** 2
    return t, w * (1 + t)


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
    S1, S2 = np.broadcast_arrays(np.asarray(S1, dtype=float), np.asarray(S2, dtype=float))
    if np.any(S1[..., :2, 2] != 0) or np.any(S2[..., :2, 2] != 0):
        raise ValueError("pair_integrals: covariances with xz or yz entries (not simple shear)")
    parts = [(S[..., 0, 0], S[..., 1, 1], S[..., 2, 2], S[..., 0, 1]) for S in (S1, S2)]
    return pair_integrals_of_components(parts[0], parts[1], k, nodes)


def pair_integrals_of_components(s1: tuple, s2: tuple, k: ArrayLike, nodes: int = NODES) -> NDArray[np.float64]:
    """pair_integrals with each covariance given by its entries (xx, yy, zz,
    xy), arrays that broadcast with k: the solvers' path, which never forms
    the 3 x 3 matrices. Lambda_u and det(I + 2u^2 Sg) are the generated
    tilted_covariance (theory/gaussian_pairs.py). Complex entries are taken (the result is then complex): every step is
    algebraic, so this is the integrals' analytic continuation."""
    k = np.asarray(k, dtype=float)
    axx, ayy, azz, axy = (np.asarray(v)[..., None] for v in s1)                   # S1, then a node axis
    gxx, gyy, gzz, gxy = (np.asarray(a)[..., None] + np.asarray(b)[..., None] for a, b in zip(s1, s2))  # Sg
    phi, w = _rule(nodes)
    # 1 / (2 tr(Sg)/3), better than det^(1/3) or any multiple; real, so that u stays real for the
    # complex covariances of scale_mixture's analytic continuation to a2 < 0
    c2 = 1.5 / np.real(gxx + gyy + gzz)
    t = np.tan(phi) ** 2
    *L, det = tilted_covariance(axx, ayy, azz, axy, gxx, gyy, gzz, gxy, 2 * c2 * t)   # (G2), generated
    weight = np.sqrt(c2) * (1 + t) * w / np.sqrt(det)                             # du / sqrt(det)
    entries = [*L, k[..., None]]
    vals = tilted_integrands(*entries)
    shape = np.broadcast_shapes(weight.shape, *(np.shape(v) for v in vals))
    return 2 / math.sqrt(math.pi) * np.array([np.sum(np.broadcast_to(v * weight, shape), axis=-1) for v in vals])
