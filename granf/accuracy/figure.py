"""The picture of what accuracy costs: how long for X%, one panel per
observable.

Every method at its error against the best truth at hand, DSMC (the
first-Sonine solver, the series and its Pade approximants, each at its
full cost, the series' expansion included), DSMC at its own standard
error over the budget ladder; the DSMC model, start-up plus cost per unit
of work with error proportional to work^(-1/2), solid over the measured
range and dashed where it is extrapolated; the time-step and finite-N
biases as bands of their uncertainty. Log-log, 1e-5 to 1, with a grid."""

from __future__ import annotations

import math
import statistics
from typing import Any

from ..figure_bytes import figure_bytes

__all__ = ["draw", "figure"]

_STYLE: dict[str, dict[str, Any]] = {
    "dsmc": dict(marker="o", linestyle="none", color="black", mfc="none",
                 label="DSMC standard error (the seeds' median; line: their range)"),
    "series": dict(marker="s", linestyle="none", color="black", mfc="none", label="series (error vs DSMC)"),
    "pade": dict(marker="^", linestyle="none", color="black", mfc="none", label="Padé (error vs DSMC)"),
    "theory": dict(marker="*", linestyle="none", color="black", ms=10, label="first Sonine (error vs DSMC)"),
    "quadratic": dict(marker="P", linestyle="none", color="0.35", ms=8, label="quadratic closure (error vs DSMC)"),
    "quadratic-a2": dict(marker="X", linestyle="none", color="black", ms=8,
                         label="quadratic-a2 closure (error vs DSMC)"),
    "quadratic-a2-strict": dict(marker="D", linestyle="none", color="0.45", ms=6,
                                label="quadratic-a2-strict closure (error vs DSMC)"),
    "scale-mixture-a2": dict(marker="h", linestyle="none", color="0.2", mfc="white", ms=8,
                             label="scale-mixture-a2 closure (error vs DSMC)")}
_LABEL = {"P_xy": "$-P_{xy}^*$", "gamma": r"$\gamma=T_1/T_2$", "T_star": "$T^*$", "a_star": "$a^*$",
          "P_yy": "$P_{yy}^*$", "P_xx": "$P_{xx}^*$", "P_zz": "$P_{zz}^*$", "zeta_star": r"$\zeta^*$"}
_Y_RANGE = (1e-5, 1.0)


def _style(name: str) -> dict:
    """A method's marks: its own where it has them, else a registered
    method's label on an open diamond (granf.methods)."""
    if name in _STYLE:
        return _STYLE[name]
    from .. import methods
    label = methods.get(name).label or name
    return dict(marker="D", linestyle="none", color="0.25", mfc="none", ms=6, label=f"{label} (error vs DSMC)")


def _side_by_side(fig, ax, marks) -> bool:
    """Move each point of a theory's symbols (and a one-point theory's bar)
    right, a symbol's width at a time, while it lies on one drawn before it;
    True if any moved."""
    placed: list = []
    moved = False
    for symbol, bars in marks:
        width = 1.1 * symbol.get_markersize() * fig.dpi / 72
        xs = []
        for x, y in zip(symbol.get_xdata(), symbol.get_ydata()):
            xy = ax.transData.transform((x, y))
            while any(math.hypot(*(xy - q)) < width for q in placed):
                xy = xy + (width, 0.0)
                moved = True
            xs.append(ax.transData.inverted().transform(xy)[0])
            placed.append(xy)
        symbol.set_xdata(xs)
        if len(xs) == 1:
            for bar in bars:
                bar.set_xdata([xs[0], xs[0]])
    return moved


def _dsmc_model(ax, report, k, dsmc) -> None:
    """error(seconds) from the -1/2 law over work and the seconds model,
    solid over the measured range, dashed (marked) beyond it."""
    sm, c = report.seconds_model, dsmc["fit_half"]["constant"]
    lo, hi = sm["measured_work"]
    def curve(works):
        return [sm["startup_seconds"] + sm["seconds_per_work"] * w for w in works], [c / math.sqrt(w) for w in works]
    span = [lo * (hi / lo) ** (i / 40) for i in range(41)]
    x, y = curve(span)
    ax.plot(x, y, "-", color="black", lw=0.9, label=r"model: start-up + cost$\times NRT$, error $\propto (NRT)^{-1/2}$")
    beyond = [hi * 30 ** (i / 40) for i in range(41)]
    x, y = curve(beyond)
    ax.plot(x, y, "--", color="black", lw=0.9, label="the same, extrapolated")


def draw(report, fmt: str = "png") -> bytes:
    import matplotlib.pyplot as plt
    fig = figure(report)
    out = figure_bytes(fig, fmt)
    plt.close(fig)
    return out


