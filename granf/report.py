"""Plain-text tables for the CLI."""

from __future__ import annotations

__all__ = ["theory_table", "format_table"]


def format_table(header: list[str], rows: list[list[str]]) -> str:
    widths = [max(len(h), *(len(r[i]) for r in rows)) for i, h in enumerate(header)]
    line = lambda cells: "  ".join(c.rjust(w) if i else c.ljust(w) for i, (c, w) in enumerate(zip(cells, widths)))  # noqa: E731
    return "\n".join([line(header), line(["-" * w for w in widths]), *(line(r) for r in rows)])


def _mixture_line(m) -> str:
    return (f"mu = {m.mass_ratio:g}, delta = {m.concentration_ratio:g}, w = {m.size_ratio:g}, "
            f"alpha_11 = {m.alpha_11:g}, alpha_22 = {m.alpha_22:g}, alpha_12 = {m.alpha_12:g}")


def theory_table(state) -> str:
    f = lambda x: f"{x:.6f}"  # noqa: E731
    head = [f"Steady simple shear, first-Sonine {state.approximation} theory",
            _mixture_line(state.mixture),
            f"gamma = T1/T2 = {state.temperature_ratio:.6f}   a* = {state.shear_rate:.6f}"
            + (" (prescribed)" if state.prescribed_shear_rate else "")
            + f"   T* = {state.reduced_temperature:.6f}   zeta* = {state.cooling_rate:.6f}", "", ""]
    s1, s2 = state.species
    rows = [["T_i/T", "1", f(s1.temperature_ratio), f(s2.temperature_ratio)],
            ["zeta_i*", f(state.cooling_rate), f(s1.cooling_rate), f(s2.cooling_rate)],
            ["P_xx*", f(state.P_xx), f(s1.P_xx), f(s2.P_xx)],
            ["P_yy*", f(state.P_yy), f(s1.P_yy), f(s2.P_yy)],
            ["P_zz*", f(state.P_zz), f(s1.P_zz), f(s2.P_zz)],
            ["P_xy*", f(state.P_xy), f(s1.P_xy), f(s2.P_xy)]]
    return "\n".join(head) + format_table(["", "total", "species 1", "species 2"], rows) + \
        "\n(partial P_i* = P_i/(x_i p), total P* = P/p)"
