"""A trial function with a tail of its own, measured over the validity map
(issue 18: quadratic-a2-strict's P_zz* misses 1.5% at mu = 1, w = 2,
alpha = 0.6). Not a speed benchmark: the measurement that led to the
registered closure scale-mixture-a2 (granf/theory/scale_mixture.py, which is
--tail inverse-gamma --exact, solved by granf), with the variants it was
chosen from. Needs SymPy (it
derives the Gaussian pairs' <V^6> integrals, or with --split their
<V^2 V_k V_l> ones: two to four minutes; --derived FILE caches the result).

Each species i is a scale mixture of two anisotropic Gaussians with one
anisotropy C_i: a fraction w_i at T_i (1 + e_a), the rest at T_i (1 + e_b),
w_i e_a + (1 - w_i) e_b = 0, so that its isotropic part has the fourth
cumulant a2_i = w_i e_a^2 + (1 - w_i) e_b^2 and a tail that is Gaussian, not
a Sonine polynomial. Its collisional moments are sums over the four
populations of Gaussian-pair integrals at unequal temperatures, theory/
closures.py's pair_moments (the unlike pair, at a2 = a3 = 0, with the mass
ratio of the pair: 1/2 within a species), to second order in C, as
quadratic. The balances, each summed over a species' two populations: the
pressure tensor (Q1), <V^4> (Q2) and <V^6> (6 a* <V^4 V_x V_y> = pi^-1/2
I6, as quadratic-a2-a3), for C_i, a2_i, w_i, a* and gamma.

The share w_i, other than from the <V^6> balance (the <V^6> balance then
left out):
- --fraction W: held at W;
- --tail LAW: from a2_i, as the two-point Gauss quadrature of a mixing law
  for the temperature with mean 1 and variance a2_i (hot_share): gamma (an
  exponential tail) or inverse-gamma (a Student-t, power-law tail);
  inverse-gamma-3 takes the law's three-point quadrature instead (three
  populations per species), to see whether two points are enough;
- --split (with one of these): the cold population has an anisotropy of its
  own, fixed by the balances of <V^2 V_x V_x>, <V^2 V_y V_y>, <V^2 V_x V_y>
  (quadratic-a2-b's pair integrals at a2 = b = 0); each species' pressure
  tensor is then its populations' mean.

Checked first: at a2_i = 0 the pressure-tensor balances are granf's
generated quadratic's, to 1e-12 (one mixture point).

Then every family of the validity map (docs/validity/validity.csv), by
Newton's method continued in alpha from 0.97 (--split: from the family's
highest grid alpha), against the map's DSMC, beside quadratic-a2-strict; the
largest errors at alpha >= 0.6 without the two tracer points (mu = 10,
delta = 0.1 and 0.01), as in docs/guide/closures.md.

Run: python research/closure_scale_mixture.py [--fraction W | --tail LAW [--split]]
     [--derived FILE] [--json out.json]
"""

import argparse
import csv
import math
import sys
from multiprocessing import Pool
from pathlib import Path

import numpy as np

ROOT = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT))
sys.path.insert(0, str(ROOT / "benchmarks"))

from _common import report  # noqa: E402
from variants import closure_named  # noqa: E402

KEYS = ("xx", "yy", "zz", "xy", "V4", "V6")
B_KEYS = ("B_xx", "B_yy", "B_xy")      # V^2 V_k V_l: the split populations' balances
QUANTITIES = ("gamma", "T_star", "P_xy", "P_yy", "P_zz")
_F: dict = {}          # the derived functions, per process


