"""The method registry (granf.methods) and its one result type (granf.state.State):
every method through granf.solve, and a method registered here appearing in
granf compare, the validity scene and granf cost with no other edit."""

import dataclasses
import json
import math

import pytest

import granf
from granf import InputError, Mixture, methods
from granf.state import Error, State
from granf_cli import granf_in_process

MIXTURE = Mixture.common_alpha(10, 1, 1, 0.75)
BUILTIN = ("sonine", "single-temperature", "quadratic", "quadratic-a2", "quadratic-a2-strict", "scale-mixture-a2",
           "dsmc")


def test_the_registry_lists_the_cli_names():
    assert methods.names() == BUILTIN
    assert methods.resolve("best") == "scale-mixture-a2"
    assert set(methods.names(kind="theory")) == set(BUILTIN) - {"dsmc"}
    assert "single-temperature" not in methods.names(flow="cooling")


@pytest.mark.parametrize("name", BUILTIN[:-1])
def test_every_theory_answers_every_flow_it_supports_as_a_state(name):
    from granf import theory
    from granf.theory import closures
    for flow in methods.get(name).flows:
        s = granf.solve(MIXTURE, method=name, flow=flow)
        assert isinstance(s, State) and (s.method, s.flow, s.mixture) == (name, flow, MIXTURE)
        assert len(s.species) == 2 and all(len(sp.P) == 3 for sp in s.species)
        # the State is the solver's answer, not another computation
        if name in ("sonine", "single-temperature") and flow == "shear":
            ref = theory.solve(MIXTURE, "two-temperature" if name == "sonine" else name)
            assert (s.gamma, s.T_star, s.P_xy, s.species[1].P_xx) == (ref.gamma, ref.T_star, ref.P_xy,
                                                                     ref.species[1].P_xx)
        elif flow == "shear":
            ref = closures.steady_shear(MIXTURE, name)
            assert (s.gamma, s.a_star, s.P_zz, s.species[0].P_xy) == (ref.gamma, ref.a_star, ref.P_zz,
                                                                     ref.species[0]["P_xy"])
            assert s.stability == ref.stability and s.stability.stable
            assert (s.species[0].a2 is None) == (name == "quadratic")
        else:
            assert s.a_star is None and s.T_star is None and s.P_xy == 0.0 and s.P_xx == 1.0
            assert math.isclose(s.zeta_star, s.species[0].zeta) and s.species[0].P_xx == s.species[0].T_over_T
        # a theory's errors are its model errors (tests/test_model_error.py), none statistical
        assert s.errors and all(e.kind == "model" for e in s.errors.values())


def test_a_dsmc_state_carries_its_standard_errors():
    from granf import dsmc
    s = granf.solve(MIXTURE, "dsmc", particles=1500, replicas=2, measure_time=15, seed=3)
    assert s.method == "dsmc" and s.errors["P_xy"].kind == "statistical"
    r = dsmc.run(MIXTURE, "shear", particles=1500, replicas=2, measure_time=15, seed=3)    # the run itself
    assert s.values == r.values and s.errors == r.errors and s.P_xy == r.values["P_xy"]
    assert 0 < s.error("P_xy") < 0.05 * abs(s.P_xy) and 0 < s.error("species2.P_xy") < 0.05 * abs(s.species[1].P_xy)
    d = s.as_dict()
    assert d["P_xy_err"] == s.error("P_xy") and d["P_xy_err_kind"] == "statistical"
    assert d["species"][1]["P_xy"] == s.species[1].P_xy and d["species"][1]["P_xy_err"] == s.error("species2.P_xy")
    assert d["counters"]["steps"] == s.details["counters"]["steps"] > 0


def test_flat_names_and_json():
    s = granf.solve(MIXTURE, "quadratic-a2")
    v = s.values
    assert v["species1.P_xy"] == s.species[0].P_xy and v["zeta_2"] == s.species[1].zeta
    assert v["P_zz"] == s.P[2][2] and v["P_xy"] == s.P[0][1] == s.P[1][0]
    assert v["species2.a2"] == s.species[1].a2
    d = json.loads(json.dumps(s.as_dict()))
    assert d["method"] == "quadratic-a2" and d["species"][1]["a2"] == s.species[1].a2 and d["stable"] is True


