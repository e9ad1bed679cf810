"""Model errors of the theories (granf.accuracy.model_error, calibrated by
granf.accuracy.calibrate) and `granf solve`, which answers a tolerance with
the cheapest method whose error meets it (granf.methods.choose)."""

import json
import math

import pytest

import granf
from granf import InputError, Mixture, methods
from granf.accuracy import calibrate, model_error
from granf_cli import granf_in_process

MIXTURE = Mixture.common_alpha(10, 1, 1, 0.75)
SHEAR = ("gamma", "a_star", "T_star", "zeta_star", "P_xx", "P_yy", "P_zz", "P_xy", "N2")


@pytest.mark.parametrize("name", [m for m in methods.names(kind="theory")])
def test_every_theory_state_carries_model_errors_in_its_own_units(name):
    s = granf.solve(MIXTURE, method=name)
    assert s.calibrated is True
    assert set(SHEAR) <= set(s.errors) and all(s.errors[k].kind == "model" for k in SHEAR)
    d = s.as_dict()
    for k in ("T_star", "P_xy", "N2"):
        assert d[k + "_err_kind"] == "model" and d[k + "_err"] > 0
    # a* = T*^(-1/2): half of T*'s relative error; P_xx* = 3 - P_yy* - P_zz*
    assert s.errors["a_star"].value / s.a_star == pytest.approx(s.errors["T_star"].value / s.T_star / 2)
    assert s.errors["P_xx"].value == pytest.approx(s.errors["P_yy"].value + s.errors["P_zz"].value)


@pytest.mark.parametrize("name", [m for m in methods.names(kind="theory") if methods.get(m).supports("cooling")])
def test_every_cooling_state_carries_calibrated_model_errors(name):
    """gamma, zeta* (= zeta_1* = zeta_2*) and, where the closure has them,
    each species' a2 (absolute), calibrated on the cooling map."""
    m = Mixture.common_alpha(4, 1, 1, 0.7)
    s = granf.solve(m, method=name, flow="cooling")
    assert s.calibrated is True, s.details.get("calibration")
    for k in ("gamma", "zeta_star", "zeta_1", "zeta_2"):
        assert s.errors[k].kind == "model" and s.errors[k].value > 0, k
    assert s.errors["zeta_1"].value == s.errors["zeta_star"].value
    has_a2 = s.species[0].a2 is not None
    assert ("species1.a2" in s.errors) == has_a2 and ("species2.a2" in s.errors) == has_a2
    if has_a2:
        d = s.as_dict()
        assert d["species"][0]["a2_err_kind"] == "model" and 0 < d["species"][0]["a2_err"] < 0.05


@pytest.mark.parametrize("flow", ["shear", "cooling"])
def test_the_a2_errors_follow_the_committed_calibration(flow):
    """An a2 closure's error on a2_i is absolute: E = k I + c (1 - alpha_min) + f,
    I = |a2_i - a2_i of quadratic-a2-strict| for the best closure."""
    m = Mixture.common_alpha(4, 1, 1, 0.7)
    best = granf.solve(m, method="best", flow=flow)
    ref = granf.solve(m, method="quadratic-a2-strict", flow=flow)
    for i in (1, 2):
        cal = model_error.load()["flows"][flow]["models"]["scale-mixture-a2"][f"a2_{i}"]
        ind = abs(best.species[i - 1].a2 - ref.species[i - 1].a2)
        assert best.errors[f"species{i}.a2"].value == pytest.approx(cal["k"] * ind + cal["c"] * 0.3 + cal["f"])


def test_the_estimate_follows_the_committed_calibration():
    """E = k I + c (1 - alpha_min) + f with the committed (k, c, f), I the
    distance from the best closure's answer."""
    cal = model_error.load()["flows"]["shear"]["models"]["sonine"]["T_star"]
    s = granf.solve(MIXTURE, method="sonine")
    best = granf.solve(MIXTURE, method="best")
    i = abs(s.T_star - best.T_star) / best.T_star
    want = cal["k"] * i + cal["c"] * 0.25 + cal["f"]
    assert s.errors["T_star"].value == pytest.approx(want * s.T_star)
    # first Sonine's T* is 14% above DSMC's here (the README's demo): the bound covers it, not twofold
    assert 0.14 < s.errors["T_star"].value / s.T_star < 0.28


@pytest.mark.parametrize("mixture, flow, why", [
    (Mixture.common_alpha(100, 1, 1, 0.75), "shear", "mass_ratio = 100 lies outside"),
    (Mixture.common_alpha(10, 1, 1, 0.1), "shear", "alpha_min = 0.1 lies outside"),
    (Mixture.common_alpha(100, 1, 1, 0.75), "cooling", "mass_ratio = 100 lies outside"),
])
def test_outside_the_calibration_the_error_is_marked_not_silent(mixture, flow, why):
    try:
        s = granf.solve(mixture, method="quadratic", flow=flow)
    except InputError:
        pytest.skip("no state here")
    assert s.calibrated is False and why in s.details["calibration"]
    d = s.as_dict()
    assert d["calibrated"] is False and why in d["calibration"]


