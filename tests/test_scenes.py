"""Scenes: the schema and its errors, the planner, the effects the kernel runs
(proven by its counters), the built-in scenes and their outputs."""

import csv
import json
import math
import os
import subprocess
import sys

import numpy as np
import pytest

from granf import Mixture, dsmc, scenes
from granf.scenes import Scene
from granf_cli import granf
from scene_files import scene_text

BUILTIN = ["discussion", "fig1", "fig2", "fig3", "fig4", "fig5", "fig6", "fig7", "validity"]

COOLING_GAMMA = scene_text("cooling_gamma")


def scene_file(tmp_path, text, name="user"):
    path = tmp_path / f"{name}.toml"
    path.write_text(text.replace("OUT", str(tmp_path / "out")))
    return path


# --- the user's scene: only the effects it needs ------------------------------------------------

def test_user_cooling_scene_runs_only_the_effects_it_needs(tmp_path):
    result = scenes.run_scene(scenes.load(scene_file(tmp_path, COOLING_GAMMA)), progress=False)
    runs = [t for t in result.plan.tasks if t.kind == "dsmc"]
    assert len(runs) == 4                      # 2 concentration ratios x 2 DSMC alphas
    for t in runs:
        c = t.counters
        assert c["shear_updates"] == 0 and c["thermostat_rescales"] > 0
        acc = c["accumulations"]
        assert acc["tensor"] == 0 and acc["energy"] == 0 and acc["time_series"] == 0 and acc["histogram"] == 0
        assert acc["temperature"] > 0
    theory = [r for r in result.rows if r["method"] == "theory:two-temperature"]
    assert len(theory) == 20 and all(r["gamma"] > 1 for r in theory)   # the heavier species is hotter
    names = sorted(p.name for p in (tmp_path / "out").iterdir())
    assert names == [".granf-cache", "user-manifest.json", "user.csv", "user.json", "user.svg"]   # vector by default
    assert len(list((tmp_path / "out" / ".granf-cache").iterdir())) == 4     # one result per DSMC task
    header = (tmp_path / "out" / "user.csv").read_text().splitlines()[0].split(",")
    assert header[:7] == ["method", "mass_ratio", "concentration_ratio", "size_ratio", "alpha_11", "alpha_22",
                          "alpha_12"] and "gamma" in header and "gamma_err" in header
    dsmc_rows = [r for r in result.rows if r["method"] == "dsmc"]
    assert all("P_xy" not in r and "zeta_star" not in r for r in dsmc_rows)   # not measured, not reported


def test_measuring_the_tensor_and_zeta_switches_those_accumulations_on():
    m = Mixture.common_alpha(4, 1 / 3, 1, 0.8)
    full = dsmc.run(m, "shear", 1000, 1, measure_time=10, measure={"tensor": True, "energy": True})
    only_gamma = dsmc.run(m, "shear", 1000, 1, measure_time=10, measure={"tensor": False, "energy": False})
    a, b = full.details["counters"]["accumulations"], only_gamma.details["counters"]["accumulations"]
    assert a["tensor"] == a["temperature"] > 0 and a["energy"] > 0
    assert b["tensor"] == 0 and b["energy"] == 0 and b["temperature"] > 0
    assert full.details["counters"]["shear_updates"] > 0 and full.details["counters"]["thermostat_rescales"] == 0
    full_json, gamma_json = full.as_dict(), only_gamma.as_dict()      # what a run did not measure is not written
    assert "P_xy" in full_json and "P_xy" not in gamma_json and "zeta_star" not in gamma_json
    assert math.isnan(only_gamma.P_xy) and math.isnan(only_gamma.zeta_star) and "P_xy" not in only_gamma.errors
    # Every accepted collision of an inelastic pair has its energy accounted, two particles each.
    assert a["energy"] == 2 * sum(full.details["counters"]["collisions"].values())
    # The same physics: gamma agrees within the errors.
    assert abs(full["gamma"] - only_gamma["gamma"]) < 5 * np.hypot(full.error("gamma"), only_gamma.error("gamma"))


def test_an_elastic_pair_takes_the_fast_path_without_energy_accounting():
    m = Mixture(4, 1, 1, 0.8, 0.8, 1.0)
    r = dsmc.run(m, "cooling", 1000, 1, measure_time=10, measure={"tensor": False, "energy": True})
    c = r.details["counters"]
    assert c["collisions"]["12"] > 0
    assert c["accumulations"]["energy"] == 2 * (c["collisions"]["11"] + c["collisions"]["22"])


