"""Series speed: exact orders k = 0..K for the paper's mu = 10 mixture, the
50-digit floating-point path at order 12 (mu = 10 and the extreme mixture
mu = 1e-3, delta = 1e-6, w = 0.1, whose exact rationals grow too large to
finish), and the generated closed forms of order 0. Targets: exact K = 8
in under a minute, order 12 for any mixture in under a minute.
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
    series.expand(10, 1, 1, order=0)  # loads the series engine (no SymPy)
    startup = time.perf_counter() - t0
    rows, payload = [("first call (imports the engine)", f"{startup:.2f} s")], {"startup_s": startup, "orders": {}}
    for K in (2, 4, args.max_order):
        t = time.perf_counter()
        series.expand(10, 1, 1, order=K, arithmetic="exact")
        dt = time.perf_counter() - t
        payload["orders"][K] = dt
        rows.append((f"exact orders 0..{K}", f"{dt:.2f} s (one run)"))
    for mix in ((10, 1, 1), (1e-3, 1e-6, 0.1)):
        t = time.perf_counter()
        s = series.expand(*mix, order=12)
        dt = time.perf_counter() - t
        payload["orders"][f"12 float {mix}"] = dt
        rows.append((f"orders 0..12, {s.arithmetic}, mu, delta, w = {mix}",
                     f"{dt:.2f} s (one run, {s.correct_digits:.0f} correct digits)"))
    lead, _ = median_time(lambda: series.leading(10, 1, 1), repeats=7, inner=100)
    payload["leading_s"] = lead
    rows.append(("order-0 closed forms (generated)", f"{lead * 1e6:.0f} us (median of 7 x 100)"))
    report("granf series benchmark, mu = 10, delta = 1, w = 1", rows, payload, args.json)


if __name__ == "__main__":
    main()
