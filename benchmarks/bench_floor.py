"""The DSMC kernel against a floor compiled in the same run (floor.c: the
leanest batched, prefetched collision loop of one elastic species), and two
runs side by side against one.

Prints, medians of repeats measured in this one run:
- the floor's time for 10^7 candidate pairs at N = 10^5 and its ns per
  candidate and per accepted collision;
- granf's kernel at the paper's mixture in shear (N = 10^5, one thread):
  the acceptance per species pair and overall, ns per candidate and per
  accepted collision, and their ratios to the floor's;
- `granf dsmc --tolerance 0.001 --quantities P_xy` at the paper's mixture:
  its wall time over the floor's 10^7 candidates (the issue's measure), and
  over the floor's time for the same number of collisions;
- two dsmc.run calls in two Python threads (one OpenMP thread each), in two
  processes, and two floors in two processes, each over one alone: where
  threads cost no more than processes, the GIL is not what slows them.

Targets (issue: fewer candidates per collision): acceptance >= 0.45;
tolerance run <= 2.5 x the floor's 10^7 candidates; two threaded runs
<= 1.15 x one, or within 5% of two processes side by side.
Run: python benchmarks/bench_floor.py [--quick] [--json out.json]
"""

import argparse
import multiprocessing as mp
import os
import shutil
import statistics
import subprocess
import sys
import tempfile
import threading
import time
import warnings

from granf import Mixture, dsmc, theory

from _common import report

HERE = os.path.dirname(os.path.abspath(__file__))
PAPER = Mixture.common_alpha(10, 1, 1, 0.75)


def build_floor(folder):
    cc = shutil.which("cc") or shutil.which("gcc")
    if cc is None:
        sys.exit("bench_floor: no C compiler (cc or gcc) on PATH")
    exe = os.path.join(folder, "floor")
    subprocess.run([cc, "-O3", "-o", exe, os.path.join(HERE, "floor.c"), "-lm"], check=True)
    return exe


def run_floor(exe, n, candidates, seed=1):
    out = subprocess.run([exe, str(n), str(candidates), str(seed)], capture_output=True, text=True, check=True)
    seconds, collisions = out.stdout.split()
    return float(seconds), int(collisions)


def kernel_rates(n, steps, repeats):
    """Acceptance and ns per candidate / collision of the kernel at the
    paper's mixture in shear, one thread, from its steady temperature."""
    t0 = theory.solve(PAPER).T_star * PAPER.mu12 * PAPER.mu21 / (2 * 3.141592653589793)
    sim = dsmc.Simulation(PAPER, "shear", n, 1, seed=3, initial_temperature=t0, threads=1)
    dt = sim.time_step(0.01, 0.02)
    every = 30
    sim.advance(steps, dt, every)
    per_cand, per_coll, pairs = [], [], None
    for _ in range(repeats):
        c0, k0 = sim.counters.copy(), sim.kernel_seconds
        sim.advance(steps, dt, every)
        dc, ks = sim.counters - c0, sim.kernel_seconds - k0
        per_cand.append(ks / dc[0].sum())
        per_coll.append(ks / dc[1].sum())
        pairs = dc
    return {"acceptance": float(pairs[1].sum() / pairs[0].sum()),
            "acceptance_per_pair": {p: float(pairs[1, k] / pairs[0, k]) for k, p in enumerate(dsmc.PAIRS)},
            "ns_per_candidate": 1e9 * statistics.median(per_cand), "ns_per_collision": 1e9 * statistics.median(per_coll)}


def tolerance_run():
    t = time.perf_counter()
    out = subprocess.run([sys.executable, "-m", "granf", "dsmc", "--tolerance", "0.001", "--quantities", "P_xy",
                          "--json"], capture_output=True, text=True, check=True)
    import json
    d = json.loads(out.stdout)
    return time.perf_counter() - t, sum(d["counters"]["collisions"].values())


def one_run(seed):
    warnings.simplefilter("ignore")
    dsmc.run(PAPER, particles=20_000, replicas=1, seed=seed, threads=1, measure_time=100)


