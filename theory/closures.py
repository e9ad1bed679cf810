"""Closures beyond first Sonine, derived from the collision integrals.

The first-Sonine theory (:mod:`.sonine`) takes f_i = f_i,M [1 + theta_i C_i:V V]
and keeps the collisional moments linear in the anisotropy C_i = P_i*/gamma_i - I.
Here the same weak form of the collision operator,

    int dV1 h(V1) J_ij[f_i, f_j] = sigma_ij^2 int dV1 dV2 f_i f_j
        int dsigma Theta(sigma.g) (sigma.g) [h(V1'') - h(V1)]                (a3)

is evaluated with richer trial functions, in the reduced units of the paper
(velocities in v0, f_i normalised to 1), and kept to second order:

``quadratic``
    f_i = f_i,M [1 + phi_i], phi_i the anisotropic Gaussian
    (theta_i/pi)^3/2 det(I + C_i)^-1/2 exp(-theta_i V.(I + C_i)^-1.V) / f_i,M - 1
    expanded to second order in C_i:
        phi_i = q + q^2/2 - theta_i V.C_i^2.V + tr(C_i^2)/4,  q = theta_i V.C_i.V.
    The collisional moments keep every term of order C_i C_j, C_i C_i, C_j C_j
    (products of the two distributions included), so the pressure-tensor
    balance gains the quadratic tensors C_i.C_i, C_i.C_j + C_j.C_i and the
    traces, and P_zz != P_yy follows. The same construction for one species
    is the anisotropic-Maxwellian theory of Jenkins & Richman (J. Fluid Mech.
    192 (1988) 313) expanded to second order, and the second-order Grad theory
    of Saha & Alam (J. Fluid Mech. 795 (2016) 549) up to the fourth-cumulant terms.

``quadratic-a2``
    phi_i as above plus a2_i S2(theta_i V^2), S2(x) = x^2/2 - 5x/2 + 15/8, the
    fourth cumulant a2_i = (4 theta_i^2/15) <V^4>_i - 1 of each species as an
    unknown. Terms kept: C to second order, a2 to first order, and a2 C
    (in shear a2 ~ C^2 ~ a*^2, so a2 C is the first neglected order but the one
    that changes the collision frequency of the shear stress). Each species adds
    the balance of <V^4>_i; its streaming term 4 a <V^2 V_x V_y>_i is closed
    by the trial function itself (theory/closures.py:streaming_moment). In the
    homogeneous cooling state C = 0 and the closure is the linear-a2 Sonine
    theory: van Noije & Ernst (Granular Matter 1 (1998) 57) for one species,
    Garzo & Dufty (Phys. Rev. E 60 (1999) 5706) for the mixture.

``quadratic-a2-strict``
    quadratic-a2 truncated at one order throughout: a2_i counted as C^2 (it is
    ~ a*^2 in shear, like C^2), every term to second order, so the a2 C terms,
    third order like the C^3 ones that both closures drop, go too. The pair
    integrals are quadratic-a2's without their a2 C monomials; the trial
    moments, the streaming closure and the cooling state are quadratic-a2's.
    Against DSMC over the validity map at alpha >= 0.6 it is the closest in T*,
    P_yy* and P_zz*; in the tracer limit quadratic-a2 is (docs/guide/closures.md).

The steady simple-shear equations in these units, per species i (Eqs. Q1-Q3 of
docs/formulas/closures.md), with M_i = <V V>_i = (I + C_i)/(2 theta_i):

    a* (delta_kx M_i,yl + delta_lx M_i,yk) = pi^-1/2 sum_j x_j s_ij^2 I2^ij_kl      (Q1)
    4 a* <V^2 V_x V_y>_i                  = pi^-1/2 sum_j x_j s_ij^2 I4^ij         (Q2)

and in the homogeneous cooling state (time in 1/nu, T(t) decaying at zeta*):

    -zeta* <V^2>_i = pi^-1/2 sum_j x_j s_ij^2 tr I2^ij,                          (Q3)
    -2 zeta* <V^4>_i = pi^-1/2 sum_j x_j s_ij^2 I4^ij  (linearised in a2).       (Q4)

I2^ij, I4^ij are the pair integrals above with h = V_k V_l and h = V^4.
"""

from __future__ import annotations

from dataclasses import dataclass
from functools import lru_cache

import sympy as sp

from . import sonine
from .sonine import MIXTURE_SYMBOLS, SMALL_SYMBOLS, X, Y, alpha, mu_ji, r, theta_i, theta_j

__all__ = ["CLOSURES", "closure_named", "FULL", "Closure", "trial_deviation", "moments_of_trial",
           "hemisphere_integrals",
           "streaming_moment", "pair_terms", "pair_moments", "tensor_structure", "structure_residual",
           "coefficient_name", "pair_coefficient_symbols", "pair_substitution", "unknowns", "shear_system", "cooling_system",
           "SPECIES_SYMBOLS", "ZETA_SYMBOLS", "A_STAR", "STRUCTURE", "sonine_s2", "shear_tensor"]

# Shear-symmetric traceless tensors: C = [[xx, xy, 0], [xy, yy, 0], [0, 0, -xx - yy]]
# (simple shear along x with gradient along y leaves C_xz = C_yz = 0).
_CI = sp.symbols("ci_xx ci_yy ci_xy", real=True)
_CJ = sp.symbols("cj_xx cj_yy cj_xy", real=True)
A2_I, A2_J = sp.symbols("a2_i a2_j", real=True)
_BI = sp.symbols("bi_xx bi_yy bi_xy", real=True)
_BJ = sp.symbols("bj_xx bj_yy bj_xy", real=True)
A3_I, A3_J = sp.symbols("a3_i a3_j", real=True)


