"""DSMC speed for the paper's mu = 10 mixture (alpha = 0.75, delta = w = 1) in
steady shear, one thread: accepted collisions per second per core and cost
per candidate at N = 1e4, 1e5, 1e6, including the shear and measurement
stages; the NumPy baseline at N = 1e5 in the same run; scaling with N; memory.

Targets: >= 5e6 collisions/s per core at N = 1e5, >= 10 x NumPy,
cost linear in N up to 1e6, O(N) memory and no allocation per step, and at
most 20 ns per candidate pair at N = 1e5 with the shear and measurement
stages on.
Run: python benchmarks/bench_dsmc.py [--quick] [--json out.json]
"""

import argparse
import resource
import statistics

from granf import Mixture, dsmc, theory

from _common import report


def steady_sim(n, engine="fortran"):
    m = Mixture.common_alpha(10, 1, 1, 0.75)
    t_star = theory.solve(m).T_star
    t0 = t_star * m.mu12 * m.mu21 / (2 * 3.141592653589793)
    sim = dsmc.Simulation(m, "shear", n, 1, seed=3, initial_temperature=t0, engine=engine, threads=1)
    dt = sim.time_step(0.05, 0.02)
    return sim, dt


def measure(sim, dt, steps, every, repeats):
    """Median rates over repeats of `steps` steps (after a warm-up that settles the bounds)."""
    sim.advance(max(steps // 2, 1), dt, every)
    rates, per_candidate = [], []
    for _ in range(repeats):
        c0, k0 = sim.counters.copy(), sim.kernel_seconds
        sim.advance(steps, dt, every)
        dc, ks = sim.counters - c0, sim.kernel_seconds - k0
        rates.append(dc[1].sum() / ks)
        per_candidate.append(ks / dc[0].sum())
    return statistics.median(rates), statistics.median(per_candidate), rates


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--quick", action="store_true", help="smaller runs (for a smoke test)")
    ap.add_argument("--json")
    args = ap.parse_args()
    repeats = 3 if args.quick else 5
    rows, payload = [], {"mixture": "mu=10, delta=1, w=1, alpha=0.75, shear, 1 thread", "fortran": {}}
    sample_every = 10
    for n in (10_000, 100_000, 1_000_000):
        steps = max(20, int(2e6 / n * 20)) if not args.quick else 20
        sim, dt = steady_sim(n)
        rss0 = resource.getrusage(resource.RUSAGE_SELF).ru_maxrss
        rate, cand, all_rates = measure(sim, dt, steps, sample_every, repeats)
        rss1 = resource.getrusage(resource.RUSAGE_SELF).ru_maxrss
        payload["fortran"][n] = {"collisions_per_s": rate, "seconds_per_candidate": cand, "rates": all_rates,
                                 "velocity_bytes": sim.velocities.nbytes, "peak_rss_growth_kib": rss1 - rss0}
        rows.append((f"Fortran N = {n:>9,}", f"{rate:.3g} collisions/s, {cand * 1e9:.1f} ns/candidate "
                                             f"(median of {repeats} x {steps} steps)"))
    n = 100_000
    sim, dt = steady_sim(n, "numpy")
    rate_np, cand_np, _ = measure(sim, dt, 10 if args.quick else 20, sample_every, repeats)
    payload["numpy"] = {n: {"collisions_per_s": rate_np, "seconds_per_candidate": cand_np}}
    f = payload["fortran"]
    rows.append((f"NumPy   N = {n:>9,}", f"{rate_np:.3g} collisions/s, {cand_np * 1e9:.1f} ns/candidate"))
    rows.append(("Fortran / NumPy at N = 1e5", f"{f[n]['collisions_per_s'] / rate_np:.1f} x"))
    rows.append(("cost per candidate, 1e6 vs 1e4", f"{f[1_000_000]['seconds_per_candidate'] / f[10_000]['seconds_per_candidate']:.2f} x"
                 " (1.00 = linear in N)"))
    rows.append(("peak RSS growth while stepping", ", ".join(f"N={k:,}: {v['peak_rss_growth_kib']} KiB"
                                                             for k, v in f.items())))
    report("granf DSMC benchmark (one thread)", rows, payload, args.json)


if __name__ == "__main__":
    main()
