"""What the next order of quadratic-a2 does, for one species in steady shear
(issue 18: P_zz* misses 1.5% at mu = 1, w = 2, alpha = 0.6). Not a speed
benchmark: a measurement, beside DSMC, of why the best closure misses where
it does. Needs SymPy (it derives; about a minute per variant).

For one species (mu = 1, delta = w = 1, the like pair alone: theta = 2, so
T* = 1/a*^2 as in granf's solver) the balances Q1 (pressure tensor) and Q2
(<V^4>) of docs/formulas/closures.md are built from theory/closures.py's
pair_moments and moments_of_trial for quadratic-a2 and its VARIANTS (the
next terms: C^3 with the Gaussian's third order; a2 C^2; S2 in the metric of
the anisotropic Gaussian; the traceless fourth-moment tensor b with the
balance of <V^2 V V>, alone and with the squares a2^2, b^2, a2 b; the sixth
cumulant a3 with the balance of <V^6>, alone and with a3 C; order 2
throughout, without a2 C) and solved
by Newton (scipy's fsolve) from the first-Sonine state, continued in alpha
from 0.99. quadratic-a2 must, and does, give what granf theory --closure
quadratic-a2 gives.

Then DSMC's own fourth moments at the same point (N = 40000, 4 replicas, the
velocities at the end): a2 beyond the anisotropic Gaussian's part 2 tr C^2/15,
and <V^2 V_x V_y>, the streaming term of the <V^4> balance, against what the
trial function gives for DSMC's C, C_xy (7 + 2 (C_xx + C_yy)) / (4 theta^2);
b from <V^2 V V> = (5 (1 + a2) I + 7 C + 2 C.C + 7 b)/(4 theta^2), which is
exact for the Gaussian part; and, at that simulated state (C, a2, b, a*),
each balance's two sides: the streaming a* <V_y d h/dV_x> from the
simulated moments against quadratic-a2-b's collisional moment. In a steady
state they are equal, so their ratio is the collisional moment's error.

Last, quadratic-a2 and quadratic-a2-strict (registered, granf's best) in
the mixture, at the validity map's points where P_zz* comes closest to its
target; at the closest (mu = 1, w = 2, alpha = 0.6), DSMC's a2 per species
and strict's pressure-tensor balances with a2 held at them
(steady_shear_given_a2). --mixture-only runs this part alone (no SymPy).

Run: python research/closure_next_order.py [--alpha 0.6] [--mixture-only] [--json out.json]
"""

import argparse
import csv
import math
import sys
from pathlib import Path

import numpy as np

ROOT = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT))
sys.path.insert(0, str(ROOT / "benchmarks"))

from _common import report  # noqa: E402
from variants import closure_named  # noqa: E402

NAMES = ("quadratic-a2", "cubic-a2", "quadratic-a2-c2", "quadratic-a2-metric", "quadratic-a2-b",
         "quadratic-a2-b-squares", "quadratic-a2-a3", "quadratic-a2-a3-c", "quadratic-a2-strict")
# a* <V_y dh/dV_x> for h = V^2 V_k V_l, from the fourth moments (moments_of_trial)
# (= 2 <V_x V_y V_k V_l> + delta_kx <V^2 V_y V_l> + delta_lx <V^2 V_y V_k>), as sums of those keys
_B_STREAM = {"xx": ("XY_xx", "XY_xx", "V2VxVy", "V2VxVy"), "yy": ("XY_yy", "XY_yy"), "zz": ("XY_zz", "XY_zz"),
             "xy": ("XY_xy", "XY_xy", "V2_yy")}


