"""The validity map: every closure of the theory against DSMC sized to a
tolerance, over a grid of mixtures (`granf validity`; committed under
docs/validity/).

The grid: mu in {1, 2, 4, 10} x alpha in ALPHAS at delta = w = 1; delta in
{0.1, 1/3, 3} at mu = 4; w = 2 at mu = 1; and the tracer limit, mu = 10 at
delta = 0.1 and 0.01 (alpha = 0.75). Each point is one DSMC run sized so that
the relative standard error of gamma, T*, P_xy*, P_yy* and P_zz* is about the
tolerance (granf.accuracy.run_to_tolerance, seeded per point), and each
closure's relative error against it is reported with the DSMC uncertainty.
"""

from __future__ import annotations

import math
from collections.abc import Callable
from dataclasses import dataclass
from pathlib import Path
from typing import Any

from ..errors import InputError
from ..mixture import Mixture
from ..vocabulary import CLOSURES

__all__ = ["ALPHAS", "OBSERVABLES", "TARGETS", "grid", "ValidityPoint", "run_validity", "summary", "write"]

ALPHAS = (0.5, 0.6, 0.7, 0.8, 0.9, 0.95)
OBSERVABLES = ("gamma", "T_star", "P_xy", "P_yy", "P_zz")
# The targets of the best closure at alpha >= 0.6 (relative, and for P_zz - P_yy
# the share of the simulated difference).
TARGETS = {"gamma": 0.02, "T_star": 0.03, "P_xy": None, "P_yy": 0.015, "P_zz": 0.015, "N2": 0.30}


def grid() -> list[tuple[str, float, float, float, float]]:
    """(family, mu, delta, w, alpha) of every point, in run order."""
    pts: list[tuple[str, float, float, float, float]] = [
        (f"mu={mu:g}", float(mu), 1.0, 1.0, a) for mu in (1, 2, 4, 10) for a in ALPHAS]
    pts += [(f"mu=4, delta={d:.3g}", 4.0, d, 1.0, a) for d in (0.1, 1 / 3, 3.0) for a in ALPHAS]
    pts += [("mu=1, w=2", 1.0, 1.0, 2.0, a) for a in ALPHAS]
    pts += [(f"tracer mu=10, delta={d:g}", 10.0, d, 1.0, 0.75) for d in (0.1, 0.01)]
    return pts


@dataclass(frozen=True)
class ValidityPoint:
    family: str
    mixture: Mixture
    dsmc: dict[str, float]          # values, OBSERVABLES
    dsmc_error: dict[str, float]    # standard errors
    seconds: float
    theory: dict[str, dict[str, float]]   # closure -> values (NaN where it has no state)
    note: dict[str, str]                  # closure -> why it has no value

    def relative_error(self, closure: str, q: str) -> tuple[float, float]:
        """(theory/DSMC - 1, its uncertainty from the DSMC standard error)."""
        t, d, e = self.theory[closure][q], self.dsmc[q], self.dsmc_error[q]
        return t / d - 1, abs(t / d) * e / abs(d)

    def normal_stress_ratio(self, closure: str) -> tuple[float, float]:
        """(P_zz - P_yy)_theory / (P_zz - P_yy)_DSMC - 1 and its uncertainty."""
        t = self.theory[closure]["P_zz"] - self.theory[closure]["P_yy"]
        d = self.dsmc["P_zz"] - self.dsmc["P_yy"]
        e = math.hypot(self.dsmc_error["P_zz"], self.dsmc_error["P_yy"])   # an upper bound (they correlate)
        return t / d - 1, abs(t / d) * e / abs(d)

    def as_dict(self) -> dict:
        return {"family": self.family, "mixture": self.mixture.as_dict(), "dsmc": self.dsmc,
                "dsmc_error": self.dsmc_error, "seconds": self.seconds, "theory": self.theory, "note": self.note}


def _theories(m: Mixture) -> tuple[dict, dict]:
    from ..theory import solve
    from ..theory.closures import solve_closure
    out, note = {}, {}
    for c in CLOSURES:
        try:
            state = solve(m) if c == "sonine" else solve_closure(m, c)
            out[c] = {q: getattr(state, q) for q in OBSERVABLES}
        except InputError as exc:
            out[c] = {q: math.nan for q in OBSERVABLES}
            note[c] = str(exc)
    return out, note


def run_validity(tolerance: float = 0.002, seed: int = 1, *, client: Any = None,
                 progress: Callable[[int, int, str], None] | None = None) -> list[ValidityPoint]:
    """DSMC at every point of the grid (seed + index), each closure beside it."""
    import time

    from .sized import run_to_tolerance
    points = []
    pts = grid()
    for k, (family, mu, d, w, a) in enumerate(pts):
        if progress is not None:
            progress(k, len(pts), f"{family}, alpha = {a:g}")
        m = Mixture.common_alpha(mu, d, w, a)
        start = time.perf_counter()
        r = run_to_tolerance(m, tolerance, OBSERVABLES, seed=seed + k, client=client)
        theory, note = _theories(m)
        points.append(ValidityPoint(family, m, {q: r.values[q] for q in OBSERVABLES},
                                    {q: r.errors[q] for q in OBSERVABLES}, time.perf_counter() - start,
                                    theory, note))
    return points


