"""The equations of the scale-mixture-a2 closure: steady shear and homogeneous cooling.

Each species i is a scale mixture of two anisotropic Gaussians with one
anisotropy C_i: a share w_i at temperature T_i (1 + e_a), the rest at
T_i (1 + e_b). The two points are the Gauss quadrature of an inverse-gamma
law for the temperature with mean 1 and variance a2_i, so that the
isotropic part has the fourth cumulant a2_i and a power-law (Student-t)
tail; w_i follows from a2_i alone, with no fitted constant (two_point_rule):

    e_a, e_b = (r +- sqrt(r^2 + 4 a2_i))/2,  r = 4 a2_i/(1 - a2_i),  w_i = -e_b / sqrt(r^2 + 4 a2_i).

Where a2_i < 0 (in shear a heavy tracer in a nearly elastic bath; the
cooling state at alpha > 0.71) the two nodes are a complex-conjugate
pair: the moments are the analytic continuation of the same formulas, and
real. To first order in a2 the scale mixture is the Sonine one
(sum_p w_p f_M(T_p) = f_M [1 + a2 S2] + O(a2^2)), so it shares quadratic-a2's
a2-linear terms.

The collisional moments are sums over the four populations' pairs of the
exact Gaussian-pair integrals (granf.theory.gaussian_pairs: every order in
C, where quadratic-a2 and quadratic-a2-strict keep the second). The
equations are those of the other a2 closures (Q1, Q2 of
docs/formulas/closures.md) in the same unknowns z = (C_1, C_2, a2_1, a2_2,
a*, log gamma) and with the same scaling,

    R_i,kl = 2 theta_i [a* (delta_kx M_i,yl + delta_lx M_i,yk) - coll_i,kl],
    R_i,4  = theta_i^2 [4 a* <V^2 V_x V_y>_i - coll_i,4],

M_i = (I + C_i)/(2 theta_i), <V^2 V_x V_y>_i = (1 + a2_i)(tr M_i M_i,xy +
2 (M_i.M_i)_xy) (Isserlis, each population's M scaled by 1 + e), and
coll_i = pi^-1/2 sum_j x_j s_ij^2 sum_pq w_p w_q I[h](S_ip, S_jq).
Its accuracy over the validity map is in docs/guide/closures.md; the
exploration that chose it is research/closure_scale_mixture.py.
"""

from __future__ import annotations

import math

import numpy as np

from .._theory_kernel import granf_theory_api as _theory_api
from .equations import Lane, kinematics
from .gaussian_pairs import pair_integrals_jacobian_of_components, pair_integrals_of_components, tangent_rule
from .unknowns import unknowns

_U = unknowns("quadratic-a2")      # its unknowns, by name: C_1, C_2 (xx, yy, xy), a2_1, a2_2, a*, log gamma

__all__ = ["NEAR_ELASTIC", "RESIDUALS", "too_near_elastic", "two_point_rule", "two_point_rule_derivatives", "residuals",
           "residuals_and_jacobian", "stability_jacobian", "cooling_balances", "cooling_jacobian", "cooling_state"]

# Within this of elastic (every pair; 1 - 1e-5 is evaluated) the closure is not evaluated. Its pair
# integrals are O(1) sums whose balance is O(1 - alpha), so in floating point its equations keep
# ~1e-16/(1 - alpha) relative (1e-10 at 1 - 1e-6, checked at 50 digits), and its small unknowns
# (C ~ (1 - alpha)^1/2, a2 ~ 1 - alpha) less: at 1 - 1e-6 Newton's steps stall at 1e-7 of them for
# some grid mixtures (mass ratio 1e3, size ratio 10). quadratic-a2-strict, which differs from it at
# O((1 - alpha)^1/2), has cancellation-free forms there.
NEAR_ELASTIC = 5e-6
RESIDUALS = ("R1_xx", "R1_yy", "R1_zz", "R1_xy", "R1_4", "R2_xx", "R2_yy", "R2_zz", "R2_xy", "R2_4")
_ROOT_PI = math.sqrt(math.pi)