def solve(name, alpha):
    import sympy as sp
    from scipy.optimize import fsolve

    from theory import closures as c
    from theory.sonine import alpha as alpha_sym, theta_i

    pm, mom = c.pair_moments(closure_named(name), True), c.moments_of_trial(closure_named(name))
    th, a_star, al = sp.Integer(2), sp.Symbol("a_star"), sp.Symbol("al")
    sub = {theta_i: th, alpha_sym: al}
    M = {k: mom["M_" + k].subs(theta_i, th) for k in c.COMPONENTS}
    stream = {"xx": 2 * M["xy"], "yy": 0, "zz": 0, "xy": M["yy"]}        # Q1's left side
    eqs = [2 * th * (a_star * stream[k] - pm[k].subs(sub) / sp.sqrt(sp.pi)) for k in c.COMPONENTS]
    eqs.append(th**2 * (4 * a_star * mom["V2VxVy"].subs(theta_i, th) - pm["V4"].subs(sub) / sp.sqrt(sp.pi)))
    state = [*sp.symbols("ci_xx ci_yy ci_xy", real=True), c.A2_I]
    if closure_named(name).b:      # the traceless part of the <V^2 V V> balance
        # its trace is the <V^4> balance: the streaming sides must agree
        assert sp.simplify(sum(mom[m] for k in ("xx", "yy", "zz") for m in _B_STREAM[k]) - 4 * mom["V2VxVy"]) == 0
        e = {k: th**3 * (a_star * sum(mom[m] for m in _B_STREAM[k]).subs(theta_i, th)
                         - pm["B_" + k].subs(sub) / sp.sqrt(sp.pi)) for k in c.COMPONENTS}
        trace = e["xx"] + e["yy"] + e["zz"]
        eqs += [e["xx"] - trace / 3, e["yy"] - trace / 3, e["xy"]]
        state += list(sp.symbols("bi_xx bi_yy bi_xy", real=True))
    if closure_named(name).a3:     # the <V^6> balance: a* <V_y d V^6/dV_x> = 6 a* <V^4 V_x V_y>
        eqs.append(th**3 * (6 * a_star * mom["V4VxVy"].subs(theta_i, th) - pm["V6"].subs(sub) / sp.sqrt(sp.pi)))
        state.append(c.A3_I)
    n = len(state)
    f = sp.lambdify([state, a_star, al], eqs, "numpy")
    z = np.array([0.0, 0.0, -0.05] + [0.0] * (n - 3) + [0.1])
    ok, lost = True, None
    for a in np.linspace(0.99, alpha, 40):
        z, info, ier, _ = fsolve(lambda v: np.array(f(v[:n], v[n], a), float), z, full_output=True, xtol=1e-13)
        if ier != 1 and ok:
            lost = float(a)
        ok = ok and ier == 1
    cxx, cyy, cxy, a2 = z[:4]
    a = z[n]
    out = {"T_star": 1 / a**2, "P_yy": 1 + cyy, "P_zz": 1 - cxx - cyy, "P_xy": cxy, "a2": a2, "converged": bool(ok),
           "lost_at_alpha": lost}
    if closure_named(name).b:
        out["b"] = [float(v) for v in z[4:7]]
    if closure_named(name).a3:
        out["a3"] = float(z[n - 1])
    return out


def balances_at(name, alpha, state, a_star):
    """The balances of closure `name` (with b) at a given state: for each h
    (V_k V_l by component, V4, then B_k for V^2 V_k V_l), the streaming side
    a* <V_y dh/dV_x> and the collisional side pi^-1/2 I^ii, one species,
    theta = 2."""
    import sympy as sp

    from theory import closures as c
    from theory.sonine import alpha as alpha_sym, theta_i

    pm, mom = c.pair_moments(closure_named(name), True), c.moments_of_trial(closure_named(name))
    symbols = [*sp.symbols("ci_xx ci_yy ci_xy", real=True), c.A2_I, *sp.symbols("bi_xx bi_yy bi_xy", real=True)]
    sub = dict(zip(symbols, [sp.Float(v) for v in state])) | {theta_i: sp.Integer(2), alpha_sym: sp.Float(alpha)}
    m = {k: float(v.subs(sub)) for k, v in mom.items()}
    stream = {"xx": 2 * m["M_xy"], "xy": m["M_yy"], "V4": 4 * m["V2VxVy"]}
    stream |= {"B_" + k: sum(m[t] for t in _B_STREAM[k]) for k in ("xx", "yy", "zz", "xy")}
    sides = {k: (a_star * v, float(pm[k].subs(sub)) / math.sqrt(math.pi)) for k, v in stream.items()}
    return sides, 16 * m["XY_xy"]          # and 4 theta^2 <V_x^2 V_y^2> of the trial function there


