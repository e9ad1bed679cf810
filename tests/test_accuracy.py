"""What accuracy costs (granf.accuracy): the statistical error falls as
work^-1/2 on a seeded ladder, runs sized to a tolerance meet it and their
predicted time, the time-step bias fit recovers a bias put in on purpose,
and the CLI of `granf cost` and `granf dsmc --tolerance`."""

import json
import math

import pytest

from granf import Mixture, dsmc
from granf.accuracy import TIME_STEP_BIAS, run_to_tolerance
from granf.accuracy.cost import fit_linear, fit_power_law
from granf_cli import granf
from scene_files import scene_text

MIXTURE = Mixture(10, 1, 1, 0.75, 0.75, 0.75)     # the paper's mixture




def test_statistical_error_falls_as_the_inverse_square_root_of_work():
    work, errors = [], []
    for n, T in ((1000, 25), (2000, 50), (4000, 100), (8000, 200)):     # four times the work per rung
        for seed in (1, 2):
            r = dsmc.run(MIXTURE, particles=n, replicas=4, measure_time=T, seed=seed,
                         measure={"tensor": True, "energy": False})
            work.append(n * 4 * r.details["counters"]["measured_reduced_time"])
            errors.append(r.error("P_xy") / abs(r.values["P_xy"]))
    fit = fit_power_law(work, errors)
    assert fit["exponent_err"] < 0.1                                  # resolved well enough to tell
    assert abs(fit["exponent"] + 0.5) < 2.5 * fit["exponent_err"], fit  # -1/2 within its uncertainty


def test_runs_sized_to_a_tolerance_meet_it_and_their_predicted_work():
    """Over four seeds: each run's worst error within 1.5 x of the tolerance,
    and the predicted work (reduced time, transient included, at the
    predicted particles and replicas) within 2 x of what the run used (the
    median over the seeds). Work, not seconds: the seconds are this work
    times a rate measured on a shared machine, which is no property of the
    model (speed lives in benchmarks/bench_accuracy.py)."""
    tol = 0.0015
    ratios = []
    for seed in (1, 2, 3, 4):
        predictions = []
        r = run_to_tolerance(MIXTURE, tol, ("P_xy", "gamma"), seed=seed, on_prediction=predictions.append)
        t = r.details["counters"]["tolerance"]
        worst = max(t["achieved"].values())
        assert tol / 1.5 <= worst <= 1.5 * tol, (seed, t["achieved"])
        (budget,) = predictions                       # announced once, before the long run
        assert budget.particles == r.details["settings"]["particles"] and budget.replicas == r.details["settings"]["replicas"]
        used = r.details["counters"]["measured_reduced_time"] + r.details["counters"]["transient_reduced_time"]
        ratios.append((budget.measure_time + budget.transient) / used)
    ratios.sort()
    median = (ratios[1] * ratios[2]) ** 0.5
    assert 0.5 <= median <= 2.0, ratios


def test_the_time_step_bias_fit_recovers_a_bias_put_in_on_purpose():
    """Deliberately large steps (0.1 ... 0.4 of a mean free time) bias gamma
    low by about 3% per unit step: the fit finds the sign and the size
    (averaged over 400 reduced times the slope is 4-5 of its standard
    errors; over 200, 1.7-2.7 at seeds 7 and 8)."""
    steps, values, weights = [], [], []
    for step in (0.4, 0.2, 0.1):
        r = dsmc.run(MIXTURE, particles=4000, replicas=4, measure_time=400, seed=7, collision_step=step,
                     shear_step=0.99, measure={"tensor": False, "energy": False})
        steps.append(step)
        values.append(r.values["gamma"])
        weights.append(1 / r.error("gamma") ** 2)
    a, b, sa, sb = fit_linear(steps, values, weights)
    c, c_err = b / a, sb / a
    assert c < 0 and abs(c) > 3 * c_err                         # the sign, resolved
    assert 0.5 < abs(c) / TIME_STEP_BIAS["gamma"] < 2.0, c      # and the order of the stored constant


