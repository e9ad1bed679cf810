"""Where a DSMC run starts, and what its transient costs: the reduced time
nu t before the first steady sample and the wall time of a default shear
run (N = 10^4, four replicas, 100 reduced times averaged) from the three
starts: Maxwellians at one temperature (equipartition, the paper's Eq. 4.2),
first Sonine's state, and the best closure's (the default), at the paper's
mixture and two others; the steady T* and P_xy from each start beside
their standard errors, so that a start that moved the answer would show.

Target (issue: runs that do not wait for a transient they need not have):
the closure start's transient shorter than first Sonine's, the steady
values the same within their errors.
Run: python benchmarks/bench_start.py [--quick] [--json out.json]
"""

import argparse
import statistics
import time

from granf import Mixture, dsmc
from granf.dsmc import error_or_bound

from _common import report

MIXTURES = {
    "paper: mu=10, delta=1, w=1, alpha=0.75": Mixture.common_alpha(10, 1, 1, 0.75),
    "mu=4, delta=1/3, w=1, alpha=0.6": Mixture.common_alpha(4, 1 / 3, 1, 0.6),
    "mu=1, delta=1, w=2, alpha=0.9": Mixture.common_alpha(1, 1, 2, 0.9),
}


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--quick", action="store_true", help="fewer seeds, shorter runs (a smoke test)")
    ap.add_argument("--json")
    args = ap.parse_args()
    seeds = (1, 2) if args.quick else (1, 2, 3, 4, 5)
    measure_time = 30.0 if args.quick else 100.0
    rows, payload = [], {"particles": 10_000, "replicas": 4, "measure_time": measure_time, "seeds": seeds,
                         "mixtures": {}}
    for label, m in MIXTURES.items():
        per = {}
        for start in dsmc.STARTS:
            transients, walls, runs = [], [], []
            for seed in seeds:
                t = time.perf_counter()
                r = dsmc.run(m, particles=10_000, replicas=4, seed=seed, measure_time=measure_time, start=start)
                walls.append(time.perf_counter() - t)
                transients.append(r.details["counters"]["transient_reduced_time"])
                runs.append(r)
            per[start] = {"transient": statistics.median(transients), "wall": statistics.median(walls),
                          "T_star": statistics.mean(r.values["T_star"] for r in runs),
                          "T_star_err": statistics.mean(error_or_bound(r, "T_star") for r in runs) / len(runs) ** 0.5,
                          "P_xy": statistics.mean(r.values["P_xy"] for r in runs),
                          "P_xy_err": statistics.mean(error_or_bound(r, "P_xy") for r in runs) / len(runs) ** 0.5}
        payload["mixtures"][label] = per
        rows.append((label, ""))
        for start, d in per.items():
            rows.append((f"  from {start}",
                         f"transient nu t = {d['transient']:5.1f}, wall {d['wall']:.2f} s (medians of {len(seeds)}); "
                         f"T* {d['T_star']:.4f} +- {d['T_star_err']:.4f}, P_xy {d['P_xy']:.5f} +- {d['P_xy_err']:.5f}"))
        c, s, e = per["closure"], per["sonine"], per["maxwellian"]
        rows.append(("  closure / sonine", f"transient {c['transient'] / s['transient']:.2f} x, "
                                           f"wall {c['wall'] / s['wall']:.2f} x"))
        rows.append(("  closure / equipartition", f"transient {c['transient'] / e['transient']:.2f} x, "
                                                  f"wall {c['wall'] / e['wall']:.2f} x"))
    report("granf DSMC: the transient from three starts (shear, N = 1e4, 4 replicas)", rows, payload, args.json)


if __name__ == "__main__":
    main()