def shear_tensor(c) -> sp.Matrix:
    xx, yy, xy = c
    return sp.Matrix([[xx, xy, 0], [xy, yy, 0], [0, 0, -xx - yy]])


C_I, C_J = shear_tensor(_CI), shear_tensor(_CJ)
B_I, B_J = shear_tensor(_BI), shear_tensor(_BJ)
COMPONENTS = ("xx", "yy", "zz", "xy")
_INDEX = {"xx": (0, 0), "yy": (1, 1), "zz": (2, 2), "xy": (0, 1)}


@dataclass(frozen=True)
class Closure:
    """A trial function and the order kept.

    gaussian: the second-order terms of the anisotropic Gaussian in phi_i;
    a2: the fourth cumulant a2_i S2 in phi_i and the <V^4>_i balance.
    Terms kept in every collisional moment: C to second order, a2 to first,
    a2 C (when a2 is on); dropped: C^3, a2 C^2, a2^2.

    The next orders, for research/variants.py (measured, never generated:
    research/README.md): cubic keeps the Gaussian's third
    order and C^3; a2_c2 keeps a2 C^2; metric puts S2 in the metric of the
    anisotropic Gaussian, S2(theta V.(I + C)^-1.V), to first order in C;
    b adds the traceless fourth-moment tensor b_i (trial_deviation) with the
    balance of <V^2 V V>_i, kept to first order with b C and b a2 (counted
    as C, so b C is second order); squares keeps, besides, a2^2, b^2, a2 b
    and a2 C^2 (every term of order at most 4, b and C counting 1 and a2 2,
    with at most two factors b or C); a3 adds the sixth cumulant a3_i S3 with
    the balance of <V^6>_i, to first order, and a3_c its a3 C terms; strict
    drops the a2 C terms (order 2 throughout, a2 counted as C^2)."""

    name: str
    gaussian: bool
    a2: bool
    doc: str
    cubic: bool = False
    a2_c2: bool = False
    metric: bool = False
    b: bool = False
    squares: bool = False
    a3: bool = False
    a3_c: bool = False
    strict: bool = False

    def keeps(self, p: int, q: int, s: int = 0, t: int = 0) -> bool:
        """Whether the term C^p a2^q b^s a3^t is kept."""
        if t:        # a3 to first order, with a3 C (the a2 C of the sixth cumulant)
            return t == 1 and q == 0 and s == 0 and p <= (1 if self.a3_c else 0)
        if self.squares:
            return p + s <= 2 and q <= 2 and p + s + 2 * q <= 4
        if s:
            return s == 1 and q <= 1 and p + s <= 2 and p + s + 2 * q <= 3
        if self.strict:   # one order throughout: a2 counts as C^2, and order 2 is kept
            return p + 2 * q <= 2
        return p <= (3 if self.cubic else 2) and q <= 1 and p + 2 * q <= (4 if self.a2_c2 else 3)


CLOSURES = {
    "quadratic": Closure("quadratic", gaussian=True, a2=False,
                         doc="anisotropic Gaussian to second order in C_i; collisional moments quadratic in C_i, C_j"),
    "quadratic-a2": Closure("quadratic-a2", gaussian=True, a2=True,
                            doc="quadratic, plus the fourth cumulant a2_i of each species and its <V^4> balance"),
    "quadratic-a2-strict": Closure("quadratic-a2-strict", gaussian=True, a2=True, strict=True,
                                   doc="quadratic-a2 to one order throughout: a2_i counted as C^2 and the "
                                       "a2 C terms, third order like the C^3 ones, dropped"),
}
def closure_named(closure: str | Closure) -> Closure:
    """A generated closure by name, or a Closure given as it is (research/
    derives its next-order variants through the same functions)."""
    return closure if isinstance(closure, Closure) else CLOSURES[closure]


_EC, _EA, _EB, _E3 = sp.symbols("epsilon_C epsilon_a epsilon_b epsilon_3", positive=True)  # bookkeeping of the orders


def _truncate(expr: sp.Expr, closure: Closure) -> sp.Expr:
    """Keep the terms C^p a2^q b^s a3^t the closure keeps (Closure.keeps)."""
    poly = sp.Poly(sp.expand(expr), _EC, _EA, _EB, _E3)
    kept = sp.Integer(0)
    for (p, q, s, t), coeff in poly.terms():
        if closure.keeps(p, q, s, t):
            kept += coeff
    return kept


def sonine_s2(x: sp.Expr) -> sp.Expr:
    """The Sonine polynomial S_2 of d = 3 in x = theta V^2: <S2^2>_M = 15/8."""
    return x**2 / 2 - sp.Rational(5, 2) * x + sp.Rational(15, 8)


def sonine_s3(x: sp.Expr) -> sp.Expr:
    """The Sonine polynomial S_3 of d = 3, L_3^(1/2)(x): <S3^2>_M = 35/16, and
    <V^6> = (105/8) theta^-3 (1 + 3 a2 - a3) for f_M (1 + a2 S2 + a3 S3)."""
    return -x**3 / 6 + sp.Rational(7, 4) * x**2 - sp.Rational(35, 8) * x + sp.Rational(35, 16)


