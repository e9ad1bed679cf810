"""What accuracy costs, measured, for the paper's mixture mu = 10,
delta = w = 1, alpha = 0.75 in steady shear, on this machine, in one run:

* seconds of dsmc.run wall time (transient and start-up included) to a
  relative standard error of 1% and 0.1% on P_xy* and gamma: from a ladder
  of budgets fitted as error = C seconds^p, and directly, a run sized by
  granf.accuracy.run_to_tolerance (pilot included; the same from the
  command line is the seeds 1-10 section below);
* a new user's first command, `granf dsmc --particles 5000
  --replicas 8`: its wall time and its P_xy error;
* from the shell over seeds 1-10 (the targets): `granf dsmc
  --tolerance 0.001 --quantities P_xy` and the same for P_xy,gamma,T_star,
  median and worst wall seconds and how many seeds land within [0.8, 1.0] of
  the tolerance, and the start-up (seconds from the interpreter's start to the
  first kernel call), the kernel's ns per candidate at N = 1e5 (the day's
  speed: this machine's host shares its cores, 17.6-19.5 ns on quiet days)
  and --threads 2 against one thread beside two independent one-thread runs
  at once (what the host gives two jobs then), with the two-thread run's seconds
  outside the kernel (the serial driver). --python picks the interpreter that runs granf (an
  installed wheel: `make wheel`; the editable build pays a rebuild check and,
  here, uncached bytecode at every start), --baseline-python an older build,
  run seed by seed alternately with it so that the machine's load falls on both;
* the kernel's cost per candidate pair with the shear and measurement stages
  on, at N = 1e4, 1e5, 1e6, one thread and two threads over four replicas,
  with the plain NumPy engine in the same run as the ratio baseline.
Medians of repeats. Run: python benchmarks/bench_accuracy.py [--repeats 3] [--json out.json]
[--only cli] [--seeds 10] [--python PY] [--baseline-python PY]
"""

import argparse
import json
import os
import statistics
import subprocess
import sys
import time

from granf import Mixture, dsmc
from granf.dsmc import error_or_bound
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
            points.append((r.details["counters"]["wall_seconds"], {k: error_or_bound(r, k) / abs(r.values[k]) for k in ("P_xy", "gamma")}))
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


# Seconds from the interpreter's start to the first kernel call of a command:
# the kernel entry is wrapped before the CLI runs, and the run stops there.
_STARTUP = """
import sys, time
t0 = time.perf_counter()
import granf.dsmc.state as st
def first(self, *a, **k):
    print(time.perf_counter() - t0)
    raise SystemExit(0)
st.Simulation.advance = first
from granf.cli import main
sys.argv = ["granf", *sys.argv[1:]]
main()
"""


def startup_seconds(python, args, repeats=5):
    """Median over repeats: the interpreter's own start (python -c pass) plus
    the time from it to the first kernel call of `granf args`."""
    bare = []
    to_kernel = []
    for _ in range(repeats):
        t = time.perf_counter()
        subprocess.run([python, "-c", "pass"], check=True)
        bare.append(time.perf_counter() - t)
        out = subprocess.run([python, "-c", _STARTUP, *args], capture_output=True, text=True, check=True)
        to_kernel.append(float(out.stdout.split()[-1]))
    return statistics.median(bare) + statistics.median(to_kernel)


def cli_over_seeds(pythons, args, seeds, tolerance):
    """{label: [(wall seconds, worst achieved / tolerance, extensions), ...]}
    for `granf dsmc args --seed s` over the seeds, the interpreters alternated seed by seed."""
    out = {label: [] for label in pythons}
    for seed in seeds:
        for label, python in pythons.items():
            t = time.perf_counter()
            res = subprocess.run([python, "-m", "granf", "dsmc", *args, "--seed", str(seed), "--json", "--quiet"],
                                 capture_output=True, text=True, check=True)
            wall = time.perf_counter() - t
            tol = json.loads(res.stdout)["counters"]["tolerance"]
            out[label].append((wall, max(tol["achieved"].values()) / tolerance, tol["extensions"]))
    return out


