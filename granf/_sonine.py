# generated from theory/sonine.py by theory/codegen.py (SymPy 1.14.0) — do not edit
"""First-Sonine coefficients of the binary mixture (Appendices A-B),
derived in theory/sonine.py from the collision integrals."""

import math

import numpy

__all__ = ["COEFFICIENT_NAMES", "collision_coefficients", "collision_coefficients_scalar",
           "collision_coefficients_generic", "cooling_rates_small", "cooling_rates_small_scalar",
           "cooling_rates_small_dlog_gamma", "cooling_rates_small_dlog_gamma_scalar"]


COEFFICIENT_NAMES = ('zeta_1', 'zeta_2', 'F_11', 'G_11', 'F_12', 'G_12', 'H_12', 'F_22', 'G_22', 'F_21', 'G_21', 'H_21')


def collision_coefficients(theta_1, theta_2, mu_12, mu_21, x_1, x_2, s_11, s_22, alpha_11, alpha_22, alpha_12):
    """Reduced cooling rates and collisional-moment coefficients.

    theta_i = 1/(gamma_i mu_ji), mu_12 = m1/(m1+m2), mu_21 = m2/(m1+m2), x_i = n_i/n,
    s_ii = sigma_ii/sigma_12. Returns (zeta_1, zeta_2, F_11, G_11, F_12, G_12, H_12, F_22, G_22, F_21, G_21, H_21).
    (NumPy, broadcasting)"""
    t0 = 1/numpy.sqrt(theta_1)
    t1 = theta_2**(3/2)
    t2 = t1**(-1.0)
    t3 = alpha_11**2
    t4 = numpy.sqrt(2)
    t5 = s_11**2*t4*x_1
    t6 = 2*theta_2
    t7 = mu_21*theta_1
    t8 = mu_21*theta_2
    t9 = alpha_12*t6
    t10 = alpha_12*t7
    t11 = alpha_12**2
    t12 = t11*t7
    t13 = t11*t8
    t14 = mu_21*t9 + 2*t10 + t12 + t13 - t6 + t7 + t8 - t9
    t15 = theta_1 + theta_2
    t16 = numpy.sqrt(t15)
    t17 = 2*t16
    t18 = mu_21*x_2
    t19 = theta_1**(3/2)
    t20 = t19**(-1.0)
    t21 = 1/numpy.sqrt(theta_2)
    t22 = alpha_22**2
    t23 = s_22**2*t4*x_2
    t24 = 2*theta_1
    t25 = mu_12*theta_1
    t26 = mu_12*theta_2
    t27 = alpha_12*t24
    t28 = t11*t25
    t29 = t11*t26
    t30 = mu_12*t27 + mu_12*t9 - t24 + t25 + t26 - t27 + t28 + t29
    t31 = mu_12*x_1
    t32 = (4/15)*t20
    t33 = 10*alpha_12 + 10
    t34 = t33*theta_2
    t35 = 12*theta_2
    t36 = 6*alpha_12
    t37 = -alpha_12*t35 + 6*t10 + 3*t12 + 3*t13 - t35 + t36*t8 + 3*t7 + 3*t8
    t38 = t34 + t37
    t39 = t15**2
    t40 = t39*theta_1
    t41 = t33*theta_1
    t42 = t37 - t41
    t43 = t39*theta_2
    t44 = theta_1**3 + 3*theta_1**2*theta_2 + 3*theta_1*theta_2**2 + theta_2**3
    t45 = 5*t44
    t46 = t44**(-1.0)
    t47 = t46*x_2
    t48 = t16*t2*t32
    t49 = (4/15)*t0*t15**(5/2)*t21
    t50 = t46*t49
    t51 = 12*theta_1
    t52 = -alpha_12*t51 + t25*t36 + 3*t25 + t26*t36 + 3*t26 + 3*t28 + 3*t29 - t51
    t53 = -t34 + t52
    t54 = t41 + t52
    t55 = t46*x_1
    zeta_1 = -2/3*t0*t2*(t1*t5*(t3 - 1) + t14*t17*t18)
    zeta_2 = -2/3*t20*t21*(t17*t30*t31 + t19*t23*(t22 - 1))
    F_11 = t32*t5*(3*alpha_11 + t3 + 2)/mu_21
    G_11 = -2/5*t0*t5*(2*alpha_11 - t3 + 3)
    F_12 = -t47*t48*(-t14*t45 + t38*t40 + t42*t43)
    G_12 = t18*t42*t50
    H_12 = mu_12*t38*t47*t49
    F_22 = (4/15)*t2*t23*(3*alpha_22 + t22 + 2)/mu_12
    G_22 = -2/5*t21*t23*(2*alpha_22 - t22 + 3)
    F_21 = -t48*t55*(-t30*t45 + t40*t53 + t43*t54)
    G_21 = t31*t50*t53
    H_21 = mu_21*t49*t54*t55
    return (zeta_1, zeta_2, F_11, G_11, F_12, G_12, H_12, F_22, G_22, F_21, G_21, H_21,)


