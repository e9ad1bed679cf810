"""The built-in figures draw what the paper draws and what the table says:
the paper's styles per curve, residual panels whose points are the table's
theory/DSMC - 1, and figure keys refused with their name when wrong."""

from __future__ import annotations

import numpy as np
import pytest

from granf import scenes
from granf.scenes import figures
from granf_cli import granf_in_process


@pytest.mark.parametrize("name,expected", [
    ("fig2", [(10.0,), (2.0,), (1.0,)]),                   # mu = 10 solid, circles (the paper's captions)
    ("fig5", [(1 / 3,), (3.0,)]),                          # delta = 1/3 solid, circles
    ("fig7", [(2.0,), (1.0,)]),                            # w = 2 solid, circles; w = 1 dashed, triangles
])
def test_curves_follow_the_order_the_scene_lists(name, expected):
    scene = scenes.load(name)
    key = {"fig2": "mass_ratio", "fig5": "concentration_ratio", "fig7": "size_ratio"}[name]
    got = figures._curve_order(scene, [key], set(expected[::-1]))
    assert got == expected


def test_fig7_takes_the_paper_s_triangles_for_w_1():
    assert scenes.load("fig7").output.figure.styles == ("-o", "--^")


def test_a_residual_is_theory_over_dsmc_with_the_dsmc_error_carried_over():
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    fig, ax = plt.subplots()
    t_raw = np.linspace(0.4, 1.0, 200)
    t_ys = 1 + t_raw**2                        # a theory line
    raw = np.array([0.5, 0.75, 0.95])
    ys = (1 + raw**2) * np.array([1.01, 0.98, 1.0])
    err = np.array([0.002, 0.003, 0.001])
    figures._residuals(ax, raw, raw, ys, err, (t_raw, t_ys), "o")
    (container,) = ax.containers
    line = container.lines[0]
    np.testing.assert_allclose(line.get_ydata(), 100 * (1 / np.array([1.01, 0.98, 1.0]) - 1), atol=2e-3)
    bars = container.lines[2][0].get_segments()
    np.testing.assert_allclose([s[1, 1] - s[0, 1] for s in bars], 2 * 100 * (1 + raw**2) * err / ys**2, rtol=1e-5)
    plt.close(fig)


def test_the_drawn_residuals_are_theory_over_dsmc_from_the_table(tmp_path):
    """The sign convention end to end: every residual point a scene draws is
    100 (theory/DSMC - 1) of its own CSV, the theory taken at the DSMC
    point itself (the scene's line passes through it), and the axis says so."""
    import csv
    import io
    import matplotlib.pyplot as plt
    result = scenes.run_scene(scenes.load("fig5"), quick=True, out=str(tmp_path), progress=False, write=False)
    rows = list(csv.DictReader(io.StringIO(result.table_csv())))
    dsmc = {(r["concentration_ratio"], float(r["alpha_12"])): float(r["gamma"]) for r in rows if r["method"] == "dsmc"}
    expected = []
    for r in rows:
        key = (r["concentration_ratio"], float(r["alpha_12"]))
        if r["method"].startswith("theory:") and key in dsmc:
            expected.append(100 * (float(r["gamma"]) / dsmc[key] - 1))
    fig = figures.figure(result)
    try:
        raxes = [ax for ax in fig.axes if (ax.get_gid() or "").startswith("residual:")]
        drawn = [y for rax in raxes for c in rax.containers for y in c.lines[0].get_ydata()]
        legend = " ".join(lg.get_title().get_text() for lg in fig.legends)
    finally:
        plt.close(fig)
    assert len(raxes) == 3 and "theory/DSMC $-1$" in legend      # one residual panel per theory, said so
    assert len(expected) == len(drawn) == 3 * 4        # three theories, two curves x two quick alphas
    assert max(abs(e) for e in expected) > 1          # a sign error would show
    np.testing.assert_allclose(sorted(drawn), sorted(expected), atol=1e-9)


def test_a_figure_with_dsmc_and_theory_has_its_residual_panels(tmp_path):
    result = scenes.run_scene(scenes.load("fig4"), quick=True, out=str(tmp_path), progress=False)
    svg = (tmp_path / "fig4.svg").read_text()
    assert svg.count("<g id=\"axes_") == 4 and svg.count("<g id=\"residual:theory:") == 4 * 3   # three under each
    assert "theory/DSMC" in svg
    assert {r["method"] for r in result.rows} >= {"theory:two-temperature", "theory:quadratic",
                                                  "theory:scale-mixture-a2", "dsmc"}


@pytest.mark.parametrize("value", ['["-x"]', '["o-"]', '"-o"', '[1]'])
def test_bad_styles_are_refused_naming_the_key(capsys, value):
    r = granf_in_process(capsys, "plan", "fig7", "--set", f"output.figure.styles={value}")
    assert r.returncode == 2 and "output.figure.styles" in r.stderr and len(r.stderr.strip().splitlines()) == 1


def test_a_sized_scene_run_takes_the_scene_s_replicas(tmp_path):
    """methods.dsmc.replicas above the sizing's 4 is the sized run's (the
    figures ask for 8: their error bars are then surer)."""
    scene = scenes.load("fig3", overrides=["mixture.mass_ratio=1", "methods.dsmc.alpha=[0.8]",
                                           "methods.dsmc.tolerance=0.02", "methods.theory.closures=[\"sonine\"]"])
    result = scenes.run_scene(scene, out=str(tmp_path), progress=False)
    (r,) = result.dsmc_results.values()
    assert r.details["settings"]["replicas"] == 8


def test_a_figure_drawn_again_is_the_same_bytes(tmp_path):
    """No creation date and fixed SVG ids: a regenerated figure differs from
    the committed one only where what it shows does."""
    scene = scenes.load("fig7")
    scenes.run_scene(scene, quick=True, out=str(tmp_path), progress=False)
    first = (tmp_path / "fig7.svg").read_bytes()
    scenes.run_scene(scene, quick=True, out=str(tmp_path), progress=False)     # DSMC from the cache
    assert (tmp_path / "fig7.svg").read_bytes() == first and b"<dc:date>" not in first


def test_a_time_series_starts_at_the_starting_state():
    """Fig. 1 starts from Maxwellians at one T(0) (Eq. 4.2): the series'
    first row is t = 0 and that state as sampled, gamma = 1 and
    T* = T(0)/T_s x T*_s within the sampling noise of N R = 2 x 10^4 particles."""
    from granf import Mixture, dsmc, theory
    m = Mixture.common_alpha(4, 1, 1, 0.75)
    r = dsmc.run(m, "shear", particles=10_000, replicas=2, seed=5, measure_time=5.0, initial_temperature=0.2,
                 start="maxwellian", time_series=True)
    ts = r.details["time_series"]
    assert ts["reduced_time"][0] == 0.0 and ts["reduced_time"][1] > 0
    assert abs(ts["gamma"][0] - 1) < 0.05                          # noise about 1.2%
    assert ts["T_star"][0] / (0.2 * theory.solve(m).T_star) == pytest.approx(1, abs=0.03)
    assert abs(ts["gamma"][1] - 1) < abs(ts["gamma"][-1] - 1)      # it then moves to the steady gamma
