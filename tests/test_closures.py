"""The closures beyond first Sonine at run time (granf.theory.closures): the
limits they must reach, the solver's honesty, the command line."""

from __future__ import annotations

import json
import math

import numpy as np
import pytest

from granf.mixture import Mixture
from granf.theory import cooling, solve, sonine_a2
from granf.errors import InputError
from granf.theory.closures import cooling_state, steady_shear, shear_curve, steady_shear_given_a2
from granf_cli import granf_in_process

CLOSURES = ("quadratic", "quadratic-a2", "quadratic-a2-strict", "scale-mixture-a2")


@pytest.mark.parametrize("alpha", [0.3, 0.5, 0.75, 0.9, 0.99])
def test_one_species_cooling_a2_is_van_noije_and_ernst(alpha):
    """quadratic-a2 in homogeneous cooling is the linear-a2 Sonine theory:
    for one species (two identical ones) van Noije & Ernst's a2(alpha),
    Granular Matter 1 (1998) 57, digit for digit."""
    state = cooling_state(Mixture.common_alpha(1.0, 1.0, 1.0, alpha), "quadratic-a2")
    for s in state.species:
        assert s["a2"] == pytest.approx(sonine_a2(alpha), rel=1e-12)
    # and the cooling rate carries it: zeta = zeta_M (1 + 3 a2 / 16)
    base = cooling(Mixture.common_alpha(1.0, 1.0, 1.0, alpha))
    assert state.zeta_star == pytest.approx(base.zeta_star * (1 + 3 * sonine_a2(alpha) / 16), rel=1e-12)


def test_mixture_cooling_a2_differs_per_species_and_moves_gamma():
    m = Mixture.common_alpha(10.0, 1.0, 1.0, 0.75)
    state, base = cooling_state(m, "quadratic-a2"), cooling(m)
    a1, a2 = (s["a2"] for s in state.species)
    assert a1 > 0 > a2                     # the heavy species the more overpopulated tail here
    assert state.gamma != pytest.approx(base.gamma, rel=1e-3)
    assert state.species[0]["zeta"] == pytest.approx(state.species[1]["zeta"], rel=1e-12)


@pytest.mark.parametrize("closure", CLOSURES)
def test_elastic_limit_reduces_to_first_sonine(closure):
    """As alpha -> 1 the anisotropy and a2 vanish and each closure's state
    tends to the first-Sonine one: the gap shrinks like 1 - alpha."""
    gaps = []
    for e in (1e-2, 1e-3, 1e-4):
        m = Mixture.common_alpha(4.0, 0.5, 1.5, 1 - e)
        s, c = solve(m), steady_shear(m, closure)
        gap = max(abs(c.T_star / s.T_star - 1), abs(c.gamma / s.gamma - 1), abs(c.P_yy / s.P_yy - 1))
        gaps.append(gap)
        assert abs(c.P_zz - c.P_yy) < 10 * e
        if closure != "quadratic":
            assert max(abs(x.a2) for x in c.species) < 10 * e
        else:
            assert all(x.a2 is None for x in c.species)
    assert gaps[1] < 0.2 * gaps[0] and gaps[2] < 0.2 * gaps[1]


@pytest.mark.parametrize("closure", CLOSURES)
def test_second_normal_stress_difference_has_the_simulated_sign(closure):
    """P_zz > P_yy, as DSMC finds (docs/validity/); first Sonine gives P_zz = P_yy."""
    c = steady_shear(Mixture.common_alpha(10.0, 1.0, 1.0, 0.75), closure)
    assert 0.02 < c.P_zz - c.P_yy < 0.06
    for s in c.species:
        assert s["P_zz"] > s["P_yy"]
    # the trace: P_xx + P_yy + P_zz = 3 gamma_i per species, 3 for the mixture
    assert c.P_xx + c.P_yy + c.P_zz == pytest.approx(3.0, rel=1e-13)


@pytest.mark.parametrize("closure", CLOSURES)
@pytest.mark.parametrize("mixture", [Mixture.common_alpha(10.0, 1.0, 1.0, 0.75), Mixture(4.0, 0.3, 2.0, 0.6, 0.8, 0.7),
                                     Mixture.common_alpha(0.01, 100.0, 0.5, 0.9)])
def test_the_generated_jacobian_is_the_derivative_in_every_unknown(closure, mixture):
    """Every column of the Newton Jacobian, log gamma's (the chain through
    theta_i, zeta_i and each pair coefficient) included, against
    Richardson-extrapolated central differences of the residuals (their own
    error about 1e-9 here), at the first-Sonine start and half-way to the
    root; the batched Jacobian is the scalar one."""
    from granf.theory import closures as C
    from granf.theory.equations import Lane
    lane, c = Lane(mixture, *mixture.alphas), C.closure_of(closure)
    start = np.array(C._start(solve(mixture), closure), dtype=float)
    root = np.array([*C._selected(mixture, closure)[1]])
    for z in (start, 0.5 * (start + root)):
        R, J = c.jacobian(lane, z)
        for k in range(z.size):
            h = 1e-4 * max(abs(z[k]), 1e-2)

            def at(x):
                zz = z.copy()
                zz[k] += x
                return np.array(c.evaluate(lane, list(zz), True, jacobian=False)[0])
            wide, narrow = (at(h) - at(-h)) / (2 * h), (at(h / 2) - at(-h / 2)) / h
            diff = (4 * narrow - wide) / 3
            scale = max(np.max(np.abs(diff)), 1e-12)
            assert np.max(np.abs(J[:, k] - diff)) < 1e-7 * scale, (k, J[:, k], diff)
        _, Jb = c.jacobian_batch(lane, z[:, None])
        assert np.array_equal(Jb[0], J)