def collision_coefficients_scalar(theta_1, theta_2, mu_12, mu_21, x_1, x_2, s_11, s_22, alpha_11, alpha_22, alpha_12):
    """Reduced cooling rates and collisional-moment coefficients.

    theta_i = 1/(gamma_i mu_ji), mu_12 = m1/(m1+m2), mu_21 = m2/(m1+m2), x_i = n_i/n,
    s_ii = sigma_ii/sigma_12. Returns (zeta_1, zeta_2, F_11, G_11, F_12, G_12, H_12, F_22, G_22, F_21, G_21, H_21).
    (Python floats)"""
    t0 = 1/math.sqrt(theta_1)
    t1 = theta_2**(3/2)
    t2 = 1/t1
    t3 = alpha_11**2
    t4 = math.sqrt(2)
    t5 = s_11**2*t4*x_1
    t6 = 2*theta_2
    t7 = mu_21*theta_1
    t8 = mu_21*theta_2
    t9 = alpha_12*t6
    t10 = alpha_12*t7
    t11 = alpha_12**2
    t12 = t11*t7
    t13 = t11*t8
    t14 = mu_21*t9 + 2*t10 + t12 + t13 - t6 + t7 + t8 - t9
    t15 = theta_1 + theta_2
    t16 = math.sqrt(t15)
    t17 = 2*t16
    t18 = mu_21*x_2
    t19 = theta_1**(3/2)
    t20 = 1/t19
    t21 = 1/math.sqrt(theta_2)
    t22 = alpha_22**2
    t23 = s_22**2*t4*x_2
    t24 = 2*theta_1
    t25 = mu_12*theta_1
    t26 = mu_12*theta_2
    t27 = alpha_12*t24
    t28 = t11*t25
    t29 = t11*t26
    t30 = mu_12*t27 + mu_12*t9 - t24 + t25 + t26 - t27 + t28 + t29
    t31 = mu_12*x_1
    t32 = (4/15)*t20
    t33 = 10*alpha_12 + 10
    t34 = t33*theta_2
    t35 = 12*theta_2
    t36 = 6*alpha_12
    t37 = -alpha_12*t35 + 6*t10 + 3*t12 + 3*t13 - t35 + t36*t8 + 3*t7 + 3*t8
    t38 = t34 + t37
    t39 = t15**2
    t40 = t39*theta_1
    t41 = t33*theta_1
    t42 = t37 - t41
    t43 = t39*theta_2
    t44 = theta_1**3 + 3*theta_1**2*theta_2 + 3*theta_1*theta_2**2 + theta_2**3
    t45 = 5*t44
    t46 = 1/t44
    t47 = t46*x_2
    t48 = t16*t2*t32
    t49 = (4/15)*t0*t15**(5/2)*t21
    t50 = t46*t49
    t51 = 12*theta_1
    t52 = -alpha_12*t51 + t25*t36 + 3*t25 + t26*t36 + 3*t26 + 3*t28 + 3*t29 - t51
    t53 = -t34 + t52
    t54 = t41 + t52
    t55 = t46*x_1
    zeta_1 = -2/3*t0*t2*(t1*t5*(t3 - 1) + t14*t17*t18)
    zeta_2 = -2/3*t20*t21*(t17*t30*t31 + t19*t23*(t22 - 1))
    F_11 = t32*t5*(3*alpha_11 + t3 + 2)/mu_21
    G_11 = -2/5*t0*t5*(2*alpha_11 - t3 + 3)
    F_12 = -t47*t48*(-t14*t45 + t38*t40 + t42*t43)
    G_12 = t18*t42*t50
    H_12 = mu_12*t38*t47*t49
    F_22 = (4/15)*t2*t23*(3*alpha_22 + t22 + 2)/mu_12
    G_22 = -2/5*t21*t23*(2*alpha_22 - t22 + 3)
    F_21 = -t48*t55*(-t30*t45 + t40*t53 + t43*t54)
    G_21 = t31*t50*t53
    H_21 = mu_21*t49*t54*t55
    return (zeta_1, zeta_2, F_11, G_11, F_12, G_12, H_12, F_22, G_22, F_21, G_21, H_21,)


