"""The closures' steady states and their linear stability
(granf.theory.closures: growth_rate, closure_steady_states), and their
numerical range over the grid of tests/golden.py: no silent garbage.

growth_rate linearises the moment equations at a fixed shear rate. Checked
here three ways that do not share its algebra: against the finite-difference
Jacobian of the nonlinear moment dynamics written out in this file, against
the exact near-elastic limit (the slow temperature mode relaxes at -zeta*),
and its hand-differentiated map of the moments against differences.
"""

from __future__ import annotations

import itertools
import json
import math
import types
import warnings

import numpy as np
import pytest

from golden import ALPHAS, DELTAS, MUS, WS
from granf.mixture import Mixture
from granf.theory import solve, solve_curve
from granf.theory import closures as C
from granf.theory import scale_mixture
from granf.theory.equations import Lane
from granf_cli import granf_in_process

CLOSURES = ("quadratic", "quadratic-a2", "quadratic-a2-strict", "scale-mixture-a2")
THREE_ROOTS = Mixture(1e3, 1e-6, 1, 0.1, 0.9999, 0.5)       # three first-Sonine states
TWO_STATES = Mixture(1e3, 1e-6, 1, 0.5, 0.9999, 0.3)        # quadratic-a2 (only): a second, unstable state


def _dynamics(lane: Lane, closure: str, a_star_s: float):
    """dY/dt of the moment equations at fixed shear rate, written from the
    definitions (not from the module): Y = per species <V_k V_l>_i (xx, yy,
    zz, xy) [and <V^4>_i] in units of the steady state's v0 (T = 1 there),
    time in units of its nu. z(Y) inverts the trial function's moments:
    T_i from the trace, T = x_1 T_1 + x_2 T_2, C_i = 2 theta_i <VV>_i / T - I,
    a* = a*_s / sqrt(T) (nu grows as T^1/2), a2_i from <V^4>_i."""
    m = lane.m
    mu = (m.mu21, m.mu12)
    a2 = "a2" in closure
    per = 5 if a2 else 4

    def z_of(Y):
        y = [Y[per * i:per * i + per] for i in range(2)]
        s = [2 * (yi[0] + yi[1] + yi[2]) / (3 * mu[i]) for i, yi in enumerate(y)]   # T gamma_i
        T = m.x1 * s[0] + m.x2 * s[1]
        th = [T / (mu[i] * s[i]) for i in range(2)]
        c = [(2 * th[i] * y[i][0] / T - 1, 2 * th[i] * y[i][1] / T - 1, 2 * th[i] * y[i][3] / T) for i in range(2)]
        z = [*c[0], *c[1]]
        if a2:
            for i in range(2):
                cxx, cyy, cxy = c[i]
                v4 = y[i][4] / T**2
                cc = cxx * cxx + cxx * cyy + cxy * cxy + cyy * cyy
                if closure == "scale-mixture-a2":   # <V^4> = (1 + a2)(3.75 + c.c)/theta^2
                    z.append(v4 * th[i] ** 2 / (3.75 + cc) - 1)
                else:                               # <V^4> = (3.75 (1 + a2) + c.c)/theta^2
                    z.append((v4 * th[i] ** 2 - cc - 3.75) / 3.75)
        return np.array(z + [a_star_s / math.sqrt(T), math.log(s[0] / s[1])]), T, th

    def G(Y):
        z, T, th = z_of(Y)
        R = np.array(C.closure_of(closure).evaluate(lane, z, True)[0])
        scale = [T / (2 * th[i]) for i in range(2) for _ in range(4)] if not a2 else \
            [f for i in range(2) for f in [T / (2 * th[i])] * 4 + [T**2 / th[i] ** 2]]
        return -math.sqrt(T) * np.array(scale) * R

    return G


def _steady_Y(lane, closure, z):
    return C._moments(lane, closure, z, z[-2])


@pytest.mark.parametrize("closure", CLOSURES)
@pytest.mark.parametrize("mixture", [Mixture.common_alpha(10, 1, 1, 0.75), Mixture.common_alpha(1, 1, 2, 0.6),
                                     Mixture(0.1, 3, 0.5, 0.5, 0.9, 0.7), THREE_ROOTS],
                         ids=["demo", "w2", "unequal", "three-roots"])
def test_growth_rate_is_the_eigenvalue_of_the_nonlinear_dynamics(closure, mixture):
    lane, z, _ = C._selected(mixture, closure)
    G = _dynamics(lane, closure, z[-2])
    Y = _steady_Y(lane, closure, z)
    assert np.max(np.abs(G(Y))) < 1e-12 * np.max(np.abs(Y))     # a steady state of the dynamics
    n = Y.size
    A = np.empty((n, n))
    for k in range(n):
        h = 1e-6 * abs(Y[k]) + 1e-9
        Yp, Ym = Y.copy(), Y.copy()
        Yp[k] += h
        Ym[k] -= h
        A[:, k] = (G(Yp) - G(Ym)) / (2 * h)
    expected = np.max(np.linalg.eigvals(A).real)
    assert C.steady_shear(mixture, closure).stability.growth_rate == pytest.approx(expected, rel=1e-5)