def test_a_tolerance_below_the_time_step_bias_is_refused():
    out = granf("dsmc", "--tolerance", "0.0005", "--quantities", "gamma", "--collision-step", "0.05")
    assert out.returncode == 2 and out.stdout == ""
    assert out.stderr == ("granf dsmc: error: --tolerance 0.0005 is below the time-step bias of gamma at "
                          "--collision-step 0.05 (about 0.0016): reduce --collision-step to 0.0054 or less, or "
                          "leave it out to have it chosen\n")


def test_granf_dsmc_tolerance_prints_its_prediction_on_stderr_and_keeps_json_clean():
    out = granf("dsmc", "--tolerance", "0.003", "--quantities", "P_xy,gamma", "--json")
    assert out.returncode == 0, out.stderr
    (line,) = out.stderr.splitlines()
    assert line.startswith("granf dsmc: tolerance 0.003: ") and "predicted relative errors P_xy" in line
    d = json.loads(out.stdout)
    t = d["counters"]["tolerance"]
    assert t["requested"] == 0.003 and set(t["achieved"]) == {"P_xy", "gamma"}
    assert d["settings"]["particles"] == t["prediction"]["particles"]
    assert all(abs(d[k + "_err"] / d[k]) == pytest.approx(t["achieved"][k]) for k in ("P_xy", "gamma"))


def test_granf_cost_quick_reports_every_method_with_its_fit(tmp_path):
    fig = tmp_path / "cost.png"
    out = granf("cost", "--quick", "--json", "--figure", str(fig), "--target", "0.001")
    assert out.returncode == 0, out.stderr
    assert out.stderr.startswith("granf cost: budget: ")     # announced before the ladder runs
    d = json.loads(out.stdout)
    names = {(m["name"], m["observable"]) for m in d["methods"]}
    assert {("dsmc", "P_xy"), ("dsmc", "gamma"), ("pade", "gamma"), ("theory", "P_xy")} <= names
    # alpha = 0.75 is beyond the truncated series' radius (1 - alpha^2 = 0.44 against about 0.3): not
    # drawn, and said so
    radius = d["series_radius"]
    assert not radius["inside"] and radius["dissipation"] > radius["radius_in_dissipation"]
    assert ("series", "gamma") not in names and any("radius of convergence" in n for n in d["notes"])
    for m in d["methods"]:
        assert m["points"] and all({"seconds", "error"} <= set(p) for p in m["points"])
        if m["name"] == "dsmc":
            f = m["fit"]
            assert set(f) == {"law", "constant", "exponent", "exponent_err"}
            assert f["exponent"] < 0.0                  # more seconds, smaller errors
            # Against work the law is the statistical one, N R T^(-1/2); against
            # seconds the quick rungs are steeper, as their fixed cost is amortised.
            # The fit weighs the errors as exact, but each is itself an estimate
            # (good to 10-20% at the quick rungs' lengths), so over their 55x in
            # work the exponent is known to about 0.05: 0.15 tells -1/2 from 0 and -1.
            w = m["fit_work"]
            assert abs(w["exponent"] + 0.5) < max(3 * w["exponent_err"], 0.15), w
            assert all("particles" in p and "replicas" in p and "measure_time" in p for p in m["points"])
        if m["name"] == "theory":
            assert m["points"][0]["error"] < 1e-13     # the solver against its 50-digit reference
        if m["name"] not in ("dsmc", "series", "pade"):   # every theory at its calibrated model error too
            p = m["points"][0]
            assert p["calibrated"] is True and 0 < p["model_error"] < 0.05, (m["name"], p)
    # seconds = start-up + cost x work, fitted over the ladder; the -1/2 law over work; the run for --target
    sm = d["seconds_model"]
    assert sm["seconds_per_work"] > 0 and abs(sm["startup_seconds"]) < sm["measured_seconds"][1]
    # (how well it fits is a property of the machine's load: benchmarks/, not here)
    tg = d["target"]
    assert tg["error"] == 0.001 and tg["particles"] >= 2000 and tg["predicted_seconds"] > sm["measured_seconds"][1]
    for m in d["methods"]:
        if m["name"] in ("series", "pade", "theory"):      # against DSMC, at their full cost
            assert all(p["error_vs_dsmc"] >= 0 and p["full_seconds"] >= p["seconds"] for p in m["points"])
    floor = d["first_sonine_model_error"]["gamma"]
    assert floor["relative"] > 3 * floor["relative_err"]   # the first-Sonine gamma is measurably off at alpha = 0.75
    assert fig.read_bytes()[:8] == b"\x89PNG\r\n\x1a\n"
    # the figure as a referee reads it: no symbol on another (seeds of one budget at one
    # symbol, theories of the same cost and error side by side)
    import matplotlib.pyplot as plt
    from granf import Mixture
    from granf.accuracy import figure as cost_figure
    from granf.accuracy.cost import CostReport
    from figure_checks import off_the_page, overlapping_symbols
    report = CostReport(Mixture(**d["mixture"]), tuple(d["observables"]), d["methods"], d["biases"], d["transient"],
                        d["error_model"], d["first_sonine_model_error"], d["seconds"], d["quick"], d["notes"],
                        d["series_radius"], d["seconds_model"], d["target"])
    drawn = cost_figure.figure(report)
    try:
        drawn.canvas.draw()
        assert overlapping_symbols(drawn) == [] and off_the_page(drawn) == []
    finally:
        plt.close(drawn)
    assert d["transient"]["reduced_time_median"] > 0 and math.isfinite(d["seconds"])


