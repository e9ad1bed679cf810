"""The validity map of a scene (output.figure.kind = "validity"; the built-in
scene `validity`, `granf validity`): each theory row's relative error
against the DSMC row of the same mixture, with the DSMC uncertainty, drawn one
panel per theory and quantity, and the summary the README's table of
accuracy per closure is taken from (NAME-summary.json)."""

from __future__ import annotations

import math
from dataclasses import dataclass

from ..figure_bytes import figure_bytes

__all__ = ["OBSERVABLES", "TARGETS", "ALPHA_MIN", "ValidityPoint", "points", "summary", "summary_dict", "draw",
           "draw_rows", "figure_rows", "FAMILY_QUANTITIES", "TRACER_SHARE"]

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


# Each theory in greyscale: marker, marker fill, line style (the best closure black and solid).
_STYLE = {"sonine": ("o", "white", ":"), "single-temperature": ("x", "black", (0, (1, 3))),
          "quadratic": ("s", "white", "--"), "quadratic-a2": ("^", "0.55", "-."),
          "quadratic-a2-strict": ("v", "white", (0, (5, 2, 1, 2))), "scale-mixture-a2": ("D", "black", "-")}
_LABELS = {"gamma": r"$\gamma$", "T_star": r"$T^*$", "P_xy": r"$-P_{xy}^*$", "P_yy": r"$P_{yy}^*$",
           "P_zz": r"$P_{zz}^*$"}
#: A point of the tracer limit: one species under this share of the particles.
TRACER_SHARE = 0.05


def _tracer(p: ValidityPoint) -> bool:
    """One species under TRACER_SHARE of the particles, or a point the map
    samples at one alpha only (the built-in map's tracer limit)."""
    d = p.mixture["concentration_ratio"]
    return min(d, 1 / d) / (1 + min(d, 1 / d)) < TRACER_SHARE or not p.sampled_in_alpha


def _model_bound(p: ValidityPoint, closure: str, q: str) -> float:
    """The closure's calibrated model error (relative) at this point, NaN where it has no state."""
    from .. import methods
    from ..errors import InputError
    from ..mixture import Mixture
    try:
        st = methods.solve(Mixture(*(p.mixture[k] for k in _MIXTURE)), closure, "shear")
    except InputError:
        return math.nan
    e = st.errors.get(q)
    return e.value / abs(st.values[q]) if e is not None else math.nan


def draw(result) -> bytes:
    """The validity map: one panel per quantity, |theory/DSMC - 1| (log
    scale) against alpha_min for every theory (marker and line style, the
    line through the median at each alpha), the best closure's calibrated
    model error shaded (its median bound at each alpha), and the tracer
    points (see _tracer) in a panel of their own."""
    return draw_rows(result.rows, result.scene.output.figure.format)


def draw_rows(rows, fmt: str = "svg") -> bytes:
    import matplotlib.pyplot as plt
    fig = figure_rows(rows)
    out = figure_bytes(fig, fmt)
    plt.close(fig)
    return out


def _alpha_min(p: ValidityPoint) -> float:
    return min(p.mixture[k] for k in _MIXTURE[3:])


# The families' marks (the best closure's panels): a marker and a line style each, in black;
# the line style steps on each time the markers start again, so 48 families have pairs of their own.
_FAMILY_MARKERS = ("o", "s", "^", "D", "v", "p", "h", "<", ">", "*", "X", "P")
_FAMILY_LINES = ("-", "--", ":", "-.")
FAMILY_QUANTITIES = ("gamma", "T_star", "P_zz")


