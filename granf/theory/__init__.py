"""Steady simple shear flow and homogeneous cooling of the binary mixture in
the first-Sonine approximation with two temperatures (Sec. III).

For a temperature ratio gamma = T1/T2 the coefficients zeta_i*, F, G, H
(generated from theory/sonine.py) fix the linear system (2.26). With
K = [[G1, H1], [H2, G2]] (G1 = G11 + G12, H1 = H12, F1 = F11 + F12, ...):

    rows 3-4 of (2.26):  K P_yy = -F          -> P_yy independent of a*
    rows 1-2 of (2.26):  K P_xy = a* P_yy     -> P_xy = a* U, U = K^-1 P_yy
    partial balance (2.19): a* P_i,xy = -(3/2) gamma_i zeta_i

so a*^2 = -(3/2) gamma_i zeta_i / U_i for i = 1, 2, and equating the two is
the closed equation (2.29) for gamma:

    R(gamma) = gamma_1 zeta_1 U_2 - gamma_2 zeta_2 U_1 = 0.

A bracket is proven, not searched for: at gamma_lo where zeta_1 = 0 the total
cooling rate x_2 gamma_2 zeta_2 is positive (collisions dissipate), so
R = -gamma_2 zeta_2 U_1 > 0; at gamma_hi where zeta_2 = 0, R = gamma_1 zeta_1 U_2 < 0
(U_i < 0: shear stresses oppose the flow; checked). Roots are found in log gamma.

Numerically (see docs/guide/numerical-range.md): the cooling rates are evaluated
in their small quantities (1 - alpha_ij, 1 - 1/gamma, 1 - gamma), a* from the
total balance (2.28), every root of R in the physical range by a scan, and
the state reached from equipartition is reported; granf.reference checks all
of it at 50 digits.
"""

from .cooling import cooling, sonine_a2
from ..vocabulary import APPROXIMATIONS
from .equations import A_STAR_RANGE, coefficients
from .roots import SCAN_POINTS
from .shear import SteadyStateBranch, solve, solve_curve

__all__ = ["APPROXIMATIONS", "A_STAR_RANGE", "SCAN_POINTS", "SteadyStateBranch", "solve", "solve_curve", "cooling",
           "sonine_a2", "coefficients"]