@pytest.mark.parametrize("closure", CLOSURES)
def test_curve_equals_the_one_mixture_solve(closure):
    m = Mixture.common_alpha(2.0, 1.0, 1.0, 0.8)
    alphas = np.array([0.55, 0.7, 0.85, 0.97])
    curve = shear_curve(m, alphas, closure=closure)
    assert all(s is not None for s in curve)
    for point, a in zip(curve, alphas):
        one = steady_shear(Mixture.common_alpha(2.0, 1.0, 1.0, float(a)), closure)
        assert point.mixture == one.mixture and point.method == closure
        for q, v in one.values.items():
            assert point.values[q] == pytest.approx(v, rel=1e-12), q


def test_balances_hold_at_the_returned_state():
    """The partial energy balance (2.19) and the xy balance are the solved
    equations; checked here through the reported numbers."""
    c = steady_shear(Mixture.common_alpha(10.0, 1.0, 1.0, 0.75), "quadratic-a2")
    total = sum(x * g * s["zeta"] for x, g, s in zip((0.5, 0.5), (c.species[0]["T_over_T"],
                                                                     c.species[1]["T_over_T"]), c.species))
    assert total == pytest.approx(c.zeta_star, rel=1e-13)
    assert (2 / 3) * c.a_star * (-c.P_xy) == pytest.approx(c.zeta_star, rel=1e-12)   # (2.28)


@pytest.mark.parametrize("closure", ["quadratic-a2", "quadratic-a2-strict"])
@pytest.mark.parametrize("mixture", [Mixture.common_alpha(1.0, 1.0, 2.0, 0.6), Mixture.common_alpha(10.0, 1.0, 1.0, 0.75)])
def test_given_a2_of_zero_is_the_quadratic_closure(closure, mixture):
    """With a2 held at zero, the pressure-tensor balances of either a2
    closure are quadratic's (its own generated functions): the held
    unknowns and the left-out balances are the a2 ones. At the closure's
    own a2 it is the closure's state; at a larger a2, T* falls (more cooling)."""
    quadratic, zero = steady_shear(mixture, "quadratic"), steady_shear_given_a2(mixture, (0.0, 0.0), closure)
    for q in ("gamma", "a_star", "P_xx", "P_yy", "P_zz", "P_xy"):
        assert getattr(zero, q) == pytest.approx(getattr(quadratic, q), rel=1e-11), q
    own = steady_shear(mixture, closure)
    a2 = (own.species[0]["a2"], own.species[1]["a2"])
    assert steady_shear_given_a2(mixture, a2, closure).P_zz == pytest.approx(own.P_zz, rel=1e-11)
    assert steady_shear_given_a2(mixture, (1.5 * a2[0], 1.5 * a2[1]), closure).T_star < own.T_star
    with pytest.raises(InputError, match="must carry a2"):
        steady_shear_given_a2(mixture, (0.0, 0.0), "quadratic")


def test_theory_command_closures_and_cooling(capsys):
    def run_cli(argv):
        r = granf_in_process(capsys, *argv)
        return r.returncode, r.stdout, r.stderr

    code, out, err = run_cli(["theory", "--closure", "best", "--json"])
    assert code == 0, err
    data = json.loads(out)
    assert data["closure"] == "scale-mixture-a2"
    assert data["P_zz"] != data["P_yy"] and all("a2" in s for s in data["species"])
    code, out, _ = run_cli(["theory", "--json"])
    plain = json.loads(out)
    assert plain["closure"] == "sonine" and plain["P_zz"] == plain["P_yy"]
    assert plain["T_star"] == solve(Mixture.common_alpha(10, 1, 1, 0.75)).T_star   # the default stays bit-identical
    code, out, _ = run_cli(["theory", "--flow", "cooling", "--closure", "quadratic-a2", "--json"])
    assert code == 0
    hc = json.loads(out)
    assert math.isclose(hc["species"][0]["zeta"], hc["species"][1]["zeta"], rel_tol=1e-12)
    code, _, err = run_cli(["theory", "--closure", "cubic"])
    assert code == 2 and err.count("\n") == 1 and "--closure" in err
    code, _, err = run_cli(["theory", "--closure", "best", "--a-star", "0.5"])
    assert code == 2 and "--a-star" in err


def test_a_singular_point_of_a_curve_fails_alone():
    """One singular Newton matrix in a batch leaves that point unsolved (NaN),
    not the whole curve (numpy raises for the batch)."""
    from granf.theory.closures import _solve_each
    jac = np.array([np.eye(2), np.zeros((2, 2)), 2 * np.eye(2)])
    rhs = np.ones((3, 2))
    out = _solve_each(jac, rhs)
    assert np.array_equal(out[0], [1, 1]) and np.all(np.isnan(out[1])) and np.array_equal(out[2], [0.5, 0.5])


@pytest.mark.parametrize("closure", ["quadratic-a2-strict", "scale-mixture-a2"])
def test_a_diverging_newton_is_said_in_one_line(capsys, closure):
    """Newton from first Sonine runs off (log gamma beyond +-60) for this
    heavy, scarce tracer: once an OverflowError traceback from exp(log gamma),
    now one line and exit status 2."""
    r = granf_in_process(capsys, "theory", "--closure", closure, "--mass-ratio", "1000", "--concentration-ratio",
                         "0.001", "--size-ratio", "0.3", "--alpha-11", "0.8", "--alpha-22", "0.6",
                         "--alpha-12", "0.9999")
    assert r.returncode == 2 and r.stdout == ""
    assert r.stderr.count("\n") == 1 and "did not converge" in r.stderr, r.stderr
