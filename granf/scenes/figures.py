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

__all__ = ["draw", "figure", "LABELS"]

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


# The theories in the order of their cost (granf.methods' registry order):
# the first drawn is black, the others greys at least 25 apart in CIE L*
# (greyscale print tells them apart), each with a width of its own.
_THEORY_ORDER = ("theory:two-temperature", "theory:single-temperature", "theory:quadratic", "theory:quadratic-a2",
                 "theory:quadratic-a2-strict", "theory:scale-mixture-a2")
_WIDTHS = (1.2, 1.8, 1.0, 2.4, 1.4)


def grey(lightness: float) -> str:
    """The sRGB grey of CIE lightness L* (0 black, 100 white), as matplotlib's "0.xx"."""
    t = (lightness + 16) / 116
    y = t**3 if lightness > 8 else lightness / 903.3
    v = 12.92 * y if y <= 0.0031308 else 1.055 * y ** (1 / 2.4) - 0.055
    return f"{v:.3f}"


def theory_styles(theories) -> dict[str, tuple[str, float, str]]:
    """(colour, width, residual marker fill) of each theory drawn: L* levels
    35 apart (25.7 for four, and closer only beyond four), the first black
    with open residual markers."""
    ordered = sorted(theories, key=lambda m: (_THEORY_ORDER.index(m) if m in _THEORY_ORDER else len(_THEORY_ORDER), m))
    step = min(35.0, 77.0 / max(1, len(ordered) - 1))
    out = {}
    for i, m in enumerate(ordered):
        colour = grey(step * i)
        out[m] = (colour, _WIDTHS[i % len(_WIDTHS)], "white" if i == 0 else colour)
    return out


_THEORY_NAME = {"theory:single-temperature": "single-temperature theory", "theory:quadratic": "quadratic closure",
                "theory:quadratic-a2": "quadratic-a2 closure",
                "theory:quadratic-a2-strict": "quadratic-a2-strict closure",
                "theory:scale-mixture-a2": "scale-mixture-a2 closure"}
_MARK_SYMBOLS = ["x", "+", "1", "2"]
_MS, _RES_MS = 4.5, 3.5   # DSMC symbol sizes (points): main and residual panels
_GAP = 1.15               # symbols of neighbouring curves at one x sit this many symbol widths apart
_MAIN_H, _RES_H = 2.7, 0.62          # inches: a main panel, a residual panel
_LEFT, _RIGHT, _WIDTH = 0.85, 0.2, 2.9   # inches: margins, a panel's width


def _layout(plt, n: int, n_res: int, top: float, bottom: float):
    """Main axes, each with n_res residual axes under it (one per theory),
    1 x n or 2 x 2; margins in inches: a title band of `top`, a legend band
    of `bottom`, so that no legend or note lies over data."""
    shape = (2, 2) if n == 4 else (1, n)
    gap_h, gap_w = 0.55, 0.75
    cell_h = _MAIN_H + n_res * _RES_H
    w = _LEFT + _RIGHT + shape[1] * _WIDTH + (shape[1] - 1) * gap_w
    h = top + bottom + shape[0] * cell_h + (shape[0] - 1) * gap_h
    fig = plt.figure(figsize=(w, h))
    outer = fig.add_gridspec(shape[0], shape[1], left=_LEFT / w, right=1 - _RIGHT / w, top=1 - top / h,
                             bottom=bottom / h, hspace=gap_h / cell_h, wspace=gap_w / _WIDTH)
    main, res = [], []
    for k in range(n):
        r, c = divmod(k, shape[1])
        if n_res:
            inner = outer[r, c].subgridspec(1 + n_res, 1, height_ratios=[_MAIN_H] + [_RES_H] * n_res, hspace=0.12)
            ax = fig.add_subplot(inner[0])
            res.append([fig.add_subplot(inner[1 + j], sharex=ax) for j in range(n_res)])
        else:
            ax = fig.add_subplot(outer[r, c])
            res.append([])
        main.append(ax)
    return fig, main, res


