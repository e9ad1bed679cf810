"""Shared helpers: medians of repeats, measured in one run, printed as a table and JSON."""

import json
import statistics
import sys
import time


def median_time(fn, repeats=7, inner=1):
    """Median wall time of `inner` calls of fn over `repeats` repeats (seconds per call)."""
    times = []
    for _ in range(repeats):
        t = time.perf_counter()
        for _ in range(inner):
            fn()
        times.append((time.perf_counter() - t) / inner)
    return statistics.median(times), times


def report(title, rows, payload, json_path=None):
    print(title)
    w = max(len(r[0]) for r in rows)
    for name, value in rows:
        print(f"  {name.ljust(w)}  {value}")
    if json_path:
        with open(json_path + ".tmp", "w") as fh:
            json.dump(payload, fh, indent=2)
        import os
        os.replace(json_path + ".tmp", json_path)
    sys.stdout.flush()