def trial_deviation(theta, C: sp.Matrix, a2, V: sp.Matrix, closure: Closure, b: sp.Matrix | None = None,
                    a3=None) -> sp.Expr:
    """phi of the trial function f = f_M (1 + phi), with the bookkeeping
    symbols epsilon_C (one per C), epsilon_a (one per a2), epsilon_b (one
    per b) and epsilon_3 (one per a3, the sixth cumulant of the closures with a3) attached. b: the traceless tensor of the closures with b, whose
    term b:psi, psi = theta (V V - V^2 I/3)(theta V^2 - 7/2), is orthogonal
    to <V V> and <V^4> and adds 7 b/(4 theta^2) to <V^2 V V>."""
    c = _EC * C
    q = theta * (V.T * c * V)[0]
    phi = q
    if closure.gaussian:
        phi += q**2 / 2 - theta * (V.T * c * c * V)[0] + (c * c).trace() / 4
    if closure.cubic:   # exp(E) - 1 to third order, E = q - theta V.C^2.V + tr C^2/4 + theta V.C^3.V - tr C^3/6
        phi += (q**3 / 6 + q * (-theta * (V.T * c * c * V)[0] + (c * c).trace() / 4)
                + theta * (V.T * c * c * c * V)[0] - (c * c * c).trace() / 6)
    if closure.a2:
        x = theta * (V.T * V)[0]
        phi += _EA * a2 * sonine_s2(x)
        if closure.metric:   # S2(x - q) (1 + q) to first order in q: the a2 C term of one particle
            phi += _EA * a2 * q * (sonine_s2(x) - (x - sp.Rational(5, 2)))
    if closure.b:
        phi += _EB * theta * (V.T * b * V)[0] * (theta * (V.T * V)[0] - sp.Rational(7, 2))
    if closure.a3:     # a3 S3, times the Gaussian's first-order factor 1 + q with a3 C
        x = theta * (V.T * V)[0]
        phi += _E3 * a3 * sonine_s3(x) * ((1 + q) if closure.a3_c else 1)
    return phi


_v = sp.Matrix(sp.symbols("w1:4", real=True))


def _maxwell_average(poly: sp.Expr, theta) -> sp.Expr:
    """<poly(w)> over the normalised Maxwellian (theta/pi)^3/2 exp(-theta w^2)."""
    out = sp.Integer(0)
    for ex, coeff in sp.Poly(sp.expand(poly), *_v).terms():
        if any(e % 2 for e in ex):
            continue
        term = coeff
        for e in ex:   # int t^e exp(-theta t^2) dt / sqrt(pi/theta) = (e-1)!!/(2 theta)^(e/2)
            term *= sp.factorial2(e - 1) / (2 * theta) ** sp.Rational(e, 2)
        out += term
    return sp.expand(out)


@lru_cache(maxsize=None)
def moments_of_trial(closure_name: str | Closure) -> dict[str, sp.Expr]:
    """<V V>, <V^4> and <V^2 V_x V_y> of the trial function of species i, to the
    closure's order: the checks that C_i and a2_i mean what they say, and the
    streaming moment of (Q2). With b, also the fourth moments of the
    streaming term of the <V^2 V_k V_l> balance: V2_kl = <V^2 V_k V_l>,
    XY_kl = <V_x V_y V_k V_l> (keys of COMPONENTS)."""
    closure = closure_named(closure_name)
    phi = trial_deviation(theta_i, C_I, A2_I, _v, closure, B_I, A3_I)

    def avg(h):
        return sp.simplify(_truncate(_maxwell_average(h * (1 + phi), theta_i), closure)
                           .subs({_EC: 1, _EA: 1, _EB: 1, _E3: 1}))

    w2 = (_v.T * _v)[0]
    out = {"M_" + k: avg(_v[_INDEX[k][0]] * _v[_INDEX[k][1]]) for k in COMPONENTS} | {
        "V4": avg(w2**2), "V2VxVy": avg(w2 * _v[0] * _v[1])}
    if closure.b:
        for k, (a, b) in _INDEX.items():
            out["V2_" + k] = avg(w2 * _v[a] * _v[b])
            out["XY_" + k] = avg(_v[0] * _v[1] * _v[a] * _v[b])
    if closure.a3:
        out["V6"] = avg(w2**3)
        out["V4VxVy"] = avg(w2**2 * _v[0] * _v[1])
    return out


def streaming_moment(closure_name: str) -> sp.Expr:
    """<V^2 V_x V_y>_i of the trial function (the closure of Q2's left side)."""
    return moments_of_trial(closure_name)["V2VxVy"]


# --- the pair integrals ---------------------------------------------------------------