# One dsmc.run of N = 2e4, 4 replicas, 100 reduced times: its wall seconds,
# then the part of them spent outside the kernel (the driver, which no thread shares).
_RUN = """
import sys
from granf import Mixture, dsmc
r = dsmc.run(Mixture(10, 1, 1, 0.75, 0.75, 0.75), particles=20000, replicas=4, measure_time=100,
             seed=int(sys.argv[2]), threads=int(sys.argv[1]), measure={"tensor": True, "energy": False})
print(r.details["counters"]["wall_seconds"], r.details["counters"]["wall_seconds"] - r.details["counters"]["kernel_seconds"])
"""


def two_cores(python, repeats=3):
    """(two threads / one thread, two one-thread runs at once / one alone,
    the two-thread run's seconds outside the kernel): the speed-up of
    --threads 2 beside what this machine gives two independent jobs at that
    moment (its ceiling, below 2 where the host shares the cores) and the
    serial driver work that keeps it below that, medians of `repeats`
    alternated rounds."""
    def run(threads, seed=1):
        return subprocess.Popen([python, "-c", _RUN, str(threads), str(seed)], stdout=subprocess.PIPE, text=True)

    def seconds(*procs):
        return [tuple(float(x) for x in p.communicate()[0].split()[-2:]) for p in procs]

    threads, ceiling, outside = [], [], []
    for _ in range(repeats):
        one = seconds(run(1))[0][0]
        two, driver = seconds(run(2))[0]
        pair = [w for w, _ in seconds(run(1, 1), run(1, 2))]
        threads.append(one / two)
        ceiling.append(2 * one / max(pair))
        outside.append(driver)
    return statistics.median(threads), statistics.median(ceiling), statistics.median(outside)


def cli_section(args):
    pythons = {"this build": args.python}
    if args.baseline_python:
        pythons["baseline"] = args.baseline_python
    rows, payload = [], {}
    for quantities in ("P_xy", "P_xy,gamma,T_star"):
        runs = cli_over_seeds(pythons, ["--tolerance", "0.001", "--quantities", quantities],
                              range(1, args.seeds + 1), 0.001)
        payload[quantities] = runs
        for label, r in runs.items():
            walls = [w for w, _, _ in r]
            inside = sum(0.8 <= a <= 1.0 for _, a, _ in r)
            rows.append((f"granf dsmc --tolerance 0.001 --quantities {quantities} ({label}), seeds 1-{args.seeds}",
                         f"median {statistics.median(walls):.2f} s, worst {max(walls):.2f} s; achieved/tolerance "
                         f"{min(a for _, a, _ in r):.2f}-{max(a for _, a, _ in r):.2f}, within [0.8, 1.0] for "
                         f"{inside} of {len(r)}"))
        if "baseline" in runs:
            ratio = statistics.median(runs["this build"][k][0] / runs["baseline"][k][0] for k in range(args.seeds))
            rows.append((f"  this build / baseline, median over seeds ({quantities})", f"{ratio:.2f}"))
    speed = _kernel_speed(args.python)
    payload["ns_per_candidate"] = speed
    rows.append(("the kernel in this run: per candidate at N = 1e5, one thread",
                 f"{speed:.1f} ns"))
    for label, python in pythons.items():
        ratio, ceiling, outside = two_cores(python)
        payload[f"two cores {label}"] = {"threads": ratio, "ceiling": ceiling, "outside_kernel_seconds": outside}
        rows.append((f"--threads 2 / 1, N = 2e4, 4 replicas ({label})",
                     f"{ratio:.2f}x (two independent one-thread runs at once: {ceiling:.2f}x, the machine's "
                     f"ceiling now); {outside:.3f} s of the two-thread run outside the kernel"))
    for label, python in pythons.items():
        sec = startup_seconds(python, ["dsmc", "--tolerance", "0.001", "--quiet"])
        payload[f"startup {label}"] = sec
        rows.append((f"start-up to the first kernel call ({label})", f"{sec:.3f} s (median of 5)"))
    return rows, payload


