"""How slowly T* decorrelates in DSMC, against the theory's relaxation time,
and what that does to the error bars of runs sized for T*.

* Sokal's integrated autocorrelation time of T* (statistics.integrated_time
  on the per-replica series) from one long run per mixture (N = 2000, 8
  replicas, 3000 reduced times or 150 relaxation times), beside 2/zeta*,
  what an Ornstein-Uhlenbeck mode relaxing at the theory's rate zeta* would
  give. The ratio is granf.accuracy.model.SLOW_TAU_FACTOR's basis.
* --sized: run_to_tolerance(0.002, P_xy, gamma, T_star) at mu = 10 over
  --seeds seeds with the budget's slow tau at SLOW_TAU_FACTOR / zeta* and,
  alternately, without it (the build before): the RMS z of each observable
  about the seeds' mean (1 when the error bars mean what they say; its own
  sampling error is about 1/sqrt(2 n)), RMS(error)/scatter and the work.

Run: python benchmarks/slow_mode.py [--sized] [--seeds 48] [--json out.json]
(about 4 minutes for the table, 3 for 48 seeds here.)
"""

import argparse
import math
import warnings

import numpy as np

from granf import Mixture, dsmc
from granf.dsmc.reduced import loss_temperatures, reduced_observables
from granf.dsmc.statistics import integrated_time
from granf.theory.relaxation import relaxation_time

from _common import report

MIXTURES = [(1, 1, 1, 0.9), (1, 1, 1, 0.75), (1, 1, 1, 0.6), (2, 1, 1, 0.75), (4, 1, 1, 0.75), (4, 1, 1, 0.6),
            (10, 1, 1, 0.9), (10, 1, 1, 0.75), (10, 1, 1, 0.6), (4, 0.1, 1, 0.75), (4, 3, 1, 0.75), (1, 1, 2, 0.75)]


def sokal_tau(mixture, seed=11):
    """(Sokal tau of T* and of gamma in reduced time, 1/zeta*) from one long run."""
    relax = relaxation_time(mixture, "shear")
    settings = dsmc.RunSettings.from_measure({"tensor": True, "energy": False}, measure_time=max(3000.0, 150 * relax))
    run = dsmc.MeasuredRun.start(mixture, "shear", 2000, 8, seed, settings)
    r = run.measure()
    rec = run.loop.record
    first = int(np.searchsorted(rec.reduced_times, r.details["counters"]["transient_reduced_time"]))
    m, e = rec.moments[:, first:], rec.energy[:, first:]
    per = reduced_observables(run.sim.units, m, e / rec.intervals[first:][None, :, None],
                              loss_temperatures("shear", m, e, rec.steps[first:]))
    dt = float(np.mean(np.diff(rec.reduced_times[first:])))
    run.close()
    return integrated_time(per["T_star"])[0] * dt, integrated_time(per["gamma"])[0] * dt, relax


def sized(seeds):
    import granf.accuracy.model as model
    from granf.accuracy import run_to_tolerance
    m, obs, factor = Mixture(10, 1, 1, 0.75, 0.75, 0.75), ("P_xy", "gamma", "T_star"), model.SLOW_TAU_FACTOR
    out = {factor: [], 0.0: []}
    try:
        for seed in range(101, 101 + seeds):
            for f in ((factor, 0.0) if seed % 2 else (0.0, factor)):
                model.SLOW_TAU_FACTOR = f
                with warnings.catch_warnings():
                    warnings.simplefilter("ignore")
                    r = run_to_tolerance(m, 0.002, obs, seed=seed)
                c, st = r.details["counters"], r.details["settings"]
                out[f].append((r.values, {k: e.value for k, e in r.errors.items()}, st["particles"] * st["replicas"] *
                               (c["transient_reduced_time"] + c["measured_reduced_time"])))
    finally:
        model.SLOW_TAU_FACTOR = factor
    rows, payload = [], {}
    for f, runs in out.items():
        label = f"slow tau {f:g}/zeta*" if f else "slow tau from the pilot (before)"
        cells = []
        for k in obs:
            v = np.array([x[0][k] for x in runs])
            e = np.array([x[1][k] for x in runs])
            z = math.sqrt(np.mean(((v - v.mean()) / e) ** 2) * len(v) / (len(v) - 1))
            cells.append(f"{k} {z:.2f} / {math.sqrt(np.mean(e ** 2)) / np.std(v, ddof=1):.2f}")
            payload[f"{f} {k}"] = {"rms_z": z}
        work = float(np.mean([x[2] for x in runs]))
        payload[f"{f} work"] = work
        rows.append((f"{label}, {seeds} seeds: RMS z / RMS err/scatter", "; ".join(cells) + f"; work {work / 1e6:.1f}M"))
    return rows, payload


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--sized", action="store_true")
    ap.add_argument("--seeds", type=int, default=48)
    ap.add_argument("--json")
    args = ap.parse_args()
    if args.sized:
        rows, payload = sized(args.seeds)
        report("run_to_tolerance(0.002, P_xy, gamma, T_star), mu = 10, delta = w = 1, alpha = 0.75", rows, payload,
               args.json)
        return
    rows, payload = [], {}
    for mu, delta, w, a in MIXTURES:
        t, g, relax = sokal_tau(Mixture(mu, delta, w, a, a, a))
        name = f"mu = {mu}, delta = {delta:g}, w = {w}, alpha = {a}"
        payload[name] = {"tau_T_star": t, "tau_gamma": g, "relaxation_time": relax}
        rows.append((name, f"tau(T*) = {t:5.2f} = {t * 0.5 / relax:.2f} x 2/zeta* (1/zeta* = {relax:.2f}); "
                           f"tau(gamma) = {g:.2f}"))
    report("Sokal tau of T* in DSMC against 2/zeta* (N = 2000, 8 replicas, 3000 reduced times each)", rows, payload,
           args.json)


if __name__ == "__main__":
    main()