def figure(report):
    """The figure of a CostReport, a matplotlib Figure (the caller closes it)."""
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    obs = list(report.observables)
    fig, axes = plt.subplots(1, len(obs), figsize=(4.8 * len(obs), 6.6), squeeze=False)
    marks_of: dict[Any, list[tuple[Any, list]]] = {}      # per panel: (a theory's symbol, its model-error bar)
    for ax, k, letter in zip(axes[0], obs, "abcdefgh"):
        theory_marks = marks_of.setdefault(ax, [])
        for m in (m for m in report.methods if m["observable"] == k):
            if m["name"] == "dsmc":
                # the seeds of one budget at one symbol (their median), a line through their
                # range: symbols of seeds with equal cost would lie on one another
                rungs: dict[tuple, list] = {}
                for p in m["points"]:
                    rungs.setdefault((p["particles"], p["replicas"], p["measure_time"]), []).append(p)
                for rung in rungs.values():
                    secs, errs = sorted(p["seconds"] for p in rung), sorted(p["error"] for p in rung)
                    x = statistics.median(secs)
                    ax.plot([x, x], [errs[0], errs[-1]], color="black", lw=0.8, zorder=2)
                    ax.plot([x], [statistics.median(errs)], **_STYLE["dsmc"], zorder=3)
                if report.seconds_model:
                    _dsmc_model(ax, report, k, m)
                continue
            pts = [p for p in m["points"] if p.get("error_vs_dsmc") is not None and p.get("full_seconds")]
            if pts:
                theory_marks.append((ax.plot([p["full_seconds"] for p in pts],
                                             [max(p["error_vs_dsmc"], _Y_RANGE[0]) for p in pts],
                                             **_style(m["name"]))[0], []))
            # a theory's calibrated model error at this mixture: a bar from the axis up to it, beside
            # its error against DSMC (the marker)
            for p in (p for p in pts if p.get("model_error") is not None):
                theory_marks[-1][1].extend(ax.plot([p["full_seconds"]] * 2,
                                                   [_Y_RANGE[0], max(p["model_error"], _Y_RANGE[0])],
                                                   color="0.55", lw=2.5, alpha=0.6, solid_capstyle="butt", zorder=1,
                                                   label="calibrated model error (bar: up to the bound at 90% of "
                                                         "mixtures)"))
        me = report.model_error[k]       # the first-Sonine model error, with its uncertainty (DSMC's)
        theory = next((m for m in report.methods if m["name"] == "theory" and m["observable"] == k), None)
        if theory:
            ax.errorbar([theory["points"][0]["full_seconds"]], [abs(me["relative"])], yerr=[me["relative_err"]],
                        fmt="none", ecolor="black", capsize=0, lw=0.8)
        for name, bias, err, shade in (
                ("time-step bias at step 0.01", report.biases[k]["time_step"]["at_default_step"],
                 report.biases[k]["time_step"]["c_err"] * 0.01, "0.85"),
                ("finite-N bias at N = 1e4", report.biases[k]["particles"]["at_N_1e4"],
                 report.biases[k]["particles"]["b_err"] / 1e4, "0.7")):
            low, high = max(abs(bias) - err, _Y_RANGE[0]), abs(bias) + err
            ax.axhspan(low, high, color=shade, alpha=0.6, lw=0, label=f"{name} (band: its uncertainty)")
        ax.set_xscale("log")
        ax.set_yscale("log")
        ax.set_ylim(*_Y_RANGE)
        ax.grid(True, which="major", color="0.85", lw=0.6)
        ax.set_xlabel("wall seconds")
        ax.set_ylabel(f"relative error of {_LABEL.get(k, k)}")
        ax.text(0.03, 0.04, f"({letter})", transform=ax.transAxes)
    # one legend under the panels, every entry once: inside, it hid points
    entries: dict[str, Any] = {}
    for ax in axes[0]:
        for handle, label in zip(*ax.get_legend_handles_labels()):
            entries.setdefault(label, handle)
    fig.legend(list(entries.values()), list(entries), fontsize=7, frameon=False, loc="lower center", ncol=2,
               bbox_to_anchor=(0.5, 0.025))
    m = report.mixture
    fig.suptitle(f"What accuracy costs: $\\mu={m.mass_ratio:g}$, $\\delta={m.concentration_ratio:g}$, "
                 f"$w={m.size_ratio:g}$, $\\alpha={m.alpha_12:g}$", fontsize=10)
    fig.tight_layout(rect=(0, 0.25, 1, 1))
    # with the layout fixed, symbols a width apart on the page
    if any([_side_by_side(fig, ax, marks) for ax, marks in marks_of.items()]):
        fig.text(0.5, 0.005, "theories of the same cost and error drawn side by side, a symbol's width apart",
                 ha="center", va="bottom", fontsize=6.5, color="0.3")
    return fig