def derive(split: bool = False, exact: bool = False) -> str:
    """Python source of the Gaussian pairs' integrals (KEYS) and of the
    streaming moments <V^2 V_x V_y>, <V^4 V_x V_y> of one Gaussian, from the
    derivation (a2 = a3 = 0 in quadratic-a2-a3's). split: instead the pairs'
    integrals of V_k V_l, V^4 and V^2 V_k V_l (B_KEYS) and the streaming
    moments of the <V^2 V_k V_l> balances, from quadratic-a2-b's at a2 = b = 0.
    exact: a banner only (exact_pair is granf's, generated from theory/gaussian_pairs.py)."""
    import sympy as sp
    from sympy.printing.pycode import pycode

    from theory import closures as c
    from theory.sonine import alpha, mu_ji, theta_i, theta_j

    name = "quadratic-a2-b" if split else "quadratic-a2-a3"
    pm = c.pair_moments(closure_named(name), False)
    zero = {c.A2_I: 0, c.A2_J: 0, c.A3_I: 0, c.A3_J: 0, **{b: 0 for b in c.B_I.free_symbols | c.B_J.free_symbols}}
    cs = sp.symbols("ci_xx ci_yy ci_xy cj_xx cj_yy cj_xy", real=True)
    lines = ["import math"]
    for k in (KEYS[:5] + B_KEYS if split else KEYS):
        rep, (red,) = sp.cse(pm[k].subs(zero))
        lines.append(f"def pm_{k}({', '.join(map(str, (theta_i, theta_j, mu_ji, alpha, *cs)))}):")
        lines += [f"    {s} = {pycode(v)}" for s, v in rep] + [f"    return {pycode(red)}"]
    mom = c.moments_of_trial(closure_named(name))
    for k in (("V2VxVy", "XY_xx", "XY_yy", "XY_xy", "V2_yy") if split else ("V2VxVy", "V4VxVy")):
        lines.append(f"def mom_{k}(theta_i, {', '.join(map(str, cs[:3]))}):")
        lines.append(f"    return {pycode(mom[k].subs(zero))}")
    return "\n".join(lines) + "\n"


def _load(source: str) -> None:
    if not _F:
        namespace: dict = {}
        exec(compile(source, "<derived Gaussian pairs>", "exec"), namespace)
        _F.update(namespace)


# --- exact Gaussian pairs (--exact): every order in C ------------------------------------

def covariance(theta, C):
    """<V V> of an anisotropic Gaussian: (I + C)/(2 theta), C = (xx, yy, xy)."""
    return np.array([[1 + C[0], C[2], 0], [C[2], 1 + C[1], 0], [0, 0, 1 - C[0] - C[1]]]) / (2 * theta)


PAIR_KEYS = ("xx", "yy", "zz", "xy", "V4")


def exact_pair(ti, tj, mu, alpha, Ci, Cj, nodes=None):
    """The pair integrals of V_k V_l (xx, yy, zz, xy) and of V^4, as pm_*, but
    exact for two anisotropic Gaussians (every order in C): granf's
    granf.theory.gaussian_pairs (Eqs. G1-G2 of theory/gaussian_pairs.py), which
    the registered closure scale-mixture-a2 solves with."""
    from granf.theory.gaussian_pairs import NODES, pair_integrals
    return pair_integrals(covariance(ti, Ci), covariance(tj, Cj), mu * (1 + alpha), nodes or NODES)


TAILS = {"gamma": lambda a2: 2 * a2, "inverse-gamma": lambda a2: 4 * a2 / (1 - a2)}


def hot_share(a2, fraction):
    """The hot share: held (a number), or that of the two-point Gauss
    quadrature of a mixing law for the temperature with mean 1 and variance
    a2 (its nodes 1 + e_a, 1 + e_b match the law's first three moments:
    e_a + e_b = mu_3 / a2, e_a e_b = -a2). A gamma law gives the exponential
    tail of a variance-gamma distribution, an inverse-gamma one the power-law
    tail of a Student-t (kappa) distribution."""
    if not isinstance(fraction, str):
        return fraction
    if fraction == "inverse-gamma-3":
        return inverse_gamma_nodes(a2)[0][0]
    r = TAILS[fraction](a2)
    root = math.sqrt(r * r + 4 * a2)
    return (root - r) / (2 * root)


def inverse_gamma_nodes(a2, n=3):
    """Shares and temperature shifts of the n-point Gauss quadrature of the
    inverse-gamma law with mean 1 and variance a2 (shape A = 2 + 1/a2): the
    nodes are the roots of its degree-n orthogonal polynomial, from the
    moments E[s^k] = (A - 1)^k Gamma(A - k) / Gamma(A), k < 2n (A > 2n - 1)."""
    A = 2 + 1 / a2
    if A <= 2 * n - 1:
        raise ValueError("the law's moments to order 2n - 1 do not exist")
    m = [1.0]
    for k in range(1, 2 * n):
        m.append(m[-1] * (A - 1) / (A - k))
    H = np.array([[m[i + j] for j in range(n)] for i in range(n)])
    c = np.linalg.solve(H, -np.array(m[n:2 * n]))
    nodes = np.sort(np.roots([1.0, *c[::-1]]).real)
    shares = np.linalg.solve(np.vander(nodes, n, increasing=True).T, np.array(m[:n]))
    return [(float(w), float(x - 1)) for w, x in zip(shares[::-1], nodes[::-1])]