def side_by_side(repeats):
    one_run(0)
    alone, threads, procs = [], [], []
    ctx = mp.get_context("fork")
    for _ in range(repeats):
        t = time.perf_counter()
        one_run(1)
        alone.append(time.perf_counter() - t)
        ts = [threading.Thread(target=one_run, args=(s,)) for s in (2, 3)]
        t = time.perf_counter()
        for th in ts:
            th.start()
        for th in ts:
            th.join()
        threads.append(time.perf_counter() - t)
        ps = [ctx.Process(target=one_run, args=(s,)) for s in (2, 3)]
        t = time.perf_counter()
        for p in ps:
            p.start()
        for p in ps:
            p.join()
        procs.append(time.perf_counter() - t)
    return statistics.median(alone), statistics.median(threads), statistics.median(procs)


def floors_side_by_side(exe, n, candidates, repeats):
    alone, both = [], []
    for _ in range(repeats):
        t = time.perf_counter()
        run_floor(exe, n, candidates)
        alone.append(time.perf_counter() - t)
        t = time.perf_counter()
        ps = [subprocess.Popen([exe, str(n), str(candidates), str(s)], stdout=subprocess.DEVNULL) for s in (2, 3)]
        for p in ps:
            p.wait()
        both.append(time.perf_counter() - t)
    return statistics.median(alone), statistics.median(both)


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--quick", action="store_true", help="fewer repeats (a smoke test)")
    ap.add_argument("--json")
    args = ap.parse_args()
    repeats = 3 if args.quick else 5
    n, candidates = 100_000, 10_000_000
    rows, payload = [], {}
    with tempfile.TemporaryDirectory() as folder:
        exe = build_floor(folder)
        runs = [run_floor(exe, n, candidates, seed) for seed in range(1, repeats + 1)]
        floor_s = statistics.median(r[0] for r in runs)
        floor_coll = statistics.median(r[1] for r in runs)
        k = kernel_rates(n, 300 if args.quick else 1000, repeats)
        tol = [tolerance_run() for _ in range(max(3, repeats - 2))]
        tol_s = statistics.median(t[0] for t in tol)
        tol_coll = statistics.median(t[1] for t in tol)
        alone, threads, procs = side_by_side(repeats)
        f_alone, f_both = floors_side_by_side(exe, n, candidates, repeats)
    floor_ns_coll = 1e9 * floor_s / floor_coll
    payload = {"floor": {"seconds": floor_s, "collisions": floor_coll, "candidates": candidates,
                         "ns_per_candidate": 1e9 * floor_s / candidates, "ns_per_collision": floor_ns_coll},
               "kernel": k, "tolerance_run": {"seconds": tol_s, "collisions": tol_coll},
               "side_by_side": {"one_run": alone, "two_threads": threads, "two_processes": procs,
                                "one_floor": f_alone, "two_floors": f_both}}
    rows += [
        ("floor, 1e7 candidates at N = 1e5", f"{floor_s:.3f} s, {1e9 * floor_s / candidates:.1f} ns/candidate, "
                                             f"{floor_ns_coll:.1f} ns/collision (acceptance {floor_coll / candidates:.3f})"),
        ("kernel acceptance (paper, shear)", f"{k['acceptance']:.3f} overall; "
                                             + ", ".join(f"{p}: {a:.3f}" for p, a in k["acceptance_per_pair"].items())),
        ("kernel ns/candidate, ns/collision", f"{k['ns_per_candidate']:.1f}, {k['ns_per_collision']:.1f} "
                                              f"({k['ns_per_candidate'] / (1e9 * floor_s / candidates):.2f} x and "
                                              f"{k['ns_per_collision'] / floor_ns_coll:.2f} x the floor's)"),
        ("dsmc --tolerance 0.001 (P_xy) wall", f"{tol_s:.2f} s: {tol_s / floor_s:.2f} x the floor's 1e7 candidates, "
                                               f"{tol_s / (floor_ns_coll * 1e-9 * tol_coll):.2f} x its time for the "
                                               f"run's {tol_coll:,} collisions"),
        ("two runs / one: threads, processes", f"{threads / alone:.2f} x, {procs / alone:.2f} x "
                                               f"(threads / processes {threads / procs:.2f})"),
        ("two floors side by side / one", f"{f_both / f_alone:.2f} x"),
    ]
    report("granf DSMC against its floor (one run, medians)", rows, payload, args.json)


if __name__ == "__main__":
    main()
