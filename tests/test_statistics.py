"""The transient detector (MSER-5 with a drift guard) on synthetic series
with a known end of the transient, and on a slow drift it must refuse."""

import numpy as np
import pytest

from granf import Mixture, dsmc
from granf.dsmc import error_or_bound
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
    return {k: (np.array([r[k] for r in runs]), np.array([error_or_bound(r, k) for r in runs])) for k in keys}


def _calibrated(values, errors, scale=1.0):
    """The RMS reported error against the scatter between seeds: within the
    sampling uncertainty of that scatter (144 seeds: about 6%, so 0.8-1.25)."""
    ratio = np.sqrt(np.mean((scale * errors) ** 2)) / np.std(values, ddof=1)
    return 0.8 < ratio < 1.25, ratio


@pytest.mark.slow
@pytest.mark.parametrize("key", ["P_xy", "P_yy", "gamma", "T_star", "zeta_star"])
def test_reported_errors_match_the_scatter_between_seeds(seeded_runs, key):
    """T* relaxes on the slow energy time scale (about 20 reduced times): the
    reblocking reaches the whole-replica level and stays calibrated."""
    values, errors = seeded_runs[key]
    ok, ratio = _calibrated(values, errors)
    assert ok, (key, ratio)
    assert not _calibrated(values, errors, 0.5)[0] and not _calibrated(values, errors, 2.0)[0], (key, ratio)


# --- the integrated-autocorrelation estimator on series of known correlation time -------------

def _ar1(rng, phi, replicas, samples, burn=300):
    """AR(1) series x_t = phi x_(t-1) + e_t: tau_int = (1 + phi)/(1 - phi) exactly."""
    from scipy.signal import lfilter
    e = rng.normal(size=(replicas, samples + burn))
    return lfilter([1.0], [1.0, -phi], e, axis=-1)[:, burn:]


@pytest.mark.parametrize("phi", [0.0, 0.5, 0.9])
def test_integrated_time_recovers_a_known_correlation_time(rng, phi):
    from granf.dsmc.statistics import integrated_time
    tau, window = integrated_time(_ar1(rng, phi, 4, 20000))
    exact = (1 + phi) / (1 - phi)
    assert window > 0 and abs(tau / exact - 1) < 0.1, (tau, exact)


@pytest.mark.parametrize("phi, replicas", [(0.85, 4), (0.6, 1)])
def test_correlated_error_matches_the_scatter_of_the_mean(rng, phi, replicas):
    """Over 600 series of 400 samples (tau = 4-12): the RMS z of the mean is
    1 within its sampling error (about 3%), and so is RMS(error)/scatter.
    Without the correction for the subtracted mean, or with a window stopped
    at c = 1, the errors come out 5-15% low."""
    from granf.dsmc.statistics import correlated_error
    x = _ar1(rng, phi, 600 * replicas, 400).reshape(600, replicas, 400)
    means = x.mean(axis=(1, 2))
    errors = np.array([correlated_error(s)[0] for s in x])
    scatter = np.std(means)
    z = np.sqrt(np.mean((means / errors) ** 2))
    assert 0.93 < z < 1.07, z
    assert 0.95 < np.sqrt(np.mean(errors ** 2)) / scatter < 1.15


def test_stacked_errors_are_each_series_own(rng):
    """correlated_errors (one FFT and one window search for a run's thirty
    observables) gives each stacked series what it gives that series alone:
    correlation times 1-99 samples, one without a window, scales 1e-3-1e3."""
    from granf.dsmc.statistics import correlated_errors, integrated_time
    series = [scale * _ar1(rng, phi, 4, 600) for phi, scale in ((0.0, 1.0), (0.5, 1e3), (0.9, 1e-3), (0.98, 2.0))]
    stacked = correlated_errors(np.stack(series))
    for x, (error, tau, reliable) in zip(series, stacked):
        alone = integrated_time(x)
        assert tau == pytest.approx(alone[0], rel=1e-12)
        assert error == pytest.approx(np.std(x, ddof=1) / np.sqrt(x.size) * np.sqrt(alone[0]), rel=1e-12)
        assert reliable == (alone[1] >= 0 and 2 * (2 * alone[1] + 1) < x.shape[-1])
    assert [r[2] for r in stacked] == [True, True, True, False]