def check_exact_pair(samples=2_000_000, chunks=15, seed=7):
    """exact_pair against (1) pm_* at C = 0, where both are exact; (2) pm_* at
    C / 20, where they differ at third order in C (relative 1e-4); (3) a Monte
    Carlo estimate of the same integrals at the heavy species of mu = 10,
    alpha = 0.6 (C_xx = 0.78) with the hot light one, within 4 standard
    errors; (4) a finer u-rule (40 nodes). Returns the four largest deviations
    (relative; (3) in standard errors), how far second order is off at C,
    and how far its yy integral is off for the heavy species' own pair."""
    Ci, Cj = np.array([0.782, -0.417, -0.590]), np.array([0.250, -0.136, -0.368])
    pair = (3.54, 1.52, 1 / 11, 0.6)

    def pm(scale):
        return np.array([_F["pm_" + k](*pair, *(scale * Ci), *(scale * Cj)) for k in PAIR_KEYS])

    zero = np.max(np.abs(exact_pair(*pair, 0 * Ci, 0 * Cj) - pm(0.0))) / np.max(np.abs(pm(0.0)))  # xy is 0 there
    small = np.max(np.abs(exact_pair(*pair, Ci / 20, Cj / 20) / pm(1 / 20) - 1))
    rng = np.random.default_rng(seed)
    Li, Lj = np.linalg.cholesky(covariance(pair[0], Ci)), np.linalg.cholesky(covariance(pair[1], Cj))
    c = pair[2] * (1 + pair[3])
    acc = []
    for _ in range(chunks):
        V1, V2 = Li @ rng.standard_normal((3, samples)), Lj @ rng.standard_normal((3, samples))
        s = rng.standard_normal((3, samples))
        s /= np.linalg.norm(s, axis=0)
        sg = np.einsum("ij,ij->j", s, V1 - V2)
        w = np.where(sg > 0, sg, 0.0) * 4 * math.pi          # s uniform: the solid angle 4 pi
        Vp = V1 - c * sg * s
        acc.append([np.mean(w * (Vp[a] * Vp[b] - V1[a] * V1[b])) for a, b in ((0, 0), (1, 1), (2, 2), (0, 1))]
                   + [np.mean(w * ((Vp**2).sum(0) ** 2 - (V1**2).sum(0) ** 2))])
    acc = np.array(acc)
    mc, se = acc.mean(axis=0), acc.std(axis=0, ddof=1) / math.sqrt(chunks)
    ex = exact_pair(*pair, Ci, Cj)
    monte_carlo = np.max(np.abs(ex - mc) / se)
    finer = np.max(np.abs(exact_pair(*pair, Ci, Cj, nodes=40) / ex - 1))
    assert zero < 1e-12 and small < 1e-3 and monte_carlo < 4 and finer < 1e-10, (zero, small, monte_carlo, finer)
    # the heavy species' hot and cold populations there (a like pair: mu = 1/2)
    like = (3.54, 8.27, 0.5, 0.6)
    yy = (_F["pm_yy"](*like, *Ci, *Ci) / exact_pair(*like, Ci, Ci)[1] - 1)
    return zero, small, monte_carlo, finer, np.max(np.abs(pm(1.0) / ex - 1)), yy


def check_quadrature():
    """The inverse-gamma law's quadratures: n points match its moments to
    order 2n - 1, and two points are hot_share's closed form."""
    worst = 0.0
    for a2 in (0.02, 0.15, 0.25):
        A = 2 + 1 / a2
        for n in (2, 3):
            nodes = inverse_gamma_nodes(a2, n)
            for k in range(2 * n):
                exact = math.prod((A - 1) / (A - j) for j in range(1, k + 1))
                worst = max(worst, abs(sum(w * (1 + e) ** k for w, e in nodes) / exact - 1))
        worst = max(worst, abs(inverse_gamma_nodes(a2, 2)[0][0] / hot_share(a2, "inverse-gamma") - 1))
    assert worst < 1e-10, worst
    return worst


def _shifts(a2, w):
    """The hot and the cold population's temperature shifts e_a, e_b."""
    return math.sqrt(a2 * (1 - w) / w), -math.sqrt(a2 * w / (1 - w))