def too_near_elastic(lane: Lane):
    """Where every 1 - alpha_ij is below NEAR_ELASTIC (an array for a curve)."""
    e11, e22, e12 = lane.small_args[6:]
    return np.maximum(np.maximum(e11, e22), e12) < NEAR_ELASTIC


def two_point_rule(a2):
    """The share w of the hot population and the shifts e_a, e_b of the two:
    the two-point Gauss quadrature of the inverse-gamma law with mean 1 and
    variance a2. Its nodes 1 + e match the law's first four moments: e_a,
    e_b are the roots of e^2 - r e - a2 (their sum is mu_3 / a2 =
    r = 4 a2/(1 - a2), their product -a2), and w makes the mean 1.

    The pair (w_p, e_p) is a symmetric function of the roots, so the rule is
    analytic in a2 through a2 = 0 (where w = 1/2 and both shifts vanish) and
    continues to a2 < 0, where the roots are a complex-conjugate pair: pass
    a complex a2 there."""
    a2 = np.asarray(a2)
    r = 4 * a2 / (1 - a2)
    root = np.sqrt(r * r + 4 * a2)
    ea, eb = (r + root) / 2, (r - root) / 2
    with np.errstate(invalid="ignore", divide="ignore"):
        w = np.where(root == 0, 0.5, -eb / np.where(root == 0, 1, root))
    return w, ea, eb


def _populations(theta, z):
    """The shares (w, 1 - w) of each species' two populations and their
    covariance entries (xx, yy, zz, xy): arrays (2 species, 2 populations, ...);
    complex where an a2 < 0."""
    C = np.array([[z[k] for k in _U.c(1)], [z[k] for k in _U.c(2)]])     # (2, 3, ...)
    a2 = np.stack([z[_U.a2(1)], z[_U.a2(2)]])
    if np.any(a2 < 0):      # the nodes of the two-point rule are then a complex-conjugate pair
        a2 = a2.astype(complex)
    w, ea, eb = two_point_rule(a2)
    scale = np.stack([1 + ea, 1 + eb], axis=1) / (2 * theta[:, None])        # S_p = (1 + e_p)(I + C_i)/(2 theta_i)
    base = (1 + C[:, 0], 1 + C[:, 1], 1 - C[:, 0] - C[:, 1], C[:, 2])
    entries = tuple(scale * v[:, None] for v in base)
    return np.stack([w, 1 - w], axis=1), entries


# the 16 ordered pairs (species i, population p; species j, population q)
_I, _P, _J, _Q = (np.array(v) for v in zip(*[(i, p, j, q) for i in (0, 1) for p in (0, 1) for j in (0, 1) for q in (0, 1)]))


def _constants(lane: Lane) -> tuple[np.ndarray, np.ndarray]:
    """k_ij = mu_ji (1 + alpha_ij), shape (2, 2) + the alphas' shape (a
    curve's), and factor_ij = x_j s_ij^2 / sqrt(pi), (2, 2)."""
    m = lane.m
    a11, a22, a12 = lane.coefficient_args[6:]
    if np.ndim(a11) == np.ndim(a22) == np.ndim(a12) == 0:      # one mixture: floats, no broadcasting
        k = np.array([[0.5 * (1 + a11), m.mu21 * (1 + a12)], [m.mu12 * (1 + a12), 0.5 * (1 + a22)]], dtype=float)
    else:
        a11, a22, a12 = np.broadcast_arrays(*(np.asarray(v, dtype=float) for v in (a11, a22, a12)))
        k = np.array([[0.5 * (1 + a11), m.mu21 * (1 + a12)], [m.mu12 * (1 + a12), 0.5 * (1 + a22)]])
    factor = np.array([[m.x1 * m.sigma11_over_sigma12**2, m.x2], [m.x1, m.x2 * m.sigma22_over_sigma12**2]])
    return k, factor / _ROOT_PI


