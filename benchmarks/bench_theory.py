"""Theory speed: one mixture after import, and a curve of 1000 alphas.

Targets: one mixture well under 1 ms, 1000 alphas under 0.1 s.
Closures beyond first Sonine: one mixture in at most 5 ms each,
and a curve of 1000 alphas vectorised.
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
    theory.solve(m)  # the first solve imports what it needs
    one, _ = median_time(lambda: theory.solve(m), repeats=7, inner=200)
    alphas = np.linspace(0.2, 0.999, 1000)
    theory.solve_curve(m, alphas)
    curve, _ = median_time(lambda: theory.solve_curve(m, alphas), repeats=7)
    single, _ = median_time(lambda: theory.solve(m, "single-temperature"), repeats=7, inner=200)
    from granf.theory import closures
    extra, timings = [], {}
    from granf.vocabulary import CLOSURES
    for name in CLOSURES[1:]:
        closures.steady_shear(m, name)
        c_one, _ = median_time(lambda: closures.steady_shear(m, name), repeats=7, inner=20)
        closures.shear_curve(m, alphas, closure=name)
        c_curve, _ = median_time(lambda: closures.shear_curve(m, alphas, closure=name), repeats=5)
        c_all, _ = median_time(lambda: closures.steady_shear(m, name, every_state=True), repeats=5)
        extra += [(f"one mixture, {name}", f"{c_one * 1e3:.2f} ms (target 5 ms; {c_one / one:.2f} x first Sonine)"),
                  ("  with every steady state", f"{c_all * 1e3:.0f} ms (granf theory --closure)"),
                  (f"1000 alphas, {name} (vectorised)", f"{c_curve * 1e3:.0f} ms")]
        timings[f"{name}_one_mixture_s"], timings[f"{name}_curve_1000_s"] = c_one, c_curve
        timings[f"{name}_every_state_s"] = c_all
    rows = [("import granf.theory", f"{import_seconds * 1e3:.0f} ms"),
            ("one mixture, two-temperature", f"{one * 1e6:.0f} us (median of 7 x 200)"),
            ("one mixture, single-temperature", f"{single * 1e6:.0f} us"),
            ("1000 alphas (vectorised)", f"{curve * 1e3:.1f} ms (median of 7)"),
            ("curve / (1000 x one mixture)", f"{curve / (1000 * one):.3f}")] + extra
    report("granf theory benchmark", rows, {"one_mixture_s": one, "curve_1000_s": curve,
                                            "single_temperature_s": single, "import_s": import_seconds,
                                            **timings}, args.json)


if __name__ == "__main__":
    main()