def collision_coefficients_generic(theta_1, theta_2, mu_12, x_1, s_11, s_22, alpha_11, alpha_22, alpha_12, ops):
    """Reduced cooling rates and collisional-moment coefficients.

    theta_i = 1/(gamma_i mu_ji), mu_12 = m1/(m1+m2), x_1 = n1/n,
    s_ii = sigma_ii/sigma_12. Returns (zeta_1, zeta_2, F_11, G_11, F_12, G_12, H_12, F_22, G_22, F_21, G_21, H_21).
    (any number type; ops supplies sqrt, rat, halfpow)"""
    sqrt, rat, halfpow = ops.sqrt, ops.rat, ops.halfpow
    t0 = halfpow(theta_1, -1)
    t1 = halfpow(theta_2, 3)
    t2 = (1/t1)
    t3 = alpha_11**2
    t4 = sqrt(2)
    t5 = s_11**2*t4*x_1
    t6 = 2*theta_2
    t7 = alpha_12*t6
    t8 = mu_12 - 1
    t9 = t8*theta_1
    t10 = t8*theta_2
    t11 = alpha_12*t9
    t12 = alpha_12**2
    t13 = t12*t9
    t14 = t10*t12
    t15 = t10 + 2*t11 + t13 + t14 + t6 + t7*t8 + t7 + t9
    t16 = theta_1 + theta_2
    t17 = sqrt(t16)
    t18 = 2*t17
    t19 = x_1 - 1
    t20 = t19*t8
    t21 = halfpow(theta_1, 3)
    t22 = (1/t21)
    t23 = halfpow(theta_2, -1)
    t24 = alpha_22**2
    t25 = s_22**2*t19*t4
    t26 = 2*theta_1
    t27 = mu_12*theta_1
    t28 = mu_12*theta_2
    t29 = alpha_12*t26
    t30 = t12*t27
    t31 = t12*t28
    t32 = mu_12*t29 + mu_12*t7 - t26 + t27 + t28 - t29 + t30 + t31
    t33 = mu_12*x_1
    t34 = (rat(4, 15))*t22
    t35 = 10*alpha_12 + 10
    t36 = -t35*theta_2
    t37 = 12*theta_2
    t38 = 6*alpha_12
    t39 = alpha_12*t37 + t10*t38 + 3*t10 + 6*t11 + 3*t13 + 3*t14 + t37 + 3*t9
    t40 = t36 + t39
    t41 = t16**2
    t42 = t41*theta_1
    t43 = t35*theta_1
    t44 = t39 + t43
    t45 = t41*theta_2
    t46 = theta_1**3 + 3*theta_1**2*theta_2 + 3*theta_1*theta_2**2 + theta_2**3
    t47 = 5*t46
    t48 = (1/t46)
    t49 = t19*t48
    t50 = t17*t2*t34
    t51 = (rat(4, 15))*t0*halfpow(t16, 5)*t23
    t52 = t48*t51
    t53 = 12*theta_1
    t54 = -alpha_12*t53 + t27*t38 + 3*t27 + t28*t38 + 3*t28 + 3*t30 + 3*t31 - t53
    t55 = t36 + t54
    t56 = t43 + t54
    t57 = t48*x_1
    zeta_1 = -rat(2, 3)*t0*t2*(t1*t5*(t3 - 1) - t15*t18*t20)
    zeta_2 = -rat(2, 3)*t22*t23*(t18*t32*t33 - t21*t25*(t24 - 1))
    F_11 = -t34*t5*(3*alpha_11 + t3 + 2)/t8
    G_11 = -rat(2, 5)*t0*t5*(2*alpha_11 - t3 + 3)
    F_12 = -t49*t50*(-t15*t47 + t40*t42 + t44*t45)
    G_12 = -t20*t44*t52
    H_12 = mu_12*t40*t49*t51
    F_22 = -rat(4, 15)*t2*t25*(3*alpha_22 + t24 + 2)/mu_12
    G_22 = (rat(2, 5))*t23*t25*(2*alpha_22 - t24 + 3)
    F_21 = -t50*t57*(-t32*t47 + t42*t55 + t45*t56)
    G_21 = t33*t52*t55
    H_21 = -t51*t56*t57*t8
    return (zeta_1, zeta_2, F_11, G_11, F_12, G_12, H_12, F_22, G_22, F_21, G_21, H_21,)


