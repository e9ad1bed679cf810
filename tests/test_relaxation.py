"""The slow temperature mode of the shear flow (granf.theory.relaxation):
a run reaches the steady state or says that it did not."""

import json
import math
import warnings

import numpy as np
import pytest

from granf import Mixture, dsmc
from granf.errors import GranfWarning, InputError, ResultCaveat
from granf.theory.relaxation import relaxation_time
from granf_cli import granf_in_process
from scene_files import scene_text

NEAR_ELASTIC = Mixture.common_alpha(4, 1 / 3, 1, 0.999999)


def test_the_relaxation_time_is_one_over_the_cooling_rate():
    from granf import theory
    m = Mixture.common_alpha(10, 1, 1, 0.75)
    assert relaxation_time(m, "shear") == pytest.approx(1 / theory.solve(m).zeta_star, rel=1e-14)
    assert relaxation_time(m, "cooling") is None
    assert relaxation_time(NEAR_ELASTIC, "shear") > 5e5          # 1/(1 - alpha^2) and then some


def test_a_start_that_cannot_relax_within_max_time_is_refused_before_it_runs():
    with pytest.raises(InputError, match=r"initial_temperature = 0\.2.*beyond max_time = 5000"):
        dsmc.MeasuredRun.start(NEAR_ELASTIC, particles=2000, replicas=2,
                               settings=dsmc.RunSettings(initial_temperature=0.2))


def test_a_window_shorter_than_the_relaxation_time_reports_t_star_as_not_measured():
    """From the theory's state at alpha = 1 - 1e-6 the run is the theory's T*
    held for 100 reduced times of a 7e5 relaxation: T* and a* are not
    reported; the fast quantities are."""
    with pytest.warns(ResultCaveat, match="not measured"):
        r = dsmc.run(NEAR_ELASTIC, particles=2000, replicas=2, seed=1)
    assert r.details["counters"]["unrelaxed"] == ["T_star", "a_star"]
    d = r.as_dict()
    assert d["T_star"] is None and d["a_star"] is None and d["T_star_err"] is None
    assert d["P_xy"] == r.values["P_xy"] and d["P_xy_err"] > 0
    # the State says it too: no T* (NaN, no error), and the state it held beside
    assert math.isnan(r.T_star) and "T_star" not in r.errors and r.details["held"]["T_star"] > 0


@pytest.mark.slow
def test_the_steady_state_does_not_depend_on_where_the_temperature_starts():
    """At alpha = 0.998 (1/zeta* = 375) MSER alone ended the transient after
    about 700 reduced times: T* from 0.2 and 5 times the theory's
    temperature differed by 7-12% (5-6 standard errors, seeds 3 and 4).
    Waiting for the slow mode, they agree within their errors, and the run,
    having stepped many relaxation times, reports T* as measured."""
    m = Mixture.common_alpha(1, 1, 1, 0.998)
    low, high = (dsmc.run(m, particles=1000, replicas=4, seed=4, initial_temperature=t) for t in (0.2, 5.0))
    diff = abs(low["T_star"] - high["T_star"])
    assert diff < 3 * np.hypot(low.error("T_star"), high.error("T_star")), (low["T_star"], high["T_star"])
    assert low.details["counters"]["unrelaxed"] == [] == high.details["counters"]["unrelaxed"]


def test_granf_dsmc_prints_not_relaxed_instead_of_a_number(capsys):
    with warnings.catch_warnings():
        warnings.simplefilter("always", GranfWarning)     # the suite ignores them; the CLI prints them
        res = granf_in_process(capsys, "dsmc", "--alpha", "0.999999", "--particles", "2000", "--replicas", "2")
    assert res.returncode == 0, res.stderr
    assert res.stderr.startswith("granf dsmc: warning: the temperature relaxes") and "not measured" in res.stderr
    rows = {line.split()[0]: line for line in res.stdout.splitlines() if line.strip()}
    assert rows["T_star"].split()[1:] == ["not", "relaxed"] and "not relaxed: T_star, a_star" in res.stdout
    res = granf_in_process(capsys, "dsmc", "--alpha", "0.999999", "--particles", "2000", "--replicas", "2",
                           "--json")
    d = json.loads(res.stdout)
    assert d["T_star"] is None and d["counters"]["unrelaxed"] == ["T_star", "a_star"]


SCENE = scene_text("near_elastic")


def test_a_near_elastic_scene_refuses_a_start_it_cannot_relax_from(capsys, tmp_path, monkeypatch):
    monkeypatch.chdir(tmp_path)
    (tmp_path / "ne.toml").write_text(SCENE.format(t0="[0.2, 1.0, 5.0]"))
    res = granf_in_process(capsys, "run", "ne.toml", "--quiet")
    assert res.returncode == 2 and "methods.dsmc.initial_temperature = 0.2" in res.stderr
    assert len(res.stderr.strip().splitlines()) == 1 and not (tmp_path / "out").exists()


def test_a_near_elastic_scene_leaves_t_star_empty_and_says_why(capsys, tmp_path, monkeypatch):
    monkeypatch.chdir(tmp_path)
    (tmp_path / "ne.toml").write_text(SCENE.format(t0="1.0"))
    with warnings.catch_warnings():
        warnings.simplefilter("always", GranfWarning)
        res = granf_in_process(capsys, "run", "ne.toml", "--quiet")
    assert res.returncode == 0, res.stderr
    (line,) = res.stderr.strip().splitlines()      # said once, by the scene, with the task's name
    assert "not relaxed: T_star, a_star" in line and line.endswith("left empty in the table")
    import csv
    rows = {r["method"]: r for r in csv.DictReader((tmp_path / "out" / "ne.csv").open())}
    assert rows["dsmc"]["T_star"] == "" and rows["dsmc"]["T_star_err"] == "" and float(rows["dsmc"]["P_xy"]) < 0


