"""Figures of a scene's results, drawn the way the paper draws them:
black lines (solid, dashed, dotted per curve) for the theory, open symbols
(circles, squares, triangles) for DSMC with their error bars beneath them,
uncapped (and a note where every bar is smaller than its symbol), mathtext
labels, the fixed parameters written on the figure, four panels as a 2 x 2
grid labelled (a)-(d). matplotlib is imported here only, with Agg."""

from __future__ import annotations

import io
from fractions import Fraction

import numpy as np

__all__ = ["draw", "LABELS"]

LABELS = {
    "alpha": r"$\alpha$", "alpha_11": r"$\alpha_{11}$", "alpha_22": r"$\alpha_{22}$", "alpha_12": r"$\alpha_{12}$",
    "dissipation_inverse": r"$(1-\alpha^2)^{-1}$", "mass_ratio": r"$\mu = m_1/m_2$",
    "concentration_ratio": r"$\delta = n_1/n_2$", "size_ratio": r"$w = \sigma_{11}/\sigma_{22}$",
    "time": r"$t\ [\lambda_{11}/V_{01}(0)]$", "gamma": r"$\gamma = T_1/T_2$", "T_star": r"$T^*$", "a_star": r"$a^*$",
    "P_xy": r"$-P_{xy}^*$", "P_xx": r"$P_{xx}^*$", "P_yy": r"$P_{yy}^*$", "P_zz": r"$P_{zz}^*$",
    "P_xz": r"$P_{xz}^*$", "P_yz": r"$P_{yz}^*$", "zeta_star": r"$\zeta^*$", "zeta_1": r"$\zeta_1^*$",
    "zeta_2": r"$\zeta_2^*$",
}
_SYMBOL = {"mass_ratio": r"\mu", "concentration_ratio": r"\delta", "size_ratio": "w", "alpha_11": r"\alpha_{11}",
           "alpha_22": r"\alpha_{22}", "alpha_12": r"\alpha_{12}", "alpha": r"\alpha",
           "initial_temperature": r"T(0)/T_s"}
_LINES = ["-", "--", ":", "-."]
_MARKERS = ["o", "s", "^", "D"]


def _nice(v: float) -> str:
    f = Fraction(v).limit_denominator(12)
    if abs(float(f) - v) < 1e-9 * max(1, abs(v)) and f.denominator != 1:
        return f"{f.numerator}/{f.denominator}"
    return f"{v:g}"


def _label(q: str) -> str:
    if q.startswith("species."):
        base = q.split(".", 1)[1]
        return LABELS.get(base, base).replace("^*", "^*_{i}") if base in LABELS else f"${base}_i$"
    return LABELS.get(q, q)


def _sign(q: str) -> float:
    return -1.0 if q.endswith("P_xy") else 1.0


def _mixture_keys(rows) -> tuple[list[str], dict]:
    keys = ["mass_ratio", "concentration_ratio", "size_ratio", "alpha_11", "alpha_22", "alpha_12"]
    varying = [k for k in keys if len({r[k] for r in rows}) > 1]
    fixed = {k: rows[0][k] for k in keys if k not in varying}
    return varying, fixed


def _fixed_text(fixed: dict, skip=()) -> str:
    parts = []
    a = {fixed.get(k) for k in ("alpha_11", "alpha_22", "alpha_12")}
    for k, v in fixed.items():
        if k in skip or (k.startswith("alpha_") and len(a) == 1 and None not in a):
            continue
        parts.append(f"${_SYMBOL[k]} = {_nice(v)}$")
    if len(a) == 1 and None not in a and not any(k.startswith("alpha") for k in skip):
        (only,) = a                           # one common alpha (checked above)
        assert only is not None
        parts.append(rf"$\alpha = {_nice(only)}$")
    return ", ".join(parts)


