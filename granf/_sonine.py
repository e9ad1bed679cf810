# generated from theory/sonine.py by theory/codegen.py (SymPy 1.14.0) — do not edit
"""First-Sonine coefficients of the binary mixture (Appendices A-B),
derived in theory/sonine.py from the collision integrals."""

import math

import numpy

__all__ = ["COEFFICIENT_NAMES", "collision_coefficients", "collision_coefficients_scalar",
           "collision_coefficients_generic", "cooling_rates", "cooling_rates_scalar"]


COEFFICIENT_NAMES = ('zeta_1', 'zeta_2', 'F_11', 'G_11', 'F_12', 'G_12', 'H_12', 'F_22', 'G_22', 'F_21', 'G_21', 'H_21')


def collision_coefficients(theta_1, theta_2, mu_12, x_1, s_11, s_22, alpha_11, alpha_22, alpha_12):
    """Reduced cooling rates and collisional-moment coefficients.

    theta_i = 1/(gamma_i mu_ji), mu_12 = m1/(m1+m2), x_1 = n1/n,
    s_ii = sigma_ii/sigma_12. Returns (zeta_1, zeta_2, F_11, G_11, F_12, G_12, H_12, F_22, G_22, F_21, G_21, H_21).
    (NumPy, broadcasting)"""
    t0 = 1/numpy.sqrt(theta_1)
    t1 = theta_2**(3/2)
    t2 = t1**(-1.0)
    t3 = alpha_11**2
    t4 = numpy.sqrt(2)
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
    t17 = numpy.sqrt(t16)
    t18 = 2*t17
    t19 = x_1 - 1
    t20 = t19*t8
    t21 = theta_1**(3/2)
    t22 = t21**(-1.0)
    t23 = 1/numpy.sqrt(theta_2)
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
    t34 = (4/15)*t22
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
    t48 = t46**(-1.0)
    t49 = t19*t48
    t50 = t17*t2*t34
    t51 = (4/15)*t0*t16**(5/2)*t23
    t52 = t48*t51
    t53 = 12*theta_1
    t54 = -alpha_12*t53 + t27*t38 + 3*t27 + t28*t38 + 3*t28 + 3*t30 + 3*t31 - t53
    t55 = t36 + t54
    t56 = t43 + t54
    t57 = t48*x_1
    zeta_1 = -2/3*t0*t2*(t1*t5*(t3 - 1) - t15*t18*t20)
    zeta_2 = -2/3*t22*t23*(t18*t32*t33 - t21*t25*(t24 - 1))
    F_11 = -t34*t5*(3*alpha_11 + t3 + 2)/t8
    G_11 = -2/5*t0*t5*(2*alpha_11 - t3 + 3)
    F_12 = -t49*t50*(-t15*t47 + t40*t42 + t44*t45)
    G_12 = -t20*t44*t52
    H_12 = mu_12*t40*t49*t51
    F_22 = -4/15*t2*t25*(3*alpha_22 + t24 + 2)/mu_12
    G_22 = (2/5)*t23*t25*(2*alpha_22 - t24 + 3)
    F_21 = -t50*t57*(-t32*t47 + t42*t55 + t45*t56)
    G_21 = t33*t52*t55
    H_21 = -t51*t56*t57*t8
    return (zeta_1, zeta_2, F_11, G_11, F_12, G_12, H_12, F_22, G_22, F_21, G_21, H_21,)