def _k_at(k: np.ndarray, shape: tuple) -> np.ndarray:
    """k broadcast to (2, 2) + shape, its axes aligned with shape's trailing ones."""
    return np.broadcast_to(k.reshape((2, 2) + (1,) * (len(shape) - (k.ndim - 2)) + k.shape[2:]), (2, 2) + shape)


def _collisions(theta, z, k, factor):
    """coll_i (the 5 components of gaussian_pairs.KEYS), shape (2 species, 5, n),
    at n points in NumPy (complex where an a2 < 0): theta (2, n), z (10, n),
    k (2, 2, n)."""
    share, entries = _populations(theta, z)
    weight = share[_I, _P] * share[_J, _Q] * factor[_I, _J][:, None]
    I = pair_integrals_of_components(tuple(e[_I, _P] for e in entries), tuple(e[_J, _Q] for e in entries),
                                     k[_I, _J])                                    # (5, 16, n)
    I = I * weight
    # summed over conjugate populations the imaginary parts cancel to round-off
    return np.real(np.stack([I[:, :8].sum(axis=1), I[:, 8:].sum(axis=1)]))


def _numpy_residuals(z, theta, k, factor):
    """R at n points, NumPy's path: z (10, n), theta (2, n), k (2, 2, n)."""
    with np.errstate(invalid="ignore", divide="ignore", over="ignore"):    # a wild Newton iterate: NaN, which the
        coll = _collisions(theta, z, k, factor)                           # solvers reject (as the compiled path's)
    out = []
    for i in (0, 1):
        th = theta[i]
        cxx, cyy, cxy = (z[k] for k in _U.c(i + 1))
        stream = _streaming(th, cxx, cyy, cxy, z[_U.a2(i + 1)])
        out.append(np.stack([2 * th] * 4 + [th**2]) * (z[_U.a_star] * stream - coll[i]))
    return np.concatenate(out)


def _compiled_residuals(z, theta, k, factor):
    """R at n points, compiled (fortran/granf_gaussian_pairs.f90; every a2 >= 0):
    k (2, 2, n) or (2, 2, 1) for all."""
    return _theory_api.scale_mixture_residuals(z, theta, k, factor, *tangent_rule())


def _streaming(theta, cxx, cyy, cxy, a2):
    """(delta_kx M_yl + delta_lx M_yk) for xx, yy, zz, xy and 4 <V^2 V_x V_y>."""
    mxx, myy, mzz, mxy = (1 + cxx) / (2 * theta), (1 + cyy) / (2 * theta), (1 - cxx - cyy) / (2 * theta), cxy / (2 * theta)
    v2vxvy = (1 + a2) * ((mxx + myy + mzz) * mxy + 2 * (mxx * mxy + mxy * myy))
    zero = 0.0 * mxx
    return np.stack([2 * mxy, zero, zero, myy, 4 * v2vxvy])


def residuals(lane: Lane, z, compiled: bool = True) -> np.ndarray:
    """R (RESIDUALS) at z = (C_1, C_2, a2_1, a2_2, a*, log gamma), each
    entry of z an array (or a float; they broadcast); shape (10, ...).
    Compiled (fortran/granf_gaussian_pairs.f90) at every point where both
    a2 >= 0; NumPy's complex arithmetic takes the continuation to a2 < 0
    (and every point with `compiled=False`)."""
    if len({np.shape(v) for v in z}) > 1:
        z = np.broadcast_arrays(*(np.asarray(v, dtype=float) for v in z))
    Z = np.array(z, dtype=float)                                     # (10, ...)
    shape = Z.shape[1:]
    Z = Z.reshape(10, -1)
    _, _, th1, th2, _, _ = kinematics(lane, Z[_U.log_gamma], False)
    theta = np.array([th1, th2])
    k, factor = _constants(lane)
    k = k.reshape(2, 2, 1) if k.ndim == 2 else _k_at(k, shape).reshape(2, 2, -1)
    continued = (Z[_U.a2(1)] < 0) | (Z[_U.a2(2)] < 0) if compiled else np.ones(Z.shape[1], bool)
    if not continued.any():
        return _compiled_residuals(Z, theta, k, factor).reshape((10,) + shape)
    R = np.empty_like(Z)
    for path, points in ((_compiled_residuals, ~continued), (_numpy_residuals, continued)):
        if points.any():
            kp = k if k.shape[-1] == 1 else k[..., points]
            R[:, points] = path(Z[:, points], theta[:, points],
                                np.broadcast_to(kp, (2, 2, points.sum())) if path is _numpy_residuals else kp, factor)
    return R.reshape((10,) + shape)