@pytest.mark.parametrize("flow", ["shear", "cooling"])
def test_effects_change_no_trajectory(flow):
    """From one state, one step sequence with and without the tensor and the
    energy accounting gives bit-identical velocities: the effects only measure.
    (In cooling the temperatures then come from the thermostat's own sums.)"""
    m = Mixture.common_alpha(4, 1 / 3, 1, 0.8)
    a = dsmc.Simulation(m, flow, 500, 2, seed=5)
    b = dsmc.Simulation(m, flow, 500, 2, seed=5)
    dt = a.time_step(0.05, 0.02)
    ma, ea = a.advance(40, dt, 4, dsmc.MEASURE_ALL)
    mb, eb = b.advance(40, dt, 4, 0)
    assert np.array_equal(a.velocities, b.velocities)
    assert np.allclose(ma[..., :3].sum(-1), mb[..., :3].sum(-1), rtol=1e-13)   # the same temperatures
    assert np.all(mb[..., 3:] == 0) and np.all(eb == 0) and np.any(ea != 0)


def test_a_theory_only_scene_never_loads_the_kernel(tmp_path):
    text = COOLING_GAMMA.split("[methods.dsmc]")[0] + '[output]\nfolder = "OUT"\n'
    path = scene_file(tmp_path, text)
    code = ("import sys; from granf import scenes; r = scenes.run_scene(scenes.load(sys.argv[1]), progress=False); "
            "print(len(r.rows), 'granf._kernel' in sys.modules)")
    out = subprocess.run([sys.executable, "-c", code, str(path)], capture_output=True, text=True, timeout=120)
    assert out.stdout.split() == ["20", "False"], out.stderr


def test_observables_of_the_same_run_share_one_run():
    text = COOLING_GAMMA.replace('quantities = ["gamma"]', 'quantities = ["gamma", "P_xx", "zeta_star"]') \
                        .replace('alpha = [0.6, 0.9]', 'alpha = [0.6, 0.6, 0.9]')
    p = scenes.plan(Scene.from_text(text, "s", "s.toml"))
    runs = [t for t in p.tasks if t.kind == "dsmc"]
    assert len(runs) == 4 and len({t.key for t in runs}) == 4
    assert all(t.effects["tensor"] and t.effects["energy"] for t in runs)
    assert sum(len(t.points) for t in runs) == 6   # the repeated alpha is served by the same run
    theory = [t for t in p.tasks if t.kind == "theory"]
    assert len(theory) == 2 and all(len(t.points) == 10 for t in theory)   # one task per line of the sweep


def test_shear_alpha_line_is_one_vectorised_theory_call():
    p = scenes.plan(scenes.load("fig3"))
    sonine = [t for t in p.tasks if t.kind == "theory" and not t.settings.get("closure")]
    assert len(sonine) == 3 and all(t.settings["vectorised"] and len(t.points) == 200 + 6 for t in sonine)
    # the line passes through the six DSMC alphas (compared there, not interpolated)
    assert all({0.5, 0.6, 0.7, 0.8, 0.9, 0.95} <= {q["alpha"] for q in t.points} for t in sonine)
    closures = [t for t in p.tasks if t.kind == "theory" and t.settings.get("closure")]
    assert sorted({t.settings["closure"] for t in closures}) == ["quadratic", "scale-mixture-a2"] and len(closures) == 6
    assert len([t for t in p.tasks if t.kind == "dsmc"]) == 18


