"""Collision integrals of two anisotropic Gaussians, exact in the anisotropy.

The closures of :mod:`.closures` expand every pair integral (a3) to second
order in C_i, C_j. Where the anisotropy is large (C_xx = 0.78 for the heavy
species at mu = 10, alpha = 0.6) that truncation is 1% off for the unlike
pair and 6% for the heavy species' own yy integral
(research/closure_scale_mixture.py). Here the same integrals,

    I[h] = E_{V1 ~ N(0, S1), V2 ~ N(0, S2)} int ds Theta(s.g)(s.g)[h(V1'') - h(V1)]   (a3)

for h = V_k V_l and h = V^4, are derived for any covariances S1, S2 (an
anisotropic Gaussian of each particle; a species made of several Gaussians
sums them). The hemisphere integral (:func:`.closures.hemisphere_integrals`)
is a polynomial in V1, g and |g| with only odd powers of |g|, so

    |g| int ds ... = P(V1, g)  (a polynomial: |g|^2 = g.g),

and 1/|g| = (2/sqrt(pi)) int_0^oo exp(-u^2 g.g) du turns the average into

    I[h] = (2/sqrt(pi)) int_0^oo du det(I + 2 u^2 Sg)^(-1/2) E_u[P],          (G1)

where Sg = S1 + S2 and E_u is the mean over (V1, g) jointly Gaussian with the
covariance tilted by exp(-u^2 g.g):

    Lambda = [[S1, S1], [S1, Sg]],
    Lambda_u = Lambda - [S1; Sg] 2u^2 (I + 2u^2 Sg)^-1 [S1, Sg].              (G2)

E_u[P] is Isserlis' theorem: a polynomial in the entries of Lambda_u, derived
here once (:func:`tilted_integrands`). The u-integral is left to the numeric
side (granf/theory/gaussian_pairs.py): with u = tan(phi)/sqrt(2 tr(Sg)/3) its
integrand is analytic on [0, pi/2], and Gauss-Legendre converges
exponentially (14 nodes: 1.5e-11 at the validity map's largest anisotropy, 16:
3e-13, against an independent nested quadrature).

In simple shear the covariances have no xz, yz entries; the z components of
V1 and g then decouple from x, y, which leaves 13 entries of Lambda_u
(:data:`LAMBDA_ENTRIES`), each a function of S1, Sg and 2u^2
(:func:`tilted_covariance`). The collision rule enters only through
k = mu_ji (1 + alpha_ij): V1'' = V1 - k (s.g) s.
"""

from __future__ import annotations

from functools import lru_cache

import sympy as sp

from . import closures, sonine

__all__ = ["KEYS", "LAMBDA_ENTRIES", "LAMBDA", "K", "Z", "S1", "SG", "U2", "isserlis", "tilted_covariance",
           "tilted_integrands"]

KEYS = ("xx", "yy", "zz", "xy", "V4")          # h = V_k V_l (the components), h = V^4

Z = sp.symbols("v1_x v1_y v1_z g_x g_y g_z", real=True)     # (V1, g)
K = sp.Symbol("k", positive=True)                           # mu_ji (1 + alpha_ij)


def _block(a: int, b: int) -> bool:
    """Whether Lambda_ab can be nonzero in simple shear: z pairs only with z."""
    return (a % 3 == 2) == (b % 3 == 2)


LAMBDA_ENTRIES = tuple((a, b) for a in range(6) for b in range(a, 6) if _block(a, b))
LAMBDA = sp.Matrix(6, 6, lambda a, b: sp.Symbol(f"L{min(a, b)}{max(a, b)}", real=True) if _block(a, b) else 0)
S1 = sp.symbols("a_xx a_yy a_zz a_xy", real=True)       # the entries of S1 (xx, yy, zz, xy)
SG = sp.symbols("g_xx g_yy g_zz g_xy", real=True)       # and of Sg = S1 + S2
U2 = sp.Symbol("u2", positive=True)                      # 2 u^2


def _shear_matrix(e) -> sp.Matrix:
    xx, yy, zz, xy = e
    return sp.Matrix([[xx, xy, 0], [xy, yy, 0], [0, 0, zz]])


