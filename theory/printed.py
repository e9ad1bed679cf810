"""Appendices A and B *as printed* in the paper, transcribed from the LaTeX
source, kept only to be compared with the derivation (:mod:`.sonine`).
Do not build on these: where they disagree with the derivation the print is
wrong (theory/ERRATA.md)."""

from __future__ import annotations

import sympy as sp

from .sonine import MIXTURE_SYMBOLS as M

__all__ = ["printed_coefficients"]


def _pair(thi, thj, muij, xi, xj, sii, aii, aij):
    """Eqs. (a7), (b5), (b8)-(b11) for species i with partner j."""
    muji = 1 - muij
    zeta = (sp.Rational(2, 3) * sp.sqrt(2) * sii**2 * xi * thi ** sp.Rational(-1, 2) * (1 - aii**2)
            + sp.Rational(4, 3) * xj * muji * sp.sqrt((thi + thj) / (thi * thj)) * (1 + aij)
            * (2 - muji * (1 + aij) * (thi + thj) / thj))                                          # (a7)
    lam = 2 * (muij * thj - muji * thi) / (thi + thj) + muji / 2 * (3 - aij)                       # (b5)
    F_ii = (sp.Rational(4, 15) * sp.sqrt(2) / muji * xi * sii**2 * thi ** sp.Rational(-3, 2)
            * (1 + aii) * (2 + aii))                                                               # (b8)
    G_ii = -sp.Rational(2, 5) * sp.sqrt(2) * xi * sii**2 * thi ** sp.Rational(-1, 2) * (1 + aii) * (3 - aii)
    F_ij = (sp.Rational(4, 3) * xj * (1 + aij) * ((thi + thj) / (thi * thj)) ** sp.Rational(3, 2)
            * (lam / 5 + muji / 2 * (1 + aij)))                                                    # (b9)
    G_ij = (-sp.Rational(8, 3) * xj * muji * (1 + aij) * sp.sqrt(thi / (thj * (thi + thj)))
            * (1 + sp.Rational(3, 5) * lam * (thi + thj) / thi))                                   # (b10)
    H_ij = (sp.Rational(8, 3) * xj * muij * (1 + aij) * sp.sqrt(thj / (thi * (thi + thj)))
            * (1 - sp.Rational(3, 5) * lam * (thi + thj) / thj))                                   # (b11)
    return zeta, F_ii, G_ii, F_ij, G_ij, H_ij


def printed_coefficients() -> dict[str, sp.Expr]:
    th1, th2, mu12, x1 = M["theta_1"], M["theta_2"], M["mu_12"], M["x_1"]
    z1, F11, G11, F12, G12, H12 = _pair(th1, th2, mu12, x1, 1 - x1, M["s_11"], M["alpha_11"], M["alpha_12"])
    z2, F22, G22, F21, G21, H21 = _pair(th2, th1, 1 - mu12, 1 - x1, x1, M["s_22"], M["alpha_22"], M["alpha_12"])
    return {"zeta_1": z1, "zeta_2": z2, "F_11": F11, "G_11": G11, "F_12": F12, "G_12": G12, "H_12": H12,
            "F_22": F22, "G_22": G22, "F_21": F21, "G_21": G21, "H_21": H21}
