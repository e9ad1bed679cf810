# generated from theory/series.py by theory/codegen.py (SymPy 1.14.0) — do not edit
"""General closed forms of the leading low-dissipation coefficients (Appendix C),
derived in theory/series.py from the derived steady-state equations."""

import numpy

__all__ = ["LEADING_NAMES", "leading_coefficients"]


LEADING_NAMES = ('alpha_0', 'gamma_0', 'a_0', 'P1_xy_1', 'P1_xy_2', 'P2_yy_1', 'P2_yy_2', 'P2_xx_1', 'P2_xx_2')


def leading_coefficients(mu, x_1, s_11, s_22):
    """alpha_0, gamma_0, a_0 (Eq. c6), P^(1)_i,xy, P^(2)_i,yy, P^(2)_i,xx for mass ratio mu = m1/m2,
    x_1 = n1/n, s_ii = sigma_ii/sigma_12 (Appendix C, derived), built step by step as
    theory/series.py:leading_steps builds them. Returns (alpha_0, gamma_0, a_0, P1_xy_1, P1_xy_2, P2_yy_1, P2_yy_2, P2_xx_1, P2_xx_2).
    """
    A_1 = (4/3)*(-numpy.sqrt(2)*s_11**2*x_1*numpy.sqrt(mu + 1) + 2*x_1 - 2)/(mu + 1)
    B_1 = (16/3)*mu*(1 - x_1)/(mu**2 + 2*mu + 1)
    A_2 = (4/3)*(numpy.sqrt(2)*mu**(7/2)*s_22**2*x_1 - numpy.sqrt(2)*mu**(7/2)*s_22**2 + 3*numpy.sqrt(2)*mu**(5/2)*s_22**2*x_1 - 3*numpy.sqrt(2)*mu**(5/2)*s_22**2 + 3*numpy.sqrt(2)*mu**(3/2)*s_22**2*x_1 - 3*numpy.sqrt(2)*mu**(3/2)*s_22**2 + numpy.sqrt(2)*numpy.sqrt(mu)*s_22**2*x_1 - numpy.sqrt(2)*numpy.sqrt(mu)*s_22**2 - 2*mu**3*x_1*numpy.sqrt(mu + 1) - 4*mu**2*x_1*numpy.sqrt(mu + 1) - 2*mu*x_1*numpy.sqrt(mu + 1))/(numpy.sqrt(mu + 1)*(mu**3 + 3*mu**2 + 3*mu + 1))
    B_2 = -16*mu*x_1/(3*mu**2 + 6*mu + 3)
    F0_11 = (8/5)*numpy.sqrt(2)*s_11**2*x_1/numpy.sqrt(mu + 1)
    G0_11 = -8/5*numpy.sqrt(2)*s_11**2*x_1/numpy.sqrt(mu + 1)
    F0_12 = (16/5)*(1 - x_1)/(mu + 1)
    G0_12 = (16/15)*(5*mu*x_1 - 5*mu + 3*x_1 - 3)/(mu**2 + 2*mu + 1)
    H0_12 = (32/15)*mu*(1 - x_1)/(mu**2 + 2*mu + 1)
    F0_22 = (8/5)*numpy.sqrt(2)*numpy.sqrt(mu)*s_22**2*(1 - x_1)/numpy.sqrt(mu + 1)
    G0_22 = (8/5)*numpy.sqrt(2)*numpy.sqrt(mu)*s_22**2*(x_1 - 1)/numpy.sqrt(mu + 1)
    F0_21 = (16/5)*mu*x_1/(mu + 1)
    G0_21 = (16/15)*mu*x_1*(-3*mu - 5)/(mu + 1)**2
    H0_21 = (32/15)*mu*x_1/(mu + 1)**2
    det_0 = -H0_12*H0_21 + (G0_11 + G0_12)*(G0_21 + G0_22)
    P0_yy_1 = H0_12*(F0_21 + F0_22)/det_0 - (F0_11 + F0_12)*(G0_21 + G0_22)/det_0
    P0_yy_2 = H0_21*(F0_11 + F0_12)/det_0 - (F0_21 + F0_22)*(G0_11 + G0_12)/det_0
    P1_xy_1 = -H0_12*P0_yy_2/det_0 + P0_yy_1*(G0_21 + G0_22)/det_0
    P1_xy_2 = -H0_21*P0_yy_1/det_0 + P0_yy_2*(G0_11 + G0_12)/det_0
    D_AB = A_1*B_2 - A_2*B_1
    alpha_0 = ((2/3)*B_1*P1_xy_2 - 2/3*B_2*P1_xy_1)/D_AB
    gamma_0 = (-2/3*A_1*P1_xy_2 + (2/3)*A_2*P1_xy_1)/D_AB
    a_0 = (1/2)*numpy.sqrt(2)/numpy.sqrt(-alpha_0)
    F2_11 = (4/15)*numpy.sqrt(2)*s_11**2*x_1*(5*alpha_0 - 9*gamma_0*(x_1 - 1))/numpy.sqrt(mu + 1)
    G2_11 = (4/5)*numpy.sqrt(2)*gamma_0*s_11**2*x_1*(x_1 - 1)/numpy.sqrt(mu + 1)
    F2_12 = (8/15)*(-5*alpha_0*mu*x_1 + 5*alpha_0*mu - 5*alpha_0*x_1 + 5*alpha_0 + 9*gamma_0*mu*x_1**2 - 11*gamma_0*mu*x_1 + 2*gamma_0*mu + 9*gamma_0*x_1**2 - 18*gamma_0*x_1 + 9*gamma_0)/(mu**2 + 2*mu + 1)
    G2_12 = (8/15)*(5*alpha_0*mu**2*x_1 - 5*alpha_0*mu**2 + 5*alpha_0*mu*x_1 - 5*alpha_0*mu - 5*gamma_0*mu**2*x_1**2 + 5*gamma_0*mu**2*x_1 - 8*gamma_0*mu*x_1**2 + 15*gamma_0*mu*x_1 - 7*gamma_0*mu - 3*gamma_0*x_1**2 + 6*gamma_0*x_1 - 3*gamma_0)/(mu**3 + 3*mu**2 + 3*mu + 1)
    H2_12 = (8/15)*mu*(-5*alpha_0*mu*x_1 + 5*alpha_0*mu - 5*alpha_0*x_1 + 5*alpha_0 + 2*gamma_0*mu*x_1**2 - 2*gamma_0*mu + 2*gamma_0*x_1**2 - 4*gamma_0*x_1 + 2*gamma_0)/(mu**3 + 3*mu**2 + 3*mu + 1)
    F2_22 = -4/15*numpy.sqrt(2)*numpy.sqrt(mu)*s_22**2*(5*alpha_0 - 9*gamma_0*x_1)*(x_1 - 1)/numpy.sqrt(mu + 1)
    G2_22 = (4/5)*numpy.sqrt(2)*gamma_0*numpy.sqrt(mu)*s_22**2*x_1*(1 - x_1)/numpy.sqrt(mu + 1)
    F2_21 = (8/15)*mu*x_1*(-7*gamma_0*mu + (mu + 1)*(5*alpha_0 - 9*gamma_0*x_1 + 7*gamma_0))/(mu + 1)**2
    G2_21 = -8/15*mu*x_1*(4*gamma_0*mu**2 - mu*(mu + 1)*(5*alpha_0 - 2*gamma_0*x_1 + 9*gamma_0) + 5*(mu + 1)**2*(alpha_0 - gamma_0*x_1 + gamma_0))/(mu + 1)**3
    H2_21 = (8/15)*mu*x_1*(5*alpha_0*mu + 5*alpha_0 - 2*gamma_0*mu*x_1 - 2*gamma_0*x_1 + 4*gamma_0)/(mu**3 + 3*mu**2 + 3*mu + 1)
    P2_yy_1 = H0_12*(F2_21 + F2_22 + H2_21*P0_yy_1 + P0_yy_2*(G2_21 + G2_22))/det_0 - (G0_21 + G0_22)*(F2_11 + F2_12 + H2_12*P0_yy_2 + P0_yy_1*(G2_11 + G2_12))/det_0
    P2_xx_1 = -2*P2_yy_1 + gamma_0*(3 - 3*x_1)
    P2_yy_2 = H0_21*(F2_11 + F2_12 + H2_12*P0_yy_2 + P0_yy_1*(G2_11 + G2_12))/det_0 - (G0_11 + G0_12)*(F2_21 + F2_22 + H2_21*P0_yy_1 + P0_yy_2*(G2_21 + G2_22))/det_0
    P2_xx_2 = -2*P2_yy_2 - 3*gamma_0*x_1
    return (alpha_0, gamma_0, a_0, P1_xy_1, P1_xy_2, P2_yy_1, P2_yy_2, P2_xx_1, P2_xx_2,)