def test_a_start_measured_by_a_pilot_waits_for_the_pilots_error_not_the_theorys():
    """A sized run starts at its pilot's T*: its transient is the time the
    pilot's uncertainty (three standard errors plus the Gaussian start's 1%)
    takes to decay, not the theory's 12.5% at alpha = 0.75 (35 reduced
    times), and it says which offset it waited for."""
    import math

    from granf.accuracy import run_to_tolerance
    from granf.theory.relaxation import RESIDUAL, shortest_transient
    m = Mixture.common_alpha(10, 1, 1, 0.75)
    tau = relaxation_time(m, "shear")
    assert shortest_transient(m, "shear", 0.5, offset=0.02) == pytest.approx(tau * math.log(0.02 / RESIDUAL))
    theory_floor = shortest_transient(m, "shear", 0.866)
    assert theory_floor == pytest.approx(tau * math.log((abs(math.log(0.866)) + 0.125) / RESIDUAL))
    r = run_to_tolerance(m, 0.002, ("P_xy",), seed=2)
    pilot = r.details["counters"]["tolerance"]["pilot"]
    assert not pilot["reused"]
    offset = r.details["settings"]["start_offset"]
    assert 0.01 < offset < 0.1
    floor = shortest_transient(m, "shear", r.details["settings"]["initial_temperature"], offset)
    assert floor <= r.details["counters"]["transient_reduced_time"] < theory_floor - 5


def test_a_run_starts_from_the_best_closures_state_and_waits_for_its_error():
    """The default start: each species an anisotropic Gaussian of the best
    closure's partial pressure tensor at its T*, so the first sample is that
    state (gamma and T* within the sampling noise of N R = 2 x 10^4
    particles), and the transient waits for the closure's offset to decay
    (CLOSURE_START_OFFSET), not first Sonine's, which a run from first
    Sonine's state waits for."""
    import math

    from granf import theory
    from granf.theory import closures
    from granf.theory.relaxation import shortest_transient
    m = Mixture.common_alpha(10, 1, 1, 0.75)
    best = closures.steady_shear(m, closures.BEST)
    assert dsmc.RunSettings().start == "closure"
    r = dsmc.run(m, particles=10_000, replicas=2, seed=5, measure_time=5.0, time_series=True)
    ts = r.details["time_series"]
    assert ts["gamma"][0] == pytest.approx(best.gamma, rel=0.02)        # first Sonine's is 2.39, DSMC's 2.88
    assert ts["T_star"][0] == pytest.approx(best.T_star, rel=0.02)      # first Sonine's is 14% off
    assert ts["P_xy"][0] == pytest.approx(best.P_xy, rel=0.03)
    assert r.details["settings"]["start_offset"] == pytest.approx(dsmc.CLOSURE_START_OFFSET)
    floor = shortest_transient(m, "shear", 1.0, dsmc.CLOSURE_START_OFFSET)
    assert floor <= r.details["counters"]["transient_reduced_time"] < shortest_transient(m, "shear", 1.0) - 5
    s = dsmc.run(m, particles=10_000, replicas=2, seed=5, measure_time=5.0, time_series=True, start="sonine")
    assert s.details["settings"]["start_offset"] is None
    assert s.details["time_series"]["gamma"][0] == pytest.approx(theory.solve(m).gamma, rel=0.02)
    assert s.details["counters"]["transient_reduced_time"] >= shortest_transient(m, "shear", 1.0)
    assert math.isclose(r.details["settings"]["initial_temperature"], 1.0)


def test_a_cooling_run_starts_from_the_closures_temperature_ratio():
    from granf.theory import closures
    m = Mixture.common_alpha(10, 1, 1, 0.75)
    best = closures.cooling_state(m, closures.BEST)
    r = dsmc.run(m, "cooling", particles=10_000, replicas=2, seed=5, measure_time=5.0, time_series=True)
    assert r.details["time_series"]["gamma"][0] == pytest.approx(best.gamma, rel=0.02)
    m_ = dsmc.run(m, "cooling", particles=10_000, replicas=2, seed=5, measure_time=5.0, time_series=True,
                  start="maxwellian")
    assert m_.details["time_series"]["gamma"][0] == pytest.approx(1.0, abs=0.02)


@pytest.mark.parametrize("flow", ["shear", "cooling"])
def test_the_steady_values_do_not_depend_on_the_start(flow):
    """The three starts, each its own seed: every steady value agrees within
    three combined standard errors."""
    m = Mixture.common_alpha(10, 1, 1, 0.75)
    runs = {start: dsmc.run(m, flow, particles=4000, replicas=4, seed=seed, measure_time=60.0, start=start)
            for seed, start in enumerate(dsmc.STARTS, 11)}
    keys = ["gamma", "T_star", "P_xy", "P_yy", "P_zz"] if flow == "shear" else ["gamma", "zeta_star"]
    ref = runs["maxwellian"]
    for start in ("closure", "sonine"):
        for k in keys:
            diff = abs(runs[start].values[k] - ref.values[k])
            assert diff < 3 * np.hypot(runs[start].error(k), ref.error(k)), (start, k)