def two_point_rule_derivatives(a2):
    """d/d a2 of two_point_rule's (w, e_a, e_b), from the same closed forms.
    Each is singular at a2 = 0 (the nodes move as sqrt(a2)); the sums over
    the two populations they enter are not, so near 0 their terms cancel
    and keep about 1e-16/sqrt(|a2|) relative (see residuals_and_jacobian)."""
    a2 = np.asarray(a2)
    r = 4 * a2 / (1 - a2)
    dr = 4 / (1 - a2) ** 2
    root = np.sqrt(r * r + 4 * a2)
    droot = (r * dr + 2) / root
    eb = (r - root) / 2
    deb = (dr - droot) / 2
    return (eb * droot - deb * root) / root**2, (dr + droot) / 2, deb


# Where |a2| is below this, the Jacobian is taken at a2 = +-this: the terms of
# two_point_rule_derivatives cancel to ~1e-16/sqrt(|a2|), and the Jacobian
# moves by O(|a2|) across the shift, so both stay near 1e-11 relative.
_A2_SHIFT = 1e-11


def _collisions_jacobian(theta, dtheta, z, k, factor):
    """coll_i (2, 5, n) as _collisions, and its exact derivatives in the
    unknowns z (2, 5, 10, n): the chain rule through the two-point rule, the
    populations' covariances S_ip = (1 + e_p)(I + C_i)/(2 theta_i) (theta_i
    a function of log gamma, dtheta its derivative) and the pair integrals'
    exact Jacobian (gaussian_pairs.pair_integrals_jacobian_of_components).
    NumPy, complex where an a2 < 0 (the real part is returned)."""
    n = z.shape[1]
    a2 = np.stack([z[_U.a2(1)], z[_U.a2(2)]]).astype(float)
    small = np.abs(a2) < _A2_SHIFT
    a2 = np.where(small, np.where(a2 < 0, -_A2_SHIFT, _A2_SHIFT), a2)
    if np.any(a2 < 0):
        a2 = a2.astype(complex)
    w, ea, eb = two_point_rule(a2)
    dw, dea, deb = two_point_rule_derivatives(a2)
    C = np.array([[z[k] for k in _U.c(1)], [z[k] for k in _U.c(2)]])          # (2, 3, n)
    base = np.stack([1 + C[:, 0], 1 + C[:, 1], 1 - C[:, 0] - C[:, 1], C[:, 2]], axis=1) / (2 * theta[:, None])
    dbase_dC = np.array([[1, 0, -1, 0], [0, 1, -1, 0], [0, 0, 0, 1]], dtype=float)  # (C_xx, C_yy, C_xy) x entries
    e = np.stack([ea, eb], axis=1)                                           # (2 species, 2 populations, n)
    de = np.stack([dea, deb], axis=1)
    share = np.stack([w, 1 - w], axis=1)
    dshare = np.stack([dw, -dw], axis=1)
    S = (1 + e)[:, :, None] * base[:, None]                                  # (2, 2, 4, n)
    dS = np.zeros((2, 2, 4, 10, n), dtype=S.dtype)
    for i in (0, 1):
        for col, d in zip(_U.c(i + 1), dbase_dC):
            dS[i, :, :, col] = (1 + e[i])[:, None] * (d[:, None] / (2 * theta[i]))[None]
        dS[i, :, :, _U.a2(i + 1)] = de[i][:, None] * base[i][None]
        dS[i, :, :, _U.log_gamma] = -S[i] * (dtheta[i] / theta[i])
    I, d1, d2 = pair_integrals_jacobian_of_components(tuple(S[_I, _P, c] for c in range(4)),
                                                      tuple(S[_J, _Q, c] for c in range(4)), k[_I, _J])
    # I (5, 16, n); d1, d2 (5, 4, 16, n); dS[_I, _P] (16, 4, 10, n)
    dI = np.einsum("mepn,pezn->mzpn", d1, dS[_I, _P]) + np.einsum("mepn,pezn->mzpn", d2, dS[_J, _Q])
    f = factor[_I, _J][:, None]
    weight = share[_I, _P] * share[_J, _Q] * f                               # (16, n)
    dweight = np.zeros((16, 10, n), dtype=weight.dtype)
    for i in (0, 1):
        col = _U.a2(i + 1)
        dweight[:, col] += np.where(_I == i, 1, 0)[:, None] * dshare[_I, _P] * share[_J, _Q] * f
        dweight[:, col] += np.where(_J == i, 1, 0)[:, None] * share[_I, _P] * dshare[_J, _Q] * f
    dcoll = dweight[None] * I[:, :, None] + weight[None, :, None] * np.moveaxis(dI, 1, 2)   # (5, 16, 10, n)
    coll = I * weight
    return (np.real(np.stack([coll[:, :8].sum(axis=1), coll[:, 8:].sum(axis=1)])),
            np.real(np.stack([dcoll[:, :8].sum(axis=1), dcoll[:, 8:].sum(axis=1)])))


