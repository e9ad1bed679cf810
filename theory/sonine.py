"""First-Sonine collision integrals of a binary granular mixture, derived.

The starting point is the weak form of the inelastic Boltzmann collision
operator (the identity behind Eq. a2) together with the definitions of the
partial cooling rate (Eq. 2.8.1) and of the collisional moment (Eq. 2.18):

    int dV1 h(V1) J_ij[f_i, f_j] = sigma_ij^2 int dV1 dV2 f_i f_j
        int dsigma Theta(sigma.g) (sigma.g) [h(V1'') - h(V1)],
    V1'' = V1 - mu_ji (1 + alpha_ij) (sigma.g) sigma                    (a3)

Nothing from the printed Appendices A and B is used: the hemisphere integrals
are done in spherical coordinates, the velocity integrals with the Gaussian
weights of the Sonine trial functions (a4.1) in the variables (a6), and the
coefficients zeta_i (a7), F_ij, G_ij, H_ij (b6-b11) are then *identified*.
:mod:`.printed` holds the appendices as printed, for comparison only.

Reduced units are the paper's: velocities in units of
v0 = sqrt(2T(m1+m2)/(m1 m2)), theta_i = m_i v0^2 / (2 T_i) = 1/(gamma_i mu_ji),
nu = sqrt(pi) n sigma_12^2 v0, P_i* = P_i/(x_i p).
"""

from __future__ import annotations

from dataclasses import dataclass
from functools import lru_cache

import sympy as sp

__all__ = [
    "PairIntegrals",
    "SpeciesCoefficients",
    "hemisphere_moments",
    "hemisphere_moments_rank3",
    "angular_integrands",
    "angular_integral",
    "gaussian_integral",
    "pair_integrals",
    "species_coefficients",
    "mixture_coefficients",
    "MIXTURE_SYMBOLS",
]

# Symbols of one collision pair (i, j).
theta_i, theta_j = sp.symbols("theta_i theta_j", positive=True)
mu_ji = sp.Symbol("mu_ji", positive=True)  # m_j / (m_i + m_j): the collision-rule mass fraction
alpha = sp.Symbol("alpha_ij", positive=True)

# Relative (x = V1 - V2), weighted (y = theta_i V1 + theta_j V2) variables of Eq. (a6),
# and r = |x| = g.
X = sp.symbols("x1:4", real=True)
Y = sp.symbols("y1:4", real=True)
r = sp.Symbol("r", positive=True)
# Traceless symmetric Sonine tensors C_i, C_j of Eq. (2.22).
_CI = sp.symbols("ci_xx ci_yy ci_xy ci_xz ci_yz", real=True)
_CJ = sp.symbols("cj_xx cj_yy cj_xy cj_xz cj_yz", real=True)


def _traceless(c) -> sp.Matrix:
    xx, yy, xy, xz, yz = c
    return sp.Matrix([[xx, xy, xz], [xy, yy, yz], [xz, yz, -xx - yy]])


C_I, C_J = _traceless(_CI), _traceless(_CJ)


# --- Step 1: the hemisphere integrals --------------------------------------

def _over_hemisphere(p: int, f) -> sp.Expr:
    """int ds Theta(s.z) (s.z)^p f(s) over the unit sphere, f a function of
    the components n of s in spherical angles about z."""
    th, ph = sp.symbols("theta phi", real=True)
    n = (sp.sin(th) * sp.cos(ph), sp.sin(th) * sp.sin(ph), sp.cos(th))
    weight = sp.cos(th) ** p * sp.sin(th)
    return sp.simplify(sp.integrate(sp.integrate(f(n) * weight, (ph, 0, 2 * sp.pi)), (th, 0, sp.pi / 2)))