@lru_cache(maxsize=None)
def _angular(same_species: bool, with_b: bool = False, with_a3: bool = False) -> dict[str, sp.Expr]:
    """Hemisphere integrals of Theta (s.g)(s.g)[h(V1'') - h(V1)] for h = V_k V_l
    (the components of COMPONENTS) and h = V^4, in V1 (sonine.V1_SYMBOLS), g, |g|;
    with_b, also h = V^2 V_k V_l (keys B_xx, B_yy, B_zz, B_xy); with_a3, h = V^6 (key V6)."""
    mu = sp.Rational(1, 2) if same_species else mu_ji
    s = sp.Matrix(sp.symbols("s1:4", real=True))
    t = sp.Symbol("t", real=True)
    v1 = sonine.V1_SYMBOLS
    v1pp = v1 - mu * (1 + alpha) * t * s                                         # (a3)
    out = {}
    for k in COMPONENTS:
        a, b = _INDEX[k]
        out[k] = sonine.angular_integral(t * (v1pp[a] * v1pp[b] - v1[a] * v1[b]), t, tuple(s))
    # V1''^2 with s.s = 1 written out, so that (V1''^2)^2 has angular rank 2
    k = mu * (1 + alpha)
    v1pp2 = (v1.T * v1)[0] - 2 * k * t * (s.T * v1)[0] + k**2 * t**2
    out["V4"] = sonine.angular_integral(t * (v1pp2**2 - (v1.T * v1)[0] ** 2), t, tuple(s))
    if with_b:
        for key, (a, b) in _INDEX.items():
            out["B_" + key] = sonine.angular_integral(
                t * (v1pp2 * v1pp[a] * v1pp[b] - (v1.T * v1)[0] * v1[a] * v1[b]), t, tuple(s))
    if with_a3:
        out["V6"] = sonine.angular_integral(t * (v1pp2**3 - (v1.T * v1)[0] ** 3), t, tuple(s))
    return out


def hemisphere_integrals(same_species: bool, with_b: bool = False, with_a3: bool = False) -> dict[str, sp.Expr]:
    """The hemisphere integrals int ds Theta(s.g)(s.g)[h(V1'') - h(V1)] of _angular,
    polynomials in V1 (sonine.V1_SYMBOLS), g (sonine.X) and |g| (sonine.r), for
    the benchmarks that average them over other distributions than granf's
    trial functions (research/closure_scale_mixture.py --exact)."""
    return dict(_angular(same_species, with_b, with_a3))


_PI = sp.Symbol("PI", positive=True)       # pi as a ring generator while integrating
_U = sp.Symbol("u", positive=True)         # 1/(theta_i + theta_j), the Jacobian of (a6)
_XYR = (*X, *Y, r)


@lru_cache(maxsize=None)
def _factor_parts(ex: tuple[int, ...], ey: tuple[int, ...], er: int) -> tuple[sp.Rational, int, int]:
    """int d^3x d^3y exp(-b x^2 - d y^2) x^ex y^ey |x|^er
       = K pi^(h/2) d^-(|ey|+3)/2 b^-(n+3)/2, n = |ex| + er: returns (K, h, n).
    Gaussian line moments in y, radial and solid-angle moments in x."""
    k = sp.Integer(1)
    for e in ey:                      # Gamma((e+1)/2) = (e-1)!! 2^(-e/2) sqrt(pi)
        k *= sp.factorial2(e - 1) / sp.Integer(2) ** sp.Rational(e, 2)
    half_pi = 3
    # solid angle: int dOmega n^ex = 4 pi (ex1-1)!!(ex2-1)!!(ex3-1)!!/(|ex|+1)!!
    k *= 4 * sp.prod([sp.factorial2(e - 1) for e in ex]) / sp.factorial2(sum(ex) + 1)
    half_pi += 2
    n = sum(ex) + er
    g = sp.gamma(sp.Rational(n + 3, 2)) / 2   # int_0^oo r^(2+n) exp(-b r^2) dr b^((n+3)/2)
    if (n + 3) % 2:                           # half-integer argument: a sqrt(pi)
        g = g / sp.sqrt(sp.pi)
        half_pi += 1
    return sp.nsimplify(k * g), half_pi, n


def _gaussian_moments(poly, n_params: int, n_state: int) -> dict[tuple, dict[tuple, dict]]:
    """int d^3x d^3y exp(-b x^2 - d y^2) poly for a ring element whose
    generators are x1..x3, y1..y3, r = |x|, then n_params parameters, then
    n_state state symbols (the rest are ignored).

    Returns {state exponents: {(|ey|, n, h): {parameter exponents: K}}}: the
    integral is sum K params pi^(h/2) d^-(|ey|+3)/2 b^-(n+3)/2 (see _factor_parts)."""
    out: dict[tuple, dict] = {}
    for monom, coeff in poly.items():
        ex, ey, er = monom[:3], monom[3:6], monom[6]
        if any(e % 2 for e in ex) or any(e % 2 for e in ey):
            continue                                        # odd moments vanish
        k, h, n = _factor_parts(tuple(ex), tuple(ey), er)
        pm, st = monom[7:7 + n_params], monom[7 + n_params:7 + n_params + n_state]
        bucket = out.setdefault(st, {}).setdefault((sum(ey), n, h), {})
        bucket[pm] = bucket.get(pm, 0) + sp.Rational(coeff.numerator, coeff.denominator) * k
    return out


@lru_cache(maxsize=None)
def pair_moments(closure_name: str | Closure, same_species: bool) -> dict[str, sp.Expr]:
    """pair_terms as expressions: I2^ij_kl, I4^ij polynomials in the state."""
    closure = closure_named(closure_name)
    state = _state_symbols(same_species, closure.b, closure.a3)
    return {key: sum((c * sp.Mul(*[s**e for s, e in zip(state, st)]) for st, c in terms.items()), sp.Integer(0))
            for key, terms in pair_terms(closure_name, same_species).items()}