@pytest.mark.parametrize("closure", CLOSURES)
def test_the_second_state_is_unstable_by_the_nonlinear_dynamics_too(closure, monkeypatch):
    if closure != "quadratic-a2":     # the second state is quadratic-a2's a2 C terms' own
        assert len(C.closure_steady_states(TWO_STATES, closure)) == 1
        return
    # Its a2_2 = 57.7 is no distribution's: not listed. Its dynamics, with the range lifted:
    assert len(C.closure_steady_states(TWO_STATES, closure)) == 1
    monkeypatch.setattr(C, "A2_RANGE", (-math.inf, math.inf))
    states = C.closure_steady_states(TWO_STATES, closure)
    assert states[1].gamma > 1e5
    assert [(s.stable, s.selected) for s in states] == [(True, True), (False, False)]
    lane, selected, _ = C._selected(TWO_STATES, closure)
    z = max(C._find_states(lane, closure, selected), key=lambda x: x[-1])
    assert math.exp(z[-1]) == pytest.approx(states[1].gamma, rel=1e-12)
    G = _dynamics(lane, closure, z[-2])
    Y = _steady_Y(lane, closure, z)
    A = np.column_stack([(G(Y + e) - G(Y - e)) / (2 * e[k]) for k, e in
                         enumerate(np.diag(1e-6 * np.abs(Y) + 1e-9))])
    assert np.max(np.linalg.eigvals(A).real) == pytest.approx(states[1].growth_rate, rel=1e-4)
    assert states[1].growth_rate > 0


@pytest.mark.parametrize("closure", CLOSURES)
@pytest.mark.parametrize("mu,delta,w", [(1, 1, 1), (10, 1, 1), (4, 1 / 3, 1), (0.1, 3, 2)])
def test_near_elastic_slow_mode_relaxes_at_minus_zeta(closure, mu, delta, w):
    """Near alpha = 1 the pressure tensor follows T adiabatically and
    d ln T / dt = (2/3) eta* a*^2 - zeta* with a*^2 proportional to 1/T: the
    slowest rate is -zeta* (1 + O(1 - alpha)). A factor in the time
    scaling of the equations, or a sign, shows here."""
    gaps = []
    for eps in ((1e-3, 1e-5) if closure == "scale-mixture-a2" else (1e-4, 1e-6)):   # scale_mixture.NEAR_ELASTIC
        s = C.steady_shear(Mixture.common_alpha(mu, delta, w, 1 - eps), closure)
        gaps.append((s.stability.growth_rate / s.zeta_star + 1) / eps)
    assert 0 < gaps[1] < 5
    assert gaps[0] == pytest.approx(gaps[1], rel=0.05)    # the O(1 - alpha) correction, linear


@pytest.mark.parametrize("closure", CLOSURES)
def test_hand_differentiated_moment_map(closure):
    m = Mixture(4, 0.5, 1.5, 0.6, 0.8, 0.7)
    lane, z, _ = C._selected(m, closure)
    exact = C._moment_jacobian(lane, closure, z)
    for k in range(z.size):
        h = 1e-6 * max(abs(z[k]), 1e-3)
        zp, zm = z.copy(), z.copy()
        zp[k] += h
        zm[k] -= h
        fd = (C._moments(lane, closure, zp, z[-2]) - C._moments(lane, closure, zm, z[-2])) / (2 * h)
        np.testing.assert_allclose(exact[:, k], fd, rtol=1e-7, atol=1e-9 * np.max(np.abs(fd)))


@pytest.mark.parametrize("closure", CLOSURES)
def test_three_first_sonine_states_are_one_in_the_closures(closure):
    """The closures keep the state reached from equipartition (gamma 23 in
    first Sonine, 19.9 here) and lose the other two: the scan of R(gamma)
    changes sign once."""
    first = solve(THREE_ROOTS)
    assert len(first.details["steady_states"]) == 3
    s = C.steady_shear(THREE_ROOTS, closure, every_state=True)
    assert [(round(b.gamma, 1), b.stable, b.selected) for b in s.stability.steady_states] == \
        [(round(s.gamma, 1), True, True)]
    assert 19 < s.gamma < 20


def test_theory_command_lists_the_states_with_their_stability(capsys, monkeypatch):
    flags = ["--mass-ratio", "1e3", "--concentration-ratio", "1e-6", "--alpha-11", "0.5", "--alpha-22", "0.9999",
             "--alpha-12", "0.3", "--closure", "quadratic-a2"]
    d = json.loads(granf_in_process(capsys, "theory", *flags, "--json").stdout)
    assert "steady_states" not in d        # the second state's a2_2 = 57.7: refused
    monkeypatch.setattr(C, "A2_RANGE", (-math.inf, math.inf))     # lifted, to see the listing
    r = granf_in_process(capsys, "theory", *flags, "--json")
    assert r.returncode == 0, r.stderr
    d = json.loads(r.stdout)
    assert d["stable"] is True and d["growth_rate"] < 0
    assert [b["stable"] for b in d["steady_states"]] == [True, False]
    out = granf_in_process(capsys, "theory", *flags).stdout
    assert "2 steady states" in out and "unstable" in out and "linearly stable" in out
    d = json.loads(granf_in_process(capsys, "theory", "--closure", "quadratic", "--json").stdout)
    assert "steady_states" not in d and d["stable"] is True


