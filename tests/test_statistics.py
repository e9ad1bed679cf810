"""The transient detector (MSER-5 with a drift guard) on synthetic series
with a known end of the transient, and on a slow drift it must refuse."""

import numpy as np
import pytest

from granf.dsmc.statistics import batch_means, mser_truncation


@pytest.mark.parametrize("end", [200, 600, 1200])
def test_mser_finds_a_known_end_of_transient(rng, end):
    n = 4000
    t = np.arange(n)
    x = rng.normal(0.0, 1.0, n) + np.where(t < end, 8.0 * (1 - t / end) ** 2, 0.0)   # decays to 0 at `end`
    cut = mser_truncation(x)
    assert cut is not None
    assert 0.5 * end <= cut <= end + 100, cut        # the transient is cut, little of the steady part lost
    assert abs(x[cut:].mean()) < 5 * x[cut:].std() / np.sqrt(len(x) - cut) + 0.05


def test_mser_refuses_a_slow_drift(rng):
    n = 4000
    x = rng.normal(0.0, 1.0, n) + np.linspace(0.0, 3.0, n)    # never steady
    assert mser_truncation(x) is None


def test_mser_waits_for_enough_data(rng):
    assert mser_truncation(rng.normal(size=150)) is None    # fewer than 40 batches of 5


def test_a_stationary_series_keeps_almost_everything(rng):
    x = rng.normal(size=4000)
    cut = mser_truncation(x)
    assert cut is not None and cut < 400


def test_batch_means_are_block_averages():
    v = np.arange(12.0)
    assert np.array_equal(batch_means(v, 3), [1.5, 5.5, 9.5])
    assert np.array_equal(batch_means(np.arange(13.0), 3), [1.5, 5.5, 9.5])   # the remainder is dropped


# --- the error bars mean what they say ------------------------------------------------------

@pytest.fixture(scope="module")
def seeded_runs():
    """144 seeded short runs of the paper's mu = 10 shear flow (N = 1000, R = 4,
    100 reduced times): values and reported errors. (With 48 the ratio below
    strayed to 1.47 for P_xy on one set of seeds: its own sampling error is
    larger than the sqrt(1/(2n)) of a Gaussian scatter.)"""
    from granf import Mixture, dsmc
    m = Mixture.common_alpha(10, 1, 1, 0.75)
    runs = [dsmc.run(m, particles=1000, replicas=4, seed=5000 + s, measure_time=100) for s in range(144)]
    keys = ("P_xy", "P_yy", "gamma", "T_star", "zeta_star")
    return {k: (np.array([r[k] for r in runs]), np.array([r.errors[k] for r in runs])) for k in keys}


def _calibrated(values, errors, scale=1.0):
    """The RMS reported error against the scatter between seeds: within the
    sampling uncertainty of that scatter (144 seeds: about 6%, so 0.8-1.25)."""
    ratio = np.sqrt(np.mean((scale * errors) ** 2)) / np.std(values, ddof=1)
    return 0.8 < ratio < 1.25, ratio


@pytest.mark.parametrize("key", ["P_xy", "P_yy", "gamma", "T_star", "zeta_star"])
def test_reported_errors_match_the_scatter_between_seeds(seeded_runs, key):
    """T* relaxes on the slow energy time scale (about 20 reduced times): the
    reblocking reaches the whole-replica level and stays calibrated."""
    values, errors = seeded_runs[key]
    ok, ratio = _calibrated(values, errors)
    assert ok, (key, ratio)
    assert not _calibrated(values, errors, 0.5)[0] and not _calibrated(values, errors, 2.0)[0], (key, ratio)