def test_correlated_error_is_never_below_the_uncorrelated_one(rng):
    from granf.dsmc.statistics import correlated_error
    x = _ar1(rng, -0.6, 1, 4000)     # anticorrelated: tau_int = 0.25
    error, tau, reliable = correlated_error(x)
    assert tau == 1.0 and error == pytest.approx(np.std(x, ddof=1) / np.sqrt(x.size)) and reliable


def test_a_series_too_short_for_its_correlation_time_is_not_reliable(rng):
    from granf.dsmc.statistics import correlated_error
    assert not correlated_error(_ar1(rng, 0.98, 1, 400))[2]      # tau = 99 samples in 400
    assert correlated_error(_ar1(rng, 0.98, 1, 40000))[2]


# --- one replica: error bars that carry the autocorrelation ------------------------------------

@pytest.fixture(scope="module")
def one_replica_runs():
    """48 seeded one-replica runs long enough for T*'s correlation time
    (N = 500, 600 reduced times, about 30 correlation times of T*)."""
    import warnings

    from granf import Mixture, dsmc
    m = Mixture.common_alpha(10, 1, 1, 0.75)
    with warnings.catch_warnings():
        warnings.simplefilter("ignore")
        return [dsmc.run(m, particles=500, replicas=1, seed=7000 + s, measure_time=600) for s in range(48)]


@pytest.mark.slow
@pytest.mark.parametrize("key", ["P_xy", "P_yy", "gamma", "T_star", "zeta_star"])
def test_one_replica_errors_match_the_scatter_between_seeds(one_replica_runs, key):
    """Reblocking to its last levels gave T* errors 10-40 times too small
    with one replica (RMS z 9.7); the autocorrelation-time errors give RMS z
    about 1 (48 seeds: its sampling error is about 12%, and a tail of
    underestimates is what remains of a 30-correlation-time series)."""
    values = np.array([r[key] for r in one_replica_runs])
    errors = np.array([error_or_bound(r, key) for r in one_replica_runs])
    z = np.sqrt(np.mean(((values - values.mean()) / errors) ** 2))
    assert 0.7 < z < 1.4, z
    assert not 0.7 < np.sqrt(np.mean(((values - values.mean()) / (0.5 * errors)) ** 2)) < 1.4
    for r in one_replica_runs:      # never below what the samples would give uncorrelated
        assert error_or_bound(r, key) >= r.details["counters"]["error_estimate"][key]["uncorrelated_error"] * (1 - 1e-12)


def test_a_short_one_replica_run_says_its_t_star_error_is_a_lower_bound():
    """100 reduced times hold about 8 correlation times of T* (1/zeta* = 6.3):
    too few for an error bar; the result says so, and --json gives none."""
    from granf import Mixture, dsmc
    from granf.errors import ResultCaveat
    with pytest.warns(ResultCaveat, match="lower bounds"):
        r = dsmc.run(Mixture.common_alpha(10, 1, 1, 0.75), particles=2000, replicas=1, seed=18)
    assert "T_star" in r.details["counters"]["too_short_for"] and "P_xy" not in r.details["counters"]["too_short_for"]
    d = r.as_dict()
    assert d["T_star_err"] is None and d["T_star_err_lower_bound"] == error_or_bound(r, "T_star") and d["P_xy_err"] > 0


# --- the fourth cumulants' standard errors ---------------------------------------------------