def cooling_rates_small(theta_1, theta_2, mu_12, mu_21, x_1, x_2, s_11, s_22, e_11, e_22, e_12, d_1, d_2):
    """zeta_1*, zeta_2* and the total zeta* = sum_i x_i gamma_i zeta_i* (Eq. a7) in the
    quantities that vanish at the elastic, equipartitioned state: e_ij = 1 - alpha_ij,
    d_1 = 1 - 1/gamma, d_2 = 1 - gamma; mu_21 and x_2 are given, not formed as 1 - mu_12,
    1 - x_1. No cancellation: full relative accuracy as alpha -> 1.
    (NumPy)"""
    t0 = 1/numpy.sqrt(theta_1)
    t1 = numpy.sqrt(2)
    t2 = e_11*s_11**2*t1*(e_11 - 2)
    t3 = -e_12
    t4 = e_12 - 2
    t5 = mu_12*t4
    t6 = mu_21*t4
    t7 = 1/numpy.sqrt(theta_2)
    t8 = 2*numpy.sqrt(theta_1 + theta_2)
    t9 = t7*t8*x_2
    t10 = e_22*s_22**2*t1*(e_22 - 2)
    t11 = t0*x_1
    zeta_1 = -2/3*t0*(t2*x_1 + t6*t9*(-d_1*t5 - t3))
    zeta_2 = -2/3*t7*(t10*x_2 + t11*t5*t8*(-d_2*t6 - t3))
    zeta = -2/3*e_12*t11*t4*t9*(theta_2**(-1.0) + theta_1**(-1.0)) - 2/3*t2*x_1**2/(mu_21*theta_1**(3/2)) - 2/3*t10*x_2**2/(mu_12*theta_2**(3/2))
    return (zeta_1, zeta_2, zeta,)


def cooling_rates_small_scalar(theta_1, theta_2, mu_12, mu_21, x_1, x_2, s_11, s_22, e_11, e_22, e_12, d_1, d_2):
    """zeta_1*, zeta_2* and the total zeta* = sum_i x_i gamma_i zeta_i* (Eq. a7) in the
    quantities that vanish at the elastic, equipartitioned state: e_ij = 1 - alpha_ij,
    d_1 = 1 - 1/gamma, d_2 = 1 - gamma; mu_21 and x_2 are given, not formed as 1 - mu_12,
    1 - x_1. No cancellation: full relative accuracy as alpha -> 1.
    (Python floats)"""
    t0 = 1/math.sqrt(theta_1)
    t1 = math.sqrt(2)
    t2 = e_11*s_11**2*t1*(e_11 - 2)
    t3 = -e_12
    t4 = e_12 - 2
    t5 = mu_12*t4
    t6 = mu_21*t4
    t7 = 1/math.sqrt(theta_2)
    t8 = 2*math.sqrt(theta_1 + theta_2)
    t9 = t7*t8*x_2
    t10 = e_22*s_22**2*t1*(e_22 - 2)
    t11 = t0*x_1
    zeta_1 = -2/3*t0*(t2*x_1 + t6*t9*(-d_1*t5 - t3))
    zeta_2 = -2/3*t7*(t10*x_2 + t11*t5*t8*(-d_2*t6 - t3))
    zeta = -2/3*e_12*t11*t4*t9*(1/theta_2 + 1/theta_1) - 2/3*t2*x_1**2/(mu_21*theta_1**(3/2)) - 2/3*t10*x_2**2/(mu_12*theta_2**(3/2))
    return (zeta_1, zeta_2, zeta,)


