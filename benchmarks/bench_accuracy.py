"""What accuracy costs, measured (issue 9), for the paper's mixture mu = 10,
delta = w = 1, alpha = 0.75 in steady shear, on this machine, in one run:

* seconds of dsmc.run wall time (transient and start-up included) to a
  relative standard error of 1% and 0.1% on P_xy* and gamma: from a ladder
  of budgets fitted as error = C seconds^p, and directly, a run sized by
  granf.accuracy.run_to_tolerance (pilot included) and the same from the
  command line (`granf dsmc --tolerance 0.001 --quantities P_xy`);
* the new user's command of the issue, `granf dsmc --particles 5000
  --replicas 8`: its wall time and its P_xy error;
* the kernel's cost per candidate pair with the shear and measurement stages
  on, at N = 1e4, 1e5, 1e6, one thread and two threads over four replicas,
  with the plain NumPy engine in the same run as the ratio baseline.
Medians of repeats. Run: python benchmarks/bench_accuracy.py [--repeats 3] [--json out.json]
"""

import argparse
import json
import statistics
import subprocess
import sys
import time

from granf import Mixture, dsmc
from granf.accuracy import run_to_tolerance
from granf.accuracy.cost import fit_power_law

from _common import report

MIXTURE = Mixture(10, 1, 1, 0.75, 0.75, 0.75)
MEASURE = {"tensor": True, "energy": False}


def ladder(repeats):
    points = []
    for n, T in ((2000, 25), (4000, 50), (8000, 100), (16000, 200), (32000, 400)):
        for seed in range(1, repeats + 1):
            r = dsmc.run(MIXTURE, particles=n, replicas=4, measure_time=T, seed=seed, measure=MEASURE)
            points.append((r.counters["wall_seconds"], {k: r.errors[k] / abs(r.values[k]) for k in ("P_xy", "gamma")}))
    out = {}
    for k in ("P_xy", "gamma"):
        f = fit_power_law([s for s, _ in points], [e[k] for _, e in points])
        out[k] = {"fit": f, "to_1%": (0.01 / f["constant"]) ** (1 / f["exponent"]),
                  "to_0.1%": (0.001 / f["constant"]) ** (1 / f["exponent"])}
    return out


def cli_seconds(args, repeats):
    times, last = [], None
    for _ in range(repeats):
        t = time.perf_counter()
        out = subprocess.run([sys.executable, "-m", "granf", "dsmc", *args, "--json"], capture_output=True, text=True,
                             check=True)
        times.append(time.perf_counter() - t)
        last = json.loads(out.stdout)
    return statistics.median(times), last


def per_candidate(n, engine="fortran", threads=1, replicas=1, candidates=3e6):
    """Kernel seconds per candidate pair at the default step (0.01), sampling
    every 0.25 reduced times as dsmc.run does; each call long enough
    (`candidates`) that the Python side of a call does not count."""
    from granf import theory
    t0 = theory.solve(MIXTURE).T_star * MIXTURE.mu12 * MIXTURE.mu21 / (2 * 3.141592653589793)   # steady T
    sim = dsmc.Simulation(MIXTURE, "shear", n, replicas, seed=3, initial_temperature=t0, engine=engine,
                          threads=threads)
    dt = sim.time_step(0.01, 0.02)
    every = max(1, round(0.25 / (sim.units.collision_frequency(sim.temperatures()) * dt)))
    c0 = sim.counters.copy()
    sim.advance(4 * every, dt, every)       # settle the bounds, and count candidates per step
    per_step = (sim.counters - c0)[0].sum() / (4 * every)
    steps = every * max(1, round(candidates / per_step / every))
    rates = []
    for _ in range(3):
        c0, k0 = sim.counters.copy(), sim.kernel_seconds
        sim.advance(steps, dt, every)
        rates.append((sim.kernel_seconds - k0) / (sim.counters - c0)[0].sum())
    return statistics.median(rates)


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--json")
    ap.add_argument("--repeats", type=int, default=3)
    args = ap.parse_args()
    fits = ladder(args.repeats)
    sized = []
    for seed in range(1, args.repeats + 1):
        t = time.perf_counter()
        r = run_to_tolerance(MIXTURE, 0.001, ("P_xy",), seed=seed)
        sized.append((time.perf_counter() - t, r.counters["wall_seconds"], r.counters["tolerance"]["achieved"]["P_xy"]))
    cli_tol, tol_json = cli_seconds(["--tolerance", "0.001", "--quantities", "P_xy"], args.repeats)
    cli_user, user_json = cli_seconds(["--particles", "5000", "--replicas", "8"], args.repeats)
    cost = {}
    for n in (10_000, 100_000, 1_000_000):
        cost[f"fortran 1 thread N={n}"] = per_candidate(n)
        cost[f"fortran 2 threads, 4 replicas N={n}"] = per_candidate(n, threads=2, replicas=4)
    cost["numpy N=100000"] = per_candidate(100_000, engine="numpy", candidates=3e5)
    rows = []
    for k in ("P_xy", "gamma"):
        f = fits[k]
        rows.append((f"{k}: ladder fit", f"error = {f['fit']['constant']:.3g} s^({f['fit']['exponent']:.3f} "
                                         f"+- {f['fit']['exponent_err']:.3f})"))
        rows.append((f"{k}: dsmc.run seconds to 1% / 0.1%", f"{f['to_1%']:.3g} s / {f['to_0.1%']:.3g} s"))
    total = statistics.median(s[0] for s in sized)
    main_run = statistics.median(s[1] for s in sized)
    rows += [("run_to_tolerance(0.001, P_xy), pilot included", f"{total:.2f} s (median; the sized run "
              f"{main_run:.2f} s), achieved {', '.join(f'{s[2]:.4%}' for s in sized)}"),
             ("granf dsmc --tolerance 0.001 --quantities P_xy", f"{cli_tol:.2f} s wall (median of {args.repeats}), "
              f"achieved {tol_json['counters']['tolerance']['achieved']['P_xy']:.4%}"),
             ("granf dsmc --particles 5000 --replicas 8", f"{cli_user:.2f} s wall, P_xy error "
              f"{user_json['P_xy_err'] / abs(user_json['P_xy']):.4%}, kernel {user_json['counters']['kernel_seconds']:.2f} s")]
    base = cost["numpy N=100000"]
    for name, sec in cost.items():
        extra = "" if name.startswith("numpy") else f" ({base / sec:.1f} x NumPy at N = 1e5)" \
            if "N=100000" in name else ""
        rows.append((f"per candidate, {name}", f"{sec * 1e9:.1f} ns wall{extra}"))
    report("granf accuracy benchmark: mu = 10, delta = w = 1, alpha = 0.75, steady shear", rows,
           {"fits": fits, "sized": sized, "cli_tolerance_seconds": cli_tol, "cli_user_seconds": cli_user,
            "per_candidate_seconds": cost}, args.json)


if __name__ == "__main__":
    main()
