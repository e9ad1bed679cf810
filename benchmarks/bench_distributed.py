"""A scene's sweep on Dask distributed: wall time of the same
seeded sweep run serially (one process, the kernel's OpenMP threads over the
replicas), on a LocalCluster of 1 worker and of 2 workers (cores/N kernel
threads each), medians of repeats measured in one run; and the scheduling
overhead per task (no-op tasks through submit / as_completed on 2 workers).
Every run gives the same table (checked here).
Run: python benchmarks/bench_distributed.py [--repeats 3] [--json out.json]
"""

import argparse
import logging
import statistics
import tempfile
import time

from distributed import Client, LocalCluster, as_completed

from granf import scenes
from granf.scenes.distributed import local_cluster_threads

from _common import report

SCENE = """
description = "benchmark sweep: 2 concentrations x 4 alphas, N = {particles}, 2 replicas"
[mixture]
mass_ratio = 4
concentration_ratio = [0.5, 2]
alpha = [0.6, 0.7, 0.8, 0.9]
[flow]
kind = "shear"
[observe]
quantities = ["gamma", "T_star", "P_xy"]
[methods.dsmc]
particles = {particles}
replicas = 2
measure_time = 40
[output]
folder = "unused"
"""


def _noop(x):
    return x


def timed(scene, client=None):
    with tempfile.TemporaryDirectory() as out:
        t = time.perf_counter()
        r = scenes.run_scene(scene, progress=False, out=out, client=client, fresh=True)
        return time.perf_counter() - t, r.table_csv()


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--json")
    ap.add_argument("--repeats", type=int, default=3)
    ap.add_argument("--particles", type=int, default=20_000)
    args = ap.parse_args()
    logging.getLogger("distributed").setLevel(logging.ERROR)
    from granf.scenes.schema import Scene
    scene = Scene.from_text(SCENE.format(particles=args.particles), "bench", "bench.toml")
    n_tasks = sum(t.kind == "dsmc" for t in scenes.plan(scene).tasks)
    times = {"serial": [], "1 worker": [], "2 workers": []}
    tables = set()
    clusters = {}
    for n in (1, 2):
        cl = LocalCluster(n_workers=n, threads_per_worker=1, processes=True, host="127.0.0.1",
                          dashboard_address=":0", silence_logs=50,
                          env={"GRANF_THREADS": str(local_cluster_threads(n))})
        clusters[n] = (cl, Client(cl))
    try:
        for _ in range(args.repeats):      # alternating, so drifts of the machine hit all three alike
            for name, client in (("serial", None), ("1 worker", clusters[1][1]), ("2 workers", clusters[2][1])):
                sec, table = timed(scene, client)
                times[name].append(sec)
                tables.add(table)
        client = clusters[2][1]
        k = 400
        t = time.perf_counter()
        for f in as_completed([client.submit(_noop, i, pure=False) for i in range(k)]):
            f.result()
        overhead = (time.perf_counter() - t) / k
    finally:
        for cl, c in clusters.values():
            c.close()
            cl.close()
    med = {k: statistics.median(v) for k, v in times.items()}
    rows = [(name, f"{med[name]:.2f} s (median of {args.repeats}; {n_tasks} DSMC tasks)") for name in times]
    rows += [("speed-up, 2 workers / 1 worker", f"{med['1 worker'] / med['2 workers']:.2f} x"),
             ("2 workers / serial", f"{med['serial'] / med['2 workers']:.2f} x"),
             ("scheduling overhead per task", f"{overhead * 1e3:.2f} ms (no-op tasks, 2 workers, {k} tasks)"),
             ("tables identical across the runs", str(len(tables) == 1))]
    report(f"granf distributed benchmark: {n_tasks} DSMC tasks of N = {args.particles:,}, R = 2, "
           "measure_time 40", rows, {"seconds": times, "medians": med, "overhead_per_task": overhead,
                                     "identical_tables": len(tables) == 1}, args.json)


if __name__ == "__main__":
    main()