def _streaming_jacobian(theta, dtheta, cxx, cyy, cxy, a2):
    """_streaming's derivatives in (C_xx, C_yy, C_xy, a2, log gamma) of one
    species: (5 components, 5, n). M = (I + C)/(2 theta) is linear in C and
    goes as 1/theta; <V^2 V_x V_y> as 1/theta^2."""
    s = _streaming(theta, cxx, cyy, cxy, a2)
    q = 1 / (2 * theta)
    mxx, myy, mxy = (1 + cxx) * q, (1 + cyy) * q, cxy * q
    zero = 0.0 * mxx
    v4 = 4 * (1 + a2)
    d_cxx = np.stack([zero, zero, zero, zero, v4 * mxy * 2 * q])
    d_cyy = np.stack([zero, zero, zero, q, v4 * mxy * 2 * q])
    d_cxy = np.stack([2 * q, zero, zero, zero, v4 * q * (3 * q + 2 * mxx + 2 * myy)])
    d_a2 = np.stack([zero, zero, zero, zero, s[4] / (1 + a2)])
    d_lg = np.stack([-s[0], zero, zero, -s[3], -2 * s[4]]) * (dtheta / theta)
    return s, np.stack([d_cxx, d_cyy, d_cxy, d_a2, d_lg], axis=1)


def _theta_and_derivative(lane: Lane, lg, scalar: bool) -> tuple[tuple, tuple]:
    """(theta_1, theta_2) at log gamma lg and their derivatives in it:
    theta_i = 1/(gamma_i mu_ji) with gamma_2 = 1/(x_2 + x_1 e^lg) and
    gamma_1 = e^lg gamma_2, so dtheta_1 = -theta_1 x_2 gamma_2 and
    dtheta_2 = theta_2 x_1 gamma_1."""
    g1, g2, th1, th2, _, _ = kinematics(lane, lg, scalar)
    return (th1, th2), (-th1 * lane.m.x2 * g2, th2 * lane.m.x1 * g1)


def _compiled_jacobian(z, theta, dtheta, k, factor):
    """R (10, n) and J (10, 10, n), compiled (fortran/granf_gaussian_pairs.f90;
    every a2 >= 0): k (2, 2, n) or (2, 2, 1) for all."""
    t, wt = tangent_rule()
    return _theory_api.scale_mixture_jacobian(z, np.stack([theta, dtheta], axis=1), k, factor, np.stack([t, wt], axis=1))