def test_closures_in_a_scene_are_rows_of_their_own(tmp_path):
    """methods.theory.closures: each closure beyond first Sonine is a task of
    its own whose rows are granf.theory.closures' states; best is resolved;
    without sonine the first-Sonine approximations are not run."""
    from granf.theory.closures import cooling_state, steady_shear
    p = scenes.plan(scenes.load("fig3", overrides=['methods.theory.closures=["sonine", "best"]']))
    kinds = sorted({t.key.split("/")[1] for t in p.tasks if t.kind == "theory"})
    assert kinds == ["scale-mixture-a2", "two-temperature"]
    cool = scenes.load(scene_file(tmp_path, COOLING_GAMMA), overrides=['methods.theory.closures=["quadratic-a2"]'])
    rows = scenes.run_scene(cool, quick=True, progress=False, write=False).rows
    mine = [r for r in rows if r["method"] == "theory:quadratic-a2"]
    assert mine and not [r for r in rows if r["method"] == "theory:two-temperature"]
    for r in mine:
        m = Mixture(r["mass_ratio"], r["concentration_ratio"], r["size_ratio"], r["alpha_11"], r["alpha_22"],
                    r["alpha_12"])
        assert r["gamma"] == cooling_state(m, "quadratic-a2").gamma
    shear = scenes.load("fig3", overrides=['methods.theory.closures=["quadratic"]', "mixture.mass_ratio=[4]"])
    rows = scenes.run_scene(shear, quick=True, progress=False, write=False).rows
    mine = [r for r in rows if r["method"] == "theory:quadratic"]
    assert mine
    for r in mine[:3]:
        m = Mixture.common_alpha(4.0, 1.0, 1.0, r["alpha_12"])
        assert r["gamma"] == steady_shear(m, "quadratic").gamma


def test_layered_configuration_set_overrides_the_file(tmp_path):
    path = scene_file(tmp_path, COOLING_GAMMA)
    p = scenes.plan(scenes.load(path, overrides=["methods.dsmc.particles=2000", "mixture.mass_ratio=2"]))
    runs = [t for t in p.tasks if t.kind == "dsmc"]
    assert {t.settings["particles"] for t in runs} == {2000}
    assert {pt["mass_ratio"] for t in p.tasks for pt in t.points} == {2.0}
    out = granf("plan", str(path), "--set", "methods.dsmc.replicas=3", "--json")
    assert out.returncode == 0, out.stderr
    assert {t["settings"]["replicas"] for t in json.loads(out.stdout)["tasks"] if t["kind"] == "dsmc"} == {3}
    out = granf("plan", str(path), "--set", "mixture.zip=true")   # 2 concentrations cannot pair with 10 alphas
    assert out.returncode == 2 and out.stderr == (f"granf plan: error: {path}: mixture.zip: the zipped sweeps have "
                                                  "different lengths (concentration_ratio: 2, alpha: 10)\n")


def test_zip_pairs_sweeps_and_a_grid_multiplies_them():
    text = COOLING_GAMMA.replace('concentration_ratio = [0.3333333333333333, 3]', 'concentration_ratio = [0.5, 1, 2]') \
                        .replace('points = 10', 'points = 3')
    grid = scenes.plan(Scene.from_text(text, "s", "s.toml"))
    zipped = scenes.plan(Scene.from_text(text.replace("[mixture]", "[mixture]\nzip = true"), "s", "s.toml"))
    assert len(grid.points) == 9 and len(zipped.points) == 3
    assert [(p["concentration_ratio"], p["alpha"]) for p in zipped.points] == [(0.5, 0.5), (1.0, 0.725), (2.0, 0.95)]


# --- bad scenes: one line, status 2, nothing written -----------------------------------------------