def dsmc_reference(alpha):
    """The validity map's DSMC row for one species at this alpha."""
    return dsmc_row((1, 1, 1, alpha))


def fourth_moments(alpha):
    from granf import Mixture, dsmc
    r = dsmc.run(Mixture(1, 1, 1, alpha, alpha, alpha), particles=40000, replicas=4, measure_time=30,
                 keep_velocities=True, seed=5)
    v = r.velocities - r.velocities.mean(axis=1, keepdims=True)
    v = v.reshape(3, -1)                             # one species: both halves alike
    s = np.trace(v @ v.T / v.shape[1]) / 3           # 1/(2 theta)
    C = v @ v.T / v.shape[1] / s - np.eye(3)
    v2 = (v**2).sum(axis=0)
    a2 = (v2**2).mean() / s**2 / 15 - 1 - 2 * np.sum(C * C) / 15
    streaming = (v2 * v[0] * v[1]).mean() / s**2 / (C[0, 1] * (7 + 2 * (C[0, 0] + C[1, 1])))
    W = (v2 * v[:, None] * v[None, :]).mean(axis=2) / s**2           # 4 theta^2 <V^2 V V>
    b = (W - 5 * (1 + a2) * np.eye(3) - 7 * C - 2 * C @ C) / 7
    state = [C[0, 0], C[1, 1], C[0, 1], a2, b[0, 0], b[1, 1], b[0, 1]]
    a_star = 1 / math.sqrt(r.values["T_star"])       # one species, theta = 2: T* = 1/a*^2
    # a3 beyond what quadratic-a2's trial function gives <V^6> at DSMC's C and
    # a2 (<V^6> = (105/8) theta^-3 (1 + 3 a2 - a3) + the Gaussian's C terms),
    # and <V^4 V_x V_y>, the streaming term of the <V^6> balance, over the trial's
    import sympy as sp

    from theory import closures as c
    from theory.sonine import theta_i
    mom = c.moments_of_trial(closure_named("quadratic-a2-a3"))
    sub = {theta_i: 1 / (2 * s), c.A2_I: a2, c.A3_I: 0,
           **dict(zip(sp.symbols("ci_xx ci_yy ci_xy", real=True), (C[0, 0], C[1, 1], C[0, 1])))}
    theta = 1 / (2 * s)
    a3 = -((v2**3).mean() - float(mom["V6"].subs(sub))) * theta**3 * 8 / 105
    v4xy = (v2**2 * v[0] * v[1]).mean() / float(mom["V4VxVy"].subs(sub))
    return {"a2": float(a2), "a3": float(a3), "V4VxVy_over_trial": float(v4xy),
            "streaming_over_trial": float(streaming), "b": [float(x) for x in state[4:]],
            "state": [float(x) for x in state], "a_star": a_star, "XY_xy": float((v[0]**2 * v[1]**2).mean() / s**2)}


# The validity map's points where P_zz* is closest to its 1.5% target (mu, delta, w, alpha)
MIXTURE_POINTS = ((1, 1, 2, 0.6), (1, 1, 2, 0.7), (1, 1, 1, 0.6), (4, 1, 1, 0.6), (10, 1, 1, 0.6))


def strict_in_mixture():
    """quadratic-a2 and quadratic-a2-strict in the mixture, by granf's solver.
    Asserted first: the strict variant solved above for one species (its own
    truncation rule, Closure.keeps) is what granf generates, quadratic-a2's
    pair integrals without their a2 C monomials (both pairs; the trial moments
    are the same)."""
    from granf import Mixture
    from granf.theory.closures import steady_shear
    from theory import closures as c

    for same in (True, False):
        full, strict = c.pair_terms(closure_named("quadratic-a2"), same), c.pair_terms(closure_named("quadratic-a2-strict"), same)
        n_c = 3 if same else 6
        for key, terms in full.items():
            kept = {st: v for st, v in terms.items() if not (sum(st[:n_c]) and sum(st[n_c:]))}
            assert strict[key] == kept, key
    assert c.moments_of_trial(closure_named("quadratic-a2")) == c.moments_of_trial(closure_named("quadratic-a2-strict"))
    return {p: {n: steady_shear(Mixture(p[0], p[1], p[2], p[3], p[3], p[3]), n)
                for n in ("quadratic-a2", "quadratic-a2-strict")} for p in MIXTURE_POINTS}