def _numpy_jacobian(z, theta, dtheta, k, factor):
    """J (10, 10, n), NumPy's path (the continuation to a2 < 0 included)."""
    with np.errstate(invalid="ignore", divide="ignore", over="ignore"):   # a wild iterate: NaN, rejected
        coll, dcoll = _collisions_jacobian(theta, dtheta, z, k, factor)
    J = np.zeros((10, 10, z.shape[1]))
    a_star = z[_U.a_star]
    for i in (0, 1):
        th, dth = theta[i], dtheta[i]
        cols = [*_U.c(i + 1), _U.a2(i + 1), _U.log_gamma]
        stream, dstream = _streaming_jacobian(th, dth, *(z[c] for c in _U.c(i + 1)), z[_U.a2(i + 1)])
        pre = np.stack([2 * th] * 4 + [th**2])
        dpre = np.stack([2 * dth] * 4 + [2 * th * dth])
        rows = slice(5 * i, 5 * i + 5)
        J[rows] = -pre[:, None] * dcoll[i]
        for c, col in enumerate(cols):
            J[rows, col] += pre * a_star * dstream[:, c]
        J[rows, _U.log_gamma] += dpre * (a_star * stream - coll[i])
        J[rows, _U.a_star] = pre * stream
    return J


def residuals_and_jacobian(lane: Lane, z, log_gamma: bool = False,
                           compiled: bool = True) -> tuple[np.ndarray, np.ndarray]:
    """R and its exact dR/dz in every unknown but log gamma, shape (10, 9, ...),
    or with `log_gamma` in every unknown, (10, 10, ...): the chain rule of
    _collisions_jacobian and _streaming_jacobian, no differences; compiled
    where both a2 >= 0 (unless `compiled=False`), as residuals is."""
    z = np.array([np.asarray(v, dtype=float) for v in z])            # (10, ...)
    shape = z.shape[1:]
    Z = z.reshape(10, -1)
    theta, dtheta = (np.array(v) for v in _theta_and_derivative(lane, Z[_U.log_gamma], False))
    k, factor = _constants(lane)
    k = k.reshape(2, 2, 1) if k.ndim == 2 else _k_at(k, shape).reshape(2, 2, -1)
    continued = (Z[_U.a2(1)] < 0) | (Z[_U.a2(2)] < 0) if compiled else np.ones(Z.shape[1], bool)
    R = np.empty_like(Z)
    J = np.empty((10, 10, Z.shape[1]))
    if not continued.all():
        kp = k if k.shape[-1] == 1 else k[..., ~continued]
        R[:, ~continued], J[..., ~continued] = _compiled_jacobian(Z[:, ~continued], theta[:, ~continued],
                                                                  dtheta[:, ~continued], kp, factor)
    if continued.any():
        kp = np.broadcast_to(k if k.shape[-1] == 1 else k[..., continued], (2, 2, int(continued.sum())))
        R[:, continued] = _numpy_residuals(Z[:, continued], theta[:, continued], kp, factor)
        J[..., continued] = _numpy_jacobian(Z[:, continued], theta[:, continued], dtheta[:, continued], kp, factor)
    J = J.reshape((10, 10) + shape)
    return R.reshape((10,) + shape), (J if log_gamma else J[:, :9])


# --- homogeneous cooling (C = 0) -------------------------------------------------------

