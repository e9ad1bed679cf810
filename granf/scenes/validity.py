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
#: Each flow's compared quantities; the fourth cumulants are compared absolutely (a2 passes through zero).
OBSERVABLES_OF = {"shear": OBSERVABLES, "cooling": ("gamma", "zeta_star", "species1.a2", "species2.a2")}
ABSOLUTE = ("species1.a2", "species2.a2")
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

    def error(self, closure: str, q: str) -> tuple[float, float]:
        """The compared error: theory/DSMC - 1, or theory - DSMC for an
        ABSOLUTE quantity, with its uncertainty (the DSMC's)."""
        if q in ABSOLUTE:
            return self.theory[closure][q] - self.dsmc[q], self.dsmc_error[q]
        return self.relative_error(closure, q)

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


def points(rows: list[dict], flow: str = "shear") -> list[ValidityPoint]:
    """Pair every DSMC row with the theory rows of its mixture, in the DSMC
    rows' order, on the flow's OBSERVABLES_OF. A quantity a method left
    empty is NaN."""
    observables = OBSERVABLES_OF[flow]
    key = lambda r: tuple(r[k] for k in _MIXTURE)  # noqa: E731
    theory: dict[tuple, dict[str, dict[str, float]]] = {}
    for r in rows:
        if r["method"].startswith("theory:"):
            theory.setdefault(key(r), {})[theory_name(r["method"])] = {q: _number(r.get(q)) for q in observables}
    dsmc = [r for r in rows if r["method"] == "dsmc"]
    family = lambda r: (f"mu={r['mass_ratio']:.3g}, delta={r['concentration_ratio']:.3g}, "  # noqa: E731
                        f"w={r['size_ratio']:.3g}")
    sizes: dict[str, int] = {}
    for r in dsmc:
        sizes[family(r)] = sizes.get(family(r), 0) + 1
    return [ValidityPoint({k: r[k] for k in _MIXTURE}, family(r), sizes[family(r)] > 1,
                          {q: _number(r.get(q)) for q in observables},
                          {q: _number(r.get(q + "_err")) for q in observables}, theory.get(key(r), {}))
            for r in dsmc]


def _closures(pts: list[ValidityPoint]) -> list[str]:
    """The theories present, in the registry's order (sonine first)."""
    from .. import methods
    order = methods.names(kind="theory")
    present = list(dict.fromkeys(c for p in pts for c in p.theory))
    return sorted(present, key=lambda c: (order.index(c) if c in order else len(order), present.index(c)))


def summary(pts: list[ValidityPoint], alpha_min: float = ALPHA_MIN) -> dict[str, dict[str, float]]:
    """Per closure, the largest |error| (ValidityPoint.error) over the points
    with alpha_12 >= alpha_min in families sampled in alpha (the one-point
    families, the tracer limit, apart), and in shear N2: the largest
    |(P_zz - P_yy)_theory / (P_zz - P_yy)_DSMC - 1|. NaN (a point without a
    state) counts as a miss: the maximum is then NaN."""
    out = {}
    observables = tuple(pts[0].dsmc) if pts else OBSERVABLES
    sel = [p for p in pts if p.mixture["alpha_12"] >= alpha_min and p.sampled_in_alpha]
    for c in _closures(pts):
        def worst(values):
            values = list(values)
            return math.nan if any(math.isnan(v) for v in values) else max(values, default=math.nan)
        row = {q: worst(abs(p.error(c, q)[0]) for p in sel) for q in observables}
        if "P_zz" in observables:
            row["N2"] = worst(abs(p.normal_stress_ratio(c)[0]) for p in sel)
        out[c] = row
    return out


def summary_dict(pts: list[ValidityPoint]) -> dict:
    """NAME-summary.json: the summary, the targets, and every point's relative errors."""
    closures = _closures(pts)
    observables = tuple(pts[0].dsmc) if pts else OBSERVABLES
    if "T_star" not in observables:     # cooling: errors, relative or absolute (ABSOLUTE), no targets
        return {"alpha_min": ALPHA_MIN, "summary": summary(pts), "absolute": list(ABSOLUTE),
                "points": [{"family": p.family, **p.mixture,
                            "error": {c: {q: p.error(c, q)[0] for q in observables} for c in closures},
                            "error_uncertainty": {c: {q: p.error(c, q)[1] for q in observables} for c in closures}}
                           for p in pts]}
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


