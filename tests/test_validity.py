"""The validity map (granf.scenes.validity, the built-in scene `validity`,
`granf validity`): its grid is the one asked for, its summary is the
relative error recomputed here from the table it writes, and a scene that
cannot draw it is refused with the key named."""

from __future__ import annotations

import csv
import itertools
import json
import math
from pathlib import Path

import pytest

from granf import scenes
from granf.scenes import validity
from granf_cli import granf_in_process

SMALL = Path(__file__).parent / "scenes" / "validity-small.toml"


def test_builtin_scene_is_the_grid_of_the_issue():
    scene = scenes.load("validity")
    p = scenes.plan(scene)
    got = sorted((q["mass_ratio"], q["concentration_ratio"], q["size_ratio"], q["alpha"]) for q in p.points)
    alphas = (0.5, 0.6, 0.7, 0.8, 0.9, 0.95)
    want = [(mu, 1, 1, a) for mu, a in itertools.product((1, 2, 4, 10), alphas)]
    want += [(4, d, 1, a) for d, a in itertools.product((0.1, 1 / 3, 3), alphas)]
    want += [(1, 1, 2, a) for a in alphas] + [(10, 0.1, 1, 0.75), (10, 0.01, 1, 0.75)]
    assert got == sorted(want)
    ds = scene.methods.dsmc
    assert ds.tolerance == 0.002
    dsmc_tasks = [t for t in p.tasks if t.kind == "dsmc"]
    assert len(dsmc_tasks) == 50 and all(len(t.points) == 1 for t in dsmc_tasks)   # --workers spreads them
    assert set(dsmc_tasks[0].settings["observables"]) == set(validity.OBSERVABLES)
    assert scene.methods.theory.closures == ("sonine", "quadratic", "quadratic-a2", "quadratic-a2-strict", "scale-mixture-a2")
    assert scene.output.figure.kind == "validity"


@pytest.fixture(scope="module")
def small(tmp_path_factory):
    out = tmp_path_factory.mktemp("validity")
    result = scenes.run_scene(scenes.load(SMALL), out=str(out), progress=False)
    return result, out


def test_summary_is_the_relative_error_of_the_table(small):
    """Recomputed from validity-small.csv alone: the largest |theory/DSMC - 1|
    at alpha >= 0.6 (the alpha = 0.5 point apart) over families sampled in
    alpha (the single mu = 10, delta = 0.1 point apart), and N2 from P_zz - P_yy."""
    _, out = small
    rows = list(csv.DictReader(open(out / "validity-small.csv")))
    name = {"theory:two-temperature": "sonine", "theory:quadratic": "quadratic",
            "theory:quadratic-a2": "quadratic-a2", "theory:quadratic-a2-strict": "quadratic-a2-strict"}
    key = lambda r: (float(r["mass_ratio"]), float(r["concentration_ratio"]), float(r["alpha_12"]))  # noqa: E731
    dsmc = {key(r): r for r in rows if r["method"] == "dsmc"}
    sampled = [k for k in dsmc if k[0] != 10 and k[2] >= 0.6]
    summary = json.loads((out / "validity-small-summary.json").read_text())["summary"]
    assert set(summary) == set(name.values())
    for method, closure in name.items():
        theory = {key(r): r for r in rows if r["method"] == method}
        for q in validity.OBSERVABLES:
            worst = max(abs(float(theory[k][q]) / float(dsmc[k][q]) - 1) for k in sampled)
            assert summary[closure][q] == pytest.approx(worst, rel=1e-12), (closure, q)
        n2 = max(abs((float(theory[k]["P_zz"]) - float(theory[k]["P_yy"]))
                     / (float(dsmc[k]["P_zz"]) - float(dsmc[k]["P_yy"])) - 1) for k in sampled)
        assert summary[closure]["N2"] == pytest.approx(n2, rel=1e-12)
    assert summary["sonine"]["N2"] == pytest.approx(1.0, abs=1e-12)    # first Sonine: P_zz = P_yy


def test_errors_carry_the_dsmc_uncertainty(small):
    result, out = small
    pts = validity.points(result.rows)
    assert [p.sampled_in_alpha for p in pts] == [True, True, True, True, True, False]
    p = pts[0]
    for q in validity.OBSERVABLES:
        rel, err = p.relative_error("quadratic-a2", q)
        t, d, e = p.theory["quadratic-a2"][q], p.dsmc[q], p.dsmc_error[q]
        assert err == pytest.approx(abs(t / d) * e / abs(d), rel=1e-12) and 0 < err < 0.05
    points = json.loads((out / "validity-small-summary.json").read_text())["points"]
    assert len(points) == 6 and points[-1]["family"] == "mu=10, delta=0.1, w=1"


def test_figure_has_a_panel_per_quantity_and_one_for_the_tracer_points(small):
    _, out = small
    svg = (out / "validity-small.svg").read_text()
    assert svg.count('<g id="axes_') == len(validity.OBSERVABLES) + 1
    for c in ("sonine", "quadratic", "quadratic-a2"):
        assert f"<!-- {c} -->" in svg            # every theory in the legend
    assert (out / "validity-small-caption.txt").read_text().strip() == "small"


