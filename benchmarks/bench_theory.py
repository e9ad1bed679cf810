"""Theory speed: one mixture after import, and a curve of 1000 alphas.

Targets (issue 3): one mixture well under 1 ms, 1000 alphas under 0.1 s.
Run: python benchmarks/bench_theory.py [--json out.json]
"""

import argparse
import time

import numpy as np

t0 = time.perf_counter()
from granf import Mixture, theory  # noqa: E402
import_seconds = time.perf_counter() - t0

from _common import median_time, report  # noqa: E402


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--json")
    args = ap.parse_args()
    m = Mixture.common_alpha(10, 1, 1, 0.75)
    theory.solve(m)  # SciPy's brentq loads on first use
    one, _ = median_time(lambda: theory.solve(m), repeats=7, inner=200)
    alphas = np.linspace(0.2, 0.999, 1000)
    theory.solve_curve(m, alphas)
    curve, _ = median_time(lambda: theory.solve_curve(m, alphas), repeats=7)
    single, _ = median_time(lambda: theory.solve(m, "single-temperature"), repeats=7, inner=200)
    rows = [("import granf.theory", f"{import_seconds * 1e3:.0f} ms"),
            ("one mixture, two-temperature", f"{one * 1e6:.0f} us (median of 7 x 200)"),
            ("one mixture, single-temperature", f"{single * 1e6:.0f} us"),
            ("1000 alphas (vectorised)", f"{curve * 1e3:.1f} ms (median of 7)"),
            ("curve / (1000 x one mixture)", f"{curve / (1000 * one):.3f}")]
    report("granf theory benchmark", rows, {"one_mixture_s": one, "curve_1000_s": curve,
                                            "single_temperature_s": single, "import_s": import_seconds},
           args.json)


if __name__ == "__main__":
    main()