@lru_cache(maxsize=None)
def hemisphere_moments(p: int) -> tuple[sp.Expr, sp.Expr, sp.Expr, sp.Expr]:
    """Moments of Theta(s.g_hat) (s.g_hat)^p over the unit sphere of s.

    Returns (m0, m1, a2, b2) with
        int ds Theta (s.g)^p           = m0
        int ds Theta (s.g)^p s_k       = m1 g_k
        int ds Theta (s.g)^p s_k s_l   = a2 delta_kl + b2 g_k g_l
    for a unit vector g, obtained in the frame g = z.
    """
    m0 = _over_hemisphere(p, lambda n: 1)
    m1 = _over_hemisphere(p, lambda n: n[2])
    a2 = _over_hemisphere(p, lambda n: n[0] ** 2)
    b2 = sp.simplify(_over_hemisphere(p, lambda n: n[2] ** 2) - a2)
    return m0, m1, a2, b2


@lru_cache(maxsize=None)
def hemisphere_moments_rank3(p: int) -> tuple[sp.Expr, sp.Expr]:
    """(a3, b3) with
        int ds Theta (s.g)^p s_i s_j s_k = a3 (g_i d_jk + g_j d_ik + g_k d_ij) + b3 g_i g_j g_k
    for a unit vector g, in the frame g = z as hemisphere_moments."""
    a3 = _over_hemisphere(p, lambda n: n[0] ** 2 * n[2])
    return a3, sp.simplify(_over_hemisphere(p, lambda n: n[2] ** 3) - 3 * a3)


def angular_integral(expr: sp.Expr, t: sp.Symbol, s: tuple[sp.Symbol, ...]) -> sp.Expr:
    """int ds Theta(s.g)[expr] for expr polynomial in t = s.g and the
    components of s, with g = x (|g| = r). The result is polynomial in x, r.
    Ranks up to 3 in s: h = V1_k V1_l and V1^4 need 2, h = V1^2 V1_k V1_l 3."""
    result = sp.Integer(0)
    for (p, *a), coeff in sp.Poly(sp.expand(expr), t, *s).terms():
        m0, m1, a2, b2 = hemisphere_moments(p)
        rank = sum(a)
        idx = [k for k in range(3) for _ in range(a[k])]
        if rank == 0:
            moment = m0 * r**p
        elif rank == 1:
            moment = m1 * r ** (p - 1) * X[idx[0]]
        elif rank == 2:
            k, l = idx
            moment = a2 * r**p * (1 if k == l else 0) + b2 * r ** (p - 2) * X[k] * X[l]
        elif rank == 3:
            i, j, k = idx
            a3, b3 = hemisphere_moments_rank3(p)
            moment = (a3 * r ** (p - 1) * (X[i] * int(j == k) + X[j] * int(i == k) + X[k] * int(i == j))
                      + b3 * r ** (p - 3) * X[i] * X[j] * X[k])
        else:  # h is at most quartic in V1 with s.s = 1 written out, so ranks stay below 4
            raise ValueError("angular moment of rank > 3 requested")
        result += coeff * moment
    return sp.expand(result)


# --- Step 2: Gaussian integrals in the variables (a6) ----------------------

_b, _d = sp.symbols("b d", positive=True)


@lru_cache(maxsize=None)
def _line_moment(n: int) -> sp.Expr:
    t = sp.Symbol("t", real=True)
    return sp.integrate(t**n * sp.exp(-_d * t**2), (t, -sp.oo, sp.oo))


@lru_cache(maxsize=None)
def _radial_moment(n: int) -> sp.Expr:
    return sp.integrate(r ** (2 + n) * sp.exp(-_b * r**2), (r, 0, sp.oo))


@lru_cache(maxsize=None)
def _solid_angle_moment(a: tuple[int, int, int]) -> sp.Expr:
    th, ph = sp.symbols("theta phi", real=True)
    n = (sp.sin(th) * sp.cos(ph), sp.sin(th) * sp.sin(ph), sp.cos(th))
    f = n[0] ** a[0] * n[1] ** a[1] * n[2] ** a[2] * sp.sin(th)
    return sp.simplify(sp.integrate(sp.integrate(f, (ph, 0, 2 * sp.pi)), (th, 0, sp.pi)))