def summary(points: list[ValidityPoint], alpha_min: float = 0.6) -> dict[str, dict[str, float]]:
    """Per closure, the largest |relative error| over the grid points with
    alpha >= alpha_min (the tracer points apart), and N2: the largest
    |(P_zz - P_yy)_theory / (P_zz - P_yy)_DSMC - 1| with the sign check."""
    out = {}
    for c in CLOSURES:
        sel = [p for p in points if p.mixture.alpha_12 >= alpha_min and not p.family.startswith("tracer")]
        row = {q: max(abs(p.relative_error(c, q)[0]) for p in sel) for q in OBSERVABLES}
        row["N2"] = max(abs(p.normal_stress_ratio(c)[0]) for p in sel)
        out[c] = row
    return out


CSV_FIELDS = ("family", "mass_ratio", "concentration_ratio", "size_ratio", "alpha", "seconds",
              *(f"dsmc_{q}" for q in OBSERVABLES), *(f"dsmc_{q}_err" for q in OBSERVABLES))


def _csv_rows(points):
    head = list(CSV_FIELDS) + [f"{c}_{q}" for c in CLOSURES for q in OBSERVABLES] + \
        [f"{c}_{q}_relerr" for c in CLOSURES for q in OBSERVABLES]
    rows = []
    for p in points:
        m = p.mixture
        row = [p.family, m.mass_ratio, m.concentration_ratio, m.size_ratio, m.alpha_12, round(p.seconds, 2)]
        row += [p.dsmc[q] for q in OBSERVABLES] + [p.dsmc_error[q] for q in OBSERVABLES]
        row += [p.theory[c][q] for c in CLOSURES for q in OBSERVABLES]
        row += [p.relative_error(c, q)[0] for c in CLOSURES for q in OBSERVABLES]
        rows.append(["" if isinstance(v, float) and math.isnan(v) else (f"{v:.10g}" if isinstance(v, float) else v)
                     for v in row])
    return head, rows


def figure(points: list[ValidityPoint], path: Path) -> None:
    """Relative error against DSMC, one panel per observable and closure,
    one marker per mixture family; DSMC's uncertainty as error bars; the
    targets as a grey band."""
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    families = list(dict.fromkeys(p.family for p in points if not p.family.startswith("tracer")))
    markers = "osD^v<>p"
    labels = {"gamma": r"$\gamma$", "T_star": r"$T^*$", "P_xy": r"$-P_{xy}^*$", "P_yy": r"$P_{yy}^*$",
              "P_zz": r"$P_{zz}^*$"}
    fig, axes = plt.subplots(len(OBSERVABLES), len(CLOSURES), figsize=(10, 11), sharex=True, sharey="row")
    for col, c in enumerate(CLOSURES):
        for row, q in enumerate(OBSERVABLES):
            ax = axes[row, col]
            target = TARGETS[q]
            if target:
                ax.axhspan(-100 * target, 100 * target, color="0.9", zorder=0)
            ax.axhline(0, color="0.5", lw=0.6)
            for f, mk in zip(families, markers):
                sel = [p for p in points if p.family == f]
                x = [p.mixture.alpha_12 + 0.004 * (families.index(f) - len(families) / 2) for p in sel]
                y = [100 * p.relative_error(c, q)[0] for p in sel]
                e = [100 * p.relative_error(c, q)[1] for p in sel]
                ax.errorbar(x, y, yerr=e, fmt=mk + "-", ms=4, lw=0.7, color="k", mfc="white", capsize=0,
                            label=f if (row, col) == (0, 0) else None)
            ax.grid(True, lw=0.3)
            if col == 0:
                ax.set_ylabel(labels[q] + r" theory/DSMC $-1$ (%)")
            if row == 0:
                ax.set_title(c)
            if row == len(OBSERVABLES) - 1:
                ax.set_xlabel(r"$\alpha$")
    fig.legend(loc="lower center", ncol=4, fontsize=8, frameon=False)
    fig.tight_layout(rect=(0, 0.05, 1, 1))
    from ..atomic import atomic_open
    with atomic_open(path, "wb") as fh:
        fig.savefig(fh, format=path.suffix.lstrip("."), dpi=300)
    plt.close(fig)


def write(points: list[ValidityPoint], folder: Path, settings: dict) -> list[Path]:
    """validity.csv, validity.json and validity.svg under `folder`, atomically."""
    import csv

    from ..atomic import atomic_open, write_atomic
    from ..jsonio import dumps
    folder.mkdir(parents=True, exist_ok=True)
    head, rows = _csv_rows(points)
    csv_path = folder / "validity.csv"
    with atomic_open(csv_path, "w", newline="") as fh:
        w = csv.writer(fh)
        w.writerow(head)
        w.writerows(rows)
    json_path = folder / "validity.json"
    write_atomic(json_path, dumps({"settings": settings, "summary_alpha_ge_0.6": summary(points),
                                   "targets": TARGETS, "points": [p.as_dict() for p in points]}, indent=1) + "\n")
    fig_path = folder / "validity.svg"
    figure(points, fig_path)
    return [csv_path, json_path, fig_path]
