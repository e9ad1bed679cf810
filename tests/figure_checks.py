"""What a referee checks on a drawn figure, shared by the figure tests."""

import itertools

import numpy as np


def overlapping_symbols(fig, share: float = 0.9) -> list[str]:
    """Pairs of symbols (markers without lines) of one axes whose centres lie
    closer than `share` of their mean width, at the figure's own size."""
    found = []
    for ax in fig.axes:
        centres, sizes = [], []
        for line in ax.get_lines():
            if line.get_marker() in (None, "None", "none", "") or line.get_linestyle() not in ("None", "none", ""):
                continue
            pts = line.get_transform().transform(np.column_stack([line.get_xdata(), line.get_ydata()]).astype(float))
            centres += list(pts)
            sizes += [line.get_markersize() * fig.dpi / 72] * len(pts)
        for (p, a), (q, b) in itertools.combinations(zip(centres, sizes), 2):
            gap = float(np.hypot(*(p - q)))
            if gap < share * (a + b) / 2:
                found.append(f"two symbols {gap:.1f} px apart, {a:.1f} and {b:.1f} px wide")
    return found


def off_the_page(fig) -> list[str]:
    """Texts and legends of the figure whose boxes run past its edges."""
    renderer = fig.canvas.get_renderer()
    items = [t for t in fig.texts if t.get_text()] + list(fig.legends)
    items += [ax.get_legend() for ax in fig.axes if ax.get_legend()]
    page = fig.bbox
    out = []
    for item in items:
        box = item.get_window_extent(renderer)
        if box.x0 < page.x0 or box.x1 > page.x1 or box.y0 < page.y0 or box.y1 > page.y1:
            out.append(getattr(item, "get_text", lambda: "legend")())
    return out