def cooling_rates_small_dlog_gamma(theta_1, theta_2, mu_12, mu_21, x_1, x_2, s_11, s_22, e_11, e_22, e_12, d_1, d_2, dtheta_1, dtheta_2, dd_1, dd_2):
    """d zeta_1*, d zeta_2* along log gamma, from the derivatives dtheta_i, dd_i of theta_i
    and d_i (the arguments of cooling_rates_small, then those). (NumPy)"""
    t0 = 1/numpy.sqrt(theta_1)
    t1 = 1/numpy.sqrt(theta_2)
    t2 = e_12 - 2
    t3 = t2**2
    t4 = numpy.sqrt(theta_1 + theta_2)
    t5 = t4**(-1.0)
    t6 = theta_2**(-1.0)
    t7 = t4*t6
    t8 = -e_12
    t9 = mu_12*t2
    t10 = -d_1*t9 - t8
    t11 = mu_21*t2
    t12 = 2*t1*t10*t11*x_2
    t13 = numpy.sqrt(2)
    t14 = theta_1**(-1.0)
    t15 = t14*t4
    t16 = -d_2*t11 - t8
    t17 = 2*t0*t16*t9*x_1
    dzeta_1 = (1/3)*t0*(4*dd_1*mu_12*mu_21*t1*t3*t4*x_2 - dtheta_1*(-e_11*s_11**2*t13*t14*x_1*(e_11 - 2) + 2*mu_21*t1*t10*t2*t5*x_2 - t12*t15) - dtheta_2*t12*(t5 - t7))
    dzeta_2 = (1/3)*t1*(4*dd_2*mu_12*mu_21*t0*t3*t4*x_1 - dtheta_1*t17*(-t15 + t5) - dtheta_2*(-e_22*s_22**2*t13*t6*x_2*(e_22 - 2) + 2*mu_12*t0*t16*t2*t5*x_1 - t17*t7))
    return (dzeta_1, dzeta_2,)


def cooling_rates_small_dlog_gamma_scalar(theta_1, theta_2, mu_12, mu_21, x_1, x_2, s_11, s_22, e_11, e_22, e_12, d_1, d_2, dtheta_1, dtheta_2, dd_1, dd_2):
    """d zeta_1*, d zeta_2* along log gamma, from the derivatives dtheta_i, dd_i of theta_i
    and d_i (the arguments of cooling_rates_small, then those). (Python floats)"""
    t0 = 1/math.sqrt(theta_1)
    t1 = 1/math.sqrt(theta_2)
    t2 = e_12 - 2
    t3 = t2**2
    t4 = math.sqrt(theta_1 + theta_2)
    t5 = 1/t4
    t6 = 1/theta_2
    t7 = t4*t6
    t8 = -e_12
    t9 = mu_12*t2
    t10 = -d_1*t9 - t8
    t11 = mu_21*t2
    t12 = 2*t1*t10*t11*x_2
    t13 = math.sqrt(2)
    t14 = 1/theta_1
    t15 = t14*t4
    t16 = -d_2*t11 - t8
    t17 = 2*t0*t16*t9*x_1
    dzeta_1 = (1/3)*t0*(4*dd_1*mu_12*mu_21*t1*t3*t4*x_2 - dtheta_1*(-e_11*s_11**2*t13*t14*x_1*(e_11 - 2) + 2*mu_21*t1*t10*t2*t5*x_2 - t12*t15) - dtheta_2*t12*(t5 - t7))
    dzeta_2 = (1/3)*t1*(4*dd_2*mu_12*mu_21*t0*t3*t4*x_1 - dtheta_1*t17*(-t15 + t5) - dtheta_2*(-e_22*s_22**2*t13*t6*x_2*(e_22 - 2) + 2*mu_12*t0*t16*t2*t5*x_1 - t17*t7))
    return (dzeta_1, dzeta_2,)
