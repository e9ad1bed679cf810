"""The gallery's figures, drawn from their committed data, read as a
referee reads them: no text or legend over the data, no DSMC symbol over
another, the theories' greys told apart in greyscale (CIE L* at least 25
apart), and the legend lists only what is drawn."""

from __future__ import annotations

import csv
import itertools
from pathlib import Path

import numpy as np
import pytest

from granf import scenes
from granf.scenes import builtin_names, figures
from granf.scenes.run import SceneResult

from figure_checks import overlapping_symbols

ROOT = Path(__file__).resolve().parent.parent
GALLERY = [n for n in builtin_names() if scenes.load(n).output.figure.kind == "curves"]


def _cell(k, v):
    if k == "method":
        return v
    return None if v == "" else float(v)


def _result(name: str) -> SceneResult:
    folder = ROOT / "docs/gallery" / name
    scene = scenes.load(name)
    rows = [{k: _cell(k, v) for k, v in r.items()} for r in csv.DictReader(open(folder / f"{name}.csv"))]
    series: dict[str, dict] = {}
    path = folder / f"{name}-time-series.csv"
    if path.exists():
        for r in csv.DictReader(open(path)):
            ts = series.setdefault(r["run"], {"initial_temperature": float(r["initial_temperature"])})
            for k, v in r.items():
                if k not in ("run", "initial_temperature"):
                    ts.setdefault(k, []).append(float(v))
    return SceneResult(scenes.plan(scene, check_sample=2), rows, list(series.values()))


@pytest.fixture(scope="module")
def drawn():
    import matplotlib.pyplot as plt
    out = {}
    for name in GALLERY:
        fig = figures.figure(_result(name))
        fig.canvas.draw()
        out[name] = fig
    yield out
    for fig in out.values():
        plt.close(fig)


def _data_lines(fig):
    """Every drawn data line (not a legend handle), with its display points."""
    for ax in fig.axes:
        for line in ax.get_lines():
            xy = np.column_stack([line.get_xdata(orig=False), line.get_ydata(orig=False)]).astype(float)
            if len(xy) == 0 or line.get_gid() == "legend" or (len(xy) == 2 and line.get_xdata()[0] == 0
                                                              and line.get_xdata()[1] == 1):
                continue                                 # axhline: drawn in axes coordinates
            yield ax, line, line.get_transform().transform(xy)


def _boxes(fig):
    renderer = fig.canvas.get_renderer()
    texts = [t for t in fig.texts if t.get_text()] + [ax.title for ax in fig.axes if ax.get_title()]
    texts += [ax._left_title for ax in fig.axes if ax._left_title.get_text()]
    legends = list(fig.legends) + [ax.get_legend() for ax in fig.axes if ax.get_legend()]
    return [(t.get_text(), t.get_window_extent(renderer)) for t in texts] + \
           [("legend", lg.get_window_extent(renderer)) for lg in legends]


@pytest.mark.parametrize("name", GALLERY)
def test_no_text_or_legend_lies_over_the_data(drawn, name):
    fig = drawn[name]
    boxes = _boxes(fig)
    assert any(label == "legend" for label, _ in boxes)
    for ax, line, pts in _data_lines(fig):
        for label, box in boxes:
            inside = (pts[:, 0] > box.x0) & (pts[:, 0] < box.x1) & (pts[:, 1] > box.y0) & (pts[:, 1] < box.y1)
            assert not inside.any(), f"{name}: {label!r} lies over {inside.sum()} point(s) of a drawn line"


@pytest.mark.parametrize("name", GALLERY)
def test_every_text_and_legend_fits_on_the_figure(drawn, name):
    fig = drawn[name]
    page = fig.bbox
    for label, box in _boxes(fig):
        assert box.x0 >= page.x0 and box.x1 <= page.x1 and box.y0 >= page.y0 and box.y1 <= page.y1, \
            f"{name}: {label!r} runs off the figure"


@pytest.mark.parametrize("name", GALLERY)
def test_no_dsmc_symbol_lies_on_another(drawn, name):
    """Symbols of a panel (DSMC, its residuals, the printed values) at least
    0.9 symbol widths apart, centre to centre, at the default size."""
    assert overlapping_symbols(drawn[name]) == [], name


def _lightness(colour) -> float:
    from matplotlib.colors import to_rgb
    y = sum(w * (c / 12.92 if c <= 0.04045 else ((c + 0.055) / 1.055) ** 2.4)
            for w, c in zip((0.2126, 0.7152, 0.0722), to_rgb(colour)))
    return 116 * y ** (1 / 3) - 16 if y > 0.008856 else 903.3 * y


@pytest.mark.parametrize("name", GALLERY)
def test_the_theories_greys_are_told_apart_in_greyscale(drawn, name):
    fig = drawn[name]
    greys = {round(_lightness(line.get_color()), 1) for ax, line, pts in _data_lines(fig)
             if line.get_marker() in (None, "None", "none", "") and len(pts) > 2}
    assert len(greys) >= (1 if name == "fig1" else 2)
    for a, b in itertools.combinations(sorted(greys), 2):
        assert b - a >= 25, f"{name}: theory greys at L* {a} and {b}"


def test_a_theory_only_figure_lists_no_dsmc_in_its_legend():
    result = _result("fig5")
    result.rows = [r for r in result.rows if r["method"] != "dsmc"]
    import matplotlib.pyplot as plt
    fig = figures.figure(result)
    try:
        labels = [t.get_text() for lg in fig.legends for t in lg.get_texts()] + [lg.get_title().get_text()
                                                                                 for lg in fig.legends]
        markers = [h.get_marker() for lg in fig.legends for h in lg.legend_handles]
    finally:
        plt.close(fig)
    assert labels and not any("DSMC" in t for t in labels)
    assert all(m in (None, "None", "none", "") for m in markers)


def test_theories_of_the_same_cost_and_error_are_drawn_side_by_side():
    """The cost figure's rule: a theory's symbol on another's moves right by
    a symbol's width, its model-error bar with it; one elsewhere stays."""
    import matplotlib.pyplot as plt
    from granf.accuracy.figure import _side_by_side
    fig, ax = plt.subplots()
    ax.set_xscale("log")
    ax.set_yscale("log")
    ax.set_xlim(1e-3, 1e2)
    ax.set_ylim(1e-5, 1)
    first = ax.plot([5e-3], [5e-3], "X", ms=8)[0]
    second = ax.plot([5.2e-3], [5.1e-3], "D", ms=6)[0]
    bar = ax.plot([5.2e-3] * 2, [1e-5, 1e-2])[0]
    apart = ax.plot([1.0], [1e-3], "*", ms=10)[0]
    try:
        assert _side_by_side(fig, ax, [(first, []), (second, [bar]), (apart, [])])
        assert first.get_xdata()[0] == pytest.approx(5e-3) and apart.get_xdata()[0] == pytest.approx(1.0)
        assert second.get_xdata()[0] > 5.2e-3 and bar.get_xdata()[0] == second.get_xdata()[0]
        assert overlapping_symbols(fig) == []
    finally:
        plt.close(fig)