def populations(m, u, fraction, split=False):
    """The four Gaussians: species, theta (in the mixture's v0), C, share.
    split: the cold population has a C of its own, u[8 + 3 i: 11 + 3 i]."""
    gam = math.exp(u[-1])
    g2 = 1 / (m.x2 + m.x1 * gam)
    g1 = gam * g2
    mu21, mu12 = 1 / (1 + m.mass_ratio), m.mass_ratio / (1 + m.mass_ratio)
    out = []
    for i, (g, mu) in enumerate(((g1, mu21), (g2, mu12))):
        C, a2 = u[3 * i:3 * i + 3], u[6 + i]
        if fraction == "inverse-gamma-3":
            for share, e in inverse_gamma_nodes(a2):
                out.append((i, 1 / (g * (1 + e) * mu), C, share))
            continue
        w = u[8 + i] if fraction is None else hot_share(a2, fraction)
        cold = u[8 + 3 * i:11 + 3 * i] if split else C
        for share, e, Cp in zip((w, 1 - w), _shifts(a2, w), (C, cold)):
            out.append((i, 1 / (g * (1 + e) * mu), Cp, share))
    return out, (1 / (g1 * mu21), 1 / (g2 * mu12))


def residuals(m, u, fraction=None, balances=6, split=False, exact=False):
    """Each species' balances (its populations' sum), scaled as granf's
    residuals by the species' theta: 2 theta (Q1), theta^2 (Q2 and, split,
    the <V^2 V_k V_l> balances B_KEYS), theta^3 (V^6). exact: the pairs'
    integrals of the pressure tensor and <V^4> from exact_pair, not pm_*.
    u = (C_1, C_2, a2_1, a2_2[, w_1, w_2][, cold C_1, cold C_2], a*, log gamma)."""
    a = u[-2]
    keys = KEYS[:5] + B_KEYS if split else KEYS[:balances]
    pops, th = populations(m, u, fraction, split)
    mass, x = (m.mass_ratio, 1.0), (m.x1, m.x2)
    sig = (m.sigma11_over_sigma12, m.sigma22_over_sigma12)
    out = []
    for i in (0, 1):
        total = np.zeros(len(keys))
        for k, t, C, share in pops:
            if k != i:
                continue
            M = np.array([1 + C[0], 1 + C[1], 1 - C[0] - C[1], C[2]]) / (2 * t)
            stream = {"xx": 2 * M[3], "yy": 0.0, "zz": 0.0, "xy": M[1], "V4": 4 * _F["mom_V2VxVy"](t, *C)}
            if "V6" in keys:
                stream["V6"] = 6 * _F["mom_V4VxVy"](t, *C)
            if split:    # <V_y d/dV_x (V^2 V_k V_l)>
                stream |= {"B_xx": 2 * _F["mom_XY_xx"](t, *C) + 2 * _F["mom_V2VxVy"](t, *C),
                           "B_yy": 2 * _F["mom_XY_yy"](t, *C), "B_xy": 2 * _F["mom_XY_xy"](t, *C) + _F["mom_V2_yy"](t, *C)}
            coll = np.zeros(len(keys))
            for j, t2, C2, share2 in pops:
                s = sig[i] if j == i else 1.0
                alpha = (m.alpha_11, m.alpha_22)[i] if j == i else m.alpha_12
                args = (t, t2, mass[j] / (mass[i] + mass[j]), alpha, *C, *C2)
                pair = (exact_pair(*args[:4], C, C2)[:len(keys)] if exact
                        else np.array([_F["pm_" + q](*args) for q in keys]))
                coll += share2 * x[j] * s**2 / math.sqrt(math.pi) * pair
            total += share * (a * np.array([stream[q] for q in keys]) - coll)
        scale = {"V4": th[i] ** 2, "V6": th[i] ** 3} | {q: th[i] ** 2 for q in B_KEYS}
        out += [v * scale.get(q, 2 * th[i]) for q, v in zip(keys, total)]
    return np.array(out)