@pytest.mark.parametrize("override,flag", [
    ("output.figure.kind=bars", "output.figure.kind"),
    ("output.figure.x=alpha", "output.figure.x"),
])
def test_bad_validity_figures_are_refused_naming_the_key(capsys, override, flag):
    r = granf_in_process(capsys, "plan", str(SMALL), "--set", override)
    assert r.returncode == 2 and flag in r.stderr and len(r.stderr.strip().splitlines()) == 1


def test_validity_figure_needs_dsmc(tmp_path, capsys):
    text = SMALL.read_text().replace("[methods.dsmc]\ntolerance = 0.05\nseed = 3\n", "")
    path = tmp_path / "nodsmc.toml"
    path.write_text(text)
    r = granf_in_process(capsys, "plan", str(path))
    assert r.returncode == 2 and "output.figure.kind" in r.stderr and "[methods.dsmc]" in r.stderr


def test_validity_command_refuses_a_bad_tolerance_before_running(capsys, tmp_path):
    r = granf_in_process(capsys, "validity", "--tolerance", "0.5", "--out", str(tmp_path / "v"))
    assert r.returncode == 2 and "tolerance" in r.stderr and not (tmp_path / "v").exists()


def test_summary_of_a_point_without_a_state_is_nan():
    p = validity.ValidityPoint({"mass_ratio": 1, "concentration_ratio": 1, "size_ratio": 1, "alpha_11": 0.7,
                                "alpha_22": 0.7, "alpha_12": 0.7}, "f", True,
                               {q: 1.0 + 0.1 * k for k, q in enumerate(validity.OBSERVABLES)},
                               {q: 0.01 for q in validity.OBSERVABLES},
                               {"quadratic": {q: math.nan for q in validity.OBSERVABLES}})
    assert all(math.isnan(v) for v in validity.summary([p, p])["quadratic"].values())


@pytest.mark.parametrize("data, figure", [("docs/validity/validity.json", "docs/validity/validity.svg"),
                                          ("docs/validity-extended/extended.json",
                                           "docs/validity-extended/extended.svg"),
                                          ("docs/validity-cooling/cooling.json", "docs/validity-cooling/cooling.svg")])
def test_the_committed_validity_maps_redraw_bit_for_bit_from_their_data(data, figure, tmp_path):
    """`python -m granf.scenes.validity NAME.json FIGURE` redraws a map from
    its committed rows (no DSMC): the committed figure is that drawing."""
    from granf.scenes import validity
    out = tmp_path / "map.svg"
    assert validity.main([data, str(out)]) == 0
    assert out.read_bytes() == open(figure, "rb").read()


def test_the_map_puts_the_tracer_points_in_a_panel_of_their_own():
    import json

    from granf.scenes import validity
    pts = validity.points(json.load(open("docs/validity-extended/extended.json"))["rows"])
    tracer = [p for p in pts if validity._tracer(p)]
    assert {(p.mixture["mass_ratio"], p.mixture["concentration_ratio"]) for p in tracer} == \
        {(10.0, 0.01), (10.0, 0.03), (0.1, 0.01), (5.0, 0.05), (0.2, 0.05)}


@pytest.mark.parametrize("data", ["docs/validity/validity.json", "docs/validity-extended/extended.json"])
def test_the_map_tells_the_families_apart_in_greyscale(data):
    """Panels (g)-(i): the best closure along every family sampled in alpha,
    each family its own pair of marker and line style, all in black."""
    import matplotlib.pyplot as plt

    from granf.scenes import validity
    rows = json.load(open(data))["rows"]
    families = {p.family for p in validity.points(rows) if p.sampled_in_alpha and not validity._tracer(p)}
    fig = validity.figure_rows(rows)
    try:
        panels = [ax for ax in fig.axes if (ax.get_gid() or "").startswith("families:")]
        assert [ax.get_gid() for ax in panels] == [f"families:{q}" for q in validity.FAMILY_QUANTITIES]
        for ax in panels:
            lines = [ln for ln in ax.get_lines() if len(ln.get_xdata()) > 1]
            assert {ln.get_label() for ln in lines} == families
            marks = {(ln.get_marker(), ln.get_linestyle()) for ln in lines}
            assert len(marks) == len(lines) and {ln.get_color() for ln in lines} == {"k"}
    finally:
        plt.close(fig)


# --- the calibration data: the maps together, and the cooling map ------------------------------

MAPS = {"shear": ["docs/validity/validity.json", "docs/validity-extended/extended.json",
                  "docs/validity-extended/held-out.json"],
        "cooling": ["docs/validity-cooling/cooling.json", "docs/validity-cooling/held-out.json"]}


def _dsmc_rows(path):
    return [r for r in json.load(open(path))["rows"] if r["method"] == "dsmc"]


