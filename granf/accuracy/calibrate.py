"""Calibrate the theories' model errors (granf.accuracy.model_error) on the
validity maps, and report how well they hold on families the fit did not see
and on maps it never saw.

    python -m granf.accuracy.calibrate docs/validity-extended/extended.csv \
        docs/validity-cooling/cooling.csv --held-out docs/validity/validity.csv \
        docs/validity-extended/held-out.csv docs/validity-cooling/held-out.csv

A table's flow is read from its columns (a shear table has T_star). For
each flow, theory and calibrated observable, (k, c, f) of E = k I + c (1 -
alpha_min) + f are the grid point with the smallest median E among those
that cover at least 95% of the points (|error| <= E + 2 u, u the DSMC's
standard error; relative, N2 and a2_i absolute). Reported beside them, by
leaving out one family of mixtures at a time (a family: the points that
differ only in alpha), fitting on the rest and testing on it: the coverage
over all the left-out points and the sharpness, median E over median
|error|. Writes granf/accuracy/model_errors.json and
docs/validity/calibration.md.

    python -m granf.accuracy.calibrate --check docs/validity/validity.csv

checks granf solve's theory answers against tables the calibration did
not use (see check).
"""

from __future__ import annotations

import csv
import math
import sys
from typing import Any
from pathlib import Path

import numpy as np

from ..atomic import atomic_open
from ..jsonio import dumps
from ..mixture import Mixture
from .model_error import ABSOLUTE, BEST, CALIBRATED, REFERENCE, heavy_tracer, indicators, load, value

__all__ = ["points", "fit", "calibrate", "check", "flow_of", "main", "CHECKED"]

COVERAGE = 0.9        # the claim: a bound at 90% of mixtures
FIT_COVERAGE = 0.95   # fitted with a margin, so that families the fit did not see are covered at 90%
_K = np.arange(0.0, 4.01, 0.1)
_C = np.arange(0.0, 0.301, 0.005)
_F = np.array([0.0, 0.001, 0.002, 0.003, 0.005, 0.01])


def _family(m: Mixture) -> str:
    kind = "equal alphas" if len(set(m.alphas)) == 1 else "unequal alphas"
    return f"mu={m.mass_ratio:g}, delta={m.concentration_ratio:g}, w={m.size_ratio:g}, {kind}"


def flow_of(path) -> str:
    """The flow of a validity table: shear where it has a T_star column."""
    with open(path, newline="") as fh:
        return "shear" if "T_star" in (csv.DictReader(fh).fieldnames or ()) else "cooling"


def _measured(row: dict, obs: str) -> tuple[float, float]:
    """A DSMC row's value and standard error of a calibrated observable."""
    if obs == "N2":
        return (float(row["P_zz"]) - float(row["P_yy"]), math.hypot(float(row["P_zz_err"]), float(row["P_yy_err"])))
    col = f"species{obs[-1]}.a2" if obs in ("a2_1", "a2_2") else obs
    if not row.get(col) or not row.get(col + "_err"):
        return math.nan, math.nan
    return float(row[col]), float(row[col + "_err"])


def points(paths) -> list[dict]:
    """The DSMC rows of validity tables, each with its mixture, flow, family,
    the measured values and uncertainties, and every theory's error
    (relative, or absolute for N2 and a2_i) and indicator at that mixture."""
    from .. import methods
    from ..errors import InputError
    out = []
    seen = set()
    for path in paths:
        flow = flow_of(path)
        with open(path, newline="") as fh:
            for row in csv.DictReader(fh):
                if row["method"] != "dsmc":
                    continue
                m = Mixture(*(float(row[k]) for k in ("mass_ratio", "concentration_ratio", "size_ratio",
                                                     "alpha_11", "alpha_22", "alpha_12")))
                if (m, flow) in seen:
                    continue
                seen.add((m, flow))
                measured = {obs: _measured(row, obs) for obs in CALIBRATED[flow]}
                states: dict[str, Any] = {}
                for meth in methods.theories(flow):
                    try:
                        states[meth.name] = meth.solve(m, flow)
                    except InputError:
                        states[meth.name] = None
                theories: dict[str, dict] = {}
                rec = {"mixture": m, "flow": flow, "family": _family(m), "eps": 1 - min(m.alphas),
                       "theories": theories, "heavy_tracer": heavy_tracer(m)}
                for name, st in states.items():
                    if st is None:
                        continue
                    ind = indicators(st, states.get(BEST), states.get(REFERENCE))
                    r, u = {}, {}
                    for obs in CALIBRATED[flow]:
                        x, (v, e) = value(st, obs), measured[obs]
                        if obs in ABSOLUTE:
                            r[obs], u[obs] = x - v, e
                        else:
                            r[obs], u[obs] = x / v - 1, e / abs(v)
                    theories[name] = {"error": r, "uncertainty": u, "indicator": ind}
                out.append(rec)
    return out