def gaussian_integral(poly_expr: sp.Expr, b: sp.Expr, d: sp.Expr) -> sp.Expr:
    """int d^3x d^3y exp(-b x^2 - d y^2) poly(x, y, r), r = |x|."""
    total = sp.Integer(0)
    for (*ex, ey1, ey2, ey3, er), coeff in sp.Poly(poly_expr, *X, *Y, r).terms():
        if any(e % 2 for e in (ey1, ey2, ey3)) or any(e % 2 for e in ex):
            continue  # odd moments vanish
        y_part = _line_moment(ey1) * _line_moment(ey2) * _line_moment(ey3)
        x_part = _radial_moment(sum(ex) + er) * _solid_angle_moment(tuple(ex))
        total += coeff * y_part * x_part
    return total.subs({_b: b, _d: d})


@dataclass(frozen=True)
class PairIntegrals:
    """The dimensionless collision integrals of pair (i, j), before prefactors.

    energy: int dV1 dV2 f_i f_j int ds Theta (s.g)[V1''^2 - V1^2]
    moment: 3x3 matrix, the same with V1''_k V1''_l - V1_k V1_l,
    for the linearised Sonine trial functions (a4.1) with tensors C_I, C_J.
    """

    energy: sp.Expr
    moment: sp.Matrix


V1_SYMBOLS = sp.Matrix(sp.symbols("v1:4", real=True))


@lru_cache(maxsize=None)
def angular_integrands(same_species: bool) -> tuple[sp.Expr, list[list[sp.Expr]]]:
    """The hemisphere integrals of (s.g) Theta [h(V1'') - h(V1)] for
    h = V1^2 and h = V1_k V1_l, in terms of V1 (V1_SYMBOLS), g (X) and |g| (r):
    the integrands of Eqs. (a4) and (b2)."""
    mu = sp.Rational(1, 2) if same_species else mu_ji
    s = sp.Matrix(sp.symbols("s1:4", real=True))
    t = sp.Symbol("t", real=True)  # t = s.g
    v1 = V1_SYMBOLS
    v1pp = v1 - mu * (1 + alpha) * t * s  # (a3)
    energy = angular_integral(t * ((v1pp.T * v1pp)[0] - (v1.T * v1)[0]), t, tuple(s))
    moment = [[angular_integral(t * (v1pp[k] * v1pp[l] - v1[k] * v1[l]), t, tuple(s))
               for l in range(3)] for k in range(3)]
    return energy, moment


@lru_cache(maxsize=None)
def pair_integrals(same_species: bool) -> PairIntegrals:
    """Collision integrals for particles i, j with Maxwellian widths theta_i,
    theta_j (theta_j = theta_i and C_j = C_i when ``same_species``)."""
    th_j = theta_i if same_species else theta_j
    c_j = C_I if same_species else C_J
    energy_ang, moment_ang = angular_integrands(same_species)

    # Variables (a6): V1 = (y + theta_j x)/(theta_i + theta_j), V2 = (y - theta_i x)/(...).
    tot = theta_i + th_j
    xv, yv = sp.Matrix(X), sp.Matrix(Y)
    V1 = (yv + th_j * xv) / tot
    V2 = (yv - theta_i * xv) / tot
    to_xy = dict(zip(V1_SYMBOLS, V1))

    def sonine(theta, c, v):  # theta C:(VV - V^2 I/3), C traceless
        return theta * sum(c[k, l] * v[k] * v[l] for k in range(3) for l in range(3))

    deviation = sonine(theta_i, C_I, V1) + sonine(th_j, c_j, V2)
    # Maxwellian normalisations and the Jacobian (theta_i + theta_j)^-3 of (a6).
    norm = (theta_i * th_j / sp.pi**2) ** sp.Rational(3, 2) / tot**3
    b = theta_i * th_j / tot   # (b4.1)
    d = 1 / tot                # (b4.2)

    def integrate(ang):
        integrand = sp.expand(ang.subs(to_xy, simultaneous=True) * (1 + deviation))
        return sp.simplify(norm * gaussian_integral(integrand, b, d))

    energy = integrate(energy_ang)
    moment = sp.Matrix(3, 3, lambda k, l: integrate(moment_ang[k][l]) if k <= l else 0)
    moment = sp.Matrix(3, 3, lambda k, l: moment[min(k, l), max(k, l)])
    return PairIntegrals(energy=energy, moment=moment)