def collision_coefficients_scalar(theta_1, theta_2, mu_12, x_1, s_11, s_22, alpha_11, alpha_22, alpha_12):
    """Reduced cooling rates and collisional-moment coefficients.

    theta_i = 1/(gamma_i mu_ji), mu_12 = m1/(m1+m2), x_1 = n1/n,
    s_ii = sigma_ii/sigma_12. Returns (zeta_1, zeta_2, F_11, G_11, F_12, G_12, H_12, F_22, G_22, F_21, G_21, H_21).
    (Python floats)"""
    t0 = 1/math.sqrt(theta_1)
    t1 = theta_2**(3/2)
    t2 = 1/t1
    t3 = alpha_11**2
    t4 = math.sqrt(2)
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
    t17 = math.sqrt(t16)
    t18 = 2*t17
    t19 = x_1 - 1
    t20 = t19*t8
    t21 = theta_1**(3/2)
    t22 = 1/t21
    t23 = 1/math.sqrt(theta_2)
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
    t34 = (4/15)*t22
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
    t48 = 1/t46
    t49 = t19*t48
    t50 = t17*t2*t34
    t51 = (4/15)*t0*t16**(5/2)*t23
    t52 = t48*t51
    t53 = 12*theta_1
    t54 = -alpha_12*t53 + t27*t38 + 3*t27 + t28*t38 + 3*t28 + 3*t30 + 3*t31 - t53
    t55 = t36 + t54
    t56 = t43 + t54
    t57 = t48*x_1
    zeta_1 = -2/3*t0*t2*(t1*t5*(t3 - 1) - t15*t18*t20)
    zeta_2 = -2/3*t22*t23*(t18*t32*t33 - t21*t25*(t24 - 1))
    F_11 = -t34*t5*(3*alpha_11 + t3 + 2)/t8
    G_11 = -2/5*t0*t5*(2*alpha_11 - t3 + 3)
    F_12 = -t49*t50*(-t15*t47 + t40*t42 + t44*t45)
    G_12 = -t20*t44*t52
    H_12 = mu_12*t40*t49*t51
    F_22 = -4/15*t2*t25*(3*alpha_22 + t24 + 2)/mu_12
    G_22 = (2/5)*t23*t25*(2*alpha_22 - t24 + 3)
    F_21 = -t50*t57*(-t32*t47 + t42*t55 + t45*t56)
    G_21 = t33*t52*t55
    H_21 = -t51*t56*t57*t8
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


def cooling_rates(theta_1, theta_2, mu_12, x_1, s_11, s_22, alpha_11, alpha_22, alpha_12):
    """Reduced cooling rates zeta_1*, zeta_2* (Eq. a7) alone.
    (NumPy)"""
    t0 = theta_2**(3/2)
    t1 = numpy.sqrt(2)
    t2 = mu_12 - 1
    t3 = x_1 - 1
    t4 = 2*theta_2
    t5 = alpha_12*t4
    t6 = t2*theta_1
    t7 = t2*theta_2
    t8 = alpha_12**2
    t9 = 2*numpy.sqrt(theta_1 + theta_2)
    t10 = theta_1**(3/2)
    t11 = 2*theta_1
    t12 = mu_12*theta_1
    t13 = mu_12*theta_2
    t14 = alpha_12*t11
    zeta_1 = -2/3*(s_11**2*t0*t1*x_1*(alpha_11**2 - 1) - t2*t3*t9*(2*alpha_12*t6 + t2*t5 + t4 + t5 + t6*t8 + t6 + t7*t8 + t7))/(t0*numpy.sqrt(theta_1))
    zeta_2 = -2/3*(mu_12*t9*x_1*(mu_12*t14 + mu_12*t5 - t11 + t12*t8 + t12 + t13*t8 + t13 - t14) - s_22**2*t1*t10*t3*(alpha_22**2 - 1))/(t10*numpy.sqrt(theta_2))
    return (zeta_1, zeta_2,)


def cooling_rates_scalar(theta_1, theta_2, mu_12, x_1, s_11, s_22, alpha_11, alpha_22, alpha_12):
    """Reduced cooling rates zeta_1*, zeta_2* (Eq. a7) alone.
    (Python floats)"""
    t0 = theta_2**(3/2)
    t1 = math.sqrt(2)
    t2 = mu_12 - 1
    t3 = x_1 - 1
    t4 = 2*theta_2
    t5 = alpha_12*t4
    t6 = t2*theta_1
    t7 = t2*theta_2
    t8 = alpha_12**2
    t9 = 2*math.sqrt(theta_1 + theta_2)
    t10 = theta_1**(3/2)
    t11 = 2*theta_1
    t12 = mu_12*theta_1
    t13 = mu_12*theta_2
    t14 = alpha_12*t11
    zeta_1 = -2/3*(s_11**2*t0*t1*x_1*(alpha_11**2 - 1) - t2*t3*t9*(2*alpha_12*t6 + t2*t5 + t4 + t5 + t6*t8 + t6 + t7*t8 + t7))/(t0*math.sqrt(theta_1))
    zeta_2 = -2/3*(mu_12*t9*x_1*(mu_12*t14 + mu_12*t5 - t11 + t12*t8 + t12 + t13*t8 + t13 - t14) - s_22**2*t1*t10*t3*(alpha_22**2 - 1))/(t10*math.sqrt(theta_2))
    return (zeta_1, zeta_2,)
