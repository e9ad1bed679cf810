"""Maxwellian initialisation of Sec. IV (Eq. 4.2) and argument checking."""

import math

import numpy as np
import pytest
from hypothesis import given, settings, strategies as st
from scipy import stats

from granf import InputError
from granf.dsmc import RandomStreams


@pytest.mark.parametrize("mass,temperature", [(1.0, 1.0), (10.0, 0.3), (0.01, 25.0)])
def test_zero_momentum_temperature_and_gaussian_components(mass, temperature):
    n = 200_001  # odd: the last Box-Muller pair is split
    v = RandomStreams(314, 1).maxwellian(n, mass, temperature)
    assert v.shape == (n, 3)
    width = math.sqrt(temperature / mass)
    assert np.all(np.abs(v.sum(axis=0)) < 1e-9 * width * n)  # round-off
    t_measured = mass * (v**2).sum() / (3 * n)
    # The estimate of T from 3n Gaussian components has relative sd sqrt(2 / 3n).
    assert abs(t_measured / temperature - 1) < 5 * math.sqrt(2 / (3 * n))
    for c in range(3):
        assert stats.kstest(v[:, c] / width, "norm").pvalue > 1e-3, c


def test_species_of_different_mass_share_temperature_not_speed():
    s = RandomStreams(1, 1)
    light, heavy = s.maxwellian(50_000, 1.0, 2.0), s.maxwellian(50_000, 100.0, 2.0)
    ratio = (heavy**2).mean() / (light**2).mean()
    assert abs(ratio - 0.01) < 0.01 * 5 * math.sqrt(4 / (3 * 50_000))


@pytest.mark.parametrize("kwargs,name", [
    (dict(n=-3, mass=1.0, temperature=1.0), "particles"),
    (dict(n=0, mass=1.0, temperature=1.0), "particles"),
    (dict(n=10, mass=0.0, temperature=1.0), "mass"),
    (dict(n=10, mass=-1.0, temperature=1.0), "mass"),
    (dict(n=10, mass=1.0, temperature=float("nan")), "temperature"),
    (dict(n=10, mass=1.0, temperature=float("inf")), "temperature"),
    (dict(n=10.5, mass=1.0, temperature=1.0), "particles"),
])
def test_bad_arguments_raise_value_error_naming_the_parameter(kwargs, name):
    with pytest.raises(ValueError, match=name):
        RandomStreams(0, 1).maxwellian(**kwargs)


@given(st.one_of(st.floats(max_value=0.0), st.just(float("nan")), st.just(float("inf"))))
@settings(max_examples=40, deadline=None)
def test_any_non_positive_or_non_finite_temperature_is_refused(t):
    with pytest.raises(InputError, match="temperature"):
        RandomStreams(0, 1).maxwellian(5, 1.0, t)


@pytest.mark.parametrize("seed", [-1, 2**64, 1.5, "7"])
def test_bad_seeds_are_refused(seed):
    with pytest.raises(InputError, match="seed"):
        RandomStreams(seed, 1)


def test_bad_replica_index_is_refused():
    with pytest.raises(InputError, match="replica"):
        RandomStreams(0, 2).uniform(3, replica=2)
