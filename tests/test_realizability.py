"""A closure's answer is realizable or refused, never printed plainly: a2_i
within the range a distribution admits (granf.theory.closures.A2_RANGE), a
positive definite pressure tensor, one positive cooling rate; and the
scale-mixture closure refused in both flows within NEAR_ELASTIC of elastic."""

import json
import math

import pytest

import granf
from granf import InputError, Mixture
from granf.theory.closures import A2_RANGE
from granf.theory.scale_mixture import NEAR_ELASTIC
from granf_cli import granf_in_process

A2_CLOSURES = ("quadratic-a2", "quadratic-a2-strict", "scale-mixture-a2")

# (mixture, closure, flow, the reason said): states these closures reach, outside what a distribution admits
REFUSED = [
    (Mixture(1e6, 1, 1e-6, 0.3, 0.3, 0.3), "quadratic-a2", "shear", "a2 = 0.963 is outside"),
    (Mixture(1e6, 1, 1e-6, 0.3, 0.3, 0.3), "quadratic-a2-strict", "shear", "a2 = 0.963 is outside"),
    (Mixture(1e6, 1, 1e-6, 0.3, 0.3, 0.3), "scale-mixture-a2", "shear", "a2 = -1.314 is outside"),
    (Mixture(1e6, 1, 1e-6, 0.3, 0.3, 0.3), "scale-mixture-a2", "cooling", "a2 = -0.4277 is outside"),
    (Mixture(1000, 0.001, 0.3, 0.8, 0.6, 0.9999), "quadratic-a2", "cooling", "a2 = 2468 is outside"),
    (Mixture(1000, 0.001, 0.3, 0.8, 0.6, 0.9999), "quadratic-a2-strict", "cooling", "a2 = 2468 is outside"),
    (Mixture(1e6, 1e-6, 1e-6, 0.3, 0.3, 0.3), "quadratic-a2", "cooling", "not one positive rate"),
    (Mixture.common_alpha(10, 1, 1, 1 - 1e-12), "scale-mixture-a2", "cooling", "not evaluated within"),
    (Mixture.common_alpha(1000, 1e-3, 10, 1 - 1e-9), "scale-mixture-a2", "cooling", "not evaluated within"),
]


@pytest.mark.parametrize("mixture, closure, flow, why", REFUSED)
def test_an_unrealizable_state_is_refused_with_its_reason(mixture, closure, flow, why):
    with pytest.raises(InputError, match=why):
        granf.solve(mixture, closure, flow)


def test_the_cli_refuses_it_in_one_line(capsys):
    out = granf_in_process(capsys, "theory", "--closure", "best", "--mass-ratio", "1e6", "--size-ratio", "1e-6",
                           "--alpha", "0.3", "--json")
    assert out.returncode == 2 and out.stdout == "" and out.stderr.count("\n") == 1
    assert "not realizable" in out.stderr and "a2 = -1.314" in out.stderr


# The documented range's corners: whatever is answered there is realizable.
CORNERS = [Mixture(mu, delta, w, a, a, a) for mu in (1e-3, 1e3) for delta in (1e-3, 1e3) for w in (0.1, 10)
           for a in (0.3, 0.9)] + [Mixture(1e3, 1e-6, 1, 0.1, 0.9999, 0.5), Mixture(1e6, 1e-6, 1, 0.3, 0.3, 0.3)]


@pytest.mark.parametrize("closure", A2_CLOSURES)
def test_every_answer_at_the_corners_is_realizable(closure):
    answered = 0
    for m in CORNERS:
        for flow in ("shear", "cooling"):
            try:
                s = granf.solve(m, closure, flow)
            except InputError:
                continue
            answered += 1
            for sp in s.species:
                assert A2_RANGE[0] <= sp.a2 <= A2_RANGE[1], (m, flow, sp.a2)
                assert sp.P_xx > 0 and sp.P_yy > 0 and sp.P_zz > 0 and sp.P_xy ** 2 < sp.P_xx * sp.P_yy
            assert math.isfinite(s.gamma) and s.gamma > 0 and s.zeta_star > 0
            if flow == "cooling":
                assert math.isclose(s.species[0].zeta, s.species[1].zeta, rel_tol=1e-8)
    assert answered >= 10          # the corners are not all refused


