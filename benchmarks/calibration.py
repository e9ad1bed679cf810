"""Do DSMC's error bars mean what they say? (one replica too)

Seeded runs of the paper's mu = 10 shear flow; for each observable, the
reported standard errors against the scatter of the values between seeds:
RMS z = sqrt(mean(((X - mean X) / err)^2)) should be about 1, and so should
RMS(err) / std(X). Not a speed benchmark: the calibration the suite checks
(tests/test_statistics.py), at more seeds.

Run: python benchmarks/calibration.py [--seeds 144] [--json out.json]
"""

import argparse
import json
import warnings

import numpy as np

KEYS = ("P_xy", "P_yy", "gamma", "T_star", "zeta_star")
CASES = {   # (particles, replicas, measure_time)
    "R = 4 (N = 1000, 100 reduced times)": (1000, 4, 100.0),
    "R = 1 (N = 500, 600 reduced times)": (500, 1, 600.0),
    "R = 1 (N = 2000, 100 reduced times: too short for T*)": (2000, 1, 100.0),
}


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--seeds", type=int, default=144)
    ap.add_argument("--json")
    args = ap.parse_args()
    from granf import Mixture, dsmc
    from granf.dsmc import error_or_bound
    m = Mixture.common_alpha(10, 1, 1, 0.75)
    out = {}
    for name, (n, r, t) in CASES.items():
        with warnings.catch_warnings():
            warnings.simplefilter("ignore")
            runs = [dsmc.run(m, particles=n, replicas=r, seed=5000 + s, measure_time=t) for s in range(args.seeds)]
        print(f"{name}, {args.seeds} seeds")
        print(f"  {'':10s} {'RMS z':>6s} {'RMS err/std':>12s} {'flagged':>8s}")
        rows = {}
        for k in KEYS:
            v = np.array([x[k] for x in runs])
            e = np.array([error_or_bound(x, k) for x in runs])
            flagged = float(np.mean([k in x.details["counters"]["too_short_for"] for x in runs]))
            z = float(np.sqrt(np.mean(((v - v.mean()) / e) ** 2)))
            ratio = float(np.sqrt(np.mean(e ** 2)) / np.std(v, ddof=1))
            rows[k] = {"rms_z": z, "rms_error_over_scatter": ratio, "flagged_lower_bound": flagged}
            print(f"  {k:10s} {z:6.2f} {ratio:12.2f} {flagged:8.0%}")
        out[name] = rows
    if args.json:
        with open(args.json, "w") as f:
            json.dump(out, f, indent=1)


if __name__ == "__main__":
    main()