def state(m, u, fraction=None, split=False):
    """gamma, T* and the pressure tensor; each species' C_i is its
    populations' mean, weighted by share and temperature."""
    gam = math.exp(u[-1])
    g2 = 1 / (m.x2 + m.x1 * gam)
    per = []
    for i, g in enumerate((gam * g2, g2)):
        c = np.array(u[3 * i:3 * i + 3])
        if split:
            w = hot_share(u[6 + i], fraction)
            ea, eb = _shifts(u[6 + i], w)
            c = w * (1 + ea) * c + (1 - w) * (1 + eb) * np.array(u[8 + 3 * i:11 + 3 * i])
        per.append((g, c))
    P = {"P_xx": lambda g, c: g * (1 + c[0]), "P_yy": lambda g, c: g * (1 + c[1]),
         "P_zz": lambda g, c: g * (1 - c[0] - c[1]), "P_xy": lambda g, c: g * c[2]}
    return {"gamma": gam, "T_star": 1 / u[-2] ** 2,
            **{k: m.x1 * f(*per[0]) + m.x2 * f(*per[1]) for k, f in P.items()}}


def fourth_cumulants(m, u, fraction=None, split=False):
    """Each species' a2 as DSMC measures it (research/closure_next_order.py's
    fourth_moments): <V^4>/(15 s^2) - 1 - 2 tr(C.C)/15, with s = <V^2>/3 and C
    of the species' pressure tensor, from its populations' Gaussian moments
    <V V> = S_p (covariance) and <V^4> = (tr S_p)^2 + 2 tr(S_p.S_p) (Isserlis)."""
    pops, _ = populations(m, u, fraction, split)
    out = []
    for i in (0, 1):
        VV, V4 = np.zeros((3, 3)), 0.0
        for k, t, C, share in pops:
            if k == i:
                S = covariance(t, C)
                VV += share * S
                V4 += share * (np.trace(S) ** 2 + 2 * np.sum(S * S))
        s = np.trace(VV) / 3
        Ce = VV / s - np.eye(3)
        out.append(float(V4 / (15 * s * s) - 1 - 2 * np.sum(Ce * Ce) / 15))
    return out


def newton(F, u, fraction, tol=1e-11, iterations=80):
    """Newton's method with a forward-difference Jacobian, each step halved
    until every population's temperature and share stay positive."""
    def admissible(v):
        for i in (0, 1):
            if isinstance(fraction, str) and not 0 < v[6 + i] < (0.3 if fraction == "inverse-gamma-3" else 0.9):
                return False
            w = v[8 + i] if fraction is None else hot_share(v[6 + i], fraction)
            if not (0 < w < 1 and 0 < v[6 + i] and v[6 + i] * w / (1 - w) < 0.95):
                return False
        return v[-2] > 0
    for _ in range(iterations):
        R = F(u)
        J = np.empty((R.size, u.size))
        for k in range(u.size):
            v = u.copy()
            v[k] += 1e-7 * max(abs(u[k]), 1e-3)
            J[:, k] = (F(v) - R) / (v[k] - u[k])
        step = np.linalg.solve(J, -R)
        lam = 1.0
        while not admissible(u + lam * step):
            lam /= 2
            if lam < 1e-4:
                return u, False
        u = u + lam * step
        if np.max(np.abs(lam * step)) < tol:
            return u, True
    return u, False


def _start(m, fraction):
    from granf.theory.closures import steady_shear
    s = steady_shear(m, "quadratic-a2-strict")
    c = [(q["P_xx"] / q["T_over_T"] - 1, q["P_yy"] / q["T_over_T"] - 1, q["P_xy"] / q["T_over_T"]) for q in s.species]
    w = [] if fraction is not None else [0.3, 0.3]
    return np.array([*c[0], *c[1], max(s.species[0]["a2"], 1e-3), max(s.species[1]["a2"], 1e-3), *w,
                     s.a_star, math.log(s.gamma)])


def check_against_quadratic(source):
    """At a2 = 0 the pressure-tensor balances are quadratic's, whatever w."""
    from scipy.optimize import fsolve

    from granf import Mixture
    from granf.theory.closures import steady_shear
    _load(source)
    m = Mixture(1, 1, 2, 0.6, 0.6, 0.6)
    u0 = _start(m, 0.5)
    def q1(v):
        return residuals(m, np.concatenate([v[:6], [0.0, 0.0], v[6:]]), 0.5, balances=4)
    v = fsolve(q1, np.concatenate([u0[:6], u0[8:]]), xtol=1e-13)
    s, q = state(m, np.concatenate([v[:6], [0.0, 0.0], v[6:]])), steady_shear(m, "quadratic")
    worst = max(abs(s[k] / getattr(q, k) - 1) for k in ("gamma", "T_star", "P_xx", "P_yy", "P_zz", "P_xy"))
    assert worst < 1e-12, worst
    return worst


