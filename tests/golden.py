"""Golden values: the 50-digit reference solution (granf.reference) of every
mixture of the stability grid, stored rounded to 25 significant digits in
tests/golden/reference.json, so the suite compares the double-precision
solver with them (at 1e-13) without redoing 1347 high-precision solves.

    python tests/golden.py --write    # regenerate (about a minute here)
    python tests/golden.py --check    # regenerate in memory and compare with the file

The suite itself recomputes a sample of the points and compares them with
the file (tests/test_stability.py::test_the_golden_file_is_the_reference),
as the generated code is regenerated and diffed: a stale file, or a changed
reference, fails it. `make golden` and `make check-golden` run the two above.
"""

from __future__ import annotations

import argparse
import itertools
import json
import os
import sys
from pathlib import Path

FILE = Path(__file__).resolve().parent / "golden" / "reference.json"
STORED_DIGITS = 25

ALPHAS = [1e-6, 0.01, 0.1, 0.5, 0.9, 0.99, 1 - 1e-6, 1 - 1e-10, 1 - 1e-12]
MUS = [1e-3, 0.01, 0.1, 1, 10, 100, 1e3]
DELTAS = [1e-6, 1e-3, 1, 1e3, 1e6]
WS = [0.1, 1, 10]
# Unequal alpha_ij with one or two pairs elastic.
PATTERNS = [lambda a: (a, 1, 1), lambda a: (1, a, 1), lambda a: (1, 1, a),
            lambda a: (a, a, 1), lambda a: (a, 1, a), lambda a: (1, a, a), lambda a: (a, 0.5, 1)]


def common_alpha_grid(alpha):
    return [(mu, delta, w, alpha, alpha, alpha) for mu, delta, w in itertools.product(MUS, DELTAS, WS)]


def elastic_pairs_grid(pattern):
    return [(mu, delta, w, *PATTERNS[pattern](a))
            for a, mu, delta, w in itertools.product((0.1, 0.9, 1 - 1e-12), (1e-3, 1, 1e3), (1e-6, 1, 1e6), (0.1, 10))]


def corners():
    return [(mu, delta, w, a, a, a)
            for mu, delta, w, a in itertools.product((1e-6, 1e6), (1e-6, 1e6), (1e-6, 1e6), (1e-6, 0.5, 1 - 1e-12))]


def all_mixtures() -> list[tuple]:
    out = [m for a in ALPHAS for m in common_alpha_grid(a)]
    out += [m for p in range(len(PATTERNS)) for m in elastic_pairs_grid(p)]
    return out + corners()


def key(m: tuple) -> str:
    """The mixture as its exact doubles (repr round-trips)."""
    return ",".join(repr(float(x)) for x in m)


def compute(mixtures) -> dict[str, dict]:
    from granf import Mixture, reference
    return {key(m): reference.solve(Mixture(*m)).as_strings(STORED_DIGITS) for m in mixtures}


def load() -> dict[str, dict]:
    return json.loads(FILE.read_text())["states"]


def main(argv=None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    group = ap.add_mutually_exclusive_group(required=True)
    group.add_argument("--write", action="store_true")
    group.add_argument("--check", action="store_true")
    args = ap.parse_args(argv)
    fresh = compute(all_mixtures())
    if args.check:
        stored = load()
        bad = sorted(k for k in fresh.keys() | stored.keys() if fresh.get(k) != stored.get(k))
        print(f"golden: {len(fresh) - len(bad)} of {len(fresh)} states agree" + (f"; differ: {bad[:5]}" if bad else ""))
        return 1 if bad else 0
    FILE.parent.mkdir(exist_ok=True)
    payload = {"about": "granf.reference.solve (50 digits) of the stability grid, rounded to "
                        f"{STORED_DIGITS} significant digits; regenerate with python tests/golden.py --write",
               "states": fresh}
    tmp = FILE.with_suffix(".tmp")
    tmp.write_text(json.dumps(payload, indent=0, sort_keys=True) + "\n")
    os.replace(tmp, FILE)
    print(f"wrote {FILE} ({len(fresh)} states)")
    return 0


if __name__ == "__main__":
    sys.exit(main())