def test_the_tracer_state_inside_the_range_is_still_answered():
    s = granf.solve(Mixture(1e3, 1e-6, 1, 0.1, 0.9999, 0.5), "scale-mixture-a2")
    assert -0.31 < s.species[0].a2 < -0.29


def test_near_elastic_scale_mixture_cooling_is_answered_just_outside_the_guard():
    m = Mixture.common_alpha(1000, 1e-3, 10, 1 - 2 * NEAR_ELASTIC)
    s = granf.solve(m, "scale-mixture-a2", "cooling")
    assert abs(s.species[0].zeta / s.species[1].zeta - 1) < 1e-10
    ref = granf.solve(m, "quadratic-a2-strict", "cooling")      # equal to first order in 1 - alpha
    assert abs(s.zeta_star / ref.zeta_star - 1) < 1e-4


def test_the_json_of_an_a2_state_names_its_cumulants(capsys):
    out = granf_in_process(capsys, "theory", "--closure", "best", "--flow", "cooling", "--json")
    d = json.loads(out.stdout)
    assert all(A2_RANGE[0] <= s["a2"] <= A2_RANGE[1] for s in d["species"])


def _q(**species1):
    """A state dict as closures._state gives it: species 2 Maxwellian, species 1 as given."""
    base = dict(T_over_T=1.0, P_xx=1.0, P_yy=1.0, P_zz=1.0, P_xy=0.0, a2=0.0, zeta=0.1)
    return {"gamma": 1.0, "a_star": 0.5, "species": [dict(base, **species1), dict(base)]}


@pytest.mark.parametrize("species1, ok", [
    ({}, True),
    ({"P_xx": 1.5, "P_yy": 0.7, "P_xy": -0.5}, True),              # 0.25 < 1.05
    ({"P_xx": 1.5, "P_yy": 0.7, "P_xy": -1.1}, False),             # 1.21 > 1.05: no distribution has it
    ({"P_zz": -0.01}, False),
    ({"a2": A2_RANGE[0] - 1e-9}, False), ({"a2": A2_RANGE[1] + 1e-9}, False),
    ({"a2": A2_RANGE[0]}, True), ({"a2": A2_RANGE[1]}, True),
])
def test_each_realizability_bound_is_applied(species1, ok):
    from granf.theory.closures import _realizable, _why_unrealizable
    q = _q(**species1)
    assert bool(_realizable(q)) is ok
    if not ok:
        assert "species 1" in _why_unrealizable(q)


@pytest.mark.parametrize("mix", [(10, 1, 1), (1e3, 1e-3, 10), (1e-3, 1e3, 0.1)])
def test_near_elastic_cooling_holds_its_digits(mix):
    """At 1 - alpha = 1e-6 ... 1e-12 the first-Sonine cooling state is the
    50-digit reference's (granf.reference) to the last bits of gamma, and the a2
    closures' gamma - 1 keeps one ratio to it (their correction is first
    order in 1 - alpha), to the digits double precision leaves gamma - 1."""
    from granf import reference
    ratios = {}
    for eps in (1e-6, 1e-9, 1e-12):
        m = Mixture.common_alpha(*mix, 1 - eps)
        ref = reference.cooling_gamma(m) - 1
        assert abs(granf.solve(m, "sonine", "cooling").gamma - float(1 + ref)) <= 4e-16    # two ulp of gamma
        for name in ("quadratic-a2", "quadratic-a2-strict"):
            ratios.setdefault(name, []).append(float((granf.solve(m, name, "cooling").gamma - 1) / ref))
    for name, r in ratios.items():
        assert abs(r[1] / r[0] - 1) < 1e-6 and abs(r[2] / r[0] - 1) < 5e-3, (name, r)
        assert 0.95 < r[0] < 1.0