@pytest.mark.parametrize("call, message", [
    (lambda: granf.solve(MIXTURE, "sonin"), "'sonin' is not a method"),
    (lambda: granf.solve(MIXTURE, "single-temperature", flow="cooling"), "answers shear flow, not 'cooling'"),
    (lambda: granf.solve({"mass_ratio": 10}, "sonine"), "mixture must be a granf.Mixture, got dict"),
    (lambda: granf.solve(None, "sonine"), "got NoneType"),
    (lambda: granf.solve(MIXTURE, 3), "must be a method's name"),
    (lambda: granf.solve(MIXTURE, "quadratic", every_state="yes"), "every_state must be True or False"),
])
def test_bad_requests_are_one_input_error(call, message):
    with pytest.raises(InputError, match=message):
        call()


def test_the_sonine_name_is_accepted_everywhere():
    """A new user's first try: the name the CLI lists works in the API."""
    assert granf.solve(MIXTURE, "sonine").gamma == granf.theory.solve(MIXTURE).gamma


@pytest.fixture
def toy():
    """A toy theory: first Sonine with T* one per cent high, and a model error."""
    def solve(m, flow):
        s = granf.solve(m, "sonine", flow)
        if flow == "shear":
            s = dataclasses.replace(s, T_star=1.01 * s.T_star, errors={"T_star": Error(0.02 * s.T_star, "model")})
        return dataclasses.replace(s, method="toy")
    methods.register(methods.Method("toy", ("shear", "cooling"), "a toy theory (tests)", solve))
    yield "toy"
    methods.unregister("toy")


def test_a_registered_method_appears_in_compare(capsys, toy):
    out = granf_in_process(capsys, "compare", "--quick", "--json")
    assert out.returncode == 0, out.stderr
    d = json.loads(out.stdout)
    assert d["closures"]["toy"]["T_star"] == pytest.approx(1.01 * d["two_temperature"]["T_star"], rel=1e-14)
    text = granf_in_process(capsys, "compare", "--quick")
    header = next(line for line in text.stdout.splitlines() if "DSMC  two-temperature" in line)
    assert header.split()[-1] == "toy"                      # the table's last column


def test_a_registered_method_appears_in_the_validity_scene(tmp_path, toy):
    from granf import scenes
    from granf.scenes.validity import points, summary
    sc = scenes.load("validity", overrides=[("mixture.mass_ratio", [4, 4]), ("mixture.concentration_ratio", [1, 1]),
                                            ("mixture.size_ratio", [1, 1]), ("mixture.alpha", [0.7, 0.8])])
    assert "toy" in sc.methods.theory.closures
    result = scenes.run_scene(sc, quick=True, out=str(tmp_path), progress=False)
    assert "toy" in summary(points(result.rows))
    assert any(r["method"] == "theory:toy" for r in result.rows)


def test_a_registered_method_appears_in_cost(capsys, toy):
    out = granf_in_process(capsys, "cost", "--quick", "--json")
    assert out.returncode == 0, out.stderr
    d = json.loads(out.stdout)
    toys = [m for m in d["methods"] if m["name"] == "toy"]
    assert {m["observable"] for m in toys} == set(d["observables"])


def test_a_registered_method_is_a_closure_choice_of_granf_theory(capsys, toy):
    out = granf_in_process(capsys, "theory", "--closure", "toy", "--json")
    assert out.returncode == 0, out.stderr
    d = json.loads(out.stdout)
    assert d["method"] == "toy" and d["T_star_err_kind"] == "model"
    assert "toy" in granf_in_process(capsys, "theory", "--help").stdout
    text = granf_in_process(capsys, "theory", "--closure", "toy").stdout
    assert "~" in text and "model error" in text


def test_names_cannot_be_registered_twice(toy):
    with pytest.raises(ValueError, match="registered already"):
        methods.register(methods.Method("best", ("shear",), "a clash", lambda m, f: None))


def test_a_state_is_rebuilt_from_its_flat_values():
    """State.from_values inverts State.values (a scene's DSMC payload travels
    as flat mappings): every value, species field and error comes back."""
    from granf.state import State
    for flow in ("shear", "cooling"):
        s = granf.solve(MIXTURE, "quadratic-a2", flow)
        back = State.from_values(s.method, flow, s.mixture, s.values, {k: e.value for k, e in s.errors.items()},
                                 kind="model")
        assert back.values == s.values and back.errors == s.errors and back.P == s.P
        assert back.species == s.species and (back.a_star is None) == (flow == "cooling")