def _arrays(pts, name: str, obs: str):
    rows = [(p["theories"][name]["indicator"][obs], p["eps"], abs(p["theories"][name]["error"][obs]),
             p["theories"][name]["uncertainty"][obs], p["family"])
            for p in pts if name in p["theories"]]
    rows = [r for r in rows if all(math.isfinite(v) for v in r[:4])]
    if not rows:
        return None
    ind, eps, err, unc = (np.array([r[i] for r in rows]) for i in range(4))
    return ind, eps, err, unc, [r[4] for r in rows]


def fit(ind, eps, err, unc) -> tuple[float, float, float]:
    """(k, c, f): the smallest median bound that covers FIT_COVERAGE of the points."""
    E = (_K[:, None, None, None] * ind + _C[None, :, None, None] * eps + _F[None, None, :, None])
    covered = (err <= E + 2 * unc).mean(axis=-1)
    med = np.median(E, axis=-1)
    med = np.where(covered >= FIT_COVERAGE, med, np.inf)
    i, j, l = np.unravel_index(np.argmin(med), med.shape)
    if not np.isfinite(med[i, j, l]):
        return float(_K[-1]), float(_C[-1]), float(_F[-1])
    return float(_K[i]), float(_C[j]), float(_F[l])


def _held_out(ind, eps, err, unc, fam):
    """Leave one family out: coverage over every left-out point, and median
    E over median |error| there."""
    E_all, ok = np.empty_like(err), np.zeros(err.shape, dtype=bool)
    fam = np.array(fam)
    for f in sorted(set(fam)):
        test = fam == f
        k, c, fl = fit(ind[~test], eps[~test], err[~test], unc[~test])
        E_all[test] = k * ind[test] + c * eps[test] + fl
        ok[test] = err[test] <= E_all[test] + 2 * unc[test]
    sharp = float(np.median(E_all) / max(np.median(err), 1e-12))
    return float(ok.mean()), sharp


def calibrate(pts: list[dict]) -> tuple[dict, list[tuple]]:
    """One flow's calibration: its models and domain, and the report's rows."""
    models: dict[str, dict] = {}
    report: list[tuple] = []
    flow = pts[0]["flow"]
    for name in sorted({n for p in pts for n in p["theories"]}):
        models[name] = {}
        for obs in CALIBRATED[flow]:
            arr = _arrays(pts, name, obs)
            if arr is None:
                continue
            ind, eps, err, unc, fam = arr
            k, c, f = fit(ind, eps, err, unc)
            cov, sharp = _held_out(ind, eps, err, unc, fam)
            E = k * ind + c * eps + f
            tracer = [abs(p["theories"][name]["error"][obs]) + 2 * p["theories"][name]["uncertainty"][obs]
                      for p in pts if p["heavy_tracer"] and name in p["theories"]]
            tracer = [t for t in tracer if math.isfinite(t)]
            models[name][obs] = {"k": k, "c": c, "f": f, "largest": float(err.max()), "points": int(err.size),
                                 "heavy_tracer_largest": max(tracer, default=0.0), "heavy_tracer_points": len(tracer),
                                 "coverage_fit": float((err <= E + 2 * unc).mean()),
                                 "coverage_held_out": cov, "sharpness_held_out": sharp,
                                 "median_error": float(np.median(err))}
            report.append((flow, name, obs, err.size, float(np.median(err)), k, c, f, cov, sharp))
    mixtures = [p["mixture"] for p in pts]
    domain = {"alpha_min": [min(min(m.alphas) for m in mixtures), 1.0],
              "mass_ratio": [min(m.mass_ratio for m in mixtures), max(m.mass_ratio for m in mixtures)],
              "concentration_ratio": [min(m.concentration_ratio for m in mixtures),
                                      max(m.concentration_ratio for m in mixtures)],
              "size_ratio": [min(m.size_ratio for m in mixtures), max(m.size_ratio for m in mixtures)]}
    return {"points": len(pts), "families": len({p["family"] for p in pts}), "domain": domain,
            "models": models}, report