BAD = [
    ("unknown key", COOLING_GAMMA.replace("[flow]", "colour = 3\n[flow]"), "mixture.colour: unknown key"),
    ("wrong type", COOLING_GAMMA.replace("mass_ratio = 4", 'mass_ratio = "four"'), "mixture.mass_ratio: must be a number"),
    ("alpha 1.5", COOLING_GAMMA.replace("to = 0.95", "to = 1.5"), "mixture.alpha.to: must lie in (0, 1]"),
    ("empty sweep", COOLING_GAMMA.replace("alpha = [0.6, 0.9]", "alpha = []"), "methods.dsmc.alpha: empty sweep"),
    ("malformed", COOLING_GAMMA.replace("[flow]", "[flow"), "malformed TOML"),
    ("unknown quantity", COOLING_GAMMA.replace('["gamma"]', '["gama"]'), "unknown quantity 'gama'"),
    ("unknown section", COOLING_GAMMA + "\n[extra]\nx = 1\n", "extra: unknown key"),
    ("unknown method", COOLING_GAMMA.replace("[methods.theory]", "[methods.magic]"), "methods.magic: unknown method"),
    ("shear-only quantity", COOLING_GAMMA.replace('["gamma"]', '["T_star"]'), "unknown quantity 'T_star'"),
    ("panel not observed", COOLING_GAMMA.replace('panels = [{ y = "gamma" }]', 'panels = [{ y = "P_xy" }]'),
     "is not observed"),
    ("log_x as a word", COOLING_GAMMA.replace('x = "alpha"', 'x = "alpha"\nlog_x = "no"'),
     "output.figure.log_x: must be true or false, got 'no'"),
    ("log_y as a word", COOLING_GAMMA.replace('{ y = "gamma" }', '{ y = "gamma", log_y = "yes" }'),
     "log_y: must be true or false"),
    ("title a number", COOLING_GAMMA.replace('x = "alpha"', 'x = "alpha"\ntitle = 5'),
     "output.figure.title: must be a string"),
    ("title unbalanced math", COOLING_GAMMA.replace('x = "alpha"', 'x = "alpha"\ntitle = "$\\\\alpha"'),
     "unbalanced $"),
    ("title bad math", COOLING_GAMMA.replace('x = "alpha"', 'x = "alpha"\ntitle = "$\\\\frac{1}$"'),
     "cannot typeset"),
    ("description bad math", COOLING_GAMMA.replace('description = "gamma', 'description = "$x^$ gamma'),
     "description: cannot typeset"),
    ("quantity twice", COOLING_GAMMA.replace('["gamma"]', '["gamma", "gamma"]'), "gamma given more than once"),
    ("unknown closure", COOLING_GAMMA.replace("[methods.theory]", '[methods.theory]\nclosures = ["cubic"]'),
     'methods.theory.closures: must be "all" or a non-empty list drawn from the registered theories sonine, '
     "quadratic, quadratic-a2, quadratic-a2-strict, scale-mixture-a2, best"),
    ("1e10-point grid", COOLING_GAMMA.replace("mass_ratio = 4", "mass_ratio = { from = 1, to = 10, points = 100000 }")
     .replace("points = 10 }", "points = 100000 }"), "a grid of 2e+10 points"),     # refused before it is built
]


@pytest.mark.parametrize("label,text,needle", BAD, ids=[b[0] for b in BAD])
def test_bad_scene_is_one_line_exit_2_and_writes_nothing(tmp_path, label, text, needle):
    path = scene_file(tmp_path, text)
    out = granf("run", str(path), "--quiet")
    assert out.returncode == 2, (out.stdout, out.stderr)
    assert out.stderr.count("\n") == 1 and "Traceback" not in out.stderr
    assert out.stderr.startswith(f"granf run: error: {path}: ") or "malformed" in out.stderr, out.stderr
    assert needle in out.stderr, out.stderr
    assert not (tmp_path / "out").exists()


def test_bad_scene_names_the_line_where_it_can(tmp_path):
    path = scene_file(tmp_path, COOLING_GAMMA.replace("mass_ratio = 4", "mass_ratio = -4"))
    out = granf("plan", str(path))
    assert out.returncode == 2 and "mixture.mass_ratio" in out.stderr and "(line 3)" in out.stderr, out.stderr


def test_unwritable_output_folder_is_refused_before_running(tmp_path):
    blocker = tmp_path / "a-file"
    blocker.write_text("")
    out = granf("run", "fig3", "--quick", "--quiet", "--out", str(blocker / "sub"))
    assert out.returncode == 2 and out.stderr.count("\n") == 1 and "not a directory" in out.stderr, out.stderr
    assert blocker.read_text() == ""


def test_bad_set_names_the_set(tmp_path):
    out = granf("plan", "fig3", "--set", "methods.dsmc.particles=-5")
    assert out.returncode == 2 and out.stderr == ("granf plan: error: --set methods.dsmc.particles=-5: must lie in "
                                                  "[8, 1e+07], got -5\n"), out.stderr
    out = granf("plan", "fig3", "--set", "nokey")
    assert out.returncode == 2 and "--set nokey: expected key=value" in out.stderr


def test_unknown_scene_name_is_one_line():
    out = granf("run", "fig9")
    assert out.returncode == 2 and "fig9" in out.stderr and out.stderr.count("\n") == 1


# --- built-in scenes ---------------------------------------------------------------------------------

def test_granf_scenes_lists_the_builtins_and_shows_one():
    out = granf("scenes")
    assert [line.split()[0] for line in out.stdout.splitlines()] == BUILTIN
    shown = granf("scenes", "--show", "fig3").stdout
    assert Scene.from_text(shown, "fig3", "shown").data == scenes.load("fig3").data   # copy, edit, run


