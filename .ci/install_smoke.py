"""What a user does first with an installed granf, run by the interpreter of a
fresh virtual environment outside the source tree (see .ci/check-install).

Usage: python install_smoke.py WORKDIR [--bundled]

--bundled: the install is a repaired wheel, and the kernel's OpenMP runtime
must be the copy inside granf.libs (the system's copies are hidden by the
caller; this checks that the one loaded is the bundled one).
"""

import json
import os
import subprocess
import sys
from importlib.metadata import version
from pathlib import Path

work = Path(sys.argv[1])
bundled = "--bundled" in sys.argv[2:]
granf_cmd = str(Path(sys.executable).with_name("granf"))


def granf(*args):
    out = subprocess.run([granf_cmd, *args], capture_output=True, text=True, cwd=work)
    if out.returncode != 0:
        sys.exit(f"install check: `granf {' '.join(args)}` exited {out.returncode}:\n{out.stderr}")
    print(f"  ok: granf {' '.join(args)}")
    return out.stdout


import granf as g  # noqa: E402  (after the helpers: the import itself is under test)

here = Path(g.__file__).resolve().parent
if Path(__file__).resolve().parents[1] in here.parents:
    sys.exit(f"install check: imported granf from the source tree ({here}), not the install")

# The version: one place (meson.build), read the same by the metadata and the CLI.
assert granf("--version").strip() == f"granf {version('granf')}" == f"granf {g.__version__}"

# What the wheel must carry besides the kernel.
for rel in ("derivation/sonine.py", "derivation/codegen.py", "scenes/builtin/discussion.toml", "py.typed"):
    assert (here / rel).is_file(), f"missing from the install: granf/{rel}"

granf("compare")
state = json.loads(granf("theory", "--json"))
assert abs(state["gamma"] - 2.9452) < 1e-3, state["gamma"]
granf("run", "fig3", "--quick", "--quiet", "--out", str(work / "scene"))
assert any((work / "scene").rglob("*.csv")), "the scene wrote no table"
granf("derive", "--out", str(work / "derived"))
assert (work / "derived" / "granf" / "_sonine.py").is_file()

from granf import Mixture, dsmc  # noqa: E402

r = dsmc.run(Mixture.common_alpha(10, 1, 1, 0.75), flow="shear", particles=4000, replicas=2, seed=1)
assert 0.45 < -r["P_xy"] < 0.55, r["P_xy"]
print(f"  ok: dsmc.run from Python, P_xy* = {r['P_xy']:.4f}")

if bundled:
    maps = Path("/proc/self/maps").read_text().splitlines()
    omp = {line.split()[-1] for line in maps if "libgomp" in line}
    assert omp and all(".libs/" in p for p in omp), f"OpenMP runtime not the bundled one: {omp}"
    print(f"  ok: OpenMP runtime loaded from {sorted(omp)[0]}")
print("install check passed" + (" (repaired wheel)" if bundled else ""))