def main(argv=None) -> int:
    paths = list(argv if argv is not None else sys.argv[1:])
    if paths and paths[0] == "--check":
        for r in check(paths[1:]):
            print(dumps(r))
        return 0
    held_out = []
    if "--held-out" in paths:
        i = paths.index("--held-out")
        held_out, paths = paths[i + 1:], paths[:i]
    if not paths:
        print(__doc__.strip().splitlines()[3].strip(), file=sys.stderr)
        return 2
    pts = points(paths)
    flows: dict[str, dict] = {}
    report: list[tuple] = []
    for flow in ("shear", "cooling"):
        sel = [p for p in pts if p["flow"] == flow]
        if sel:
            flows[flow], rows = calibrate(sel)
            flows[flow]["sources"] = [str(p) for p in paths if flow_of(p) == flow]
            report += rows
    payload = {"coverage_target": COVERAGE, "flows": flows}
    here = Path(__file__).with_name("model_errors.json")
    with atomic_open(here, "w") as fh:
        fh.write(dumps(payload, indent=1, sort_keys=True) + "\n")
    command = "python -m granf.accuracy.calibrate " + " ".join(str(p) for p in paths)
    if held_out:
        command += " --held-out " + " ".join(held_out)
    counts = "; ".join(f"{flow}: {c['points']} mixtures in {c['families']} families" for flow, c in flows.items())
    lines = ["# Model errors: calibration and held-out coverage", "", f"`{command}`", "",
             f"{counts}. E = k I + c (1 - alpha_min) + f, relative (N2 = P_zz* - P_yy* and a2_i: absolute). "
             "Held out: each family left out of the fit in turn and tested.", "",
             "| flow | theory | observable | points | median error | k | c | f | held-out coverage | sharpness |",
             "| --- | --- | --- | --- | --- | --- | --- | --- | --- | --- |"]
    for flow, name, obs, n, med, k, c, f, cov, sharp in report:
        lines.append(f"| {flow} | `{name}` | {obs} | {n} | {med:.4f} | {k:.1f} | {c:.3f} | {f:.3f} | {cov:.0%} | "
                     f"{sharp:.2f} |")
    if held_out:
        load.cache_clear()
        lines += ["", "`granf solve --tolerance TOL` on the mixtures of " + ", ".join(held_out) + " that the "
                  "calibration's maps do not hold (their own DSMC): each (mixture, observable) asked alone; "
                  "where a theory is chosen, is its answer within TOL of DSMC (two standard errors added)?", "",
                  "| flow | TOL | mixtures | pairs | answered by a theory | within TOL | sent to DSMC | theories chosen |",
                  "| --- | --- | --- | --- | --- | --- | --- | --- |"]
        for r in check(held_out):
            chosen = ", ".join(f"{k} {v}" for k, v in sorted(r["chosen"].items()))
            lines.append(f"| {r['flow']} | {r['tolerance']:.0%} | {r['mixtures']} | {r['pairs']} | "
                         f"{r['theory_answers']} | {r['within_tolerance']:.1%} | {r['sent_to_dsmc']} | {chosen} |")
    out = Path("docs/validity/calibration.md")
    if out.parent.is_dir():
        with atomic_open(out, "w") as fh:
            fh.write("\n".join(lines) + "\n")
    print("\n".join(lines))
    return 0


#: The observables granf solve is checked on, per flow (those it can be asked for).
CHECKED = {"shear": ("gamma", "T_star", "P_xy", "P_yy", "P_zz"), "cooling": ("gamma", "zeta_star")}


def check(paths, tolerances=(0.01, 0.03)) -> list[dict]:
    """granf solve's answers against the DSMC of validity tables the
    calibration did not use: for each flow, tolerance and (mixture,
    observable) pair, the method it chooses and, where a theory is chosen,
    whether its answer lies within the tolerance of DSMC (DSMC's two
    standard errors added). Pairs it would send to DSMC are counted apart
    (not run), and mixtures the calibration's own maps hold are left out."""
    from ..methods.choose import choose
    key = ("mass_ratio", "concentration_ratio", "size_ratio", "alpha_11", "alpha_22", "alpha_12")

    def rows_of(path):
        with open(path, newline="") as fh:
            return [row for row in csv.DictReader(fh) if row["method"] == "dsmc"]

    out = []
    for flow in ("shear", "cooling"):
        tables = [p for p in paths if flow_of(p) == flow]
        if not tables:
            continue
        sources = load()["flows"].get(flow, {}).get("sources", [])
        seen = {tuple(float(r[k]) for k in key) for src in sources for r in rows_of(src)}
        pairs = [row for path in tables for row in rows_of(path) if tuple(float(row[k]) for k in key) not in seen]
        for tol in tolerances:
            theory_ok = theory_n = to_dsmc = 0
            chosen: dict[str, int] = {}
            for row in pairs:
                m = Mixture(*(float(row[k]) for k in key))
                for obs in CHECKED[flow]:
                    x, u = float(row[obs]), float(row[obs + "_err"])
                    c = choose(m, flow, tol, (obs,), simulate=False)
                    if c.state is None:
                        to_dsmc += 1
                        continue
                    chosen[c.method] = chosen.get(c.method, 0) + 1
                    theory_n += 1
                    theory_ok += abs(c.state.values[obs] - x) <= tol * abs(x) + 2 * u
            out.append({"flow": flow, "tolerance": tol, "mixtures": len(pairs), "pairs": len(pairs) * len(CHECKED[flow]),
                        "theory_answers": theory_n, "within_tolerance": theory_ok / theory_n if theory_n else math.nan,
                        "sent_to_dsmc": to_dsmc, "chosen": chosen})
    return out


if __name__ == "__main__":
    raise SystemExit(main())