@pytest.mark.parametrize("name", BUILTIN)
def test_every_builtin_scene_runs_quick_and_writes_its_outputs(tmp_path, name):
    result = scenes.run_scene(scenes.load(name), quick=True, out=str(tmp_path), progress=False)
    files = sorted(p.name for p in tmp_path.iterdir())
    assert f"{name}.csv" in files and f"{name}.json" in files
    figure = tmp_path / f"{name}.svg"               # the built-in figures are vector
    text = figure.read_text(encoding="utf-8")
    assert "<svg" in text[:2000] and len(text) > 20_000
    assert oct(figure.stat().st_mode & 0o777) != oct(0o600)
    caption = scenes.load(name).output.figure.caption
    assert (tmp_path / f"{name}-caption.txt").exists() == bool(caption)
    rows = list(csv.DictReader((tmp_path / f"{name}.csv").open()))
    assert rows and {r["method"] for r in rows} >= {"dsmc"}
    assert not [p for p in files if p.startswith(".") and p != ".granf-cache"]     # no temporary left behind
    assert not [p for p in (tmp_path / ".granf-cache").iterdir() if not p.name.endswith(".json")]
    assert json.loads((tmp_path / f"{name}.json").read_text())["outputs"] == result.outputs


def test_fig4_points_agree_with_the_theory_where_the_paper_says(tmp_path):
    """A full-budget fig4 point (mu = 1, alpha = 0.9): DSMC -P_xy within 2%
    of the first-Sonine value, with an error bar below 1%."""
    result = scenes.run_scene(scenes.load("fig4", overrides=["mixture.mass_ratio=1", "methods.dsmc.alpha=[0.9]"]),
                              out=str(tmp_path), progress=False)
    d = next(r for r in result.rows if r["method"] == "dsmc")
    t = min((r for r in result.rows if r["method"].startswith("theory")), key=lambda r: abs(r["alpha_12"] - 0.9))
    assert d["P_xy_err"] < 0.01 * abs(d["P_xy"])
    assert abs(d["P_xy"] / t["P_xy"] - 1) < 0.02 + 3 * d["P_xy_err"] / abs(d["P_xy"])


def test_cli_run_prints_where_outputs_landed(tmp_path):
    out = granf("run", "fig3", "--quick", "--quiet", "--out", str(tmp_path))
    assert out.returncode == 0, out.stderr
    assert out.stdout.splitlines() == [f"wrote {tmp_path}/fig3{ext}" for ext in (".csv", ".svg", "-caption.txt",
                                                                               "-manifest.json", ".json")]
    js = granf("run", "fig3", "--quick", "--quiet", "--out", str(tmp_path), "--json")
    d = json.loads(js.stdout)
    assert {t["kind"] for t in d["tasks"]} == {"theory", "dsmc"} and d["outputs"]
    assert all("counters" in t and "effects" in t and "predicted_seconds" in t for t in d["tasks"])


def test_a_scene_asks_a2_and_a_sized_run_measures_it(tmp_path):
    """species.a2 in [observe]: the DSMC task, sized to a tolerance, measures
    the distribution (and nothing a2 does not need); each theory row carries
    its a2 where it has one (the a2 closures), none where it has not."""
    text = """
[mixture]
mass_ratio = 2
alpha = 0.7
[flow]
kind = "shear"
[observe]
quantities = ["T_star", "species.a2"]
[methods.theory]
closures = ["sonine", "scale-mixture-a2"]
[methods.dsmc]
tolerance = 0.02
[output]
folder = "OUT"
table = true
"""
    result = scenes.run_scene(scenes.load(scene_file(tmp_path, text)), progress=False)
    (task,) = [t for t in result.plan.tasks if t.kind == "dsmc"]
    assert task.effects["distribution"] and not task.effects["tensor"]
    assert task.counters["accumulations"]["histogram"] > 0 and task.counters["accumulations"]["tensor"] == 0
    rows = {r["method"]: r for r in result.rows}
    assert math.isfinite(rows["dsmc"]["species1.a2"]) and 0 < rows["dsmc"]["species1.a2_err"] < 0.05
    assert rows["theory:two-temperature"].get("species1.a2") is None
    best = rows["theory:scale-mixture-a2"]["species1.a2"]
    assert abs(best - rows["dsmc"]["species1.a2"]) < 0.05 + 2 * rows["dsmc"]["species1.a2_err"]