def test_the_committed_maps_hold_a_few_hundred_mixtures_in_both_flows():
    """Every map a DSMC row per mixture, the flows as their scenes say, and
    together a few hundred mixtures: unequal alphas, size and concentration
    ratios on both sides of 1, alpha down to 0.3, the tracer limits."""
    total = 0
    for flow, paths in MAPS.items():
        rows = []
        for path in paths:
            assert json.load(open(path))["flow"] == flow
            rows += _dsmc_rows(path)
        keys = {tuple(r[k] for k in validity._MIXTURE) for r in rows}
        total += len(keys)
        assert any(len({r["alpha_11"], r["alpha_22"], r["alpha_12"]}) == 3 for r in rows)
        for k in ("mass_ratio", "concentration_ratio", "size_ratio"):
            assert min(r[k] for r in rows) < 1 < max(r[k] for r in rows), (flow, k)
        assert min(min(r["alpha_11"], r["alpha_22"], r["alpha_12"]) for r in rows) == 0.3
        assert min(min(r["concentration_ratio"], 1 / r["concentration_ratio"]) for r in rows) == 0.01
    assert total >= 300


def test_every_dsmc_point_of_the_maps_measured_a2_with_its_error():
    for path in MAPS["shear"][1:] + MAPS["cooling"]:
        for r in _dsmc_rows(path):
            for i in (1, 2):
                assert math.isfinite(r[f"species{i}.a2"]) and 0 < r[f"species{i}.a2_err"] < 0.02, (path, r)


def _one_species_a2(alpha):
    """van Noije and Ernst's a2 for d dimensions, written out here apart from granf's: 16 (1 - a)(1 - 2 a^2) / (9 + 24 d - (41 - 8 d) a + 30 a^2 (1 - a))."""
    d = 3
    return 16 * (1 - alpha) * (1 - 2 * alpha**2) / (9 + 24 * d - (41 - 8 * d) * alpha + 30 * alpha**2 * (1 - alpha))


def test_one_species_dsmc_a2_against_van_noije_and_ernst():
    """The cooling map's one-species family: DSMC's a2 (both species are the
    same gas, so their mean) follows van Noije and Ernst's first-Sonine a2:
    within 0.003 of it for alpha >= 0.6 (a tenth of its largest value
    there), and below it at alpha = 0.3, where a2 is no longer small and
    the first Sonine approximation overestimates it."""
    pts = validity.one_species(validity.points(json.load(open("docs/validity-cooling/cooling.json"))["rows"], "cooling"))
    assert [validity._alpha_min(p) for p in pts] == [0.3, 0.4, 0.5, 0.6, 0.7, 0.8, 0.9, 0.95]
    for p in pts:
        a = validity._alpha_min(p)
        a2 = (p.dsmc["species1.a2"] + p.dsmc["species2.a2"]) / 2
        err = math.hypot(p.dsmc_error["species1.a2"], p.dsmc_error["species2.a2"]) / 2
        assert abs(p.dsmc["species1.a2"] - p.dsmc["species2.a2"]) < 3 * 2 * err      # one gas
        if a >= 0.6:
            assert abs(a2 - _one_species_a2(a)) < 0.003 + 2 * err, (a, a2, _one_species_a2(a))
    low = pts[0]
    assert (low.dsmc["species1.a2"] + low.dsmc["species2.a2"]) / 2 < _one_species_a2(0.3) - 0.005
    assert validity.van_noije_ernst_a2(0.3) == pytest.approx(_one_species_a2(0.3), rel=1e-14)


def test_the_cooling_map_draws_van_noije_and_ernst_beside_dsmc():
    """Panel (e): one species' a2 less van Noije and Ernst's, DSMC's points
    (their mean over the two identical species) and each a2 closure's line;
    panels (a)-(d), (f) the errors."""
    import matplotlib.pyplot as plt
    import numpy as np
    rows = json.load(open("docs/validity-cooling/cooling.json"))["rows"]
    fig = validity.cooling_figure_rows(rows)
    def one_species(method):
        return {r["alpha_11"]: r for r in rows if r["method"] == method and r["mass_ratio"] == 1
                and r["size_ratio"] == 1 and r["concentration_ratio"] == 1 and r["alpha_11"] == r["alpha_22"] == r["alpha_12"]}

    try:
        assert len(fig.axes) == 6
        ax = fig.axes[4]
        (dsmc,) = [c for c in ax.containers if c.get_label().startswith("DSMC")]
        x, y = (np.asarray(v, dtype=float) for v in dsmc.lines[0].get_data())
        one = one_species("dsmc")
        want = [(one[a]["species1.a2"] + one[a]["species2.a2"]) / 2 - _one_species_a2(a) for a in x]
        assert np.allclose(y, want, rtol=1e-12, atol=1e-15) and len(x) == 8
        best = {a: r["species1.a2"] for a, r in one_species("theory:scale-mixture-a2").items()}
        lines = [ln for ln in ax.get_lines() if len(ln.get_xdata()) == 8 and ln.get_marker() == "D"]
        assert len(lines) == 1
        lx, ly = (np.asarray(v, dtype=float) for v in lines[0].get_data())
        assert np.allclose(ly, [best[a] - _one_species_a2(a) for a in lx], rtol=1e-12, atol=1e-15)
    finally:
        plt.close(fig)