SCENE = scene_text("sized_point")


def test_a_scene_with_a_tolerance_sizes_its_runs(tmp_path):
    from granf import scenes
    from granf.scenes.schema import Scene
    text = SCENE.replace("OUT", str(tmp_path)).replace("QUANTITIES", '["P_xy", "gamma"]')
    result = scenes.run_scene(Scene.from_text(text, "sized", "sized.toml"), progress=False)
    (r,) = result.dsmc_results.values()
    t = r.details["counters"]["tolerance"]
    assert t["requested"] == 0.004 and set(t["observables"]) == {"P_xy", "gamma"}
    # the budget fits in the pilot's particles, so the pilot is the run: its
    # fixed length for gamma (240 reduced times) may land below the tolerance
    assert t["pilot"]["reused"] and max(t["achieved"].values()) <= 0.004
    (row,) = [x for x in result.rows if x["method"] == "dsmc"]
    assert row["P_xy_err"] / abs(row["P_xy"]) == pytest.approx(t["achieved"]["P_xy"])
    with pytest.raises(scenes.SceneError, match="methods.dsmc.tolerance: needs one of"):
        Scene.from_text(text.replace('["P_xy", "gamma"]', '["species.T_over_T"]'), "s", "s.toml")


def test_granf_cost_takes_a_scene_first_point_and_its_quantities():
    out = granf("cost", "fig4", "--quick", "--json")
    assert out.returncode == 0, out.stderr
    d = json.loads(out.stdout)
    assert d["observables"] == ["P_xy", "P_xx", "P_yy", "P_zz"]          # fig4's quantities
    m = d["mixture"]
    assert (m["mass_ratio"], m["alpha_12"]) == (10.0, 0.4)              # the first point of its sweep
    assert {x["observable"] for x in d["methods"] if x["name"] == "dsmc"} == set(d["observables"])