def _model_bound(p: ValidityPoint, closure: str, q: str, flow: str = "shear") -> float:
    """The closure's calibrated model error at this point (relative, or
    absolute for an ABSOLUTE quantity), NaN where it has no state or none."""
    from .. import methods
    from ..errors import InputError
    from ..mixture import Mixture
    try:
        st = methods.solve(Mixture(*(p.mixture[k] for k in _MIXTURE)), closure, flow)
    except InputError:
        return math.nan
    e = st.errors.get(q)
    if e is None:
        return math.nan
    return e.value if q in ABSOLUTE else e.value / abs(st.values[q])


def draw(result) -> bytes:
    """The validity map: one panel per quantity, |theory/DSMC - 1| (log
    scale) against alpha_min for every theory (marker and line style, the
    line through the median at each alpha), the best closure's calibrated
    model error shaded (its median bound at each alpha), and the tracer
    points (see _tracer) in a panel of their own."""
    return draw_rows(result.rows, result.scene.output.figure.format, result.scene.flow)


def draw_rows(rows, fmt: str = "svg", flow: str = "shear") -> bytes:
    import matplotlib.pyplot as plt
    fig = figure_rows(rows) if flow == "shear" else cooling_figure_rows(rows)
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


def _error_panel(ax, q: str, sel: list[ValidityPoint], closures: list[str], flow: str, floor: float) -> None:
    """One panel of a validity map: |error| of every theory at each point of
    `sel` against alpha_min (percent, or for an ABSOLUTE quantity in its own
    units), the median at each alpha, the best closure's calibrated bound shaded."""
    from ..accuracy.model_error import BEST
    scale = 1.0 if q in ABSOLUTE else 100.0
    alphas = sorted({_alpha_min(p) for p in sel})
    if BEST in closures and sel:
        bound = []
        for a in alphas:
            at = [_model_bound(p, BEST, q, flow) for p in sel if _alpha_min(p) == a]
            at = [b for b in at if math.isfinite(b)]
            bound.append(scale * sorted(at)[len(at) // 2] if at else math.nan)
        ax.fill_between(alphas, floor, bound, color="0.88", lw=0, zorder=0,
                        label=f"{BEST}: calibrated model error (median bound at each alpha)")
    for c in closures:
        marker, fill, line = _STYLE.get(c, ("P", "0.3", "-"))
        xs, ys = [], []
        for p in sel:
            r = p.error(c, q)[0]
            if math.isfinite(r):
                xs.append(_alpha_min(p))
                ys.append(max(scale * abs(r), floor))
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
    ax.set_ylim(floor, 300 if scale == 100.0 else 1.0)
    ax.grid(True, which="major", lw=0.3, color="0.8")
    ax.set_ylabel(r"|theory/DSMC $-1$| (%)" if scale == 100.0 else r"|theory $-$ DSMC|")
    ax.set_xlabel(r"$\alpha_{\min}$")


def van_noije_ernst_a2(alpha):
    """One species' fourth cumulant in the homogeneous cooling state to first
    Sonine order, three dimensions (van Noije and Ernst, Granular Matter 1
    (1998) 57): 16 (1 - alpha)(1 - 2 alpha^2) / (81 - 17 alpha + 30 alpha^2 (1 - alpha))."""
    return 16 * (1 - alpha) * (1 - 2 * alpha**2) / (81 - 17 * alpha + 30 * alpha**2 * (1 - alpha))


def one_species(pts: list[ValidityPoint]) -> list[ValidityPoint]:
    """The points of one species: equal masses, sizes, concentrations and alphas."""
    return sorted((p for p in pts if p.mixture["mass_ratio"] == 1 and p.mixture["size_ratio"] == 1
                   and p.mixture["concentration_ratio"] == 1 and len({p.mixture[k] for k in _MIXTURE[3:]}) == 1),
                  key=_alpha_min)


_COOLING_LABELS = {"gamma": r"$\gamma$", "zeta_star": r"$\zeta^*$", "species1.a2": r"$a_{2,1}$",
                   "species2.a2": r"$a_{2,2}$"}


def cooling_figure_rows(rows):
    """The cooling validity map (a matplotlib Figure; the caller closes it):
    (a)-(d) gamma, zeta* (percent) and each species' a2 (absolute) as in the
    shear map, (e) one species' a2 less van Noije and Ernst's against
    alpha, DSMC's with two standard errors and every closure's, (f) gamma
    at the tracer points."""
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    import numpy as np
    pts = points(rows, "cooling")
    closures = _closures(pts)
    main = [p for p in pts if not _tracer(p)]
    tracer = [p for p in pts if _tracer(p)]
    fig, axes = plt.subplots(2, 3, figsize=(11, 7.6), squeeze=False)
    panels = [("gamma", main), ("zeta_star", main), ("species1.a2", main), ("species2.a2", main)]
    for ax, (q, sel), letter in zip(list(axes.flat[:3]) + [axes.flat[3]], panels, "abcd"):
        _error_panel(ax, q, sel, closures, "cooling", 1e-3 if q not in ABSOLUTE else 1e-5)
        ax.text(0.03, 0.95, f"({letter}) {_COOLING_LABELS[q]}", transform=ax.transAxes, va="top", fontsize=9)
    _error_panel(axes.flat[5], "gamma", tracer, closures, "cooling", 1e-3)
    axes.flat[5].text(0.03, 0.95, r"(f) $\gamma$ (tracer points)", transform=axes.flat[5].transAxes, va="top",
                      fontsize=9)
    ax = axes.flat[4]
    one = one_species(pts)
    ax.axhline(0, color="0.45", lw=2.2, label="van Noije & Ernst (first Sonine), the zero of (e)")
    for c in closures:
        d = [(_alpha_min(p), p.theory[c]["species1.a2"] - van_noije_ernst_a2(_alpha_min(p))) for p in one]
        d = [(x, y) for x, y in d if math.isfinite(y)]
        if d:
            marker, fill, line = _STYLE.get(c, ("P", "0.3", "-"))
            ax.plot(*zip(*d), color="k", ls=line, lw=1.0, marker=marker, ms=4, mfc=fill, mec="k")
    if one:
        x = [_alpha_min(p) for p in one]
        y = [(p.dsmc["species1.a2"] + p.dsmc["species2.a2"]) / 2 - van_noije_ernst_a2(a) for p, a in zip(one, x)]
        e = [math.hypot(p.dsmc_error["species1.a2"], p.dsmc_error["species2.a2"]) / 2 for p in one]
        ax.errorbar(x, y, yerr=[2 * v for v in e], fmt="*", ms=8, mfc="white", mec="k", ecolor="k", capsize=2,
                    label="DSMC (both species; two standard errors)", zorder=4)
    ax.set_xlabel(r"$\alpha$")
    ax.set_ylabel(r"$a_2 - a_2^{\mathrm{vNE}}$")
    ax.grid(True, lw=0.3, color="0.8")
    ax.text(0.97, 0.05, "(e) one species: $a_2$ less\nvan Noije & Ernst's", transform=ax.transAxes, va="bottom",
            ha="right", fontsize=9)
    handles: dict = {}
    for a in axes.flat:
        for h, label in zip(*a.get_legend_handles_labels()):
            handles.setdefault(label, h)
    fig.legend(list(handles.values()), list(handles), loc="lower center", ncol=3, fontsize=8, frameon=False)
    fig.tight_layout(rect=(0, 0.1, 1, 1))
    return fig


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
    # the legends in bands below the panels, each as tall as its rows (inches)
    n_families = len({p.family for p in main if p.sampled_in_alpha}) if by_family else 0
    family_band = (math.ceil(n_families / 4) + 2) * 0.125 if n_families else 0.0
    top_band = math.ceil((len(closures) + 1) / 4) * 0.2 + 0.15
    height = (10.0 if by_family else 6.6) + family_band + top_band
    fig, axes = plt.subplots(3 if by_family else 2, 3, figsize=(11, height), sharex=True, squeeze=False)
    floor = 1e-3         # percent: the axis' bottom, below DSMC's resolution
    for ax, (q, sel), letter in zip(axes.flat, panels, "abcdef"):
        _error_panel(ax, q, sel, closures, "shear", floor)
        title = _LABELS[q] + (" (tracer points)" if sel is tracer else "")
        ax.text(0.03, 0.95, f"({letter}) {title}", transform=ax.transAxes, va="top", fontsize=9)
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
                     bbox_to_anchor=(0.5, family_band / height))
    fig.add_artist(top)
    if families:
        fig.legend(list(families.values()), list(families), loc="lower center", ncol=4, fontsize=6.5,
                   frameon=False, title="(g)-(i): the families (mixtures that differ only in alpha)", title_fontsize=7)
    fig.tight_layout(rect=(0, (family_band + top_band) / height, 1, 1))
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
        data = json.load(fh)
    data = draw_rows(data["rows"], args[1].rsplit(".", 1)[-1], data["flow"])
    with atomic_open(args[1], "wb") as fh:
        fh.write(data)
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