def cooling_balances(lane: Lane, lg: float, a2_1: float, a2_2: float) -> tuple[float, float, float, float]:
    """(zeta_1*, zeta_2*, R_1,4, R_2,4) at log gamma lg and the a2's, for the
    isotropic scale mixtures of the homogeneous cooling state (Q3, and Q4 kept
    whole, not linearised):

        zeta_i* = -2 theta_i pi^-1/2 sum_j x_j s_ij^2 sum_pq w_p w_q I2_one(p, q),
        R_i,4   = theta_i^2 [2 zeta_i* <V^4>_i + pi^-1/2 sum_j x_j s_ij^2 sum_pq w_p w_q I4_one(p, q)],

    with <V^4>_i = (1 + a2_i) 15/(4 theta_i^2) and I2_one, I4_one the isotropic
    Gaussian pair's integrals (granf/_closures.py's pair_unlike at C = 0, exact
    there). Where a2_i < 0, as it is near alpha = 1, the quadrature's two
    nodes are a complex-conjugate pair: the moments are the analytic
    continuation of the same formulas and come out real (the imaginary parts
    cancel to round-off and are dropped)."""
    from .._closures import UNLIKE_NAMES, pair_unlike     # NumPy's: it takes complex temperatures
    m = lane.m
    a11, a22, a12 = lane.coefficient_args[6:]
    _, _, th1, th2, _, _ = kinematics(lane, lg, True)
    pops = []
    for th, a2 in ((th1, a2_1), (th2, a2_2)):
        w, ea, eb = (complex(v) for v in two_point_rule(complex(a2)))
        pops.append([(w, th / (1 + ea)), (1 - w, th / (1 + eb))])
    i2, i4 = UNLIKE_NAMES.index("I2_one"), UNLIKE_NAMES.index("I4_one")
    mu = ((0.5, m.mu21), (m.mu12, 0.5))
    alpha = ((a11, a12), (a12, a22))
    size = ((m.sigma11_over_sigma12, 1.0), (1.0, m.sigma22_over_sigma12))
    out = []
    for i, th, a2 in ((0, th1, a2_1), (1, th2, a2_2)):
        e2 = e4 = 0j
        for j in (0, 1):
            f = (m.x1, m.x2)[j] * size[i][j] ** 2 / _ROOT_PI
            for wp, tp in pops[i]:
                for wq, tq in pops[j]:
                    c = pair_unlike(np.complex128(tp), np.complex128(tq), mu[i][j], alpha[i][j])
                    e2 += f * wp * wq * c[i2]
                    e4 += f * wp * wq * c[i4]
        zeta = -2 * th * e2.real
        out.append((zeta, th**2 * (2 * zeta * (1 + a2) * 15 / (4 * th**2) + e4.real)))
    return out[0][0], out[1][0], out[0][1], out[1][1]