def _kernel_speed(python):
    """per_candidate(1e5) in the interpreter whose granf the shell runs, ns."""
    code = "import sys; sys.path.insert(0, sys.argv[1]); from bench_accuracy import per_candidate; " \
           "print(per_candidate(100_000))"
    out = subprocess.run([python, "-c", code, os.path.dirname(os.path.abspath(__file__))], capture_output=True,
                         text=True, check=True)
    return float(out.stdout.split()[-1]) * 1e9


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
    ap.add_argument("--seeds", type=int, default=10)
    ap.add_argument("--only", choices=("all", "cli"), default="all")
    ap.add_argument("--python", default=sys.executable, help="the interpreter whose granf the shell runs")
    ap.add_argument("--baseline-python", help="an older build's interpreter, alternated with --python")
    args = ap.parse_args()
    cli_rows, cli_payload = cli_section(args)
    if args.only == "cli":
        report("granf accuracy benchmark from the shell: mu = 10, delta = w = 1, alpha = 0.75, steady shear",
               cli_rows, {"cli": cli_payload}, args.json)
        return
    fits = ladder(args.repeats)
    sized = []
    for seed in range(1, args.repeats + 1):
        t = time.perf_counter()
        r = run_to_tolerance(MIXTURE, 0.001, ("P_xy",), seed=seed)
        sized.append((time.perf_counter() - t, r.details["counters"]["wall_seconds"], r.details["counters"]["tolerance"]["achieved"]["P_xy"]))
    cli_user, user_json = cli_seconds(["--particles", "5000", "--replicas", "8"], args.repeats)
    cost = {}
    for n in (10_000, 100_000, 1_000_000):
        cost[f"fortran 1 thread N={n}"] = per_candidate(n)
        cost[f"fortran 2 threads, 4 replicas N={n}"] = per_candidate(n, threads=2, replicas=4)
    cost["numpy N=100000"] = per_candidate(100_000, engine="numpy", candidates=3e5)
    rows = list(cli_rows)
    for k in ("P_xy", "gamma"):
        f = fits[k]
        rows.append((f"{k}: ladder fit", f"error = {f['fit']['constant']:.3g} s^({f['fit']['exponent']:.3f} "
                                         f"+- {f['fit']['exponent_err']:.3f})"))
        rows.append((f"{k}: dsmc.run seconds to 1% / 0.1%", f"{f['to_1%']:.3g} s / {f['to_0.1%']:.3g} s"))
    total = statistics.median(s[0] for s in sized)
    main_run = statistics.median(s[1] for s in sized)
    rows += [("run_to_tolerance(0.001, P_xy), pilot included", f"{total:.2f} s (median; the sized run "
              f"{main_run:.2f} s), achieved {', '.join(f'{s[2]:.4%}' for s in sized)}"),
             ("granf dsmc --particles 5000 --replicas 8", f"{cli_user:.2f} s wall, P_xy error "
              f"{user_json['P_xy_err'] / abs(user_json['P_xy']):.4%}, kernel {user_json['counters']['kernel_seconds']:.2f} s")]
    base = cost["numpy N=100000"]
    for name, sec in cost.items():
        extra = "" if name.startswith("numpy") else f" ({base / sec:.1f} x NumPy at N = 1e5)" \
            if "N=100000" in name else ""
        rows.append((f"per candidate, {name}", f"{sec * 1e9:.1f} ns wall{extra}"))
    report("granf accuracy benchmark: mu = 10, delta = w = 1, alpha = 0.75, steady shear", rows,
           {"fits": fits, "sized": sized, "cli_user_seconds": cli_user,
            "per_candidate_seconds": cost, "cli": cli_payload}, args.json)


if __name__ == "__main__":
    main()
