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

from .._gaussian_pairs import (COVARIANCE_DERIVATIVES, INTEGRAND_DERIVATIVES, KEYS, LAMBDA_ENTRIES, tilted_covariance,
                               tilted_covariance_derivatives, tilted_integrands, tilted_integrands_derivatives)

__all__ = ["KEYS", "NODES", "pair_integrals", "pair_integrals_of_components", "pair_integrals_jacobian_of_components",
           "shear_covariance", "tangent_rule"]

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


_ENTRIES = tuple(f"L{a}{b}" for a, b in LAMBDA_ENTRIES)
_A_INPUTS, _G_INPUTS = ("a_xx", "a_yy", "a_zz", "a_xy"), ("g_xx", "g_yy", "g_zz", "g_xy")


def pair_integrals_jacobian_of_components(s1: tuple, s2: tuple, k: ArrayLike,
                                          nodes: int = NODES) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """(I, dI/ds1, dI/ds2): pair_integrals_of_components' I, shape (5, ...),
    and its exact derivatives in the entries (xx, yy, zz, xy) of S1 and of
    S2, shape (5, 4, ...) each. The chain rule runs through the generated
    derivatives of Lambda_u and det (tilted_covariance_derivatives) and of
    the integrands (tilted_integrands_derivatives), at every node, the
    rule's own scale c2 = 3/(2 tr Sg) included: the derivative of the
    quadrature as computed, not of the integral it approximates. Complex
    entries are taken as in pair_integrals_of_components (c2 then moves
    with the trace as if it were real: the integral itself does not depend
    on c2, so this changes the result by the rule's error alone)."""
    k = np.asarray(k, dtype=float)[..., None]
    axx, ayy, azz, axy = (np.asarray(v)[..., None] for v in s1)
    gxx, gyy, gzz, gxy = (np.asarray(x)[..., None] + np.asarray(y)[..., None] for x, y in zip(s1, s2))
    phi, w = _rule(nodes)
    c2 = 1.5 / np.real(gxx + gyy + gzz)
    t = np.tan(phi) ** 2
    u2 = 2 * c2 * t
    *L, det = tilted_covariance(axx, ayy, azz, axy, gxx, gyy, gzz, gxy, u2)
    weight = np.sqrt(c2) * (1 + t) * w / np.sqrt(det)
    point = [*L, k]
    h = dict(zip(KEYS, tilted_integrands(*point)))
    dh: dict[str, list] = {key: [] for key in KEYS}
    for (key, entry), v in zip(INTEGRAND_DERIVATIVES, tilted_integrands_derivatives(*point)):
        dh[key].append((entry, v))
    dcov: dict[str, dict] = {}
    for (out, x), v in zip(COVARIANCE_DERIVATIVES,
                           tilted_covariance_derivatives(axx, ayy, azz, axy, gxx, gyy, gzz, gxy, u2)):
        dcov.setdefault(x, {})[out] = v
    zero = 0.0 * weight

    def along(x: str, scale=1.0):
        """d(weight h)/dx at fixed c2, for every key, summed over the nodes."""
        d = dcov.get(x, {})
        ddet = d.get("det", zero) * scale
        out = []
        for key in KEYS:
            dL = sum((v * d[e] for e, v in dh[key] if e in d), zero) * scale
            out.append(np.sum(weight * (dL - 0.5 * ddet / det * h[key]), axis=-1))
        return np.array(out)
    # c2 enters through u2 = 2 c2 t (each node) and the weight's sqrt(c2)
    d_c2 = along("u2", 2 * t) + np.array([np.sum(weight * h[key], axis=-1) for key in KEYS]) * (0.5 / c2[..., 0])
    dc2_dtrace = -c2[..., 0] ** 2 / 1.5
    d_a = [along(x) for x in _A_INPUTS]
    d_g = [along(x) + (d_c2 * dc2_dtrace if x != "g_xy" else 0.0) for x in _G_INPUTS]
    scale = 2 / math.sqrt(math.pi)
    I = scale * np.array([np.sum(weight * h[key], axis=-1) for key in KEYS])
    d1 = scale * np.stack([da + dg for da, dg in zip(d_a, d_g)], axis=1)
    d2 = scale * np.stack(d_g, axis=1)
    return I, d1, d2