def _families(axes_row, main: list[ValidityPoint], best: str, floor: float) -> None:
    """The best closure's |theory/DSMC - 1| against alpha along each family
    of the map (the mixtures that differ only in alpha), one marker and one
    line style per family, so that families are told apart in greyscale."""
    fams = sorted({p.family for p in main if p.sampled_in_alpha})
    for ax, q in zip(axes_row, FAMILY_QUANTITIES):
        ax.set_gid(f"families:{q}")
        for i, fam in enumerate(fams):
            sel = sorted((p for p in main if p.family == fam and math.isfinite(p.relative_error(best, q)[0])),
                         key=_alpha_min)
            if not sel:
                continue
            ax.plot([_alpha_min(p) for p in sel], [max(100 * abs(p.relative_error(best, q)[0]), floor) for p in sel],
                    color="k", lw=0.8, ls=_FAMILY_LINES[(i + i // len(_FAMILY_MARKERS)) % len(_FAMILY_LINES)],
                    marker=_FAMILY_MARKERS[i % len(_FAMILY_MARKERS)], ms=4, mfc="white", mec="k", label=fam)


def figure_rows(rows):
    """The validity map's figure (a matplotlib Figure; the caller closes it)."""
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    from ..accuracy.model_error import BEST
    pts = points(rows)
    closures = _closures(pts)
    main = [p for p in pts if not _tracer(p)]
    tracer = [p for p in pts if _tracer(p)]
    panels = [(q, main) for q in OBSERVABLES] + [("gamma", tracer)]
    by_family = BEST in closures        # a third row: the best closure along each family
    fig, axes = plt.subplots(3 if by_family else 2, 3, figsize=(11, 11.4 if by_family else 7.2), sharex=True,
                             squeeze=False)
    floor = 1e-3         # percent: the axis' bottom, below DSMC's resolution
    for ax, (q, sel), letter in zip(axes.flat, panels, "abcdef"):
        alphas = sorted({min(p.mixture[k] for k in _MIXTURE[3:]) for p in sel})
        if BEST in closures and sel:
            bound = []
            for a in alphas:
                at = [_model_bound(p, BEST, q) for p in sel if min(p.mixture[k] for k in _MIXTURE[3:]) == a]
                at = [b for b in at if math.isfinite(b)]
                bound.append(100 * sorted(at)[len(at) // 2] if at else math.nan)
            ax.fill_between(alphas, floor, bound, color="0.88", lw=0, zorder=0,
                            label=f"{BEST}: calibrated model error (median bound at each alpha)")
        for c in closures:
            marker, fill, line = _STYLE.get(c, ("P", "0.3", "-"))
            xs, ys = [], []
            for p in sel:
                r = p.relative_error(c, q)[0]
                if math.isfinite(r):
                    xs.append(min(p.mixture[k] for k in _MIXTURE[3:]))
                    ys.append(max(100 * abs(r), floor))
            if not xs:
                continue
            ax.plot(xs, ys, marker, ms=3.5, mfc=fill, mec="k", mew=0.6, ls="none", alpha=0.75, zorder=2)
            med = []
            for a in alphas:
                at = sorted(y for x, y in zip(xs, ys) if x == a)
                med.append(at[len(at) // 2] if at else math.nan)
            ax.plot(alphas, med, color="k", ls=line, lw=1.1, marker=marker, ms=5, mfc=fill, mec="k", zorder=3,
                    label=c)
        ax.set_yscale("log")
        ax.set_ylim(floor, 300)
        ax.grid(True, which="major", lw=0.3, color="0.8")
        title = _LABELS[q] + (" (tracer points)" if sel is tracer else "")
        ax.text(0.03, 0.95, f"({letter}) {title}", transform=ax.transAxes, va="top", fontsize=9)
        ax.set_ylabel(r"|theory/DSMC $-1$| (%)")
        ax.set_xlabel(r"$\alpha_{\min}$")
    handles: dict = {}
    for ax in axes.flat[:6]:
        for h, label in zip(*ax.get_legend_handles_labels()):
            handles.setdefault(label, h)
    if by_family:
        _families(axes[2], main, BEST, floor)
        for ax, q, letter in zip(axes[2], FAMILY_QUANTITIES, "ghi"):
            ax.set_yscale("log")
            ax.set_ylim(floor, 300)
            ax.grid(True, which="major", lw=0.3, color="0.8")
            ax.text(0.03, 0.95, f"({letter}) {_LABELS[q]}: {BEST} by family", transform=ax.transAxes, va="top",
                    fontsize=9)
            ax.set_ylabel(r"|theory/DSMC $-1$| (%)")
            ax.set_xlabel(r"$\alpha_{\min}$")
    families: dict = {}
    for h, label in zip(*(axes[2][0].get_legend_handles_labels() if by_family else ([], []))):
        families.setdefault(label, h)
    top = fig.legend(list(handles.values()), list(handles), loc="lower center", ncol=4, fontsize=8, frameon=False,
                     bbox_to_anchor=(0.5, 0.075 if families else 0.0))
    fig.add_artist(top)
    if families:
        fig.legend(list(families.values()), list(families), loc="lower center", ncol=4, fontsize=6.5,
                   frameon=False, title="(g)-(i): the families (mixtures that differ only in alpha)", title_fontsize=7)
    fig.tight_layout(rect=(0, 0.14 if families else 0.08, 1, 1))
    return fig


def main(argv=None) -> int:
    """python -m granf.scenes.validity NAME.json FIGURE: redraw a validity
    scene's figure from its committed JSON (no DSMC is run)."""
    import json
    import sys

    from ..atomic import atomic_open
    args = list(argv if argv is not None else sys.argv[1:])
    if len(args) != 2:
        print("usage: python -m granf.scenes.validity NAME.json FIGURE.svg", file=sys.stderr)
        return 2
    with open(args[0], encoding="utf-8") as fh:
        rows = json.load(fh)["rows"]
    data = draw_rows(rows, args[1].rsplit(".", 1)[-1])
    with atomic_open(args[1], "wb") as fh:
        fh.write(data)
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