def mixture_fourth_cumulants(p, seeds=12):
    """Each species' a2 beyond its anisotropic Gaussian's part (as in
    fourth_moments), from the velocities at the end of `seeds` runs at the
    mixture point p (N = 40000, 4 replicas each, about 1 s): the mean over
    seeds and its standard error. For delta = 1 only: species 1 is the first
    half of the particles."""
    from granf import Mixture, dsmc
    half = 20000
    per_seed = []
    for seed in range(1, seeds + 1):
        r = dsmc.run(Mixture(p[0], p[1], p[2], p[3], p[3], p[3]), particles=2 * half, replicas=4, measure_time=30,
                     keep_velocities=True, seed=seed)
        row = []
        for part in (slice(0, half), slice(half, 2 * half)):
            v = r.velocities[:, part, :]
            v = (v - v.mean(axis=1, keepdims=True)).reshape(3, -1)
            s = np.trace(v @ v.T / v.shape[1]) / 3
            C = v @ v.T / v.shape[1] / s - np.eye(3)
            row.append(((v**2).sum(axis=0)**2).mean() / s**2 / 15 - 1 - 2 * np.sum(C * C) / 15)
        per_seed.append(row)
    a = np.array(per_seed)
    return a.mean(axis=0), a.std(axis=0, ddof=1) / math.sqrt(seeds)


def pressure_balances_at_dsmc_a2(p):
    """quadratic-a2-strict with each species' a2 held at DSMC's
    (steady_shear_given_a2): the pressure-tensor balances (Q1) alone, at the
    fourth cumulants the simulation has. Against its own state, this tells
    whether the a2 balance (Q2) or (Q1) itself carries the miss."""
    from granf import Mixture
    from granf.theory.closures import steady_shear, steady_shear_given_a2
    m = Mixture(p[0], p[1], p[2], p[3], p[3], p[3])
    a2, a2_err = mixture_fourth_cumulants(p)
    own = steady_shear(m, "quadratic-a2-strict")
    held = steady_shear_given_a2(m, (float(a2[0]), float(a2[1])), "quadratic-a2-strict")
    return a2, a2_err, own, held


def dsmc_row(p):
    """The validity map's DSMC row at (mu, delta, w, alpha) (docs/validity/validity.csv)."""
    with open(ROOT / "docs" / "validity" / "validity.csv") as fh:
        for row in csv.DictReader(fh):
            if row["method"] == "dsmc" and (float(row["mass_ratio"]), float(row["concentration_ratio"]),
                                            float(row["size_ratio"]), float(row["alpha_11"])) == tuple(map(float, p)):
                return {k: float(row[k]) for k in ("T_star", "P_yy", "P_zz", "P_xy", "gamma")}
    return None


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--alpha", type=float, default=0.6)
    ap.add_argument("--json")
    ap.add_argument("--mixture-only", action="store_true",
                    help="only the mixture rows (no SymPy, about a minute)")
    args = ap.parse_args()
    ref = dsmc_reference(args.alpha)
    rows, payload = [], {"dsmc": ref}
    for name in () if args.mixture_only else NAMES:
        q = solve(name, args.alpha)
        payload[name] = q
        if not q["converged"]:   # a state Newton did not reach is not printed
            rows.append((name, "no steady state: Newton, continued from alpha = 0.99, first fails at "
                               f"{q['lost_at_alpha']:.3f}"))
            continue
        rel = "" if ref is None else "; against DSMC " + ", ".join(
            f"{k} {q[k] / ref[k] - 1:+.2%}" for k in ("T_star", "P_yy", "P_zz", "P_xy"))
        rows.append((name, f"T* {q['T_star']:.4f}, P_yy* {q['P_yy']:.4f}, P_zz* {q['P_zz']:.4f}, "
                           f"P_xy* {q['P_xy']:.4f}, a2 {q['a2']:.4f}{rel}"
                           + ("" if "b" not in q else ", b " + ", ".join(f"{v:.4f}" for v in q["b"]))
                           + ("" if "a3" not in q else f", a3 {q['a3']:.4f}")))
    if not args.mixture_only:
        one_species(args.alpha, ref, rows, payload)
    mixture(rows, payload)
    report(f"the next order of quadratic-a2, alpha = {args.alpha:g}", rows, payload, args.json)


