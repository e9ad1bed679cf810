"""The validity map of a scene (output.figure.kind = "validity"; the built-in
scene `validity`, `granf validity`): each theory row's relative error
against the DSMC row of the same mixture, with the DSMC uncertainty, drawn one
panel per theory and quantity, and the summary the README's table of
accuracy per closure is taken from (NAME-summary.json)."""

from __future__ import annotations

import math
from dataclasses import dataclass

from ..figure_bytes import figure_bytes

__all__ = ["OBSERVABLES", "TARGETS", "ALPHA_MIN", "ValidityPoint", "points", "summary", "summary_dict", "draw"]

OBSERVABLES = ("gamma", "T_star", "P_xy", "P_yy", "P_zz")
# The targets for the best closure at alpha >= ALPHA_MIN (relative, and for
# P_zz - P_yy the share of the simulated difference).
TARGETS = {"gamma": 0.02, "T_star": 0.03, "P_xy": None, "P_yy": 0.015, "P_zz": 0.015, "N2": 0.30}
ALPHA_MIN = 0.6
_MIXTURE = ("mass_ratio", "concentration_ratio", "size_ratio", "alpha_11", "alpha_22", "alpha_12")


def theory_name(method: str) -> str:
    """The closure's name of a theory row ("theory:two-temperature" is sonine)."""
    name = method.split(":", 1)[1]
    return "sonine" if name == "two-temperature" else name


@dataclass(frozen=True)
class ValidityPoint:
    mixture: dict                   # the _MIXTURE columns of the rows
    family: str                     # "mu=4, delta=0.333, w=1": the points that differ only in alpha
    sampled_in_alpha: bool          # False: the family has this one point (the tracer limit)
    dsmc: dict[str, float]
    dsmc_error: dict[str, float]    # standard errors
    theory: dict[str, dict[str, float]]   # closure -> values (NaN where it has no state)

    def relative_error(self, closure: str, q: str) -> tuple[float, float]:
        """(theory/DSMC - 1, its uncertainty from the DSMC standard error)."""
        t, d, e = self.theory[closure][q], self.dsmc[q], self.dsmc_error[q]
        return t / d - 1, abs(t / d) * e / abs(d)

    def normal_stress_ratio(self, closure: str) -> tuple[float, float]:
        """(P_zz - P_yy)_theory / (P_zz - P_yy)_DSMC - 1 and its uncertainty
        (the two errors added in quadrature: an upper bound, they correlate)."""
        t = self.theory[closure]["P_zz"] - self.theory[closure]["P_yy"]
        d = self.dsmc["P_zz"] - self.dsmc["P_yy"]
        e = math.hypot(self.dsmc_error["P_zz"], self.dsmc_error["P_yy"])
        if d == 0:
            return math.nan, math.nan
        return t / d - 1, abs(t / d) * e / abs(d)


def _number(v) -> float:
    return math.nan if v is None or v == "" else float(v)


def points(rows: list[dict]) -> list[ValidityPoint]:
    """Pair every DSMC row with the theory rows of its mixture, in the DSMC
    rows' order. A quantity a method left empty is NaN."""
    key = lambda r: tuple(r[k] for k in _MIXTURE)  # noqa: E731
    theory: dict[tuple, dict[str, dict[str, float]]] = {}
    for r in rows:
        if r["method"].startswith("theory:"):
            theory.setdefault(key(r), {})[theory_name(r["method"])] = {q: _number(r.get(q)) for q in OBSERVABLES}
    dsmc = [r for r in rows if r["method"] == "dsmc"]
    family = lambda r: (f"mu={r['mass_ratio']:.3g}, delta={r['concentration_ratio']:.3g}, "  # noqa: E731
                        f"w={r['size_ratio']:.3g}")
    sizes: dict[str, int] = {}
    for r in dsmc:
        sizes[family(r)] = sizes.get(family(r), 0) + 1
    return [ValidityPoint({k: r[k] for k in _MIXTURE}, family(r), sizes[family(r)] > 1,
                          {q: _number(r.get(q)) for q in OBSERVABLES},
                          {q: _number(r.get(q + "_err")) for q in OBSERVABLES}, theory.get(key(r), {}))
            for r in dsmc]


