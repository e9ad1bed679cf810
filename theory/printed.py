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


def printed_appendix_c(alpha_0: sp.Symbol, gamma_0: sp.Symbol) -> dict[str, tuple[sp.Expr, sp.Expr]]:
    """Eqs. (c7)-(c13) as printed: name -> (value at a* = 0, coefficient of a*^2),
    species 2 by 1 <-> 2, alpha_0 -> alpha_0, gamma_0 -> -gamma_0 as the text says."""
    mu12, x1, s11, s22 = M["mu_12"], M["x_1"], M["s_11"], M["s_22"]

    def species(mu12, mu21, x1, x2, s11, g0):
        r = sp.sqrt(2 * mu21) * x1 * s11**2
        F11 = sp.Rational(8, 5) * r
        G11 = -sp.Rational(8, 5) * r
        F12 = sp.Rational(16, 5) * mu21 * x2
        G12 = -sp.Rational(16, 15) * x2 * mu21 * (3 + 2 * mu12)
        H12 = sp.Rational(16, 15) * x2 * mu12
        return {
            "F_11": (F11, F11 * (sp.Rational(5, 6) * alpha_0 - sp.Rational(3, 2) * x2 * g0)),            # (c7)
            "G_11": (G11, G11 * sp.Rational(1, 2) * g0 * x2),                                               # (c8)
            "F_12": (F12, F12 * (5 * alpha_0 + g0 * (9 * x2 - 7 * mu12)) / 6),                              # (c9)
            "G_12": (G12, G12 * (5 * alpha_0 * mu12 - g0 * (4 * mu12**2 + mu12 * (2 * x1 - 1) + 3 * (x1 - 1)))
                     / (2 * (3 + 2 * mu12))),                                                                # (c10)
            "H_12": (H12, H12 * sp.Rational(3, 2) * mu21 * (alpha_0 - 2 * g0 * mu12)),                      # (c11)
        }

    one = species(mu12, 1 - mu12, x1, 1 - x1, s11, gamma_0)
    two = species(1 - mu12, mu12, 1 - x1, x1, s22, -gamma_0)
    rename = {"F_11": "F_22", "G_11": "G_22", "F_12": "F_21", "G_12": "G_21", "H_12": "H_21"}
    out = dict(one)
    out.update({rename[k]: v for k, v in two.items()})
    mu21, x2 = 1 - mu12, 1 - x1
    out["zeta_1"] = (sp.Integer(0), -sp.Rational(4, 3) * ((sp.sqrt(2 * mu21) * s11**2 * x1 + 2 * mu21 * x2) * alpha_0
                                                        - 4 * mu21 * mu12 * x2 * gamma_0))                     # (c12)
    out["zeta_2"] = (sp.Integer(0), -sp.Rational(4, 3) * ((sp.sqrt(2 * mu12) * s22**2 * x2 + 2 * mu12 * x1) * alpha_0
                                                        + 4 * mu12 * mu21 * x1 * gamma_0))                     # (c13)
    return out


def printed_p1_xy(F, G, H) -> tuple[sp.Expr, sp.Expr]:
    """Eq. (c17) for species 1, and species 2 by 1 <-> 2, from the order-0 F, G, H."""
    def one(F11, F12, F22, F21, G11, G12, G22, G21, H12, H21):
        num = (H12 * (F22 + F21) * (G11 + G22 + G12 + G21)
               - (F11 + F12) * ((G22 + G21) ** 2 + H12 * H21))
        return num / ((G11 + G12) * (G22 + G21) - H12 * H21) ** 2
    p1 = one(F["F_11"], F["F_12"], F["F_22"], F["F_21"], G["G_11"], G["G_12"], G["G_22"], G["G_21"], H["H_12"], H["H_21"])
    p2 = one(F["F_22"], F["F_21"], F["F_11"], F["F_12"], G["G_22"], G["G_21"], G["G_11"], G["G_12"], H["H_21"], H["H_12"])
    return p1, p2