def family(job):
    """Continue one family of the map in alpha; its errors at the map's points."""
    source, fam, rows, fraction, split, exact = job
    _load(source)
    from granf import Mixture
    from granf.theory.closures import steady_shear
    grid = sorted(rows, reverse=True)
    # split: from the map's highest alpha, since as a2 -> 0 the two populations
    # merge and the difference of their C's is lost to the balances
    top = max(grid) if split else 0.97
    path = sorted(set(np.round(np.linspace(top, min(grid), 40), 4)) | set(grid), reverse=True)
    out, u = {}, None
    for al in path:
        m = Mixture(*fam, al, al, al)
        try:
            if u is None:
                u, ok = newton(lambda v: residuals(m, v, fraction, 6 if fraction is None else 5),
                               _start(m, fraction), fraction)
                if split:       # the cold population's C starts at the hot one's
                    u = np.concatenate([u[:8], u[:6], u[8:]])
            u, ok = newton(lambda v: residuals(m, v, fraction, 6 if fraction is None else 5, split, exact), u, fraction)
        except np.linalg.LinAlgError:
            ok = False
        if not ok:
            out["lost_at"] = float(al)
            break
        if al in rows:
            s, d = state(m, u, fraction, split), rows[al]
            strict = steady_shear(m, "quadratic-a2-strict")
            n2 = d["P_zz"] - d["P_yy"]          # the second normal stress difference, N2
            th = {"scale_mixture": s, "quadratic-a2-strict": {k: getattr(strict, k) for k in QUANTITIES}}
            out[al] = {c: {k: v[k] / d[k] - 1 for k in QUANTITIES} | {"N2": (v["P_zz"] - v["P_yy"]) / n2 - 1}
                       for c, v in th.items()}
            out[al] |= {"a2": [float(u[6]), float(u[7])],
                       "a2_as_dsmc_measures": fourth_cumulants(m, u, fraction, split),
                       "hot_fraction": [float(u[8]), float(u[9])] if fraction is None
                       else [hot_share(float(u[6 + i]), fraction) for i in (0, 1)]}
            if split:
                out[al]["cold_C_minus_hot_C"] = [float(x) for x in u[8:14] - u[0:6]]
    return fam, out


A2_POINTS = ((1.0, 1.0, 1.0), (1.0, 1.0, 2.0), (10.0, 1.0, 1.0))   # delta = 1: mixture_fourth_cumulants


def fourth_cumulant_rows(results, payload, alpha=0.6):
    """Each species' a2 as DSMC measures it (closure_next_order.py's
    mixture_fourth_cumulants: the end velocities of 12 runs, N = 40000, 4
    replicas) beside this trial function's and quadratic-a2-strict's."""
    from closure_next_order import mixture_fourth_cumulants

    from granf import Mixture
    from granf.theory.closures import steady_shear
    out, rows = {}, []
    for fam, res in results:
        if fam in A2_POINTS and alpha in res:
            mean, se = mixture_fourth_cumulants((*fam, alpha))
            strict = [q["a2"] for q in steady_shear(Mixture(*fam, alpha, alpha, alpha), "quadratic-a2-strict").species]
            mine = res[alpha]["a2_as_dsmc_measures"]
            out[str(fam)] = {"dsmc": mean.tolist(), "dsmc_err": se.tolist(), "scale_mixture": mine, "strict": strict}
            rows.append((f"a2 per species at mu = {fam[0]:g}, w = {fam[2]:g}, alpha = {alpha:g}",
                         "DSMC " + ", ".join(f"{m:.4f}({e:.4f})" for m, e in zip(mean, se))
                         + "; this " + ", ".join(f"{m:.4f}" for m in mine)
                         + "; strict " + ", ".join(f"{m:.4f}" for m in strict)))
    payload["a2_against_dsmc"] = out
    return rows