def test_distribution_reports_histograms_and_a2():
    m = Mixture.common_alpha(1, 1, 1, 0.8)
    r = dsmc.run(m, "cooling", 2000, 1, measure_time=20, measure={"tensor": False, "energy": False,
                                                                   "distribution": True})
    d = r.details["distribution"]
    assert d["snapshots"] > 0 and r.details["counters"]["accumulations"]["histogram"] == 2000 * d["snapshots"]
    dens = np.array(d["density"])
    assert dens.shape == (2, 3, 80) and np.allclose((dens * np.diff(d["edges"])).sum(-1), 1)
    # alpha = 0.8 one-component-like mixture: a2 small and positive-ish, far from the Maxwellian's
    # sampling noise only in sign; its size is what the Sonine theory assumes small.
    assert all(abs(a) < 0.1 for a in d["a2"])


def test_scenes_whose_names_hold_dots_write_their_own_files(tmp_path):
    """v1.5.toml and v1.7.toml: each writes v1.5.csv / v1.7.csv (Path.with_suffix
    would make both v1.csv, the second over the first)."""
    text = scene_text("dotted")
    for name in ("v1.5", "v1.7"):
        scenes.run_scene(scenes.load(scene_file(tmp_path, text, name)), progress=False)
    written = sorted(p.name for p in (tmp_path / "out").iterdir() if p.is_file())
    assert {"v1.5.csv", "v1.7.csv", "v1.5.json", "v1.7.json"} <= set(written) and "v1.csv" not in written


def test_the_series_gives_the_cooling_rates_from_the_steady_balances(tmp_path):
    """zeta_star, zeta_1, zeta_2 of the series (from a* P_i,xy* + (3/2) gamma_i
    zeta_i* = 0, Eq. 2.19) against the theory's own (from the collision
    integrals) near the elastic limit, where the series converges; an empty
    column before."""
    text = scene_text("series_cooling_rates")
    result = scenes.run_scene(scenes.load(scene_file(tmp_path, text, "zeta")), progress=False, write=False)
    rows = {(r["method"], r["alpha_12"]): r for r in result.rows}
    for alpha in (0.99, 0.995):
        th, se = rows[("theory:two-temperature", alpha)], rows[("series", alpha)]
        for k in ("zeta_star", "zeta_1", "zeta_2"):
            assert se[k] == pytest.approx(th[k], rel=1e-6), (alpha, k, se[k], th[k])
        assert se["species1.zeta"] == se["zeta_1"]


CACHE_SCENE = scene_text("cache")


@pytest.mark.parametrize("damage", ["[]", "null", "incomplete", "folder", "cache is a file"])
def test_a_damaged_cache_costs_a_recomputation_not_the_run(tmp_path, damage):
    """Cache entries that are [], null, a dict without the payload, a folder,
    and .granf-cache itself a file: the run still gives the same numbers
    (recomputed; an entry it cannot write is a warning). Tracebacks before."""
    import warnings as _warnings
    path = scene_file(tmp_path, CACHE_SCENE, "cache")
    first = scenes.run_scene(scenes.load(path), progress=False)
    root = tmp_path / "out" / ".granf-cache"
    (entry,) = root.glob("*.json")
    if damage == "cache is a file":
        for p in root.iterdir():
            p.unlink()
        root.rmdir()
        root.write_text("")
    elif damage == "folder":
        entry.unlink()
        entry.mkdir()
    else:
        entry.write_text({"[]": "[]", "null": "null", "incomplete": json.dumps({"hash": entry.stem})}[damage])
    with _warnings.catch_warnings():
        _warnings.simplefilter("ignore")
        again = scenes.run_scene(scenes.load(path), progress=False)
    pick = lambda res: [(r["method"], r["gamma"], r["gamma_err"]) for r in res.rows]  # noqa: E731
    assert pick(again) == pick(first)