# --- Step 3: identify zeta_i, F, G, H ---------------------------------------

@dataclass(frozen=True)
class SpeciesCoefficients:
    """Contributions of pair (i, j) to species i: zeta_ij (summed over j it is
    zeta_i*, Eq. a7) and A_kl^ij = F delta_kl + G P_i,kl* + H P_j,kl* (b6-b7).
    For i = j, H is zero and G carries both distributions."""

    zeta: sp.Expr
    F: sp.Expr
    G: sp.Expr
    H: sp.Expr


# Prefactor symbols: mixture mass fraction m_j/(m_1+m_2) of species i's partner
# (enters through m_i v0^2/T = 2/mu_ji and theta_i), molar fraction x_j of the
# partner, and sigma_ij/sigma_12.
mix_mu_ji = sp.Symbol("M_ji", positive=True)
mix_mu_ij = sp.Symbol("M_ij", positive=True)  # = 1 - M_ji, kept apart (see mixture_coefficients)
x_j = sp.Symbol("x_j", positive=True)
s_ij = sp.Symbol("s_ij", positive=True)


def species_coefficients(same_species: bool) -> SpeciesCoefficients:
    """Apply the reduced-unit prefactors of Eqs. (2.8.1) and (2.18) to the
    pair integrals and read off the coefficients.

    zeta_i* = -(2/3) pi^(-1/2) theta_i sum_j x_j (sigma_ij/sigma_12)^2 I_energy
    A_kl*   = (m_i v0^2/T) pi^(-1/2) x_j (sigma_ij/sigma_12)^2 I_moment
    with m_i v0^2 / T = 2 / mu_ji (mixture mass fractions).
    """
    pi = pair_integrals(same_species)
    zeta = sp.simplify(-sp.Rational(2, 3) / sp.sqrt(sp.pi) * theta_i * x_j * s_ij**2 * pi.energy)
    A = (2 / mix_mu_ji) / sp.sqrt(sp.pi) * x_j * s_ij**2 * pi.moment
    zero = {c: 0 for c in (*_CI, *_CJ)}
    a_iso = sp.simplify(A[0, 0].subs(zero))
    g_i = sp.simplify(sp.diff(A[0, 1], _CI[2]))
    g_j = sp.Integer(0) if same_species else sp.simplify(sp.diff(A[0, 1], _CJ[2]))
    # The isotropy of the collision operator forces A = a I + g_i C_i + g_j C_j;
    # check every component instead of assuming it.
    residual = A - a_iso * sp.eye(3) - g_i * C_I - g_j * C_J  # g_j = 0 for a like pair
    assert all(sp.simplify(e) == 0 for e in residual), "collisional moment is not isotropic"
    # C_i = P_i*/gamma_i - I (Eq. 2.24 in reduced units), gamma_i = 1/(theta_i mu_ji).
    gamma_i = 1 / (theta_i * mix_mu_ji)
    gamma_j = 1 / (theta_j * mix_mu_ij)
    F = sp.simplify(a_iso - g_i - g_j)
    G = sp.simplify(g_i / gamma_i)
    H = sp.simplify(g_j / gamma_j)
    return SpeciesCoefficients(zeta=zeta, F=F, G=G, H=H)


# --- Step 4: the mixture ------------------------------------------------------

