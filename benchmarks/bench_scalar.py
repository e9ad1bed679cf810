"""Why the generated closure code has a `math` twin of each NumPy function:
one point's residuals and Jacobian (what every Newton step of a single
solve evaluates) through the NumPy functions and through their `_scalar`
twins, at the first-Sonine start of the paper's mixture (mu = 10, delta = w = 1, alpha = 0.75), for each generated closure.

Target (issue: one way to ask any method): keep the twins only where one
point costs several times less through them.
Run: python benchmarks/bench_scalar.py [--json out.json]
"""

import argparse

import numpy as np

from granf import Mixture, theory
from granf.theory import closures
from granf.theory.equations import Lane

from _common import median_time, report


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--json")
    args = ap.parse_args()
    m = Mixture.common_alpha(10, 1, 1, 0.75)
    lane = Lane(m, *m.alphas)
    rows, payload = [], {}
    for name in ("quadratic", "quadratic-a2", "quadratic-a2-strict"):
        z = np.array(closures._start(theory.solve(m), name), dtype=float)    # a Newton start
        scalar, _ = median_time(lambda: closures._evaluate(lane, name, z, True), repeats=7, inner=200)
        numpy, _ = median_time(lambda: closures._evaluate(lane, name, z, False), repeats=7, inner=200)
        payload[name] = {"scalar_seconds": scalar, "numpy_seconds": numpy, "ratio": numpy / scalar}
        rows.append((name, f"one point: math twin {1e6 * scalar:6.1f} us, NumPy {1e6 * numpy:6.1f} us: "
                           f"the twin {numpy / scalar:.1f}x faster"))
    report("generated closure code, one point: the math twin against NumPy (medians of 7 x 200 calls)", rows,
           payload, args.json)


if __name__ == "__main__":
    main()
