"""Series speed: exact orders k = 0..K for the paper's mu = 10 mixture, and the
generated closed forms of order 0. Target (issue 5): K = 8 in under a minute.
Run: python benchmarks/bench_series.py [--max-order 8] [--json out.json]
"""

import argparse
import time

from _common import median_time, report


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--max-order", type=int, default=8)
    ap.add_argument("--json")
    args = ap.parse_args()
    t0 = time.perf_counter()
    from granf import series
    series.expand(10, 1, 1, order=0)  # loads SymPy and the series engine
    startup = time.perf_counter() - t0
    rows, payload = [("first call (imports SymPy)", f"{startup:.2f} s")], {"startup_s": startup, "orders": {}}
    for K in (2, 4, args.max_order):
        t = time.perf_counter()
        series.expand(10, 1, 1, order=K)
        dt = time.perf_counter() - t
        payload["orders"][K] = dt
        rows.append((f"exact orders 0..{K}", f"{dt:.2f} s (one run)"))
    lead, _ = median_time(lambda: series.leading(10, 1, 1), repeats=7, inner=100)
    payload["leading_s"] = lead
    rows.append(("order-0 closed forms (generated)", f"{lead * 1e6:.0f} us (median of 7 x 100)"))
    report("granf series benchmark, mu = 10, delta = 1, w = 1", rows, payload, args.json)


if __name__ == "__main__":
    main()