def draw(result) -> bytes:
    """The scene's figure as bytes of its format (PNG, PDF or SVG)."""
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    scene = result.scene
    spec = scene.output.figure
    assert spec is not None, "a scene without [output.figure] draws nothing"
    panels = spec.panels
    n = len(panels)
    shape = (2, 2) if n == 4 else (1, n)
    fig, axes = plt.subplots(*shape, figsize=(3.4 * shape[1] + 0.4, 2.9 * shape[0] + 0.5), squeeze=False)
    axes = axes.ravel()
    dsmc_errors: dict[int, tuple] = {}     # per axes: the DSMC error bars' full heights
    x = spec.x
    rows = result.rows
    if x == "time":
        _draw_time(result, axes[0], panels[0])
        varying, fixed = _mixture_keys(rows) if rows else ([], {})
    else:
        varying, fixed = _mixture_keys(rows)
        xkey = "alpha_12" if x in ("alpha", "dissipation_inverse") else x
        curve_keys = [k for k in varying if k != xkey and not (x in ("alpha", "dissipation_inverse")
                                                                 and k.startswith("alpha"))]
        curves = sorted({tuple(r[k] for k in curve_keys) for r in rows}, key=lambda c: [-v for v in c])
        for ax, panel in zip(axes, panels):
            q = panel.y
            col = q.replace("species.", "species1.") if q.startswith("species.") else q
            for ci, c in enumerate(curves):
                ls, mk = _LINES[ci % 4], _MARKERS[ci % 4]
                tag = ", ".join(f"${_SYMBOL[k]} = {_nice(v)}$" for k, v in zip(curve_keys, c))
                methods = sorted({r["method"] for r in rows},
                                 key=lambda m: (m == "dsmc", m != "theory:two-temperature", m))
                for method in methods:
                    pts = [r for r in rows if r["method"] == method and tuple(r[k] for k in curve_keys) == c
                           and r.get(col) is not None]
                    if not pts:
                        continue
                    pts.sort(key=lambda r: r[xkey])
                    xs = np.array([r[xkey] for r in pts])
                    if x == "dissipation_inverse":
                        xs = 1 / (1 - xs**2)
                    ys = _sign(q) * np.array([r[col] for r in pts])
                    if method == "dsmc":
                        err = np.array([r.get(col + "_err") or 0.0 for r in pts])
                        ax.plot(xs, ys, mk, ms=4.5, mfc="white", mec="k", zorder=3,
                                label=f"DSMC, {tag}" if tag else "DSMC")
                        # error bars under the open symbols and without caps (caps over an
                        # open marker read as another symbol); smaller ones are said below
                        ax.errorbar(xs, ys, yerr=err, fmt="none", ecolor="k", capsize=0, elinewidth=0.8, zorder=2)
                        dsmc_errors.setdefault(id(ax), (ax, []))[1].extend(2 * err)
                    else:
                        # one curve: the single-temperature theory dashed beside the solid
                        # two-temperature one (greyscale-safe); several: a line style per curve
                        single = dict(ls="--" if len(curves) == 1 else ls, lw=1.0, color="k" if len(curves) == 1
                                      else "0.45")
                        style = {"theory:two-temperature": dict(ls=ls, lw=1.2),
                                 "theory:single-temperature": single,
                                 "theory:quadratic": dict(ls=":", lw=1.2, color="0.35"),
                                 "theory:quadratic-a2": dict(ls="-.", lw=1.2, color="0.2"),
                                 }.get(method, dict(ls=ls, lw=0.8, color="0.6"))
                        both = "theory:single-temperature" in methods
                        name = {"theory:two-temperature": "two-temperature theory" if both else "theory",
                                "theory:single-temperature": "single-temperature theory",
                                "theory:quadratic": "quadratic closure",
                                "theory:quadratic-a2": "quadratic-a2 closure"}.get(method, method)
                        ax.plot(xs, ys, color=style.pop("color", "k"), label=f"{name}, {tag}" if tag else name, **style)
            ax.set_xlabel(LABELS.get(x, x))
            ax.set_ylabel(_label(q))
            if spec.log_x:
                ax.set_xscale("log")
            if panel.log_y:
                ax.set_yscale("log")
            ax.margins(x=0.04, y=0.08)
    for ax, bars in dsmc_errors.values():
        # a symbol is 4.5 pt tall; an axis about 200 pt: bars below that are hidden by the symbols
        lo, hi = ax.get_ylim()
        span = (np.log10(hi) - np.log10(lo)) if ax.get_yscale() == "log" else (hi - lo)
        tallest = max(bars) if bars else 0.0
        if ax.get_yscale() != "log" and span > 0 and tallest / span < 4.5 * fig.dpi / (72 * ax.bbox.height):
            ax.text(0.98, 0.02, "DSMC error bars smaller than the symbols", transform=ax.transAxes,
                    ha="right", va="bottom", fontsize=6.5, color="0.3")
    if n > 1:
        for ax, letter in zip(axes, "abcd"):
            ax.set_title(f"({letter})", loc="left", fontsize=9)
    axes[0].legend(fontsize=7, frameon=False, loc="best")
    skip = set(varying) | ({"alpha_11", "alpha_22", "alpha_12"} if x in ("alpha", "dissipation_inverse") else set())
    text = _fixed_text(fixed, skip) if x != "time" else _fixed_text(fixed)
    # The title: the figure's own, or the description up to its colon ("Fig. 4").
    title = spec.title or scene.description.split(":")[0]
    fig.suptitle(f"{title}: {text}" if text and title else (title or text), fontsize=9)
    fig.tight_layout()
    buf = io.BytesIO()
    fig.savefig(buf, format=spec.format, dpi=300)
    plt.close(fig)
    return buf.getvalue()


def _draw_time(result, ax, panel):
    q = panel.y
    for k, ts in enumerate(result.time_series):
        ax.plot(ts["time_paper_units"], _sign(q) * np.asarray(ts[q]), ls=_LINES[k % 4], color="k", lw=1,
                label=rf"DSMC, $T(0) = {_nice(ts['initial_temperature'])}\,T_s$")
    theory_rows = [r for r in result.rows if r["method"] == "theory:two-temperature" and r.get(q) is not None]
    if theory_rows:
        ax.axhline(_sign(q) * theory_rows[0][q], color="0.4", ls=":", lw=1, label="first-Sonine theory")
    if result.time_series:   # the three initial conditions over the same time span
        ax.set_xlim(0, min(ts["time_paper_units"][-1] for ts in result.time_series))
    ax.set_xlabel(LABELS["time"])
    ax.set_ylabel(_label(q))
    if panel.log_y:
        ax.set_yscale("log")