MIXTURE_SYMBOLS = dict(
    theta_1=sp.Symbol("theta_1", positive=True),
    theta_2=sp.Symbol("theta_2", positive=True),
    mu_12=sp.Symbol("mu_12", positive=True),   # m1/(m1+m2); mu_21 = 1 - mu_12
    x_1=sp.Symbol("x_1", positive=True),       # n1/n; x_2 = 1 - x_1
    s_11=sp.Symbol("s_11", positive=True),     # sigma_11/sigma_12
    s_22=sp.Symbol("s_22", positive=True),     # sigma_22/sigma_12
    alpha_11=sp.Symbol("alpha_11", positive=True),
    alpha_22=sp.Symbol("alpha_22", positive=True),
    alpha_12=sp.Symbol("alpha_12", positive=True),
)


@lru_cache(maxsize=None)
def mixture_coefficients(split: bool = False) -> dict[str, sp.Expr]:
    """zeta_1*, zeta_2* and every F, G, H of the binary mixture, as functions
    of MIXTURE_SYMBOLS. Keys: zeta_1, zeta_2, F_11, G_11, F_12, G_12, H_12,
    F_22, G_22, F_21, G_21, H_21.

    split: write mu_21 and x_2 as symbols of their own (SMALL_SYMBOLS) instead
    of 1 - mu_12 and 1 - x_1. The same functions on mu_12 + mu_21 = 1,
    x_1 + x_2 = 1; evaluated in floating point, they never form a small
    mu_21 or x_2 by cancellation (a heavy or abundant species 1)."""
    m = MIXTURE_SYMBOLS
    th1, th2, mu12, x1 = m["theta_1"], m["theta_2"], m["mu_12"], m["x_1"]
    if split:
        mu21, x2 = SMALL_SYMBOLS["mu_21"], SMALL_SYMBOLS["x_2"]
    else:
        mu21, x2 = 1 - mu12, 1 - x1
    like, unlike = species_coefficients(True), species_coefficients(False)

    def pair(c, i_is_1, same):
        thi, thj = (th1, th2) if i_is_1 else (th2, th1)
        sub = {theta_i: thi, theta_j: thj,
               mix_mu_ji: mu21 if i_is_1 else mu12,
               mix_mu_ij: mu12 if i_is_1 else mu21,
               x_j: (x1 if i_is_1 else x2) if same else (x2 if i_is_1 else x1),
               s_ij: (m["s_11"] if i_is_1 else m["s_22"]) if same else 1,
               alpha: (m["alpha_11"] if i_is_1 else m["alpha_22"]) if same else m["alpha_12"],
               mu_ji: mu21 if i_is_1 else mu12}
        return [sp.simplify(e.subs(sub, simultaneous=True)) for e in (c.zeta, c.F, c.G, c.H)]

    z11, F11, G11, _ = pair(like, True, True)
    z12, F12, G12, H12 = pair(unlike, True, False)
    z22, F22, G22, _ = pair(like, False, True)
    z21, F21, G21, H21 = pair(unlike, False, False)
    return {"zeta_1": sp.simplify(z11 + z12), "zeta_2": sp.simplify(z22 + z21),
            "F_11": F11, "G_11": G11, "F_12": F12, "G_12": G12, "H_12": H12,
            "F_22": F22, "G_22": G22, "F_21": F21, "G_21": G21, "H_21": H21}


# --- Step 5: the cooling rates in their small quantities ----------------------

SMALL_SYMBOLS = dict(
    mu_21=sp.Symbol("mu_21", positive=True),    # m2/(m1+m2), given, not 1 - mu_12
    x_2=sp.Symbol("x_2", positive=True),        # n2/n, given, not 1 - x_1
    e_11=sp.Symbol("e_11", nonnegative=True),   # 1 - alpha_11
    e_22=sp.Symbol("e_22", nonnegative=True),
    e_12=sp.Symbol("e_12", nonnegative=True),
    d_1=sp.Symbol("d_1", real=True),            # 1 - T2/T1 = 1 - 1/gamma
    d_2=sp.Symbol("d_2", real=True),            # 1 - T1/T2 = 1 - gamma
)