def test_the_series_leaves_points_beyond_its_radius_empty_and_says_so(tmp_path):
    """Orders 2 and 5 of mu = 10 from alpha = 0.3 wrote P_yy* = -2.63 and
    gamma = -10.98 into the table, or failed with a math domain error:
    beyond the estimated radius the cells are empty, with one warning per
    task, and every value written is a realizable state."""
    from granf.errors import GranfWarning
    text = scene_text("series_radius")
    for order in (2, 5):
        scene = scenes.load(scene_file(tmp_path, text.replace("{order}", str(order)), f"radius{order}"))
        with pytest.warns(GranfWarning, match="radius of convergence.*left empty") as caught:
            result = scenes.run_scene(scene, progress=False, write=False)
        assert len([w for w in caught if "left empty" in str(w.message)]) == 1
        rows = {r["alpha_12"]: r for r in result.rows if r["method"] == "series"}
        assert "gamma" not in rows[0.3] and "T_star" not in rows[0.3]          # empty, not garbage
        assert rows[0.99]["gamma"] > 1 and rows[0.99]["T_star"] > 0
        for r in rows.values():
            if "gamma" in r:
                assert r["gamma"] > 0 and r["T_star"] > 0 and r["P_yy"] > 0 and r["P_xy"] ** 2 < r["P_yy"] * 3


KEYED_SCENE = scene_text("cache_key")

# Every input that decides a DSMC task's result, as a scene override: each must change the key.
DECIDING = ["mixture.mass_ratio=5", "mixture.concentration_ratio=0.6", "mixture.size_ratio=1.4",
            "mixture.alpha_11=0.7", "mixture.alpha_22=0.7", "mixture.alpha_12=0.7", "flow.kind=cooling",
            "methods.dsmc.particles=1200", "methods.dsmc.replicas=3", "methods.dsmc.seed=4",
            "methods.dsmc.measure_time=21", "methods.dsmc.collision_step=0.02",
            "methods.dsmc.initial_temperature=2", "methods.dsmc.tolerance=0.05",
            "methods.dsmc.allow_coarse=true", "observe.quantities=[\"P_xy\", \"zeta_star\"]",
            "observe.time_series=[\"T_star\"]", "observe.distribution=true", "methods.dsmc.seed_per_task=false",
            "methods.dsmc.start=maxwellian"]


def _dsmc_hashes(path, overrides=()):
    from granf.scenes.cache import spec_hash
    from granf.scenes.tasks import dsmc_spec
    scene = scenes.load(path, overrides=list(overrides))
    p = scenes.plan(scene)
    return [spec_hash(dsmc_spec(t, scene.flow, scene.data["methods"]["dsmc"]["allow_coarse"]))
            for t in p.tasks if t.kind == "dsmc"]


@pytest.mark.parametrize("override", DECIDING)
def test_every_input_of_a_dsmc_task_is_in_its_cache_key(tmp_path, override):
    """A key that ignores the seed, the particle count or any other input
    serves one run's result for another; changed one at a time, each input
    changes the key (and the values the run computes)."""
    path = scene_file(tmp_path, KEYED_SCENE)
    (base,) = _dsmc_hashes(path)
    (changed,) = _dsmc_hashes(path, [override])
    assert changed != base, override


@pytest.mark.parametrize("override", ["methods.dsmc.threads=2", "output.folder=\"elsewhere\"",
                                      "description=\"other words\""])
def test_what_does_not_decide_a_result_is_not_in_its_cache_key(tmp_path, override):
    path = scene_file(tmp_path, KEYED_SCENE)
    assert _dsmc_hashes(path) == _dsmc_hashes(path, [override])


# --- the typed scene --------------------------------------------------------------------------

def test_a_scene_is_typed_and_frozen():
    import dataclasses

    from granf.scenes.spec import DSMCMethod, Figure, SceneSpec
    s = scenes.load("fig2")
    assert isinstance(s.spec, SceneSpec) and isinstance(s.methods.dsmc, DSMCMethod)
    assert isinstance(s.output.figure, Figure) and s.output.figure.x == "dissipation_inverse"
    assert s.methods.dsmc.sweeps["alpha"] == (0.5, 0.6, 0.7, 0.8, 0.9, 0.95) and s.methods.series is None
    with pytest.raises(dataclasses.FrozenInstanceError):
        s.methods.dsmc.particles = 3        # type: ignore[misc]
    # what the planner reads is the typed value: a --set reaches it
    s = scenes.load("fig2", overrides=["methods.dsmc.particles=2000"])
    assert s.methods.dsmc.particles == 2000
    assert {t.settings["particles"] for t in scenes.plan(s).tasks if t.kind == "dsmc"} == {2000}