@lru_cache(maxsize=None)
def pair_terms(closure_name: str | Closure, same_species: bool) -> dict[str, dict[tuple, sp.Expr]]:
    """{key: {state exponents: coefficient}} with the state symbols of
    _state_symbols: I2^ij_kl (keys of COMPONENTS), I4^ij (key V4) and, for a closure
    with b, the integrals of h = V^2 V_k V_l (keys B_xx, ...), for one with a3, that of
    h = V^6 (key V6): the dimensionless pair
    integrals of (Q1)-(Q4), polynomials in the C's and a2's of the pair with
    coefficients in theta_i, theta_j, mu_ji, alpha_ij. A like pair has one
    species' C_i, a2_i, theta_i on both particles.

    The same steps as sonine.pair_integrals (the variables (a6), the
    hemisphere integrals, Gaussian moments), done in a sparse polynomial
    ring: the second-order trial functions make the integrands a hundred
    times longer."""
    closure = closure_named(closure_name)
    th_j = theta_i if same_species else theta_j
    c_j, a_j = (C_I, A2_I) if same_species else (C_J, A2_J)
    b_j = B_I if same_species else B_J
    state = _state_symbols(same_species, closure.b, closure.a3)
    a3_j = A3_I if same_species else A3_J
    params = (theta_i,) + (() if same_species else (theta_j, mu_ji)) + (_U, alpha, _PI)
    w = tuple(sp.symbols("w1:4", real=True))
    gens = (*_XYR, *params, *state, _EC, _EA, _EB, _E3, *w, *sonine.V1_SYMBOLS)
    R = sp.ring(gens, sp.QQ)[0]
    G = dict(zip(gens, R.gens))
    ic, ia, ib, i3 = gens.index(_EC), gens.index(_EA), gens.index(_EB), gens.index(_E3)

    def ring(expr):
        return R(sp.expand(expr))

    def compose(p, first: int, V):
        """p with the generators first..first+2 replaced by the elements V."""
        out = R.zero
        powers: dict = {}
        for monom, coeff in p.items():
            rest = list(monom)
            term = R({tuple(rest[:first] + [0, 0, 0] + rest[first + 3:]): coeff})
            for k in range(3):
                e = monom[first + k]
                if e:
                    if (k, e) not in powers:
                        powers[(k, e)] = V[k] ** e
                    term = term * powers[(k, e)]
            out += term
        return out

    def truncate(p):
        return R({m: c for m, c in p.items() if closure.keeps(m[ic], m[ia], m[ib], m[i3])})

    u = G[_U]
    V1 = [(G[Y[k]] + G[th_j] * G[X[k]]) * u for k in range(3)]         # the variables (a6)
    V2 = [(G[Y[k]] - G[theta_i] * G[X[k]]) * u for k in range(3)]
    wv = sp.Matrix(w)
    iw, iv = gens.index(w[0]), gens.index(sonine.V1_SYMBOLS[0])
    dev_i = compose(ring(trial_deviation(theta_i, C_I, A2_I, wv, closure, B_I, A3_I)), iw, V1)
    dev_j = compose(ring(trial_deviation(th_j, c_j, a_j, wv, closure, b_j, a3_j)), iw, V2)
    weight = truncate((1 + dev_i) * (1 + dev_j))
    # norm (theta_i theta_j / pi^2)^3/2 u^3 of the Maxwellians and (a6); b, d of (b4)
    out = {}
    for key, ang in _angular(same_species, closure.b, closure.a3).items():
        integrand = truncate(compose(ring(ang.subs(sp.pi, _PI)), iv, V1) * weight)
        by_state = _gaussian_moments(integrand, len(params), len(state))
        value = {}
        for st, groups in by_state.items():
            coeff = sp.Integer(0)
            for (ny, n, h), terms in groups.items():
                part = sum(c * sp.Mul(*[p**e for p, e in zip(params, pm)]) for pm, c in terms.items())
                # d = u, b = theta_i theta_j u: powers of u and of theta_i theta_j
                coeff += (part * sp.pi ** (sp.Rational(h, 2) - 3) * _U ** sp.Rational(6 - (ny + 3) - (n + 3), 2)
                          * (theta_i * th_j) ** (sp.Rational(3, 2) - sp.Rational(n + 3, 2)))
            value[st] = coeff.subs({_PI: sp.pi, _U: 1 / (theta_i + th_j)})
        out[key] = value
    return out


def _state_symbols(same_species: bool, with_b: bool = False, with_a3: bool = False):
    """The state of a pair integral: C, a2 (then b, for the closures with b, and
    a3, for those with a3) of i, then of j."""
    b = (_BI if same_species else (*_BI, *_BJ)) if with_b else ()
    a3 = ((A3_I,) if same_species else (A3_I, A3_J)) if with_a3 else ()
    return ((*_CI, A2_I) if same_species else (*_CI, *_CJ, A2_I, A2_J)) + b + a3


# --- the tensor structure, identified --------------------------------------------------

STRUCTURE = ("1", "C_i", "C_j", "C_i.C_i", "C_j.C_j", "C_i.C_j+C_j.C_i", "tr(C_i.C_i)", "tr(C_j.C_j)",
             "tr(C_i.C_j)", "a2_i", "a2_j", "a2_i C_i", "a2_j C_i", "a2_i C_j", "a2_j C_j")


