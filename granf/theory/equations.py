"""The steady-state functions of the first-Sonine equations, as functions of
log gamma: every evaluation the solvers make goes through here (Sec. III,
the generated coefficients of granf/_sonine.py)."""

from __future__ import annotations

import math

import numpy as np

from .. import _sonine
from ..mixture import Mixture

LOG_GAMMA_LIMIT = 60.0  # |log gamma| beyond this is outside double precision work
A_STAR_RANGE = (1e-100, 1e100)  # a prescribed a*: T* = 1/a*^2 and P_xy = a* U stay in double range


def _parameters(m: Mixture, alpha_11=None, alpha_22=None, alpha_12=None):
    """Generated-code arguments other than theta_1, theta_2 (mu_21 and x_2
    given, never formed as 1 - mu_12, 1 - x_1)."""
    return (m.mu12, m.mu21, m.x1, m.x2, m.sigma11_over_sigma12, m.sigma22_over_sigma12,
            m.alpha_11 if alpha_11 is None else alpha_11,
            m.alpha_22 if alpha_22 is None else alpha_22,
            m.alpha_12 if alpha_12 is None else alpha_12)


def coefficients(mixture: Mixture, gamma: float = 1.0) -> dict[str, float]:
    """zeta_i*, F_ij, G_ij, H_ij at temperature ratio gamma (Appendices A-B)."""
    _, _, th1, th2, _, _ = kinematics(Lane(mixture, *mixture.alphas), math.log(gamma), True)
    values = _sonine.collision_coefficients_scalar(th1, th2, *_parameters(mixture))
    return dict(zip(_sonine.COEFFICIENT_NAMES, values))


def _linear_solution(c):
    """P_yy and U = P_xy/a* per species from the coefficient tuple (2.26-2.27)."""
    z1, z2, F11, G11, F12, G12, H12, F22, G22, F21, G21, H21 = c
    G1, G2, H1, H2, F1, F2 = G11 + G12, G22 + G21, H12, H21, F11 + F12, F22 + F21
    det = G1 * G2 - H1 * H2
    Pyy1 = -(G2 * F1 - H1 * F2) / det
    Pyy2 = -(G1 * F2 - H2 * F1) / det
    U1 = (G2 * Pyy1 - H1 * Pyy2) / det
    U2 = (G1 * Pyy2 - H2 * Pyy1) / det
    return z1, z2, Pyy1, Pyy2, U1, U2


# --- the steady-state functions of log gamma -------------------------------------------
#
# Everything the solvers evaluate goes through steady_terms. Near alpha = 1 and
# gamma = 1 the cooling rates are small differences of O(1) terms; the
# generated cooling_rates_small takes the small quantities themselves
# (e_ij = 1 - alpha_ij, d_1 = 1 - 1/gamma = -expm1(-lg), d_2 = 1 - gamma =
# -expm1(lg)) so they keep full relative accuracy. a* comes from the total
# energy balance (2.28), a sum of positive terms: the partial balance (2.19)
# of a scarce or light species is ill conditioned.

class Lane:
    """Mixture parameters prepared once for the generated functions."""

    def __init__(self, m: Mixture, a11, a22, a12):
        self.m = m
        self.coefficient_args = _parameters(m, a11, a22, a12)
        self.small_args = (m.mu12, m.mu21, m.x1, m.x2, m.sigma11_over_sigma12, m.sigma22_over_sigma12,
                           1.0 - a11, 1.0 - a22, 1.0 - a12)


def kinematics(lane: Lane, lg, scalar: bool):
    """gamma_1, gamma_2, theta_1, theta_2 and d_1 = 1 - 1/gamma, d_2 = 1 - gamma at lg."""
    m = lane.m
    xp = math if scalar else np
    em, ep, ex = xp.expm1(lg), xp.expm1(-lg), xp.exp(lg)
    g2 = 1.0 / (m.x2 + m.x1 * ex)                 # (2.25): 1 + x_1 (gamma - 1), without cancellation
    g1 = ex * g2
    return g1, g2, 1.0 / (g1 * m.mu21), 1.0 / (g2 * m.mu12), -ep, -em


def cooling_rates(lane: Lane, lg, scalar: bool):
    """(zeta_1*, zeta_2*, zeta*) at log gamma = lg, in their small quantities."""
    _, _, th1, th2, d1, d2 = kinematics(lane, lg, scalar)
    rates = _sonine.cooling_rates_small_scalar if scalar else _sonine.cooling_rates_small
    return rates(th1, th2, *lane.small_args, d1, d2)


def steady_terms(lane: Lane, lg, scalar: bool):
    """(g1, g2, zeta_1, zeta_2, zeta, P_yy1, P_yy2, U1, U2) at log gamma = lg."""
    g1, g2, th1, th2, d1, d2 = kinematics(lane, lg, scalar)
    if scalar:
        coefficients_of, rates_of = _sonine.collision_coefficients_scalar, _sonine.cooling_rates_small_scalar
    else:
        coefficients_of, rates_of = _sonine.collision_coefficients, _sonine.cooling_rates_small
    _, _, Pyy1, Pyy2, U1, U2 = _linear_solution(coefficients_of(th1, th2, *lane.coefficient_args))
    z1, z2, zt = rates_of(th1, th2, *lane.small_args, d1, d2)
    return g1, g2, z1, z2, zt, Pyy1, Pyy2, U1, U2


def residual(lane: Lane, lg, scalar: bool):
    """R = gamma_1 zeta_1 U_2 - gamma_2 zeta_2 U_1 of (2.29); R > 0 means that at
    the common a* species 1 gains energy relative to species 2, so gamma grows."""
    g1, g2, z1, z2, _, _, _, U1, U2 = steady_terms(lane, lg, scalar)
    return g1 * z1 * U2 - g2 * z2 * U1


