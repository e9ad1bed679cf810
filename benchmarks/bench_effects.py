"""What simulating only the needed effects buys accepted collisions
per second of a gamma-only homogeneous-cooling run (temperatures only, no
energy accounting, sampled every step) against the full-measurement run of
the same mixture (tensor and collisional energy), measured in one process,
alternating, one thread. Mixture: mu = 4, delta = 1/3, w = 1, alpha = 0.75.
Run: python benchmarks/bench_effects.py [--json out.json]
"""

import argparse
import statistics

from granf import Mixture, dsmc

from _common import report


def rate(sim, dt, steps, measure):
    c0, k0 = sim.counters.copy(), sim.kernel_seconds
    sim.advance(steps, dt, 1, measure)
    return (sim.counters - c0)[1].sum() / (sim.kernel_seconds - k0)


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--json")
    ap.add_argument("--particles", type=int, default=100_000)
    args = ap.parse_args()
    m = Mixture.common_alpha(4, 1 / 3, 1, 0.75)
    sim = dsmc.Simulation(m, "cooling", args.particles, 1, seed=3, threads=1)
    dt = sim.time_step(0.05, 0.02)
    sim.advance(50, dt, 1)   # settle the bounds
    full, lean = [], []
    for _ in range(7):
        full.append(rate(sim, dt, 40, dsmc.MEASURE_ALL))
        lean.append(rate(sim, dt, 40, 0))
    f, g = statistics.median(full), statistics.median(lean)
    rows = [("full measurement (tensor + energy)", f"{f:.3g} collisions/s (median of 7 x 40 steps)"),
            ("gamma only (temperatures, no energy)", f"{g:.3g} collisions/s"),
            ("gamma-only / full", f"{g / f:.2f} x")]
    report(f"granf effects benchmark, cooling, N = {args.particles:,}, one thread, sampled every step", rows,
           {"full": full, "gamma_only": lean, "ratio": g / f}, args.json)


if __name__ == "__main__":
    main()
