"""Seeded DSMC runs checked against exact physics; tolerances in standard
errors (sigma) of the measured quantity unless stated otherwise."""

import math
import statistics

import numpy as np
import pytest
from scipy import stats

from granf import Mixture, dsmc, theory


def test_elastic_mixture_at_equilibrium():
    """alpha = 1, no thermostat: pair collision frequencies are the hard-sphere
    ones, temperature and momentum are conserved to round-off, the velocity
    distribution stays Maxwellian."""
    m = Mixture.common_alpha(4.0, 0.5, 1.5, 1.0)
    sim = dsmc.Simulation(m, "free", 20_000, 2, seed=21, initial_temperature=1.3)
    e0 = sim.temperatures() @ np.array(sim.units.densities)
    dt = sim.time_step(0.05, 0.02)
    sim.advance(1500, dt, 1500)
    u, T = sim.units, 1.3
    (m1, m2), (n1, n2), (s11, s22, s12) = u.masses, u.densities, u.diameters
    mean_g = lambda inv_mass: math.sqrt(8 * T / math.pi * inv_mass)  # noqa: E731
    expected = np.array([0.5 * u.n1 * math.pi * s11**2 * n1 * mean_g(2 / m1),
                         0.5 * u.n2 * math.pi * s22**2 * n2 * mean_g(2 / m2),
                         u.n1 * math.pi * s12**2 * n2 * mean_g(1 / m1 + 1 / m2)]) * sim.time * sim.replicas
    observed = sim.counters[1]
    assert np.all(np.abs(observed - expected) < 4 * np.sqrt(expected)), (observed, expected)
    e1 = sim.temperatures() @ np.array(u.densities)
    assert abs(e1 / e0 - 1) < 1e-11
    assert np.abs(sim.momentum().sum(axis=1)).max() < 1e-11 * u.n1
    for i, (sl, mass) in enumerate(((slice(0, u.n1), m1), (slice(u.n1, None), m2))):
        v = sim.velocities[:, sl, :] / math.sqrt(T / mass)
        for c in range(3):
            assert stats.kstest(v[c].ravel(), "norm").pvalue > 1e-3, (i, c)


def test_one_component_cooling_rate_is_the_first_sonine_value():
    """zeta* = zeta_Maxwell (1 + 3 a2/16), a2 of van Noije & Ernst, alpha = 0.8.
    The a2 correction (0.24 %) is resolved: the Maxwellian value is excluded."""
    alpha = 0.8
    m = Mixture.common_alpha(1, 1, 1, alpha)
    r = dsmc.run(m, "cooling", particles=20_000, replicas=4, seed=3, measure_time=200)
    z_maxwell = theory.cooling(m).zeta_star
    z_sonine = z_maxwell * (1 + 3 * theory.sonine_a2(alpha) / 16)
    err = r.error("zeta_star")
    assert abs(r["zeta_star"] - z_sonine) < 3 * err, (r["zeta_star"], z_sonine, err)
    assert abs(r["zeta_star"] - z_maxwell) > 4 * err
    assert abs(r["P_xx"] - 1) < 4 * r.error("P_xx") and abs(r["P_xy"]) < 4 * r.error("P_xy")


def test_cooling_mixture_temperature_ratio_and_equal_cooling_rates():
    m = Mixture.common_alpha(4, 1, 1, 0.8)
    r = dsmc.run(m, "cooling", particles=10_000, replicas=4, seed=4, measure_time=100)
    hcs = theory.cooling(m)
    assert abs(r["gamma"] / hcs.gamma - 1) < 0.03   # the Maxwellian theory: a few percent
    assert r["gamma"] > 1 + 10 * r.error("gamma")              # and equipartition is broken
    # The cooling state has one cooling rate: zeta_1 = zeta_2.
    d = r["zeta_1"] - r["zeta_2"]
    assert abs(d) < 4 * math.hypot(r.error("zeta_1"), r.error("zeta_2"))