def test_granf_theory_prints_and_emits_the_model_errors(capsys):
    out = granf_in_process(capsys, "theory")
    assert out.returncode == 0 and "model errors (a bound at 90% of mixtures" in out.stdout and "T_star 15%" in out.stdout
    out = granf_in_process(capsys, "theory", "--closure", "best", "--json")
    d = json.loads(out.stdout)
    assert d["calibrated"] is True and d["T_star_err_kind"] == "model" and 0 < d["T_star_err"] < 0.05 * d["T_star"]
    out = granf_in_process(capsys, "theory", "--flow", "cooling", "--closure", "best")
    assert "model errors (a bound at 90% of mixtures" in out.stdout and "a2_1 +-" in out.stdout
    out = granf_in_process(capsys, "theory", "--flow", "cooling", "--closure", "best", "--mass-ratio", "100")
    assert "NOT CALIBRATED here (mass_ratio = 100 lies outside the calibrated" in out.stdout


def test_solve_chooses_the_cheapest_theory_that_meets_the_tolerance(capsys):
    out = granf_in_process(capsys, "solve", "--tolerance", "0.2", "--json")
    d = json.loads(out.stdout)
    assert out.returncode == 0 and d["method"] == "sonine"                       # 15% < 20%: the cheapest
    assert set(d) >= {"method", "flow", "mixture", "values", "errors", "error_kinds", "considered", "seconds"}
    assert d["error_kinds"] == {"T_star": "model"} and d["seconds"] < 1.0
    assert [c["method"] for c in d["considered"]][:2] == ["sonine", "single-temperature"]
    d = json.loads(granf_in_process(capsys, "solve", "--tolerance", "0.02", "--json").stdout)
    assert d["method"] == "quadratic-a2"                                   # first Sonine 15%, quadratic 2.7% > 2%
    assert all(c["predicted_errors"]["T_star"] > 0.02 for c in d["considered"][:3])
    text = granf_in_process(capsys, "solve", "--tolerance", "0.02").stdout
    sonine = granf.solve(MIXTURE, method="sonine")
    rel = sonine.errors["T_star"].value / sonine.T_star
    assert "chosen: quadratic-a2: the cheapest theory" in text and f"no: T_star model error {rel:.2%} > 2.00%" in text


def test_solve_runs_dsmc_sized_to_the_tolerance_where_no_theory_meets_it():
    s = granf.solve(MIXTURE, tolerance=0.004, quantities="T_star,gamma", seed=3)
    c = s.details["choice"]
    assert c.method == "dsmc" and s.method == "dsmc"
    assert [x["method"] for x in c.considered][-1] == "dsmc" and not any(x["meets"] for x in c.considered[:-1])
    for q in ("T_star", "gamma"):
        e = s.errors[q]
        assert e.kind == "statistical" and e.value < 0.004 * abs(s.values[q]) * 1.5


def test_an_unreachable_tolerance_is_refused_with_what_it_would_need(capsys, monkeypatch):
    """Beyond the budget (lowered here to 2 s; 5 min by default) the sized
    DSMC is refused before it starts, in one line with its prediction."""
    monkeypatch.setenv("GRANF_LONG_SECONDS", "2")
    out = granf_in_process(capsys, "solve", "--tolerance", "0.0003", "--quantities", "P_xy")
    err = out.stderr.strip()
    assert out.returncode == 2 and "--allow-long" in err and "is predicted to take" in err and "\n" not in err


def test_solve_refuses_bad_input_naming_the_flag(capsys):
    for argv, needle in ((["--tolerance", "0"], "--tolerance must be positive"),
                         (["--tolerance", "0.9"], "--tolerance must lie in"),
                         (["--quantities", "P_xq"], "--quantities: P_xq cannot be asked in shear flow"),
                         (["--flow", "cooling", "--quantities", "T_star"], "cannot be asked in cooling flow")):
        out = granf_in_process(capsys, "solve", *argv)
        assert out.returncode == 2 and needle in out.stderr, argv


@pytest.mark.slow
def test_the_committed_calibration_is_what_the_maps_give():
    """Regenerated from the committed map it was fitted on, the calibration
    is the committed one (model_errors.json's models, every number)."""
    for flow, committed in model_error.load()["flows"].items():
        pts = calibrate.points(committed["sources"])
        assert {p["flow"] for p in pts} == {flow} and len(pts) == committed["points"]
        for name, per in committed["models"].items():
            for obs, p in per.items():
                arr = calibrate._arrays(pts, name, obs)
                k, c, f = calibrate.fit(*arr[:4])
                assert (k, c, f) == (p["k"], p["c"], p["f"]), (flow, name, obs)


@pytest.mark.slow
def test_solve_meets_the_tolerance_on_maps_the_calibration_never_saw():
    """The built-in validity map (its own DSMC, seed 1) and the held-out maps
    (mixtures drawn at random, unequal alphas, their own seeds) were not in
    the calibration: in each flow granf solve's theory answers lie within the
    tolerance of their DSMC (two standard errors added) on at least 90% of
    the (mixture, observable) pairs, at 1% and 3%."""
    held_out = ["docs/validity/validity.csv", "docs/validity-extended/held-out.csv", "docs/validity-cooling/held-out.csv"]
    sources = [s for c in model_error.load()["flows"].values() for s in c["sources"]]
    assert not any(h in s for h in held_out for s in sources)
    results = calibrate.check(held_out)
    assert {r["flow"] for r in results} == {"shear", "cooling"}
    for r in results:
        assert r["within_tolerance"] >= 0.9, r
        assert r["theory_answers"] >= 0.5 * r["pairs"], r
        assert math.isfinite(r["within_tolerance"])