@lru_cache(maxsize=None)
def cooling_rates_small() -> dict[str, sp.Expr]:
    """zeta_1*, zeta_2* and the total zeta* = x_1 gamma_1 zeta_1* + x_2 gamma_2 zeta_2*
    written in the quantities that vanish at the elastic, equipartitioned
    state: e_ij = 1 - alpha_ij and d_1 = 1 - 1/gamma, d_2 = 1 - gamma.

    Near alpha = 1 every zeta_i is a difference of O(1) terms in the form
    the derivation gives; here (the structure of Eq. a7) the bracket
    2 - mu_ji (1 + alpha_12)(theta_i + theta_j)/theta_j becomes
    e_12 + (2 - e_12) mu_ij d_i, and in the total the energy exchanged between
    the species cancels exactly, leaving a sum of positive terms. Evaluated
    from e_ij and d_i (computed without cancellation: 1 - alpha is exact in
    floating point for alpha >= 1/2, d_i from expm1), the cooling rates keep
    their relative accuracy however close to elastic the mixture is.

    Checked here, symbolically, against the derived cooling rates.
    """
    m, s = MIXTURE_SYMBOLS, SMALL_SYMBOLS
    th1, th2, mu12, x1, s11, s22 = (m[k] for k in ("theta_1", "theta_2", "mu_12", "x_1", "s_11", "s_22"))
    mu21, x2, e11, e22, e12, d1, d2 = (s[k] for k in ("mu_21", "x_2", "e_11", "e_22", "e_12", "d_1", "d_2"))
    root = sp.sqrt((th1 + th2) / (th1 * th2))

    def like(x_i, s_ii, th_i, e_ii):   # pair (i,i): (2/3) sqrt2 s_ii^2 x_i theta_i^(-1/2) (1 - alpha_ii^2)
        return sp.Rational(2, 3) * sp.sqrt(2) * s_ii**2 * x_i * e_ii * (2 - e_ii) / sp.sqrt(th_i)

    def unlike(x_j, mu_ji, mu_ij, d_i):  # pair (i,j) of (a7), bracket in e_12 and d_i
        return sp.Rational(4, 3) * x_j * mu_ji * root * (2 - e12) * (e12 + (2 - e12) * mu_ij * d_i)

    z1 = like(x1, s11, th1, e11) + unlike(x2, mu21, mu12, d1)
    z2 = like(x2, s22, th2, e22) + unlike(x1, mu12, mu21, d2)
    g1, g2 = 1 / (th1 * mu21), 1 / (th2 * mu12)    # gamma_i = 1/(theta_i mu_ji)
    # x1 g1 z1 + x2 g2 z2: the d-terms carry g1 d1 + g2 d2 = g1 - g2 + g2 - g1 = 0.
    total = (x1 * g1 * like(x1, s11, th1, e11) + x2 * g2 * like(x2, s22, th2, e22)
             + sp.Rational(4, 3) * x1 * x2 * root * (2 - e12) * e12 * (mu21 * g1 + mu12 * g2))
    back = {mu21: 1 - mu12, x2: 1 - x1, e11: 1 - m["alpha_11"], e22: 1 - m["alpha_22"],
            e12: 1 - m["alpha_12"], d1: 1 - th1 * (1 - mu12) / (th2 * mu12),
            d2: 1 - th2 * mu12 / (th1 * (1 - mu12))}
    derived = mixture_coefficients()
    g1_d, g2_d = 1 / (th1 * (1 - mu12)), 1 / (th2 * mu12)
    for mine, theirs in ((z1, derived["zeta_1"]), (z2, derived["zeta_2"]),
                         (total, x1 * g1_d * derived["zeta_1"] + (1 - x1) * g2_d * derived["zeta_2"])):
        assert sp.simplify(mine.subs(back, simultaneous=True) - theirs) == 0, "small-quantity form differs"
    return {"zeta_1": z1, "zeta_2": z2, "zeta": total}