@pytest.fixture(scope="module")
def fig1_runs():
    """Fig. 1 parameters: alpha = 0.75, w = 1, mu = 4, delta = 1/3, from T(0)
    one fifth and five times the steady temperature."""
    m = Mixture.common_alpha(4, 1 / 3, 1, 0.75)
    return [dsmc.run(m, particles=8000, replicas=4, seed=s, initial_temperature=t0, measure_time=80,
                     time_series=True) for s, t0 in ((7, 0.2), (8, 5.0))]


def test_shear_steady_state_does_not_depend_on_the_initial_temperature(fig1_runs):
    cold, hot = fig1_runs
    assert cold.details["time_series"]["T_star"][0] < 0.3 * hot.details["time_series"]["T_star"][0]
    for k in ("T_star", "gamma", "P_xy", "P_yy", "P_xx"):
        d, e = cold[k] - hot[k], math.hypot(cold.error(k), hot.error(k))
        assert abs(d) < 4 * e, (k, cold[k], hot[k], e)


def test_shear_energy_balance_holds(fig1_runs):
    """a P_xy = -(3/2) zeta p (2.14), and per species (2.19), from independent
    measurements (velocity moments; energy lost in collisions)."""
    for r in fig1_runs:
        balance = r.details["diagnostics"]
        for k in ("energy_balance", "energy_balance_1", "energy_balance_2"):
            assert abs(balance[k][0]) < 4 * balance[k][1], (k, balance[k])
        assert balance["energy_balance"][1] < 0.01 * abs(r["a_star"] * r["P_xy"])  # the test has power


def test_papers_simulation_values_for_mu_10():
    """Sec. VI: mu = 10, delta = 1, w = 1, alpha = 0.75: -P_xy* = 0.498,
    P_yy* = 0.723 (printed to 3 digits; the paper's own simulation has
    statistical and time-step errors it does not state, about 0.5% judging by
    ours), within that 0.5% plus the print's rounding and 3 of our standard
    errors; and P_zz* > P_yy*, which the theory misses."""
    r = dsmc.run(Mixture.common_alpha(10, 1, 1, 0.75), particles=10_000, replicas=4, seed=10)
    for value, printed in ((-r["P_xy"], 0.498), (r["P_yy"], 0.723)):
        tolerance = 0.005 * printed + 0.0005 + 3 * r.error("P_xy" if printed == 0.498 else "P_yy")
        assert abs(value - printed) < tolerance, (value, printed, tolerance)
    assert r["P_zz"] - r["P_yy"] > 5 * math.hypot(r.error("P_zz"), r.error("P_yy"))


@pytest.mark.slow
def test_fortran_and_numpy_engines_agree_statistically():
    """The kernel against the plain NumPy engine (another implementation of
    the same rules). The kernel's side is the mean of 16 seeds, its error the
    scatter between them: a run this short (60 reduced times) estimates the
    error of the slow T* and a* from few blocks, and one run's estimate can
    be well below the truth."""
    m = Mixture(3, 1, 1.2, 0.7, 0.8, 0.75)
    kw = dict(particles=1500, replicas=4, measure_time=60)
    fs = [dsmc.run(m, seed=31 + s, engine="fortran", **kw) for s in range(16)]
    n = dsmc.run(m, seed=32, engine="numpy", **kw)
    for k in ("gamma", "a_star", "P_xx", "P_yy", "P_zz", "P_xy", "zeta_star"):
        values = [f[k] for f in fs]
        mean, se = statistics.mean(values), statistics.stdev(values) / math.sqrt(len(values))
        d, e = mean - n[k], math.hypot(se, n.error(k))
        assert abs(d) < 4 * e, (k, mean, n[k], e)


def test_run_reproducible_whatever_the_thread_count():
    m = Mixture.common_alpha(2, 1, 1, 0.8)
    a = dsmc.run(m, particles=2000, replicas=3, seed=5, measure_time=20, threads=1)
    b = dsmc.run(m, particles=2000, replicas=3, seed=5, measure_time=20, threads=2)
    assert a.values == b.values and a.errors == b.errors
    c = dsmc.run(m, particles=2000, replicas=3, seed=6, measure_time=20, threads=2)
    assert c.values != a.values
