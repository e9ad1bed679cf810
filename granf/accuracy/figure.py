"""The picture of what accuracy costs: error against seconds, log-log, one
panel per observable, a curve per method with its fitted line, and the
floors (the first-Sonine model error, the DSMC time-step bias)."""

from __future__ import annotations

import io
from typing import Any

__all__ = ["draw"]

_STYLE: dict[str, dict[str, Any]] = {"dsmc": dict(marker="o", linestyle="none", color="black", mfc="none", label="DSMC (budget ladder)"),
          "series": dict(marker="s", linestyle="--", color="black", mfc="none", label="series, orders 0..K (vs first Sonine)"),
          "pade": dict(marker="^", linestyle=":", color="black", mfc="none", label="Padé (vs first Sonine)"),
          "theory": dict(marker="*", linestyle="none", color="black", ms=10, label="first Sonine (vs 50 digits)")}
_LABEL = {"P_xy": "$-P_{xy}^*$", "gamma": r"$\gamma=T_1/T_2$", "T_star": "$T^*$", "a_star": "$a^*$",
          "P_yy": "$P_{yy}^*$", "P_xx": "$P_{xx}^*$", "P_zz": "$P_{zz}^*$", "zeta_star": r"$\zeta^*$"}


def draw(report, fmt: str = "png") -> bytes:
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    obs = list(report.observables)
    fig, axes = plt.subplots(1, len(obs), figsize=(4.6 * len(obs), 4.2), squeeze=False)
    for ax, k, letter in zip(axes[0], obs, "abcdefgh"):
        for m in (m for m in report.methods if m["observable"] == k):
            pts = [p for p in m["points"] if p.get("seconds") and p.get("error") is not None]
            if not pts:
                continue
            # an error of exactly zero (round-off agreement) is drawn at 2^-53
            x, y = [p["seconds"] for p in pts], [max(p["error"], 2.0 ** -53) for p in pts]
            ax.plot(x, y, **_STYLE[m["name"]])
            if m["name"] == "dsmc" and m["fit"]:
                f = m["fit"]
                xs = [min(x) / 2, max(x) * 20]
                ax.plot(xs, [f["constant"] * v ** f["exponent"] for v in xs], "-", color="black", lw=0.8,
                        label=f"fit: error $\\propto$ s$^{{{f['exponent']:.2f}}}$")
        me = report.model_error[k]
        ax.axhline(abs(me["relative"]), color="gray", linestyle="-.", lw=1,
                   label="first-Sonine model error (vs DSMC)")
        bias = abs(report.biases[k]["time_step"]["at_default_step"])
        ax.axhline(bias, color="gray", linestyle=(0, (1, 1)), lw=1, label="DSMC time-step bias, step 0.01")
        ax.set_xscale("log")
        ax.set_yscale("log")
        ax.set_xlabel("seconds")
        ax.set_ylabel(f"relative error of {_LABEL.get(k, k)}")
        ax.text(0.03, 0.04, f"({letter})", transform=ax.transAxes)
        ax.legend(fontsize=7, frameon=False, loc="best")
    m = report.mixture
    fig.suptitle(f"What accuracy costs: $\\mu={m.mass_ratio:g}$, $\\delta={m.concentration_ratio:g}$, "
                 f"$w={m.size_ratio:g}$, $\\alpha={m.alpha_12:g}$", fontsize=10)
    fig.tight_layout()
    buf = io.BytesIO()
    fig.savefig(buf, format=fmt, dpi=130)
    plt.close(fig)
    return buf.getvalue()
