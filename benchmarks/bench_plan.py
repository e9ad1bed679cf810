"""What `granf plan` predicts against what `granf run` takes: for every
built-in scene, the predicted wall and CPU seconds (`granf plan NAME
--json`) beside those measured for `granf run NAME --quiet` into an empty
folder (no cache), as one process: wall from the clock, CPU from the
child's rusage (user + system).

Target (issue: figures and pages a referee would pass): predicted/measured
within 1.5x (0.67 ... 1.5) for wall and CPU, every scene.
Run: python benchmarks/bench_plan.py [--scenes fig1,fig5] [--json out.json]
"""

import argparse
import json
import os
import resource
import subprocess
import sys
import tempfile
import time

from _common import report


def _granf(*args, capture=True):
    return subprocess.run([sys.executable, "-m", "granf", *args], capture_output=capture, text=True, check=True)


def measure(name: str) -> dict:
    plan = json.loads(_granf("plan", name, "--json").stdout)
    with tempfile.TemporaryDirectory() as out:
        before = resource.getrusage(resource.RUSAGE_CHILDREN)
        t0 = time.perf_counter()
        _granf("run", name, "--out", out, "--quiet")
        wall = time.perf_counter() - t0
        after = resource.getrusage(resource.RUSAGE_CHILDREN)
    cpu = (after.ru_utime - before.ru_utime) + (after.ru_stime - before.ru_stime)
    return {"scene": name, "predicted_wall": plan["predicted_seconds"], "predicted_cpu": plan["predicted_cpu_seconds"],
            "wall": wall, "cpu": cpu}


def main():
    from granf.scenes import builtin_names
    ap = argparse.ArgumentParser()
    ap.add_argument("--scenes", help="comma-separated built-in scenes (default: every one)")
    ap.add_argument("--json")
    args = ap.parse_args()
    names = args.scenes.split(",") if args.scenes else builtin_names()
    results = [measure(n) for n in names]
    rows = []
    for r in results:
        rw, rc = r["predicted_wall"] / r["wall"], r["predicted_cpu"] / r["cpu"]
        ok = all(1 / 1.5 <= x <= 1.5 for x in (rw, rc))
        rows.append((r["scene"], f"wall {r['predicted_wall']:7.1f} s predicted / {r['wall']:7.1f} s measured = {rw:4.2f}x;"
                                 f"  CPU {r['predicted_cpu']:7.1f} / {r['cpu']:7.1f} s = {rc:4.2f}x"
                                 f"  {'within 1.5x' if ok else 'OUTSIDE 1.5x'}"))
    worst = max(max(r["predicted_wall"] / r["wall"], r["wall"] / r["predicted_wall"],
                    r["predicted_cpu"] / r["cpu"], r["cpu"] / r["predicted_cpu"]) for r in results)
    rows.append(("worst", f"{worst:.2f}x either way (target <= 1.5x), on {os.cpu_count()} cores"))
    report("granf plan against granf run (one run each, empty cache)", rows, {"scenes": results}, args.json)


if __name__ == "__main__":
    main()
