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