def test_the_defaults_file_names_only_fields_of_the_typed_scene():
    """granf/scenes/defaults.toml holds the defaults; every key it gives is a
    field of granf/scenes/spec.py, and every field without a default there
    is one a scene must give or that means 'the flow's own' (None)."""
    import dataclasses
    import tomllib
    from pathlib import Path

    import granf.scenes.schema as schema
    from granf.scenes import spec
    with open(Path(schema.__file__).with_name("defaults.toml"), "rb") as fh:
        d = tomllib.load(fh)
    for name, cls in (("theory", spec.TheoryMethod), ("series", spec.SeriesMethod), ("dsmc", spec.DSMCMethod)):
        fields = {f.name for f in dataclasses.fields(cls)} - {"sweeps"}
        assert set(d["method"][name]) <= fields, name
        assert fields - set(d["method"][name]) <= {"collision_step"}, name
    assert set(d["figure"]) <= {f.name for f in dataclasses.fields(spec.Figure)}
    assert set(d["panel"]) <= {f.name for f in dataclasses.fields(spec.Panel)}
    assert set(d["scene"]) == {"description", "mixture", "flow", "observe", "methods", "output"}
    # a scene with nothing but a method takes them
    s = Scene.from_dict({"methods": {"dsmc": {}}})
    assert (s.methods.dsmc.particles, s.methods.dsmc.collision_step) == (d["method"]["dsmc"]["particles"], None)
    assert s.observe.quantities == tuple(d["scene"]["observe"]["quantities"])


def test_fig1_starts_from_maxwellians_at_one_temperature_and_writes_only_what_it_measured(tmp_path):
    """The paper's Fig. 1 experiment (Eq. 4.2): every run starts at gamma =
    1; its time series holds T*, a*, gamma and no pressure column (the run
    does not measure the tensor: the kernel's P there is the trace alone)."""
    result = scenes.run_scene(scenes.load("fig1"), quick=True, progress=False, out=str(tmp_path))
    assert len(result.time_series) == 3
    (r, *_) = result.dsmc_results.values()
    n1, n2 = r.details["settings"]["N1"], r.details["settings"]["N2"]
    sigma = (2 / (3 * n1) + 2 / (3 * n2)) ** 0.5                   # of a sampled gamma: 7.7% at N = 600
    for ts in result.time_series:
        assert ts["reduced_time"][0] == 0.0                         # the first row is the starting state
        assert abs(ts["gamma"][0] - 1) < 4 * sigma, ts["gamma"][:3]  # the theory's start had gamma = 1.8
        assert not any(k.startswith("P_") for k in ts) and "zeta_star" not in ts
    header = (tmp_path / "fig1-time-series.csv").read_text().splitlines()[0].split(",")
    assert "T_star" in header and not any(h.startswith("P_") for h in header)
    assert all(r.details["settings"]["start"] == "maxwellian" for r in result.dsmc_results.values())


def test_a_sized_task_is_predicted_from_its_error_constants():
    """granf plan's sized DSMC task: the work of its main run scales as
    1/tolerance^2 (Eq. (1) of granf.accuracy.model), a scarce species costs
    more, and CPU seconds are the wall seconds times the cores it keeps busy."""
    from granf import Mixture
    from granf.accuracy.sized import predicted_work
    m = Mixture.common_alpha(4, 1, 1, 0.7)
    obs = ("gamma", "P_xy")
    (w1, p1, _), (w2, p2, _) = predicted_work(m, "shear", obs, 0.002, 8), predicted_work(m, "shear", obs, 0.001, 8)
    assert p1 == p2 and w2 / w1 == pytest.approx(4, rel=0.05)            # the transient is a small share
    scarce, _, _ = predicted_work(Mixture.common_alpha(4, 0.1, 1, 0.7), "shear", obs, 0.002, 8)
    assert scarce > 3 * w1
    p = scenes.plan(scenes.load("fig5"))
    sized = [t for t in p.tasks if t.kind == "dsmc"]
    assert all(t.cores == min(8, os.cpu_count() or 1) for t in sized)
    assert p.predicted_cpu_seconds == pytest.approx(p.predicted_seconds + sum(t.predicted_seconds * (t.cores - 1)
                                                                              for t in p.tasks))