def test_the_a2_jackknife_matches_the_scatter_of_synthetic_snapshots(rng):
    """Snapshots of Maxwellian species (a2 = 0): the jackknife error of each
    estimate against the scatter of 400 estimates."""
    from granf.dsmc.distribution import fourth_cumulants
    estimates, errors = [], []
    for _ in range(400):
        v = rng.normal(size=(24, 2, 3, 300, 2))          # snapshots, species, components, particles, replicas
        v2 = np.sum(v**2, axis=2)                       # (S, 2, N, R)
        m = [(v[:, :, k] * v[:, :, l]).mean(axis=2) for k, l in ((0, 0), (1, 1), (2, 2), (0, 1), (0, 2), (1, 2))]
        sums = np.stack([v2.mean(axis=2), (v2**2).mean(axis=2), *m], axis=2)     # (S, 2, 8, R)
        a2, err = fourth_cumulants(sums)
        estimates.append(a2)
        errors.append(err)
    estimates, errors = np.array(estimates), np.array(errors)
    assert np.all(np.abs(estimates.mean(axis=0)) < 4 * estimates.std(axis=0) / 20)      # unbiased about 0
    ratio = np.median(errors, axis=0) / estimates.std(axis=0, ddof=1)
    assert np.all((0.85 < ratio) & (ratio < 1.15)), ratio


def test_a2_is_the_cumulant_beyond_the_anisotropic_gaussian(rng):
    """An anisotropic Gaussian (a sheared one's second moments) has a2 = 0,
    though (3/5) <V^4>/<V^2>^2 - 1 of it is (2/15) tr(C.C); a scale mixture
    of it, (1 + e) and (1 - e) times the temperature in equal shares, has
    <V^4> = (1 + e^2) G(M): a2 = (3/5) e^2 G(M)/<V^2>^2."""
    from granf.dsmc.distribution import fourth_cumulants
    M = np.array([[1.6, -0.5, 0.0], [-0.5, 0.7, 0.0], [0.0, 0.0, 0.7]])
    L = np.linalg.cholesky(M)
    n, e = 400_000, 0.3
    v = np.einsum("kl,l...->k...", L, rng.normal(size=(3, 2, n)))             # (3, species, N)
    v[:, 1] *= np.sqrt(np.where(np.arange(n) % 2 == 0, 1 + e, 1 - e))         # species 2: the scale mixture
    pairs = ((0, 0), (1, 1), (2, 2), (0, 1), (0, 2), (1, 2))
    v2 = np.sum(v**2, axis=0)
    sums = np.stack([v2.mean(-1), (v2**2).mean(-1), *((v[k] * v[l]).mean(-1) for k, l in pairs)], axis=1)
    a2, err = fourth_cumulants(np.repeat(sums[None, :, :, None], 16, axis=0))   # 16 identical snapshots
    gaussian = np.trace(M) ** 2 + 2 * np.trace(M @ M)
    assert abs(a2[0]) < 0.01 < 2 / 15 * np.trace((3 * M / np.trace(M) - np.eye(3)) @ (3 * M / np.trace(M) - np.eye(3)))
    assert a2[1] == pytest.approx(0.6 * e**2 * gaussian / np.trace(M) ** 2, abs=0.01)


@pytest.mark.slow
def test_dsmc_a2_errors_match_the_scatter_between_seeds():
    """30 seeds of the paper's mixture: the reported a2 standard error over
    the scatter of the a2's, within [0.7, 1.4] for both species."""
    m = Mixture(10, 1, 1, 0.75, 0.75, 0.75)
    a2, err = [], []
    for seed in range(1, 31):
        r = dsmc.run(m, particles=2000, replicas=2, measure_time=40, seed=seed, distribution=True)
        a2.append([s.a2 for s in r.species])
        err.append([r.error(f"species{i}.a2") for i in (1, 2)])
    ratio = np.median(err, axis=0) / np.std(a2, axis=0, ddof=1)
    assert np.all((0.7 <= ratio) & (ratio <= 1.4)), ratio