def _sideways(xs_all, log_x: bool):
    """(x, m) -> x moved right by m DSMC symbol widths (_GAP of them per
    unit), from the axis' span (its data and margins) and a panel's width."""
    lo, hi = min(xs_all), max(xs_all)
    frac = _GAP * (_MS / 72) / _WIDTH
    if hi <= lo:
        return lambda xs, m: xs
    if log_x:
        decades = np.log10(hi / lo) * 1.08
        return lambda xs, m: xs * 10 ** (m * frac * decades)
    span = (hi - lo) * 1.08
    return lambda xs, m: xs + m * frac * span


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
    theory/DSMC - 1 for every theory drawn (granf's one convention: the
    captions, the tables and the validity map use it), with the DSMC error
    bars carried over."""
    spec = result.scene.output.figure
    assert spec is not None, "a scene without [output.figure] draws nothing"
    if spec.kind == "validity":
        from .validity import draw as draw_validity
        return draw_validity(result)
    import matplotlib.pyplot as plt
    fig = figure(result)
    out = figure_bytes(fig, spec.format)
    plt.close(fig)
    return out


def figure(result):
    """The scene's curves figure, a matplotlib Figure (the caller closes it)."""
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    scene = result.scene
    spec = scene.output.figure
    panels = spec.panels
    n = len(panels)
    x = spec.x
    rows = result.rows
    methods_all = {r["method"] for r in rows}
    has_dsmc = "dsmc" in methods_all
    if x == "time":
        fig, axes, _ = _layout(plt, 1, 0, 0.5, 1.45)
        handles = _draw_time(plt, result, axes[0], panels[0])
        fig.legend(handles=handles, fontsize=7, frameon=False, loc="lower center", ncol=1,
                   bbox_to_anchor=(0.5, 0.02 / fig.get_size_inches()[1]))
        fig.suptitle(f"{spec.title or scene.description.split(':')[0]}: {_fixed_text(_mixture_keys(rows)[1])}"
                     if rows else spec.title, fontsize=9)
        return fig
    varying, fixed = _mixture_keys(rows)
    xkey = "alpha_12" if x in ("alpha", "dissipation_inverse") else x
    curve_keys = [k for k in varying if k != xkey and not (x in ("alpha", "dissipation_inverse")
                                                             and k.startswith("alpha"))]
    curves = _curve_order(scene, curve_keys, {tuple(r[k] for k in curve_keys) for r in rows})
    styles = theory_styles(m for m in methods_all if m.startswith("theory:"))
    theories = list(styles)
    methods = theories + (["dsmc"] if has_dsmc else [])
    residuals = theories if has_dsmc else []
    marks = list(dict.fromkeys(m.label for p in panels for m in p.marks))
    entries = len(curves) + len(theories) + len(marks)
    ncol = 3 if n == 1 else 4
    legend_h = 0.2 + 0.17 * -(-entries // ncol)
    fig, axes, res_axes = _layout(plt, n, len(residuals), 0.75, 0.55 + legend_h)
    to_x = (lambda a: 1 / (1 - a**2)) if x == "dissipation_inverse" else (lambda a: a)  # noqa: E731
    sideways = _sideways([to_x(r[xkey]) for r in rows], spec.log_x)

    def shift(xs, k):        # curve k of several, centred: neighbouring symbols a width apart
        return sideways(xs, k - (len(curves) - 1) / 2) if len(curves) > 1 else xs

    def mark_shift(x0, k):   # the k-th printed value: right of the DSMC symbol and of the one before
        return sideways(float(x0), 1.1 + 1.25 * k)

    hidden_bars = []          # panels whose DSMC error bars all hide under the symbols
    curve_handles: list = []
    theory_handles: dict[str, dict] = {}
    for pi, (ax, raxes, panel) in enumerate(zip(axes, res_axes, panels)):
        q = panel.y
        col = q.replace("species.", "species1.") if q.startswith("species.") else q
        bars: list[float] = []
        for ci, c in enumerate(curves):
            ls, mk = (spec.styles[ci][:-1], spec.styles[ci][-1]) if ci < len(spec.styles) else \
                (_LINES[ci % 4], _MARKERS[ci % 4])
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
                    # error bars under the open symbols and without caps (caps over an
                    # open marker read as another symbol)
                    ax.plot(shift(xs, ci), ys, mk, ms=_MS, mfc="white", mec="k", zorder=3)
                    ax.errorbar(shift(xs, ci), ys, yerr=err, fmt="none", ecolor="k", capsize=0, elinewidth=0.8,
                                zorder=2)
                    bars.extend(2 * err)
                    for rax, theory in zip(raxes, residuals):
                        if theory in line_of:
                            _residuals(rax, raw, shift(xs, ci), ys, err, line_of[theory], mk)
                    continue
                # each curve its line style (the paper's); each theory a grey and a width.
                # One curve: the single-temperature theory dashed beside the solid first Sonine
                t_col, t_lw, _ = styles[method]
                dashed = method == "theory:single-temperature" and len(curves) == 1
                style = dict(ls="--" if dashed else ls, lw=t_lw, color=t_col)
                ax.plot(xs, ys, **style)
                line_of[method] = (raw, ys)
                theory_handles.setdefault(method, style)
            if pi == 0:
                tag = ", ".join(f"${_SYMBOL[k]} = {_nice(v)}$" for k, v in zip(curve_keys, c))
                curve_handles.append(plt.Line2D([], [], ls=ls, marker=mk if has_dsmc else "none", color="k",
                                                mfc="white", ms=_MS, lw=1.0, label=tag or "DSMC"))
        for mark in panel.marks:      # printed values (the paper's text): crosses, one kind per label,
            k = marks.index(mark.label)   # each beside the DSMC symbol, not on it or on another
            ax.plot(mark_shift(to_x(mark.x), k), _sign(q) * mark.value, _MARK_SYMBOLS[k % 4], color="k",
                    ms=7, mew=1.2, zorder=4)
        ax.set_ylabel(_label(q))
        for a in (ax, *raxes):
            if spec.log_x:
                a.set_xscale("log")
        if panel.log_y:
            ax.set_yscale("log")
        ax.margins(x=0.04, y=0.08)
        for rax, theory in zip(raxes, residuals):
            rax.axhline(0, color="0.5", lw=0.6, zorder=1)
            rax.set_ylabel(_SHORT.get(theory, theory), fontsize=6)
            rax.set_gid(f"residual:{theory}")       # theory/DSMC - 1 of this theory (the figure tests find it)
            rax.tick_params(labelsize=6.5)
            rax.margins(y=0.25)
        for a in (ax, *raxes[:-1]):
            a.tick_params(labelbottom=False)
        (raxes[-1] if raxes else ax).set_xlabel(LABELS.get(x, x))
        lo, hi = ax.get_ylim()
        if bars and ax.get_yscale() != "log" and max(bars) / (hi - lo) < _MS / 72 / _MAIN_H:
            hidden_bars.append(pi)
        if n > 1:
            ax.set_title(f"({'abcd'[pi]})", loc="left", fontsize=9)
    notes = []
    if len(curves) > 1 and has_dsmc:
        notes.append("DSMC symbols of neighbouring curves drawn a symbol's width apart in x")
    if marks:
        notes.append("the printed values (crosses) are at the alpha of the DSMC symbol they follow, drawn beside it")
    if hidden_bars:
        where = "" if n == 1 else " in " + ", ".join(f"({'abcd'[i]})" for i in hidden_bars)
        notes.append(f"DSMC error bars smaller than the symbols{where}" +
                     ("; the residual panels show them" if residuals else ""))
    h = fig.get_size_inches()[1]
    for i, note in enumerate(notes):     # under the title, clear of every panel
        fig.text(0.5, 1 - (0.38 + 0.13 * i) / h, note, ha="center", va="top", fontsize=6, color="0.3")
    both = "theory:single-temperature" in methods_all
    theory_lines = [plt.Line2D([], [], label=_name(m, both), **st) for m, st in theory_handles.items()]
    for line in theory_lines:
        line.set_linestyle("--" if line.get_linestyle() == "--" else "-")
    mark_lines = [plt.Line2D([], [], ls="none", marker=_MARK_SYMBOLS[k % 4], color="k", ms=7, mew=1.2, label=label)
                  for k, label in enumerate(marks)]
    fig.legend(handles=curve_handles + theory_lines + mark_lines, fontsize=7, frameon=False, loc="lower center",
               ncol=ncol, bbox_to_anchor=(0.5, 0.02 / h),
               title=("lines: theory; symbols: DSMC; panels below: theory/DSMC $-1$ (%)"
                      if residuals else "lines: theory; symbols: DSMC" if has_dsmc else "lines: theory"),
               title_fontsize=7)
    skip = set(varying) | ({"alpha_11", "alpha_22", "alpha_12"} if x in ("alpha", "dissipation_inverse") else set())
    text = _fixed_text(fixed, skip)
    # The title: the figure's own, or the description up to its colon ("Fig. 4").
    title = spec.title or scene.description.split(":")[0]
    fig.suptitle(f"{title}: {text}" if text and title else (title or text), fontsize=9, y=1 - 0.12 / h, va="top")
    return fig


def _name(method: str, both: bool) -> str:
    if method == "theory:two-temperature":
        return ("two-temperature theory" if both else "first-Sonine theory")
    return _THEORY_NAME.get(method, method)


_SHORT = {"theory:two-temperature": "first Sonine", "theory:single-temperature": "single-temperature",
          "theory:quadratic": "quadratic", "theory:quadratic-a2": "quadratic-a2",
          "theory:quadratic-a2-strict": "quadratic-a2-strict", "theory:scale-mixture-a2": "scale-mixture-a2"}


def _residuals(rax, raw, xs, ys, err, line, marker: str) -> None:
    """100 (theory/DSMC - 1) of one theory line, where the DSMC points lie
    inside it; the theory is evaluated at the DSMC points (the scenes add
    them to the line) or interpolated linearly in the swept parameter. The
    bar is the DSMC error carried over, 100 theory sigma / DSMC^2."""
    t_raw, t_ys = line
    inside = (raw >= t_raw.min()) & (raw <= t_raw.max())
    if not inside.any():
        return
    theory = np.interp(raw[inside], t_raw, t_ys)
    r = 100 * (theory / ys[inside] - 1)
    e = 100 * np.abs(theory) * err[inside] / ys[inside] ** 2
    rax.errorbar(xs[inside], r, yerr=e, fmt=marker, ms=_RES_MS, mfc="white", mec="k", ecolor="k",
                 capsize=0, elinewidth=0.7, lw=0, zorder=3)


def _draw_time(plt, result, ax, panel) -> list:
    """The runs' series and the theory's steady value; their legend handles."""
    q = panel.y
    handles = []
    for k, ts in enumerate(result.time_series):
        handles += ax.plot(ts["time_paper_units"], _sign(q) * np.asarray(ts[q]), ls=_LINES[k % 3], color="k", lw=1,
                           label=rf"DSMC, $T(0) = {ts['initial_temperature']:g}\,T_s$")
    theory_rows = [r for r in result.rows if r["method"] == "theory:two-temperature" and r.get(q) is not None]
    if theory_rows:    # a style of its own: the runs take solid, dashed, dotted
        handles.append(ax.axhline(_sign(q) * theory_rows[0][q], color="0.5", ls="-.", lw=1.4,
                                  label="first-Sonine theory: $T_s$, its steady value"))
    if result.time_series:   # the three initial conditions over the same time span
        ax.set_xlim(0, min(ts["time_paper_units"][-1] for ts in result.time_series))
    ax.set_xlabel(LABELS["time"])
    ax.set_ylabel(_label(q))
    if panel.log_y:
        ax.set_yscale("log")
    return handles