# --- the grid: every point solved or said, never garbage -----------------------------------

def _columns(curve):
    """A curve's States as arrays (NaN, ok False, where a point has none)."""
    ok = np.array([s is not None for s in curve])
    col = lambda get: np.array([get(s) if s is not None else np.nan for s in curve])  # noqa: E731
    out = {q: col(lambda s: getattr(s, q)) for q in ("gamma", "a_star", "P_xx", "P_yy", "P_zz", "P_xy")}
    a2 = np.array([[s.species[i].a2 if s is not None and s.species[i].a2 is not None else np.nan for s in curve]
                   for i in range(2)])
    return types.SimpleNamespace(ok=ok, a2=a2, **out)


@pytest.mark.slow
@pytest.mark.parametrize("closure", CLOSURES)
@pytest.mark.parametrize("mu", MUS)
def test_closures_over_the_grid_are_realizable_or_missing(closure, mu, monkeypatch):
    """shear_curve over the stability grid (mass, concentration and
    size ratios 1e-6 to 1e6, alpha 1e-6 to 1 - 1e-12): a point is either a
    converged, realizable state (finite, traces exact, positive definite)
    or None. Where alpha -> 1 the closures approach first
    Sonine linearly in 1 - alpha (their corrections are quadratic in
    C ~ a* ~ (1 - alpha)^1/2): the gap shrinks 100x from 1 - 1e-10 to
    1 - 1e-12, or is round-off (1e-12)."""
    alphas = np.array(ALPHAS)
    last = [ALPHAS.index(1 - 1e-10), ALPHAS.index(1 - 1e-12)]
    for delta, w in itertools.product(DELTAS, WS):
        base = Mixture.common_alpha(mu, delta, w, 0.5)
        with warnings.catch_warnings():
            warnings.simplefilter("error")       # no floating-point warning escapes either
            curve = C.shear_curve(base, alphas, closure=closure)
        c = _columns(curve)
        first = _columns(solve_curve(base, alphas))
        assert all(s.method == closure for s in curve if s is not None)
        assert np.all(np.isnan(c.gamma[~c.ok])) and np.all(np.isnan(c.P_zz[~c.ok]))
        ok = c.ok
        for v in (c.gamma, c.a_star, c.P_xx, c.P_yy, c.P_zz, c.P_xy):
            assert np.all(np.isfinite(v[ok]))
        assert np.all(c.P_xx[ok] + c.P_yy[ok] + c.P_zz[ok] == pytest.approx(3, rel=1e-13))
        assert np.all(np.minimum(c.P_yy[ok], c.P_zz[ok]) > 0) and np.all(c.P_xy[ok] < 0)
        # Measured: quadratic solves all 945 points; quadratic-a2 845, every
        # one with alpha >= 0.999999 or mu = 1, the misses at |log mu| >= 1 and
        # alpha <= 0.99, where Newton from first Sonine does not converge.
        if closure == "scale-mixture-a2":
            # Not evaluated within NEAR_ELASTIC of elastic: said by NaN. Elsewhere, measured: 534 of
            # the 630 points with alpha < 1 - 1e-6, strict 528; 526 of those (the misses at alpha = 0.5,
            # mu = 1e-3, delta = 1e3, w = 0.1 and its mirror image; 8 points are its alone).
            near = alphas > 1 - scale_mixture.NEAR_ELASTIC
            strict = _columns(C.shear_curve(base, alphas, closure="quadratic-a2-strict")).ok
            assert near.sum() == 3 and not c.ok[near].any(), (mu, delta, w)
            # Where strict has a state it converges too; the points it refuses there are those whose
            # fourth cumulant no distribution has (seen with the range lifted).
            with monkeypatch.context() as mp:
                mp.setattr(C, "A2_RANGE", (-np.inf, np.inf))
                wide = _columns(C.shear_curve(base, alphas, closure=closure))
            assert wide.ok[strict & ~near & (alphas >= 0.9)].all(), (mu, delta, w)
            refused = wide.ok & ~c.ok
            lo, hi = C.A2_RANGE
            assert np.all(np.any((wide.a2[:, refused] < lo) | (wide.a2[:, refused] > hi), axis=0)), (mu, delta, w)
            continue
        if closure == "quadratic" or mu == 1:
            assert c.ok.all(), (mu, delta, w, alphas[~c.ok])
        assert c.ok[alphas >= 1 - 1e-6].all(), (mu, delta, w)
        for field in ("gamma", "P_xy", "P_yy"):
            gap = getattr(c, field)[last] / getattr(first, field)[last] - 1
            assert abs(gap[1]) < 1e-12 or gap[0] / gap[1] == pytest.approx(100, rel=0.05), (mu, delta, w, field, gap)
