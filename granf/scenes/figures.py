"""Figures of a scene's results, drawn the way the paper draws them:
black lines (solid, dashed, dotted per curve) for the theory, open symbols
(circles, squares, triangles) for DSMC with their error bars beneath them,
uncapped (and a note where every bar is smaller than its symbol), mathtext
labels, the fixed parameters written on the figure, four panels as a 2 x 2
grid labelled (a)-(d). matplotlib is imported here only, with Agg."""

from __future__ import annotations

from fractions import Fraction

import numpy as np

from ..figure_bytes import figure_bytes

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


_THEORY_STYLE = {   # (colour, width, residual marker fill): the curve's own line style, greyscale-safe
    "theory:two-temperature": ("k", 1.2, "white"),
    "theory:quadratic": ("0.62", 1.0, "0.62"),
    "theory:quadratic-a2": ("0.3", 1.8, "k"),
    "theory:quadratic-a2-strict": ("0.45", 2.4, "0.45"),
    "theory:scale-mixture-a2": ("0.15", 1.4, "0.8"),
}
_THEORY_NAME = {"theory:single-temperature": "single-temperature theory", "theory:quadratic": "quadratic closure",
                "theory:quadratic-a2": "quadratic-a2 closure",
                "theory:quadratic-a2-strict": "quadratic-a2-strict closure",
                "theory:scale-mixture-a2": "scale-mixture-a2 closure"}
_MARK_SYMBOLS = ["x", "+", "1", "2"]
_OFFSET = 0.006      # DSMC symbols of several curves spread by this share of the x range, so none hides another


def _layout(plt, n: int, residuals: bool):
    """Main axes (and a residual axes under each when residuals), 1 x n or 2 x 2."""
    shape = (2, 2) if n == 4 else (1, n)
    height = (3.0 + (1.1 if residuals else 0)) * shape[0] + 0.9
    fig = plt.figure(figsize=(3.4 * shape[1] + 0.4, height))
    outer = fig.add_gridspec(shape[0], shape[1], hspace=0.32, wspace=0.3)
    main, res = [], []
    for k in range(n):
        r, c = divmod(k, shape[1])
        if residuals:
            inner = outer[r, c].subgridspec(2, 1, height_ratios=[3, 1], hspace=0.06)
            ax = fig.add_subplot(inner[0])
            res.append(fig.add_subplot(inner[1], sharex=ax))
        else:
            ax = fig.add_subplot(outer[r, c])
            res.append(None)
        main.append(ax)
    return fig, main, res


def _curve_order(scene, curve_keys, curves):
    """The curves in the order the scene lists the swept values (the paper's
    order: its captions give styles in it), unlisted values last."""
    listed = scene.mixture.values
    def rank(c):
        out = []
        for k, v in zip(curve_keys, c):
            vals = list(listed.get(k, ()))
            out.append(vals.index(v) if v in vals else len(vals))
        return out
    return sorted(curves, key=rank)


