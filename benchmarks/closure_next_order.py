"""What the next order of quadratic-a2 does, for one species in steady shear
(issue 18: P_zz* misses 1.5% at mu = 1, w = 2, alpha = 0.6). Not a speed
benchmark: a measurement, beside DSMC, of why the best closure misses where
it does. Needs SymPy (it derives; about a minute per variant).

For one species (mu = 1, delta = w = 1, the like pair alone: theta = 2, so
T* = 1/a*^2 as in granf's solver) the balances Q1 (pressure tensor) and Q2
(<V^4>) of docs/formulas/closures.md are built from theory/closures.py's
pair_moments and moments_of_trial for quadratic-a2 and its VARIANTS (the
next terms: C^3 with the Gaussian's third order; a2 C^2; S2 in the metric of
the anisotropic Gaussian) and solved by Newton (scipy's fsolve) from the
first-Sonine state, continued in alpha from 0.99. quadratic-a2 must, and
does, give what granf theory --closure quadratic-a2 gives.

Then DSMC's own fourth moments at the same point (N = 40000, 4 replicas, the
velocities at the end): a2 beyond the anisotropic Gaussian's part 2 tr C^2/15,
and <V^2 V_x V_y>, the streaming term of the <V^4> balance, against what the
trial function gives for DSMC's C, C_xy (7 + 2 (C_xx + C_yy)) / (4 theta^2).

Run: python benchmarks/closure_next_order.py [--alpha 0.6] [--json out.json]
"""

import argparse
import csv
import sys
from pathlib import Path

import numpy as np

ROOT = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT))

from _common import report  # noqa: E402

NAMES = ("quadratic-a2", "cubic-a2", "quadratic-a2-c2", "quadratic-a2-metric")


def solve(name, alpha):
    import sympy as sp
    from scipy.optimize import fsolve

    from theory import closures as c
    from theory.sonine import alpha as alpha_sym, theta_i

    pm, mom = c.pair_moments(name, True), c.moments_of_trial(name)
    th, a_star, al = sp.Integer(2), sp.Symbol("a_star"), sp.Symbol("al")
    sub = {theta_i: th, alpha_sym: al}
    M = {k: mom["M_" + k].subs(theta_i, th) for k in c.COMPONENTS}
    stream = {"xx": 2 * M["xy"], "yy": 0, "zz": 0, "xy": M["yy"]}        # Q1's left side
    eqs = [2 * th * (a_star * stream[k] - pm[k].subs(sub) / sp.sqrt(sp.pi)) for k in c.COMPONENTS]
    eqs.append(th**2 * (4 * a_star * mom["V2VxVy"].subs(theta_i, th) - pm["V4"].subs(sub) / sp.sqrt(sp.pi)))
    state = [*sp.symbols("ci_xx ci_yy ci_xy", real=True), c.A2_I]
    f = sp.lambdify([state, a_star, al], eqs, "numpy")
    z = np.array([0.0, 0.0, -0.05, 0.0, 0.1])
    ok = True
    for a in np.linspace(0.99, alpha, 40):
        z, info, ier, _ = fsolve(lambda v: np.array(f(v[:4], v[4], a), float), z, full_output=True, xtol=1e-13)
        ok = ok and ier == 1
    cxx, cyy, cxy, a2, a = z
    return {"T_star": 1 / a**2, "P_yy": 1 + cyy, "P_zz": 1 - cxx - cyy, "P_xy": cxy, "a2": a2, "converged": bool(ok)}


def dsmc_reference(alpha):
    """The validity map's DSMC row at this point (docs/validity/validity.csv)."""
    with open(ROOT / "docs" / "validity" / "validity.csv") as fh:
        for row in csv.DictReader(fh):
            if row["method"] == "dsmc" and float(row["mass_ratio"]) == 1 and float(row["size_ratio"]) == 1 \
                    and float(row["concentration_ratio"]) == 1 and abs(float(row["alpha_11"]) - alpha) < 1e-9:
                return {k: float(row[k]) for k in ("T_star", "P_yy", "P_zz", "P_xy")}
    return None


def fourth_moments(alpha):
    from granf import Mixture, dsmc
    r = dsmc.run(Mixture(1, 1, 1, alpha, alpha, alpha), particles=40000, replicas=4, measure_time=30,
                 keep_velocities=True, seed=5)
    v = r.velocities.reshape(3, -1)                  # one species: both halves alike
    v = v - v.mean(axis=1, keepdims=True)
    s = np.trace(v @ v.T / v.shape[1]) / 3           # 1/(2 theta)
    C = v @ v.T / v.shape[1] / s - np.eye(3)
    v2 = (v**2).sum(axis=0)
    a2 = (v2**2).mean() / s**2 / 15 - 1 - 2 * np.sum(C * C) / 15
    streaming = (v2 * v[0] * v[1]).mean() / s**2 / (C[0, 1] * (7 + 2 * (C[0, 0] + C[1, 1])))
    return {"a2": float(a2), "streaming_over_trial": float(streaming)}


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--alpha", type=float, default=0.6)
    ap.add_argument("--json")
    args = ap.parse_args()
    ref = dsmc_reference(args.alpha)
    rows, payload = [], {"dsmc": ref}
    for name in NAMES:
        q = solve(name, args.alpha)
        payload[name] = q
        rel = "" if ref is None else "; against DSMC " + ", ".join(
            f"{k} {q[k] / ref[k] - 1:+.2%}" for k in ("T_star", "P_yy", "P_zz", "P_xy"))
        rows.append((name, f"T* {q['T_star']:.4f}, P_yy* {q['P_yy']:.4f}, P_zz* {q['P_zz']:.4f}, "
                           f"P_xy* {q['P_xy']:.4f}, a2 {q['a2']:.4f}{rel}"
                           + ("" if q["converged"] else " (not converged)")))
    m = fourth_moments(args.alpha)
    payload["dsmc_fourth_moments"] = m
    rows.append(("DSMC, fourth moments", f"a2 beyond the anisotropic Gaussian {m['a2']:.3f}; <V^2 V_x V_y> "
                                         f"{m['streaming_over_trial']:.3f} x the trial function's"))
    if ref is not None:
        rows.append(("DSMC (docs/validity)", ", ".join(f"{k} {v:.4f}" for k, v in ref.items())))
    report(f"the next order of quadratic-a2, one species, alpha = {args.alpha:g}", rows, payload, args.json)


if __name__ == "__main__":
    main()