def map_rows():
    fams: dict = {}
    with open(ROOT / "docs" / "validity" / "validity.csv") as fh:
        for r in csv.DictReader(fh):
            if r["method"] == "dsmc":
                fam = (float(r["mass_ratio"]), float(r["concentration_ratio"]), float(r["size_ratio"]))
                fams.setdefault(fam, {})[float(r["alpha_11"])] = {k: float(r[k]) for k in QUANTITIES}
    return fams


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--fraction", type=float, help="hold each species' hot share at this value (no <V^6> balance)")
    ap.add_argument("--tail", choices=sorted(TAILS) + ["inverse-gamma-3"],
                    help="each species' hot share from its a2, by a mixing law (no <V^6> balance)")
    ap.add_argument("--split", action="store_true",
                    help="the cold population's C its own, with the <V^2 V_k V_l> balances (needs --tail or --fraction)")
    ap.add_argument("--exact", action="store_true",
                    help="the Gaussian pairs' integrals at every order in C (exact_pair), not to second order "
                         "(needs --tail or --fraction, not --split)")
    ap.add_argument("--derived", help="a file caching the derived source (written if absent)")
    ap.add_argument("--json")
    args = ap.parse_args()
    if args.tail:
        args.fraction = args.tail
    if args.split and args.fraction is None:
        ap.error("--split needs --tail or --fraction")
    if args.exact and (args.fraction is None or args.split):
        ap.error("--exact needs --tail or --fraction, and not --split")
    banner = f"# closure_scale_mixture.derive(split={args.split}, exact={args.exact})\n"
    if args.derived and Path(args.derived).exists():
        source = Path(args.derived).read_text()
        if not source.startswith(banner):
            ap.error(f"--derived {args.derived}: not derived with split={args.split}, exact={args.exact}")
    else:
        source = banner + derive(args.split, args.exact)
        if args.derived:
            Path(args.derived).write_text(source)
    rows, payload = [], {}
    if isinstance(args.fraction, str):
        rows.append(("inverse-gamma quadratures: moments to order 2n - 1, two points against the closed form",
                     f"largest relative difference {check_quadrature():.1e}"))
    if args.exact:
        _load(source)
        z, sm, mc, fine, trunc, yy = check_exact_pair()
        rows.append(("exact_pair: against pm_* at C = 0, at C/20; Monte Carlo at C_xx = 0.78; a finer u-rule",
                     f"{z:.1e}, {sm:.1e} (third order), {mc:.1f} standard errors, {fine:.1e}; "
                     f"second order there is {trunc:.2%} off, and {yy:+.1%} in the yy integral of the "
                     f"heavy species' own pair"))
    rows.append(("at a2 = 0, against granf's quadratic (mu = 1, w = 2, alpha = 0.6)",
                 f"largest relative difference {check_against_quadratic(source):.1e}"))
    with Pool(2) as pool:
        results = pool.map(family, [(source, f, r, args.fraction, args.split, args.exact) for f, r in map_rows().items()])
    worst: dict = {"scale_mixture": {}, "quadratic-a2-strict": {}}
    for fam, out in results:
        payload[str(fam)] = {str(k): v for k, v in out.items()}
        label = f"mu = {fam[0]:g}, delta = {fam[1]:.3g}, w = {fam[2]:g}"
        for al, v in out.items():
            if al == "lost_at":
                rows.append((label, f"no state below alpha = {v:.3f} (Newton, continued in alpha)"))
                continue
            rows.append((f"{label}, alpha = {al:g}",
                         ", ".join(f"{k} {e:+.2%}" for k, e in v["scale_mixture"].items())
                         + f"; strict P_zz {v['quadratic-a2-strict']['P_zz']:+.2%}, T* "
                           f"{v['quadratic-a2-strict']['T_star']:+.2%}; hot share "
                         + ", ".join(f"{w:.2f}" for w in v["hot_fraction"])))
            if al >= 0.6 and not (fam[0] == 10 and fam[1] < 1):      # the two tracer points apart
                for c in worst:
                    for k, e in v[c].items():
                        worst[c][k] = max(worst[c].get(k, 0.0), abs(e))
    payload["worst"] = worst
    if args.exact:
        rows += fourth_cumulant_rows(results, payload)
    for c, w in worst.items():
        rows.append((f"largest |theory/DSMC - 1| at alpha >= 0.6 (tracer apart): {c}",
                     ", ".join(f"{k} {e:.2%}" for k, e in w.items())))
    report("a scale mixture of Gaussians per species, over the validity map"
           + ("" if args.fraction is None else f" (hot share: {args.fraction})"), rows, payload, args.json)


if __name__ == "__main__":
    main()