def _closures(pts: list[ValidityPoint]) -> list[str]:
    """The theories present, in the registry's order (sonine first)."""
    from .. import methods
    order = methods.names(kind="theory")
    present = list(dict.fromkeys(c for p in pts for c in p.theory))
    return sorted(present, key=lambda c: (order.index(c) if c in order else len(order), present.index(c)))


def summary(pts: list[ValidityPoint], alpha_min: float = ALPHA_MIN) -> dict[str, dict[str, float]]:
    """Per closure, the largest |relative error| over the points with
    alpha_12 >= alpha_min in families sampled in alpha (the one-point
    families, the tracer limit, apart), and N2: the largest
    |(P_zz - P_yy)_theory / (P_zz - P_yy)_DSMC - 1|. NaN (a point without a
    state) counts as a miss: the maximum is then NaN."""
    out = {}
    sel = [p for p in pts if p.mixture["alpha_12"] >= alpha_min and p.sampled_in_alpha]
    for c in _closures(pts):
        def worst(values):
            values = list(values)
            return math.nan if any(math.isnan(v) for v in values) else max(values, default=math.nan)
        row = {q: worst(abs(p.relative_error(c, q)[0]) for p in sel) for q in OBSERVABLES}
        row["N2"] = worst(abs(p.normal_stress_ratio(c)[0]) for p in sel)
        out[c] = row
    return out


def summary_dict(pts: list[ValidityPoint]) -> dict:
    """NAME-summary.json: the summary, the targets, and every point's relative errors."""
    closures = _closures(pts)
    return {"alpha_min": ALPHA_MIN, "summary": summary(pts), "targets": TARGETS,
            "points": [{"family": p.family, **p.mixture,
                        "relative_error": {c: {q: p.relative_error(c, q)[0] for q in OBSERVABLES} for c in closures},
                        "relative_error_uncertainty": {c: {q: p.relative_error(c, q)[1] for q in OBSERVABLES}
                                                       for c in closures},
                        "N2": {c: p.normal_stress_ratio(c)[0] for c in closures}} for p in pts]}


def draw(result) -> bytes:
    """Relative error against DSMC, one panel per quantity (rows) and closure
    (columns), one marker per family, DSMC's uncertainty as error bars and
    the targets as a grey band."""
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    pts = points(result.rows)
    closures = _closures(pts)
    families = list(dict.fromkeys(p.family for p in pts))
    markers = "osD^v<>ph*"
    labels = {"gamma": r"$\gamma$", "T_star": r"$T^*$", "P_xy": r"$-P_{xy}^*$", "P_yy": r"$P_{yy}^*$",
              "P_zz": r"$P_{zz}^*$"}
    fig, axes = plt.subplots(len(OBSERVABLES), len(closures), figsize=(3.4 * len(closures) + 0.4, 11),
                             sharex=True, sharey="row", squeeze=False)
    for col, c in enumerate(closures):
        for row, q in enumerate(OBSERVABLES):
            ax = axes[row, col]
            target = TARGETS[q]
            if target:
                ax.axhspan(-100 * target, 100 * target, color="0.9", zorder=0)
            ax.axhline(0, color="0.5", lw=0.6)
            for k, f in enumerate(families):
                sel = [p for p in pts if p.family == f]
                x = [p.mixture["alpha_12"] + 0.004 * (k - len(families) / 2) for p in sel]   # apart, not on top
                y = [100 * p.relative_error(c, q)[0] for p in sel]
                e = [100 * p.relative_error(c, q)[1] for p in sel]
                label = "$" + f.replace("mu", r"\mu").replace("delta", r"\delta").replace(", ", r",\ ") + "$"
                ax.errorbar(x, y, yerr=e, fmt=markers[k % len(markers)] + ("-" if len(sel) > 1 else ""), ms=4,
                            lw=0.7, color="k", mfc="white", capsize=0, label=label if (row, col) == (0, 0) else None)
            ax.grid(True, lw=0.3)
            if col == 0:
                ax.set_ylabel(labels[q] + r" theory/DSMC $-1$ (%)")
            if row == 0:
                ax.set_title(c)
            if row == len(OBSERVABLES) - 1:
                ax.set_xlabel(r"$\alpha$")
    fig.legend(loc="lower center", ncol=3, fontsize=8, frameon=False)
    fig.tight_layout(rect=(0, 0.07, 1, 1))
    spec = result.scene.output.figure
    out = figure_bytes(fig, spec.format)
    plt.close(fig)
    return out
