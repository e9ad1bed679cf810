"""The paper's figures: theory curves (lines) and, on request, DSMC points
(symbols with error bars). matplotlib is imported here only, with the Agg
backend, when a figure is drawn.

fig1: T*(t) from three initial temperatures (DSMC), mu = 4, delta = 1/3, alpha = 0.75.
fig2: T* against (1 - alpha^2)^-1; fig3: gamma against alpha; fig4: -P_xy*, P_xx*,
P_yy*, P_zz* against alpha, for delta = w = 1 and mu = 10, 2, 1.
fig5, fig6: the same as fig3, fig4 for mu = 4, w = 1, delta = 1/3 and 3.
fig7: as fig4 for mu = delta = 1, w = 2 and 1.
"""

from __future__ import annotations

import os
import tempfile

import numpy as np

from . import theory
from .errors import InputError
from .mixture import Mixture

__all__ = ["FIGURES", "draw"]

_MASS = [("mu = 10", (10, 1, 1)), ("mu = 2", (2, 1, 1)), ("mu = 1", (1, 1, 1))]
_CONC = [("delta = 1/3", (4, 1 / 3, 1)), ("delta = 3", (4, 3, 1))]
_SIZE = [("w = 2", (1, 1, 2)), ("w = 1", (1, 1, 1))]
FIGURES = {
    "fig1": ("time", None), "fig2": ("temperature", _MASS), "fig3": ("gamma", _MASS), "fig4": ("pressure", _MASS),
    "fig5": ("gamma", _CONC), "fig6": ("pressure", _CONC), "fig7": ("pressure", _SIZE),
}
_PANELS = [("-P_xy*", lambda c: -c.P_xy, "P_xy", -1), ("P_xx*", lambda c: c.P_xx, "P_xx", 1),
           ("P_yy*", lambda c: c.P_yy, "P_yy", 1), ("P_zz*", lambda c: c.P_zz, "P_zz", 1)]


def _dsmc_points(params, alphas, particles, seed):
    from . import dsmc
    out = []
    for k, a in enumerate(alphas):
        r = dsmc.run(Mixture.common_alpha(*params, a), particles=particles, replicas=2, seed=seed + k,
                     measure_time=40)
        out.append(r)
    return out


def draw(name: str, path: str, *, dsmc: bool = False, particles: int = 4000, seed: int = 1) -> str:
    """Draw figure `name` into `path` (PNG, PDF or SVG by extension), atomically."""
    if name not in FIGURES:
        raise InputError(f"figure must be one of {', '.join(FIGURES)}, got {name!r}")
    ext = os.path.splitext(path)[1].lower()
    if ext not in (".png", ".pdf", ".svg"):
        raise InputError(f"output must end in .png, .pdf or .svg, got {path!r}")
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    kind, cases = FIGURES[name]
    alphas = np.linspace(0.3, 0.995, 300)
    points = np.array([0.5, 0.7, 0.9])
    if kind == "time":
        from . import dsmc as _dsmc
        fig, ax = plt.subplots(figsize=(5, 3.6))
        m = Mixture.common_alpha(4, 1 / 3, 1, 0.75)
        for k, t0 in enumerate((0.2, 1.0, 5.0)):
            r = _dsmc.run(m, particles=particles, replicas=2, seed=seed + k, initial_temperature=t0,
                          measure_time=40, time_series=True)
            ts = r.time_series
            ax.plot(ts["time_paper_units"], ts["T_star"], lw=1, label=f"T(0) = {t0:g} x steady")
        ax.axhline(theory.solve(m).reduced_temperature, color="k", ls=":", lw=1, label="Sonine theory")
        ax.set(xlabel="t  [lambda_11 / V_01(0)]", ylabel="T*", yscale="log")
        ax.legend(fontsize=8)
    else:
        npanel = 4 if kind == "pressure" else 1
        fig, axes = plt.subplots(1, npanel, figsize=(4.2 * npanel, 3.6), squeeze=False)
        axes = axes[0]
        for (label, params), color in zip(cases, ("C0", "C1", "C2")):
            c = theory.solve_curve(Mixture.common_alpha(*params, 0.5), alphas)
            runs = _dsmc_points(params, points, particles, seed) if dsmc else []
            if kind == "temperature":
                x = 1 / (1 - alphas**2)
                axes[0].plot(x, c.reduced_temperature, color=color, label=label)
                for a, r in zip(points, runs):
                    axes[0].errorbar(1 / (1 - a**2), r["T_star"], r.errors["T_star"], fmt="o", color=color, ms=4)
                axes[0].set(xlabel="(1 - alpha^2)^-1", ylabel="T*")
            elif kind == "gamma":
                axes[0].plot(alphas, c.temperature_ratio, color=color, label=label)
                for a, r in zip(points, runs):
                    axes[0].errorbar(a, r["gamma"], r.errors["gamma"], fmt="o", color=color, ms=4)
                axes[0].set(xlabel="alpha", ylabel="gamma = T1/T2")
            else:
                for ax, (title, f, key, sign) in zip(axes, _PANELS):
                    ax.plot(alphas, f(c), color=color, label=label)
                    for a, r in zip(points, runs):
                        ax.errorbar(a, sign * r[key], r.errors[key], fmt="o", color=color, ms=4)
                    ax.set(xlabel="alpha", title=title)
        axes[0].legend(fontsize=8)
    title = (f"{name}: DSMC T*(t) from three initial temperatures, dotted: first-Sonine theory" if kind == "time"
             else f"{name}: lines first-Sonine theory" + (", symbols DSMC" if dsmc else ""))
    fig.suptitle(title, fontsize=9)
    fig.tight_layout()
    folder = os.path.dirname(os.path.abspath(path))
    fd, tmp = tempfile.mkstemp(suffix=ext, dir=folder)
    os.close(fd)
    try:
        fig.savefig(tmp, dpi=120)
        os.replace(tmp, path)   # atomic: no half-written figure
    finally:
        if os.path.exists(tmp):
            os.unlink(tmp)
        plt.close(fig)
    return path