def test_a_budget_within_the_pilots_particles_continues_the_pilot():
    """At 1% on P_xy the budget is the pilot's 2000 particles and 4 replicas:
    the pilot is continued, not repeated, so the sized result is the pilot's
    own run to the bit (the pilot's seed, transient and samples), at the cost
    of the pilot alone; at 0.4% it extends the pilot, whose transient is not
    paid again."""
    from granf.accuracy.sized import measure_for
    from granf.seeds import derived_seed
    r = run_to_tolerance(MIXTURE, 0.01, ("P_xy",), seed=3)
    t = r.details["counters"]["tolerance"]
    assert t["pilot"]["reused"] and t["extensions"] == 0 and r.details["settings"]["particles"] == 2000
    pilot = dsmc.run(MIXTURE, particles=2000, replicas=4, seed=derived_seed(3, "pilot"), measure_time=60,
                     collision_step=0.01, measure=measure_for(("P_xy",)))
    assert r.values == pilot.values and r.errors == pilot.errors
    assert t["seconds"] == t["pilot"]["wall_seconds"]
    r = run_to_tolerance(MIXTURE, 0.004, ("P_xy",), seed=3)
    t = r.details["counters"]["tolerance"]
    assert t["pilot"]["reused"] and t["extensions"] >= 1 and max(t["achieved"].values()) <= 0.004
    # the transient is not paid again: MSER, reading the longer series, may end it earlier, never later
    assert r.details["counters"]["transient_reduced_time"] <= t["pilot"]["transient_reduced_time"] + 1e-9
    assert r.details["counters"]["measured_reduced_time"] > t["pilot"]["measure_time"]      # extended, not repeated


def test_a_tolerance_not_met_says_so(monkeypatch):
    """Seed 2 misses 0.1% on P_xy at its first measurement (1.05 x); with no
    extension allowed the run must say it missed, not print its number as if
    it were the tolerance: met False, a ResultCaveat, and the report's line."""
    from granf.accuracy import sized
    from granf.errors import ResultCaveat
    from granf.report import dsmc_caveats
    monkeypatch.setattr(sized, "_MAX_EXTENSIONS", 0)
    with pytest.warns(ResultCaveat, match="tolerance 0.001 not met after 0 extensions: P_xy 0.1"):
        r = run_to_tolerance(MIXTURE, 0.001, ("P_xy",), seed=2)
    t = r.details["counters"]["tolerance"]
    assert t["met"] is False and t["achieved"]["P_xy"] > 0.001
    assert any(line.startswith("tolerance 0.001 not met") for line in dsmc_caveats(r.details["counters"]))
    monkeypatch.setattr(sized, "_MAX_EXTENSIONS", 6)
    r = run_to_tolerance(MIXTURE, 0.001, ("P_xy",), seed=2)
    assert r.details["counters"]["tolerance"]["met"] is True and not dsmc_caveats(r.details["counters"])


def test_pooled_error_constants_scatter_less_than_one_runs():
    """ErrorModel.pooled: K from two pilot-sized runs of 16 seed pairs. One
    run's log K scatters by 0.4-0.6 (its correlation time is short-sampled);
    pooled with an equal run's it must scatter about 1/sqrt(2) as much (0.69
    and 0.54 here), which is what lets a sized run's extension trust neither
    estimate alone. Keeping one of the two fails."""
    import numpy as np
    from granf.accuracy import ErrorModel
    obs = ("P_xy", "T_star")
    single, pooled = [], []
    for s in range(1, 17):
        a, b = (ErrorModel.from_run(dsmc.run(MIXTURE, particles=2000, replicas=4, measure_time=60, seed=seed,
                                             energy=False), obs) for seed in (s, 1000 + s))
        single.append([math.log(a.K[k]) for k in obs])
        pooled.append([math.log(a.pooled(b).K[k]) for k in obs])
    ratio = np.std(pooled, axis=0, ddof=1) / np.std(single, axis=0, ddof=1)
    assert np.all(ratio < 0.85), ratio