def draw(result) -> bytes:
    """The scene's figure as bytes of its format (PNG, PDF or SVG). Where a
    panel has DSMC points and a theory, a residual panel under it shows
    DSMC/theory - 1 for every theory drawn, with the DSMC error bars."""
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    scene = result.scene
    spec = scene.output.figure
    assert spec is not None, "a scene without [output.figure] draws nothing"
    if spec.kind == "validity":
        from .validity import draw as draw_validity
        return draw_validity(result)
    panels = spec.panels
    n = len(panels)
    x = spec.x
    rows = result.rows
    methods_all = {r["method"] for r in rows}
    residuals = x != "time" and "dsmc" in methods_all and any(m.startswith("theory:") for m in methods_all)
    fig, axes, res_axes = _layout(plt, n, residuals)
    dsmc_errors: dict[int, tuple] = {}     # per axes: the DSMC error bars' full heights
    offset_note = False
    legend_parts: tuple[list, dict, list] = ([], {}, [])
    mark_handles: list[tuple[str, str]] = []
    if x == "time":
        _draw_time(result, axes[0], panels[0])
        varying, fixed = _mixture_keys(rows) if rows else ([], {})
    else:
        varying, fixed = _mixture_keys(rows)
        xkey = "alpha_12" if x in ("alpha", "dissipation_inverse") else x
        curve_keys = [k for k in varying if k != xkey and not (x in ("alpha", "dissipation_inverse")
                                                                 and k.startswith("alpha"))]
        curves = _curve_order(scene, curve_keys, {tuple(r[k] for k in curve_keys) for r in rows})
        methods = sorted(methods_all, key=lambda m: (m == "dsmc", m != "theory:two-temperature", m))
        theories = [m for m in methods if m.startswith("theory:")]
        to_x = (lambda a: 1 / (1 - a**2)) if x == "dissipation_inverse" else (lambda a: a)  # noqa: E731
        for ax, rax, panel in zip(axes, res_axes, panels):
            q = panel.y
            curve_handles: list[tuple] = []
            theory_handles: dict[str, dict] = {}
            col = q.replace("species.", "species1.") if q.startswith("species.") else q
            dsmc_x = [to_x(r[xkey]) for r in rows if r["method"] == "dsmc" and r.get(col) is not None]
            spread = (max(dsmc_x) - min(dsmc_x)) * _OFFSET if len(dsmc_x) > 1 and len(curves) > 1 else 0.0
            offset_note |= spread > 0
            for ci, c in enumerate(curves):
                ls, mk = (spec.styles[ci][:-1], spec.styles[ci][-1]) if ci < len(spec.styles) else \
                    (_LINES[ci % 4], _MARKERS[ci % 4])
                tag = ", ".join(f"${_SYMBOL[k]} = {_nice(v)}$" for k, v in zip(curve_keys, c))
                shift = (ci - (len(curves) - 1) / 2) * spread
                line_of: dict[str, tuple] = {}
                for method in methods:
                    pts = sorted((r for r in rows if r["method"] == method and r.get(col) is not None
                                  and tuple(r[k] for k in curve_keys) == c), key=lambda r: r[xkey])
                    if not pts:
                        continue
                    raw = np.array([r[xkey] for r in pts])
                    xs = to_x(raw)
                    ys = _sign(q) * np.array([r[col] for r in pts])
                    if method == "dsmc":
                        err = np.array([r.get(col + "_err") or 0.0 for r in pts])
                        ax.plot(xs + shift, ys, mk, ms=4.5, mfc="white", mec="k", zorder=3)
                        # error bars under the open symbols and without caps (caps over an
                        # open marker read as another symbol); smaller ones are said below
                        ax.errorbar(xs + shift, ys, yerr=err, fmt="none", ecolor="k", capsize=0, elinewidth=0.8,
                                    zorder=2)
                        dsmc_errors.setdefault(id(ax), (ax, []))[1].extend(2 * err)
                        if rax is not None:
                            _residuals(rax, raw, xs + shift, ys, err, line_of, mk)
                        continue
                    # each curve its line style (the paper's); each theory a grey and a width.
                    # One curve: the single-temperature theory dashed beside the solid
                    # two-temperature one
                    if method == "theory:single-temperature":
                        style = dict(ls="--" if len(curves) == 1 else ls, lw=1.0,
                                     color="k" if len(curves) == 1 else "0.45")
                    elif method in _THEORY_STYLE:
                        t_col, t_lw, _ = _THEORY_STYLE[method]
                        style = dict(ls=ls, lw=t_lw, color=t_col)
                    else:
                        style = dict(ls=ls, lw=0.8, color="0.6")
                    ax.plot(xs, ys, **style)
                    line_of[method] = (raw, ys)
                    theory_handles.setdefault(method, style)
                curve_handles.append((ls, mk, tag))
            labels = list(dict.fromkeys(m.label for m in panel.marks))
            for mark in panel.marks:      # printed values (the paper's text): crosses, one kind per label
                k = labels.index(mark.label)
                ax.plot(to_x(mark.x), _sign(q) * mark.value, _MARK_SYMBOLS[k % len(_MARK_SYMBOLS)], color="k",
                        ms=7, mew=1.2, zorder=4)
                if not any(h[1] == mark.label for h in mark_handles):
                    mark_handles.append((_MARK_SYMBOLS[k % len(_MARK_SYMBOLS)], mark.label))
            ax.set_ylabel(_label(q))
            if spec.log_x:
                ax.set_xscale("log")
            if panel.log_y:
                ax.set_yscale("log")
            ax.margins(x=0.04, y=0.08)
            if rax is not None:
                rax.axhline(0, color="0.5", lw=0.6)
                rax.set_ylabel(r"DSMC/th. $-1$ (%)", fontsize=7)
                rax.tick_params(labelsize=7)
                rax.set_xlabel(LABELS.get(x, x))
                ax.tick_params(labelbottom=False)
            else:
                ax.set_xlabel(LABELS.get(x, x))
            if ax is axes[0]:
                legend_parts = (curve_handles, theory_handles, theories)
    for ax, bars in dsmc_errors.values():
        # a symbol is 4.5 pt tall; an axis about 200 pt: bars below that are hidden by the symbols
        lo, hi = ax.get_ylim()
        span = (np.log10(hi) - np.log10(lo)) if ax.get_yscale() == "log" else (hi - lo)
        tallest = max(bars) if bars else 0.0
        if ax.get_yscale() != "log" and span > 0 and tallest / span < 4.5 * fig.dpi / (72 * ax.bbox.height):
            ax.text(0.98, 0.02, "DSMC error bars smaller than the symbols (see below)" if residuals else
                    "DSMC error bars smaller than the symbols", transform=ax.transAxes,
                    ha="right", va="bottom", fontsize=6.5, color="0.3")
    if offset_note:   # under the title, clear of every panel and of the panel letters (the top margin)
        fig.text(0.5, 1 - 0.42 / fig.get_size_inches()[1],
                 f"DSMC symbols of the curves offset by up to {100 * _OFFSET:g}% of the x range",
                 ha="center", va="top", fontsize=6, color="0.3")
    if n > 1:
        for ax, letter in zip(axes, "abcd"):
            ax.set_title(f"({letter})", loc="left", fontsize=9)
    if x == "time":
        axes[0].legend(fontsize=7, frameon=False, loc="best")
    else:
        _legends(plt, fig, axes, *legend_parts, residuals, "theory:single-temperature" in methods_all, mark_handles)
    skip = set(varying) | ({"alpha_11", "alpha_22", "alpha_12"} if x in ("alpha", "dissipation_inverse") else set())
    text = _fixed_text(fixed, skip) if x != "time" else _fixed_text(fixed)
    # The title: the figure's own, or the description up to its colon ("Fig. 4").
    title = spec.title or scene.description.split(":")[0]
    fig.suptitle(f"{title}: {text}" if text and title else (title or text), fontsize=9)
    w, h = fig.get_size_inches()      # margins in inches: the labels fit whatever the panel count
    fig.subplots_adjust(left=0.8 / w, right=1 - 0.15 / w, top=1 - (0.78 if offset_note else 0.45) / h,
                        bottom=(1.05 if residuals and len(axes) == 1 else 0.85 if residuals else 0.55) / h)
    out = figure_bytes(fig, spec.format)
    plt.close(fig)
    return out