def one_species(alpha, ref, rows, payload):
    m = fourth_moments(alpha)
    payload["dsmc_fourth_moments"] = m
    rows.append(("DSMC, sixth moments", f"a3 beyond quadratic-a2's trial function {m['a3']:.3f}; <V^4 V_x V_y> "
                                        f"{m['V4VxVy_over_trial']:.3f} x the trial function's"))
    rows.append(("DSMC, fourth moments", f"a2 beyond the anisotropic Gaussian {m['a2']:.3f}; <V^2 V_x V_y> "
                                         f"{m['streaming_over_trial']:.3f} x the trial function's; b "
                                         + ", ".join(f"{k} {v:.4f}" for k, v in zip(("xx", "yy", "xy"), m["b"]))))
    sides, xy_trial = balances_at("quadratic-a2-b", alpha, m["state"], m["a_star"])
    payload["balances_at_dsmc_state"] = sides
    payload["Vx2Vy2_trial_over_dsmc"] = xy_trial / m["XY_xy"]
    rows.append(("quadratic-a2-b's <V_x^2 V_y^2> at DSMC's state, over DSMC's", f"{xy_trial / m['XY_xy']:.4f}"))
    rows.append(("quadratic-a2-b's collisional moments at DSMC's state, over the streaming",
                 ", ".join(f"{k} {coll / stream:.3f}" for k, (stream, coll) in sides.items())))
    if ref is not None:
        rows.append(("DSMC (docs/validity)", ", ".join(f"{k} {v:.4f}" for k, v in ref.items())))


def mixture(rows, payload):
    for p, sol in strict_in_mixture().items():
        ref = dsmc_row(p)
        payload[f"mixture {p}"] = {n: {k: getattr(q, k) for k in ("T_star", "P_yy", "P_zz", "gamma")}
                                   for n, q in sol.items()}
        rows.append((f"mixture mu = {p[0]}, delta = {p[1]}, w = {p[2]}, alpha = {p[3]}: against DSMC (docs/validity)",
                     "; ".join(f"{n} " + ", ".join(f"{k} {getattr(q, k) / ref[k] - 1:+.2%}"
                                                   for k in ("T_star", "P_yy", "P_zz", "gamma"))
                               for n, q in sol.items())))
    p = MIXTURE_POINTS[0]
    a2, a2_err, own, held = pressure_balances_at_dsmc_a2(p)
    ref = dsmc_row(p)
    payload[f"mixture {p}, DSMC's a2"] = {"a2": a2.tolist(), "a2_err": a2_err.tolist(),
                                         "strict_a2": [own.species[i]["a2"] for i in (0, 1)],
                                         "held": {k: getattr(held, k) for k in ("T_star", "P_yy", "P_zz", "gamma")}}
    rows.append((f"mixture {p}: DSMC's a2 per species (12 seeds)",
                 f"{a2[0]:.4f}({a2_err[0]:.4f}), {a2[1]:.4f}({a2_err[1]:.4f}); quadratic-a2-strict's "
                 f"{own.species[0]['a2']:.4f}, {own.species[1]['a2']:.4f}"))
    rows.append((f"mixture {p}: quadratic-a2-strict's (Q1) at DSMC's a2, against DSMC (docs/validity)",
                 ", ".join(f"{k} {getattr(held, k) / ref[k] - 1:+.2%}" for k in ("T_star", "P_yy", "P_zz", "gamma"))))


if __name__ == "__main__":
    main()