def _basis(same_species: bool, with_a2: bool) -> dict[str, sp.Matrix]:
    ci, cj = C_I, (C_I if same_species else C_J)
    a2i, a2j = A2_I, (A2_I if same_species else A2_J)
    eye = sp.eye(3)
    full = {"1": eye, "C_i": ci, "C_j": cj, "C_i.C_i": ci * ci, "C_j.C_j": cj * cj,
            "C_i.C_j+C_j.C_i": ci * cj + cj * ci, "tr(C_i.C_i)": (ci * ci).trace() * eye,
            "tr(C_j.C_j)": (cj * cj).trace() * eye, "tr(C_i.C_j)": (ci * cj).trace() * eye,
            "a2_i": a2i * eye, "a2_j": a2j * eye, "a2_i C_i": a2i * ci, "a2_j C_i": a2j * ci,
            "a2_i C_j": a2i * cj, "a2_j C_j": a2j * cj}
    keep = [k for k in STRUCTURE if (with_a2 or "a2" not in k)
            and (not same_species or ("_j" not in k and "C_j" not in k))]
    return {k: full[k] for k in keep}


# The monomial (of _state_symbols, i then j) and component that read off each
# coefficient: a term of the basis that no earlier term reaches there.
def _reader(same_species: bool) -> dict[str, tuple[str, dict]]:
    i = dict(zip(("xx", "yy", "xy"), range(3)))
    j = {k: v + 3 for k, v in i.items()}
    ai, aj = (3, 3) if same_species else (6, 7)
    return {"1": ("xx", {}), "C_i": ("xy", {i["xy"]: 1}), "C_j": ("xy", {j["xy"]: 1}),
            "C_i.C_i": ("xy", {i["xx"]: 1, i["xy"]: 1}), "C_j.C_j": ("xy", {j["xx"]: 1, j["xy"]: 1}),
            "C_i.C_j+C_j.C_i": ("xy", {i["xx"]: 1, j["xy"]: 1}),
            "tr(C_i.C_i)": ("zz", {i["xy"]: 2}), "tr(C_j.C_j)": ("zz", {j["xy"]: 2}),
            "tr(C_i.C_j)": ("zz", {i["xy"]: 1, j["xy"]: 1}),
            "a2_i": ("xx", {ai: 1}), "a2_j": ("xx", {aj: 1}), "a2_i C_i": ("xy", {ai: 1, i["xy"]: 1}),
            "a2_j C_i": ("xy", {aj: 1, i["xy"]: 1}), "a2_i C_j": ("xy", {ai: 1, j["xy"]: 1}),
            "a2_j C_j": ("xy", {aj: 1, j["xy"]: 1})}


@lru_cache(maxsize=None)
def tensor_structure(closure_name: str, same_species: bool) -> dict[str, dict[str, sp.Expr]]:
    """The pair integrals in their isotropic form,

        I2^ij = sum_k b_k B_k   (B_k: the tensors of STRUCTURE),
        I4^ij = sum_k d_k tr-or-scalar(B_k),

    each coefficient read off one monomial of one component (the rest of
    the components are the check: theory/closures.py:structure_residual).
    tr(C_i.C_i) appears in the zz component only through the trace term and
    C_i.C_i, so it is read there with C_i.C_i's share taken off.
    Returns {"I2": {term: b}, "I4": {term: d}}."""
    terms = pair_terms(closure_name, same_species)
    basis = _basis(same_species, CLOSURES[closure_name].a2)
    n = len(_state_symbols(same_species))
    reader = _reader(same_species)

    def coeff(key, exps):
        mono = tuple(exps.get(k, 0) for k in range(n))
        return terms[key].get(mono, sp.Integer(0))

    i2 = {}
    for k in basis:
        comp, exps = reader[k]
        value = coeff(comp, exps)
        if k.startswith("tr("):   # zz component: trace term plus the matrix product's zz share
            a, b = _INDEX[comp]
            product = k[3:-1].replace("C_i.C_j", "C_i.C_j+C_j.C_i")
            mono = sp.Mul(*[_state_symbols(same_species)[m] ** e for m, e in exps.items()])
            share = sp.Poly(basis[product][a, b], *_state_symbols(same_species)).coeff_monomial(mono) \
                if product in basis else 0
            trace = sp.Poly(basis[k][a, b], *_state_symbols(same_species)).coeff_monomial(mono)
            value = (value - share * i2[product]) / trace
        i2[k] = value
    scalars = [k for k in basis if k in ("1", "a2_i", "a2_j") or k.startswith("tr(")]
    i4 = {}
    for k in scalars:
        comp, exps = reader[k]
        if k.startswith("tr("):
            mono = sp.Mul(*[_state_symbols(same_species)[m] ** e for m, e in exps.items()])
            trace = sp.Poly(basis[k][2, 2], *_state_symbols(same_species)).coeff_monomial(mono)
            i4[k] = coeff("V4", exps) / trace
        else:
            i4[k] = coeff("V4", exps)
    return {"I2": {k: sp.factor(v) for k, v in i2.items()}, "I4": {k: sp.factor(v) for k, v in i4.items()}}