def _name(method: str, both: bool) -> str:
    if method == "theory:two-temperature":
        return ("two-temperature theory" if both else "first-Sonine theory")
    return _THEORY_NAME.get(method, method)


_SHORT = {"theory:two-temperature": "first Sonine", "theory:single-temperature": "single-temperature",
          "theory:quadratic": "quadratic", "theory:quadratic-a2": "quadratic-a2",
          "theory:quadratic-a2-strict": "quadratic-a2-strict", "theory:scale-mixture-a2": "scale-mixture-a2"}


def _legends(plt, fig, axes, curve_handles, theory_handles, theories, residuals: bool, both: bool,
             mark_handles=()) -> None:
    """One legend for the curves (line style and symbol: the swept value) and
    one for the theories (grey and width), instead of one entry per pair (in
    one box when the figure has one panel); the residual symbols' fill per
    theory, under the figure."""
    first = [plt.Line2D([], [], ls=ls, marker=mk, color="k", mfc="white", ms=4.5, lw=1.0, label=tag or "DSMC")
             for ls, mk, tag in curve_handles]
    second = [plt.Line2D([], [], color=st.get("color", "k"), lw=st.get("lw", 1.0),
                         ls="--" if m == "theory:single-temperature" and st.get("ls") == "--" else "-",
                         label=_name(m, both)) for m, st in theory_handles.items()] if len(theory_handles) > 1 else []
    second += [plt.Line2D([], [], ls="none", marker=mk, color="k", ms=7, mew=1.2, label=label)
               for mk, label in mark_handles]
    title = "lines: theory; symbols: DSMC"
    if len(axes) == 1:
        axes[0].legend(handles=first + second, fontsize=6.5, frameon=False, loc="best", title=title,
                       title_fontsize=6.5)
    else:
        leg = axes[0].legend(handles=first, fontsize=7, frameon=False, loc="best", title=title, title_fontsize=6.5)
        axes[0].add_artist(leg)
        if second:
            axes[1].legend(handles=second, fontsize=7, frameon=False, loc="best")
    if residuals:
        fills = [plt.Line2D([], [], ls="none", marker="o", mfc=_fill(m), mec="k", ms=4, fillstyle=_fillstyle(m),
                            label=("two-temperature" if both and m == "theory:two-temperature" else _SHORT.get(m, m)))
                 for m in theories]
        fig.legend(handles=fills, fontsize=7, frameon=False, ncol=min(len(fills), 2 if len(axes) == 1 else 4),
                   loc="lower center", title="residuals, DSMC/theory $-1$, against (symbol fill):", title_fontsize=7)