@lru_cache(maxsize=None)
def tilted_covariance() -> dict[str, sp.Expr]:
    """The entries of Lambda_u (Eq. G2) in the order of LAMBDA_ENTRIES, as
    L{a}{b}, and det, the determinant of P = I + 2u^2 Sg (the weight of
    (G1) is det^-1/2). With Lambda = [[S1, S1], [S1, Sg]] (g = V1 - V2),
    (G2) is, block by block, Sg P^-1 for (g, g), S1 P^-1 for (V1, g) and
    S1 - 2u^2 S1 P^-1 S1 for (V1, V1) (P - 2u^2 Sg = I). P^-1 is taken by
    its blocks, the xy block's adjugate over its determinant and 1/P_zz, and
    each entry is one polynomial over its block's determinant (sp.cancel:
    its numerator has no spurious cancellation, as gxy (1 + 2u^2 gxx) -
    2u^2 gxx gxy would; 50-digit checks give the same worst relative error,
    1.5e-12 at 2u^2 = 3e4, as the blockwise form)."""
    s1, sg = _shear_matrix(S1), _shear_matrix(SG)
    P = sp.eye(3) + U2 * sg
    det_xy = P[0, 0] * P[1, 1] - P[0, 1] ** 2
    inverse = sp.Matrix([[P[1, 1] / det_xy, -P[0, 1] / det_xy, 0], [-P[0, 1] / det_xy, P[0, 0] / det_xy, 0],
                         [0, 0, 1 / P[2, 2]]])
    blocks = {"11": s1 - U2 * s1 * inverse * s1, "1g": s1 * inverse, "gg": sg * inverse}
    out = {}
    for a, b in LAMBDA_ENTRIES:
        block = ("1" if a < 3 else "g") + ("1" if b < 3 else "g")
        out[f"L{a}{b}"] = sp.cancel(blocks[block][a % 3, b % 3])
    out["det"] = sp.expand(det_xy * P[2, 2])
    return out


def isserlis(expr: sp.Expr, z: tuple[sp.Symbol, ...], cov: sp.Matrix) -> sp.Expr:
    """E over z ~ N(0, cov) of a polynomial in z (Isserlis' theorem, 1918):
    each monomial's mean is the sum over its pairings of the products of
    covariances; odd monomials vanish."""
    memo: dict[tuple[int, ...], sp.Expr] = {}

    def pairings(idx: tuple[int, ...]) -> sp.Expr:
        if not idx:
            return sp.Integer(1)
        if idx not in memo:
            first, rest = idx[0], idx[1:]
            memo[idx] = sp.Add(*(cov[first, rest[k]] * pairings(rest[:k] + rest[k + 1:]) for k in range(len(rest))))
        return memo[idx]

    out = []
    for exps, coeff in sp.Poly(sp.expand(expr), *z).terms():
        idx = tuple(k for k, e in enumerate(exps) for _ in range(e))
        if len(idx) % 2 == 0:
            out.append(coeff * pairings(idx))
    return sp.expand(sp.Add(*out))


def _polynomial_part(expr: sp.Expr) -> sp.Expr:
    """|g| times a hemisphere integral, with V1, g as Z and |g|^2 as g.g."""
    e = sp.expand(expr * sonine.r)
    e = e.subs({**{v: Z[k] for k, v in enumerate(sonine.V1_SYMBOLS)},
                **{sonine.X[k]: Z[3 + k] for k in range(3)}}, simultaneous=True)
    g2 = Z[3] ** 2 + Z[4] ** 2 + Z[5] ** 2
    out = sp.Integer(0)
    for (p,), coeff in sp.Poly(e, sonine.r).terms():
        if p % 2:
            raise ValueError(f"|g|^{p - 1} in a hemisphere integral: not odd, so (G1) does not apply")
        out += coeff * g2 ** (p // 2)
    return out


@lru_cache(maxsize=None)
def tilted_integrands() -> dict[str, sp.Expr]:
    """E_u[P] of (G1) for each of KEYS: polynomials in the entries of
    Lambda_u (LAMBDA's symbols) and k."""
    alpha_of_k = K / sonine.mu_ji - 1
    out = {}
    for key, e in closures.hemisphere_integrals(False).items():
        if key not in KEYS:
            continue
        e = sp.expand(e.subs(sonine.alpha, alpha_of_k))
        if sonine.mu_ji in e.free_symbols:
            raise ValueError(f"{key}: the collision rule enters through more than mu (1 + alpha)")
        out[key] = isserlis(_polynomial_part(e), Z, LAMBDA)
    return out


COVARIANCE_INPUTS = (*S1, *SG, U2)


@lru_cache(maxsize=None)
def tilted_covariance_derivatives() -> dict[tuple[str, str], sp.Expr]:
    """The nonzero partial derivatives of tilted_covariance()'s outputs (each
    L_ab, then det) in each of COVARIANCE_INPUTS (S1's entries, Sg's, u2),
    keyed (output, input), outputs in order and inputs in order within each:
    the chain rule of the pair integrals' exact Jacobian
    (granf.theory.gaussian_pairs.pair_integrals_jacobian_of_components)."""
    out = {}
    for name, expr in tilted_covariance().items():
        for x in COVARIANCE_INPUTS:
            d = sp.diff(expr, x)
            if d != 0:
                out[(name, str(x))] = d
    return out


@lru_cache(maxsize=None)
def tilted_integrands_derivatives() -> dict[tuple[str, str], sp.Expr]:
    """The nonzero partial derivatives of tilted_integrands() in each entry
    of Lambda_u, keyed (key, entry) in KEYS' and LAMBDA_ENTRIES' order:
    polynomials in the entries and k, as the integrands are."""
    entries = [LAMBDA[a, b] for a, b in LAMBDA_ENTRIES]
    out = {}
    for key, expr in tilted_integrands().items():
        poly = sp.Poly(expr, *entries, K)
        for entry in entries:
            d = poly.diff(entry)
            if not d.is_zero:
                out[(key, str(entry))] = d.as_expr()
    return out