def test_a_sized_run_depends_only_on_its_inputs_not_the_core_count():
    """The same tolerance, observables and seed on 1 and on 3 threads: the
    same particles, replicas and averaging, so the same numbers to the bit
    (the replica count used to come from the machine's cores)."""
    a = run_to_tolerance(MIXTURE, 0.01, ("P_xy",), seed=3, threads=1)
    b = run_to_tolerance(MIXTURE, 0.01, ("P_xy",), seed=3, threads=3)
    assert a.details["settings"]["replicas"] == b.details["settings"]["replicas"] and a.details["settings"]["particles"] == b.details["settings"]["particles"]
    assert a.values == b.values and a.errors == b.errors


def test_the_budget_ignores_the_core_count_except_in_its_seconds():
    from granf.accuracy import ErrorModel
    pilot = dsmc.run(MIXTURE, particles=2000, replicas=4, seed=2, measure_time=40)
    model = ErrorModel.from_run(pilot, ("P_xy",))
    one, many = (model.budget(0.002, ("P_xy",), cores=c, collision_step=0.01) for c in (1, 64))
    assert (one.particles, one.replicas, one.measure_time) == (many.particles, many.replicas, many.measure_time)
    assert one.predicted_seconds > many.predicted_seconds


def test_a_budget_for_t_star_averages_long_enough_for_its_slow_mode():
    """T* decorrelates up to 2.1 times more slowly than 1/zeta* says
    (benchmarks/slow_mode.py: Sokal tau 23.5 reduced times at mu = 10 against
    2/zeta* = 12.5), and a pilot cannot see it: the model takes tau_int(T*)
    at least SLOW_TAU_FACTOR/zeta*, so a run sized for T* averages 40 of
    those (530 reduced times here), long enough for its own window, whose
    error bar then needs no floor; P_xy's tau stays the pilot's."""
    from granf.accuracy import ErrorModel
    from granf.accuracy.model import SLOW_TAU_FACTOR
    from granf.theory.relaxation import relaxation_time
    pilot = dsmc.run(MIXTURE, particles=2000, replicas=4, seed=2, measure_time=60)
    model = ErrorModel.from_run(pilot, ("P_xy", "T_star"))
    relax = relaxation_time(MIXTURE, "shear")
    assert SLOW_TAU_FACTOR == 2.1 and model.tau_int["T_star"] >= SLOW_TAU_FACTOR * relax
    assert model.tau_int["P_xy"] < 0.5 * SLOW_TAU_FACTOR * relax          # not floored
    assert model.budget(0.002, ("T_star",), cores=2, collision_step=0.01).measure_time >= 0.999 * 40 * 2.1 * relax
    assert model.budget(0.002, ("P_xy",), cores=2, collision_step=0.01).measure_time < 200


def test_the_cost_models_time_step_bias_keeps_its_sign():
    """Points on X = X0 (1 + c s) with c = -0.031 (gamma's, biased low) and
    c = +0.01: the fit gives c with its sign, and at the default step 0.01 c."""
    from granf.accuracy.cost import time_step_bias
    for c in (-0.031, 0.01):
        pts = [(s, 2.9 * (1 + c * s), 1e-4) for s in (0.4, 0.2, 0.1, 0.05)]
        fit = time_step_bias(pts)
        assert fit["c"] == pytest.approx(c, rel=1e-9) and fit["X0"] == pytest.approx(2.9, rel=1e-12)
        assert fit["at_default_step"] == pytest.approx(0.01 * c, rel=1e-9)


def test_granf_cost_targets_a_step_from_the_bias_it_measured(capsys):
    """The target's collision step is chosen from the measured bias's size:
    a target below the bias at the default step takes a smaller step."""
    from granf_cli import granf_in_process
    d = json.loads(granf_in_process(capsys, "cost", "--quick", "--quiet", "--json", "--target", "1e-4").stdout)
    at_default = max(abs(d["biases"][k]["time_step"]["at_default_step"]) for k in d["observables"])
    tg = d["target"]
    if at_default > 1e-4 / 3:
        assert tg["collision_step"] == pytest.approx(0.01 * 1e-4 / (3 * at_default), rel=1e-9)
    assert max(tg["time_step_bias"].values()) <= 1e-4 / 3 * (1 + 1e-9)