def cooling_jacobian(lane: Lane, lg: float, a2_1: float, a2_2: float) -> tuple[np.ndarray, np.ndarray]:
    """F = (zeta_1* - zeta_2*, R_1,4, R_2,4) of cooling_balances and its exact
    Jacobian in u = (log gamma, a2_1, a2_2): the chain rule through the
    two-point rule, the populations' temperatures theta_i/(1 + e_p) and the
    isotropic pair's generated theta-derivatives (pair_unlike_dtheta).
    Where |a2_i| < _A2_SHIFT the Jacobian is taken at +-_A2_SHIFT (as in
    _collisions_jacobian)."""
    from .._closures import UNLIKE_NAMES, pair_unlike, pair_unlike_dtheta
    m = lane.m
    a11, a22, a12 = lane.coefficient_args[6:]
    theta, dtheta = _theta_and_derivative(lane, lg, True)
    a2 = (a2_1, a2_2)
    pops, dpops = [], []          # per species: (w, t) of each population; (dw/da2, dt/dlg, dt/da2)
    for th, dth, x in zip(theta, dtheta, a2):
        xs = x if abs(x) >= _A2_SHIFT else math.copysign(_A2_SHIFT, x)
        w, ea, eb = (complex(v) for v in two_point_rule(complex(xs)))
        dw, dea, deb = (complex(v) for v in two_point_rule_derivatives(complex(xs)))
        pops.append([(w, th / (1 + ea)), (1 - w, th / (1 + eb))])
        dpops.append([(dw, dth / (1 + ea), -th * dea / (1 + ea) ** 2),
                      (-dw, dth / (1 + eb), -th * deb / (1 + eb) ** 2)])
    i2, i4 = UNLIKE_NAMES.index("I2_one"), UNLIKE_NAMES.index("I4_one")
    n = len(UNLIKE_NAMES)
    mu = ((0.5, m.mu21), (m.mu12, 0.5))
    alpha = ((a11, a12), (a12, a22))
    size = ((m.sigma11_over_sigma12, 1.0), (1.0, m.sigma22_over_sigma12))
    zeta, dzeta, r4, dr4 = [], [], [], []
    for i in (0, 1):
        e2, e4 = 0j, 0j
        de2, de4 = np.zeros(3, complex), np.zeros(3, complex)     # d/d (lg, a2_1, a2_2)
        for j in (0, 1):
            f = (m.x1, m.x2)[j] * size[i][j] ** 2 / _ROOT_PI
            for (wp, tp), (dwp, dtp_lg, dtp_a2) in zip(pops[i], dpops[i]):
                for (wq, tq), (dwq, dtq_lg, dtq_a2) in zip(pops[j], dpops[j]):
                    c = pair_unlike(np.complex128(tp), np.complex128(tq), mu[i][j], alpha[i][j])
                    d = pair_unlike_dtheta(np.complex128(tp), np.complex128(tq), mu[i][j], alpha[i][j])
                    for out, idx in ((0, i2), (1, i4)):
                        ci, di, dj = c[idx], d[idx], d[n + idx]
                        grad = np.zeros(3, complex)
                        grad[0] = wp * wq * (di * dtp_lg + dj * dtq_lg)
                        grad[1 + i] += dwp * wq * ci + wp * wq * di * dtp_a2
                        grad[1 + j] += wp * dwq * ci + wp * wq * dj * dtq_a2
                        if out == 0:
                            e2 += f * wp * wq * ci
                            de2 += f * grad
                        else:
                            e4 += f * wp * wq * ci
                            de4 += f * grad
        th, dth = theta[i], dtheta[i]
        z_i = -2 * th * e2.real
        dz_i = -2 * (np.array([dth, 0.0, 0.0]) * e2.real + th * de2.real)
        r = 7.5 * z_i * (1 + a2[i]) + th**2 * e4.real           # 2 zeta (1 + a2) 15/(4 theta^2) theta^2
        dr = 7.5 * dz_i * (1 + a2[i]) + np.array([2 * th * dth * e4.real, 0.0, 0.0]) + th**2 * de4.real
        dr[1 + i] += 7.5 * z_i
        zeta.append(z_i)
        dzeta.append(dz_i)
        r4.append(r)
        dr4.append(dr)
    F = np.array([zeta[0] - zeta[1], r4[0], r4[1]])
    return F, np.array([dzeta[0] - dzeta[1], dr4[0], dr4[1]])


def cooling_state(lane: Lane, start: tuple[float, float, float], tol: float = 1e-13,
                  iterations: int = 40) -> tuple[np.ndarray, bool]:
    """The homogeneous cooling state: zeta_1* = zeta_2* and R_1,4 = R_2,4 = 0
    in u = (log gamma, a2_1, a2_2), by Newton's method with the exact
    Jacobian (cooling_jacobian) from `start` (quadratic-a2's state, the same
    to first order in a2). Returns (u, converged)."""
    def F(u):
        z1, z2, r1, r2 = cooling_balances(lane, *u)
        return np.array([z1 - z2, r1, r2])
    u = np.array(start, dtype=float)
    final = False
    for _ in range(iterations):
        R = F(u)
        J = cooling_jacobian(lane, *u)[1]
        try:
            step = np.linalg.solve(J, -R)
        except np.linalg.LinAlgError:
            return u, False
        u = u + step
        if not np.all(np.isfinite(u)):
            return u, False
        if final:
            return u, True
        # floors: log gamma 1 and a2 1e-2, so that steps at round-off (a2 crosses 0 near alpha = 0.71) count
        final = bool(np.all(np.abs(step) <= tol * np.maximum(np.abs(u), [1.0, 1e-2, 1e-2])))
    return u, False


def stability_jacobian(lane: Lane, z) -> np.ndarray:
    """dR/dz (10 x 10) at one point, exact (residuals_and_jacobian), for the
    linear stability (closures.growth_rate): near elastic the slow mode is
    O(1 - alpha), which differences of R, with its round-off, would blur."""
    return residuals_and_jacobian(lane, np.asarray(z, dtype=float), log_gamma=True)[1]