def structure_residual(closure_name: str, same_species: bool, point: dict, digits: int = 30) -> float:
    """max |pair integral - isotropic form| over every component and monomial,
    at numeric parameter values `point` (theta_i, theta_j, mu_ji, alpha_ij),
    relative to the largest coefficient: zero to `digits` when the form holds."""
    terms = pair_terms(closure_name, same_species)
    form = tensor_structure(closure_name, same_species)
    basis = _basis(same_species, CLOSURES[closure_name].a2)
    state = _state_symbols(same_species)
    worst, scale = sp.Integer(0), sp.Integer(0)
    for comp in (*COMPONENTS, "V4"):
        if comp == "V4":
            model = sum((form["I4"][k] * (basis[k][2, 2] if k.startswith("tr(") else basis[k][0, 0])
                         for k in form["I4"]), sp.Integer(0))
        else:
            a, b = _INDEX[comp]
            model = sum((form["I2"][k] * basis[k][a, b] for k in form["I2"]), sp.Integer(0))
        model_terms = sp.Poly(sp.expand(model.subs(point)), *state).as_dict()
        for mono in set(model_terms) | set(terms[comp]):
            got = sp.N(terms[comp].get(mono, 0).subs(point), digits)
            want = sp.N(model_terms.get(mono, 0), digits)
            worst = max(worst, abs(got - want))
            scale = max(scale, abs(got))
    return float(worst / scale)


# --- the mixture's equations ----------------------------------------------------------

SPECIES_SYMBOLS = {
    1: dict(c=sp.symbols("c1_xx c1_yy c1_xy", real=True), a2=sp.Symbol("a2_1", real=True)),
    2: dict(c=sp.symbols("c2_xx c2_yy c2_xy", real=True), a2=sp.Symbol("a2_2", real=True)),
}
A_STAR = sp.Symbol("a_star", positive=True)


def unknowns(closure_name: str) -> tuple[sp.Symbol, ...]:
    """The unknowns of the shear equations besides log gamma: C_1, C_2 (xx, yy,
    xy), the a2's when the closure has them, a*."""
    a2 = (SPECIES_SYMBOLS[1]["a2"], SPECIES_SYMBOLS[2]["a2"]) if CLOSURES[closure_name].a2 else ()
    return (*SPECIES_SYMBOLS[1]["c"], *SPECIES_SYMBOLS[2]["c"], *a2, A_STAR)


def pair_substitution(i: int, same: bool, split: bool = True) -> dict:
    """Pair symbols -> mixture symbols for species i and its partner (mu_21
    given as a symbol of its own when split)."""
    m, s = MIXTURE_SYMBOLS, SMALL_SYMBOLS
    j = 3 - i
    mu12 = m["mu_12"]
    mu21 = s["mu_21"] if split else 1 - mu12
    si, sj = SPECIES_SYMBOLS[i], SPECIES_SYMBOLS[j]
    sub = {theta_i: m[f"theta_{i}"], A2_I: si["a2"], **dict(zip(_CI, si["c"]))}
    if same:
        sub[alpha] = m[f"alpha_{i}{i}"]
    else:
        sub.update({theta_j: m[f"theta_{j}"], mu_ji: mu21 if i == 1 else mu12, alpha: m["alpha_12"],
                    A2_J: sj["a2"], **dict(zip(_CJ, sj["c"]))})
    return sub


def _weights(i: int, split: bool = True) -> tuple[sp.Expr, sp.Expr]:
    """x_i s_ii^2 (like pair) and x_j (unlike pair) of species i's sum."""
    m, s = MIXTURE_SYMBOLS, SMALL_SYMBOLS
    x1 = m["x_1"]
    x2 = s["x_2"] if split else 1 - x1
    return ((x1 if i == 1 else x2) * m[f"s_{i}{i}"] ** 2, x2 if i == 1 else x1)


def _trial_moment(closure_name: str, key: str, i: int) -> sp.Expr:
    si = SPECIES_SYMBOLS[i]
    return moments_of_trial(closure_name)[key].subs(
        {theta_i: MIXTURE_SYMBOLS[f"theta_{i}"], A2_I: si["a2"], **dict(zip(_CI, si["c"]))}, simultaneous=True)


ZETA_SYMBOLS = (sp.Symbol("zeta_1", real=True), sp.Symbol("zeta_2", real=True))


def coefficient_name(term: str) -> str:
    """An identifier for a term of STRUCTURE ("C_i.C_j+C_j.C_i" -> "CiCj")."""
    return {"1": "one", "C_i": "Ci", "C_j": "Cj", "C_i.C_i": "CiCi", "C_j.C_j": "CjCj", "C_i.C_j+C_j.C_i": "CiCj",
            "tr(C_i.C_i)": "trCiCi", "tr(C_j.C_j)": "trCjCj", "tr(C_i.C_j)": "trCiCj", "a2_i": "a2i",
            "a2_j": "a2j", "a2_i C_i": "a2iCi", "a2_j C_i": "a2jCi", "a2_i C_j": "a2iCj", "a2_j C_j": "a2jCj"}[term]


def pair_coefficient_symbols(same_species: bool, prefix: str) -> dict[tuple[str, str], sp.Symbol]:
    """{("I2"|"I4", term): symbol} for the coefficients of one pair, named
    prefix_I2_term (e.g. L1_I2_CiCi: like pair of species 1)."""
    form = tensor_structure(FULL, same_species)
    return {(kind, t): sp.Symbol(f"{prefix}_{kind}_{coefficient_name(t)}", real=True)
            for kind in ("I2", "I4") for t in form[kind]}


# One set of pair coefficients serves both closures: quadratic is quadratic-a2
# at a2_i = 0 (the same trial function, and the same rule C^p, p <= 2, for the
# terms without a2), so its pair integrals are quadratic-a2's a2-free monomials.
FULL = "quadratic-a2"


