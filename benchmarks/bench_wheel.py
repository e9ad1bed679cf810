"""The repaired wheel's DSMC speed against the editable build's:
the same kernel workload as bench_dsmc.py (paper's mu = 10 mixture, steady
shear, one thread, N = 1e5), run by two interpreters, this one (the editable
build) and a fresh virtual environment with the wheel installed, alternating
A B A B ... so that a change in the machine's load falls on both.

Target: the wheel as fast as the editable build. Both are built with the
same meson flags (-O3, LTO, -fno-semantic-interposition); auditwheel only
copies libgomp and rewrites the RPATH, so the script also compares the two
kernels' disassembly, which the machine's load cannot move.
Run: make wheel && python benchmarks/bench_wheel.py [--rounds 5] [--wheel FILE] [--json out.json]
"""

import argparse
import glob
import json
import shutil
import statistics
import subprocess
import sys
import tempfile
from pathlib import Path

from _common import report

HERE = Path(__file__).resolve().parent


def worker(n: int, steps: int, repeats: int) -> None:
    import granf
    from granf import _kernel
    from bench_dsmc import measure, steady_sim
    sim, dt = steady_sim(n)
    rate, per_candidate, _ = measure(sim, dt, steps, 10, repeats)
    print(json.dumps({"granf": str(Path(granf.__file__).parent), "kernel": _kernel.__file__,
                      "collisions_per_s": rate, "seconds_per_candidate": per_candidate}))


def same_machine_code(a: str, b: str) -> bool | None:
    """Whether two builds of the kernel disassemble to the same instructions
    at the same addresses (None without objdump). The shared machine's load
    moves single timings by up to 2x; this does not move."""
    if shutil.which("objdump") is None:
        return None
    dis = [subprocess.run(["objdump", "-d", "--no-show-raw-insn", f], capture_output=True, text=True,
                          check=True).stdout.split("\n", 3)[3] for f in (a, b)]
    return dis[0] == dis[1]


def timed(python: str, n: int, steps: int, repeats: int) -> dict:
    out = subprocess.run([python, str(Path(__file__)), "--worker", str(n), str(steps), str(repeats)],
                         capture_output=True, text=True, check=True, cwd=tempfile.gettempdir())
    return json.loads(out.stdout.splitlines()[-1])


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--wheel", help="the wheel to measure (default: the manylinux wheel in dist/)")
    ap.add_argument("--rounds", type=int, default=5)
    ap.add_argument("--json")
    ap.add_argument("--worker", nargs=3, type=int, help=argparse.SUPPRESS)
    args = ap.parse_args()
    if args.worker:
        return worker(*args.worker)
    wheels = [args.wheel] if args.wheel else glob.glob(str(HERE.parent / "dist" / "granf-*-manylinux_*.whl"))
    if len(wheels) != 1:
        sys.exit("bench_wheel: run `make wheel` first (or pass --wheel FILE): found " + (", ".join(wheels) or "none"))
    n, steps, repeats = 100_000, 400, 3
    with tempfile.TemporaryDirectory() as env:
        subprocess.run([sys.executable, "-m", "venv", env], check=True)
        subprocess.run([f"{env}/bin/pip", "install", "-q", "--disable-pip-version-check", wheels[0]], check=True,
                       stderr=subprocess.DEVNULL)
        runs = {"editable": [], "wheel": []}
        for _ in range(args.rounds):
            runs["editable"].append(timed(sys.executable, n, steps, repeats))
            runs["wheel"].append(timed(f"{env}/bin/python", n, steps, repeats))
        same = same_machine_code(runs["editable"][0]["kernel"], runs["wheel"][0]["kernel"])
    med = {k: statistics.median(r["seconds_per_candidate"] for r in v) for k, v in runs.items()}
    rows = [(f"{k:<8} ({v[0]['granf']})", f"{med[k] * 1e9:.2f} ns/candidate, median of {args.rounds} "
             f"(each the median of {repeats} x {steps} steps; all: "
             + ", ".join(f"{r['seconds_per_candidate'] * 1e9:.2f}" for r in v) + ")")
            for k, v in runs.items()]
    paired = statistics.median(w["seconds_per_candidate"] / e["seconds_per_candidate"]
                               for e, w in zip(runs["editable"], runs["wheel"]))
    rows.append(("wheel / editable", f"{paired:.3f} x per candidate (median of the {args.rounds} paired rounds)"))
    rows.append(("same machine code", {True: "yes (objdump -d of the two _kernel builds is identical)",
                                        False: "NO: the two builds differ", None: "unknown (no objdump)"}[same]))
    payload = {"mixture": "mu=10, delta=1, w=1, alpha=0.75, shear, 1 thread, N=1e5",
               "wheel": Path(wheels[0]).name, "runs": runs, "median_seconds_per_candidate": med,
               "paired_ratio": paired, "same_machine_code": same}
    report("granf wheel against the editable build (DSMC kernel, one thread)", rows, payload, args.json)


if __name__ == "__main__":
    main()