def _fill(method: str) -> str:
    """The residual marker's face colour of a theory (white: first Sonine)."""
    return _THEORY_STYLE[method][2] if method in _THEORY_STYLE else "k"


def _fillstyle(method: str) -> str:
    """Full, but half (left) for a theory without a grey of its own."""
    return "full" if method in _THEORY_STYLE else "left"


def _residuals(rax, raw, xs, ys, err, line_of: dict, marker: str) -> None:
    """100 (DSMC/theory - 1) for every theory line of this curve, the theory
    interpolated linearly in the swept parameter at the DSMC points (its
    lines have 200 points: the interpolation error is far below the DSMC
    error bars), where the DSMC points lie inside the line."""
    for method, (t_raw, t_ys) in line_of.items():
        inside = (raw >= t_raw.min()) & (raw <= t_raw.max())
        if not inside.any():
            continue
        theory = np.interp(raw[inside], t_raw, t_ys)
        r = 100 * (ys[inside] / theory - 1)
        e = 100 * err[inside] / np.abs(theory)
        rax.errorbar(xs[inside], r, yerr=e, fmt=marker, ms=3.5, mfc=_fill(method), mec="k", ecolor="k",
                     capsize=0, elinewidth=0.7, lw=0, zorder=3, fillstyle=_fillstyle(method))


def _draw_time(result, ax, panel):
    q = panel.y
    for k, ts in enumerate(result.time_series):
        ax.plot(ts["time_paper_units"], _sign(q) * np.asarray(ts[q]), ls=_LINES[k % 3], color="k", lw=1,
                label=rf"DSMC, $T(0) = {ts['initial_temperature']:g}\,T_s$")
    theory_rows = [r for r in result.rows if r["method"] == "theory:two-temperature" and r.get(q) is not None]
    if theory_rows:    # a style of its own: the runs take solid, dashed, dotted
        ax.axhline(_sign(q) * theory_rows[0][q], color="0.5", ls="-.", lw=1.4, label="first-Sonine theory")
    ax.text(0.98, 0.55, "$T_s$: the steady temperature\n(first-Sonine theory)", transform=ax.transAxes,
            ha="right", va="center", fontsize=7, color="0.3")
    if result.time_series:   # the three initial conditions over the same time span
        ax.set_xlim(0, min(ts["time_paper_units"][-1] for ts in result.time_series))
    ax.set_xlabel(LABELS["time"])
    ax.set_ylabel(_label(q))
    if panel.log_y:
        ax.set_yscale("log")