def _species_rhs(i: int, kind: str, comp: str, with_a2: bool, drop_isotropic: bool,
                 with_a2_c: bool = True) -> sp.Expr:
    """pi^-1/2 sum_j x_j s_ij^2 I^ij for species i in the coefficient symbols:
    kind I2 (component comp) or I4; with_a2_c False drops the a2 C terms."""
    out = sp.Integer(0)
    for same, wgt, prefix in zip((True, False), _weights(i), (f"L{i}", f"X{i}")):
        sym = pair_coefficient_symbols(same, prefix)
        basis = _basis(same, True)
        sub = pair_substitution(i, same)
        for (k, term), b in sym.items():
            if k != kind or (drop_isotropic and term == "1") or (not with_a2 and "a2" in term) \
                    or (not with_a2_c and "a2" in term and "C" in term):
                continue
            if kind == "I2":
                a, c = _INDEX[comp]
                tensor = basis[term][a, c]
            else:
                tensor = basis[term][2, 2] if term.startswith("tr(") else basis[term][0, 0]
            out += wgt * b * tensor.subs(sub, simultaneous=True)
    return out / sp.sqrt(sp.pi)


@lru_cache(maxsize=None)
def shear_system(closure_name: str) -> dict[str, sp.Expr]:
    """The residuals of the steady simple-shear equations (Q1, Q2), each made
    dimensionless by the species' own theta_i,

        R_i,kl = 2 theta_i [a* (delta_kx M_i,yl + delta_lx M_i,yk) - rhs(Q1)_kl]
        R_i,4  = theta_i^2 [4 a* <V^2 V_x V_y>_i - rhs(Q2)],

    written in the pair coefficients (pair_coefficient_symbols: L1, X1 for
    species 1's like and unlike pair, L2, X2) and the state. Keys R1_xx,
    R1_yy, R1_zz, R1_xy (R1_4), then species 2.

    The isotropic Maxwellian part of rhs(Q1) is -zeta_i*/(2 theta_i) delta_kl
    (Q3 at C = 0): the first-Sonine cooling rate, left to the symbols zeta_1,
    zeta_2 (ZETA_SYMBOLS), which the solver fills from the cancellation-free
    granf/_sonine.py:cooling_rates_small, so R_kk keeps its digits as alpha -> 1."""
    closure = CLOSURES[closure_name]
    m = MIXTURE_SYMBOLS
    out = {}
    for i in (1, 2):
        th = m[f"theta_{i}"]
        M = {k: _trial_moment(closure_name, "M_" + k, i) for k in COMPONENTS}
        stream = {"xx": 2 * M["xy"], "yy": 0, "zz": 0, "xy": M["yy"]}   # delta_kx M_yl + delta_lx M_yk
        for k in COMPONENTS:
            iso = -ZETA_SYMBOLS[i - 1] / (2 * th) if k != "xy" else 0
            rhs = _species_rhs(i, "I2", k, closure.a2, drop_isotropic=True, with_a2_c=not closure.strict)
            out[f"R{i}_{k}"] = sp.expand(2 * th * (A_STAR * stream[k] - iso - rhs))
        if closure.a2:
            out[f"R{i}_4"] = sp.expand(th**2 * (4 * A_STAR * _trial_moment(closure_name, "V2VxVy", i)
                                                - _species_rhs(i, "I4", "", True, drop_isotropic=False)))
    return out


@lru_cache(maxsize=None)
def cooling_system() -> dict[str, sp.Expr]:
    """The homogeneous cooling state of quadratic-a2 (C = 0), linear in the a2's:

        zeta_i* = zeta_i*(Maxwellian) + z_i1 a2_1 + z_i2 a2_2                (Q3)
        R_i,4   = theta_i^2 [2 zeta_i* <V^4>_i + rhs(Q4)]
                = r_i0 + r_i1 a2_1 + r_i2 a2_2                                 (Q4)

    (the product zeta_i* <V^4>_i linearised in the a2's), in the pair
    coefficients and ZETA_SYMBOLS as shear_system. Keys z1_1, z1_2, r1_0,
    r1_1, r1_2 and the same for species 2."""
    m = MIXTURE_SYMBOLS
    zero = {c: 0 for i in (1, 2) for c in SPECIES_SYMBOLS[i]["c"]}
    a2s = (SPECIES_SYMBOLS[1]["a2"], SPECIES_SYMBOLS[2]["a2"])
    out = {}
    for i in (1, 2):
        th = m[f"theta_{i}"]
        trace = sum((_species_rhs(i, "I2", k, True, drop_isotropic=True) for k in ("xx", "yy", "zz")),
                    sp.Integer(0)).subs(zero)
        zeta = ZETA_SYMBOLS[i - 1] - trace * 2 * th / 3            # -zeta <V^2> = tr rhs, <V^2> = 3/(2 theta)
        v4 = _trial_moment(FULL, "V4", i).subs(zero)
        r4 = sp.expand(th**2 * (2 * zeta * v4 + _species_rhs(i, "I4", "", True, drop_isotropic=False).subs(zero)))
        zeta = sp.expand(zeta)
        for n, a in enumerate(a2s, 1):
            out[f"z{i}_{n}"] = sp.diff(zeta, a)
        out[f"r{i}_0"] = r4.subs({a: 0 for a in a2s})
        for n, a in enumerate(a2s, 1):
            out[f"r{i}_{n}"] = sp.diff(r4, a).subs({b: 0 for b in a2s})   # drops the a2^2 of the product
    return out
