"""Statistics of simulation time series: the end of the transient (MSER) and
batch means."""

from __future__ import annotations

import math

import numpy as np

__all__ = ["mser_truncation", "batch_means", "optimal_block_level", "autocorrelation", "integrated_time",
           "correlated_error", "correlated_errors", "WINDOW_C"]

# Sokal's window: the autocorrelation sum stops at lag M >= WINDOW_C tau(M).
WINDOW_C = 5.0


def mser_truncation(series: np.ndarray, batch: int = 5, drift_sigmas: float = 4.0) -> int | None:
    """End of the initial transient of `series`, or None while it still drifts.

    MSER-5 (White 1997): the truncation d minimising the squared standard
    error of the mean of series[d:], searched in the first half. Then a drift
    guard: the means of the two halves of series[d:] must agree within
    `drift_sigmas` standard errors (each from ten batch means), so a run that
    is still relaxing, or too short to tell, is not called steady.
    """
    x = np.asarray(series, dtype=float)
    nb = len(x) // batch
    if nb < 40:
        return None
    y = x[: nb * batch].reshape(nb, batch).mean(axis=1)
    # suffix sums give sum((y[d:] - mean)^2) for every d in O(n)
    s1 = np.cumsum(y[::-1])[::-1]
    s2 = np.cumsum((y**2)[::-1])[::-1]
    k = np.arange(nb, 0, -1, dtype=float)
    stat = (s2 - s1**2 / k) / k**2
    d = int(np.argmin(stat[: nb // 2 + 1]))
    post = y[d:]
    half = len(post) // 2
    a, b = batch_means(post[:half], 10), batch_means(post[half:2 * half], 10)
    se = np.sqrt(a.var(ddof=1) / 10 + b.var(ddof=1) / 10)
    if abs(b.mean() - a.mean()) > drift_sigmas * se:
        return None
    return d * batch


def batch_means(values: np.ndarray, batches: int) -> np.ndarray:
    """Split axis -1 into `batches` equal contiguous blocks and average each."""
    n = values.shape[-1] // batches
    v = values[..., : n * batches]
    return v.reshape(*v.shape[:-1], batches, n).mean(axis=-1)


def optimal_block_level(standard_errors, samples: int) -> tuple[int, bool]:
    """The reblocking level at which a standard error has plateaued.

    standard_errors[l] is the standard error of the mean estimated from
    blocks of B_l samples, B_0 = 1 (Flyvbjerg & Petersen, J. Chem. Phys. 91
    (1989) 461: correlated samples make the naive estimate too small, and it
    grows with the block size until the blocks are independent). The optimal
    level is the first with B**3 > 2 n (se_l / se_0)**4 (Lee, Needs &
    Drummond, Phys. Rev. B 83 (2011) 066706, the criterion of pyblock), n the
    number of samples; B_l = 2**l here. Returns (level, found); without a
    plateau the last level is returned with found = False.
    """
    se = np.asarray(standard_errors, dtype=float)
    if se.size == 0 or not se[0] > 0:
        return 0, se.size > 0
    for level, value in enumerate(se):
        if (2.0**level) ** 3 > 2.0 * samples * (value / se[0]) ** 4:
            return level, True
    return se.size - 1, False


def autocorrelation(series: np.ndarray) -> np.ndarray:
    """The normalised autocorrelation function of (R, n) series (R
    independent replicas of one stationary process), lags 0 .. n - 1: each
    replica's autocovariance about its own mean, averaged over the replicas
    before normalising, as emcee's autocorr does for walkers
    (Foreman-Mackey et al., PASP 125 (2013) 306). By FFT, zero-padded
    against wrap-around. A stack (K, R, n) of K observables' series gives
    (K, n), one transform for all of them."""
    x = np.asarray(series, dtype=float)
    if x.ndim < 2:
        x = np.atleast_2d(x)
    n = x.shape[-1]
    d = x - x.mean(axis=-1, keepdims=True)
    size = 1 << (2 * n - 1).bit_length()
    f = np.fft.rfft(d, n=size, axis=-1)
    acov = np.fft.irfft(f * np.conjugate(f), n=size, axis=-1)[..., :n].mean(axis=-2)
    zero = acov[..., :1]
    with np.errstate(divide="ignore", invalid="ignore"):
        return np.where(zero > 0, acov / np.where(zero > 0, zero, 1.0), 0.0)


def integrated_time(series: np.ndarray, c: float = WINDOW_C) -> tuple[float, int]:
    """Integrated autocorrelation time tau = sum_{|t| <= M} rho(t), in
    samples, with Sokal's automatic window: M is the first lag with
    M >= c tau(M) (A. D. Sokal, "Monte Carlo methods in statistical
    mechanics: foundations and new algorithms", Cargese lectures 1996,
    Sec. 3; c = 5 as in emcee's autocorr). The variance of the mean of n
    samples is then tau var / n.

    Deviations from each replica's own mean make every autocovariance low
    by the variance of that mean, tau var / n, so the windowed sum of 2M + 1
    lags falls short by a factor 1 - (2M + 1)/n (n the samples per replica);
    tau(M) is corrected for it before the window is chosen (uncorrected, the
    error of a series of 18 correlation times comes out about 0.6 of the
    scatter between seeds). Returns (tau, M), tau at least 1; M = -1 when
    no window fits in the series: too short for its own correlation time."""
    x = np.atleast_2d(np.asarray(series, dtype=float))
    return _windows(autocorrelation(x)[None], x.shape[-1], c)[0]


def _windows(rho: np.ndarray, n: int, c: float) -> list[tuple[float, int]]:
    """(tau, M) of integrated_time for each row of rho (K, n), the
    autocorrelations of series of n samples, in one pass."""
    lags = np.arange(rho.shape[-1])
    short = 1.0 - (2 * lags + 1) / n
    with np.errstate(divide="ignore", invalid="ignore"):
        taus = np.where(short > 0, (2.0 * np.cumsum(rho, axis=-1) - 1.0) / short, np.inf)
    inside = lags < c * taus
    out = []
    for k in range(rho.shape[0]):
        if inside[k].all():    # the lower bound from the longest sum corrected by at most 2
            out.append((max(1.0, float(taus[k][short >= 0.5][-1])), -1))
        else:
            window = int(np.argmin(inside[k]))
            out.append((max(1.0, float(taus[k, window])), window))
    return out


def correlated_error(series: np.ndarray, c: float = WINDOW_C, shortest: float = 2.0) -> tuple[float, float, bool]:
    """Standard error of the mean of a correlated (R, n) series from its
    integrated autocorrelation time (integrated_time), never below the
    uncorrelated error std/sqrt(R n). Returns (error, tau, reliable):
    reliable is False when no window was found or the window's 2M + 1 lags
    cover more than 1/shortest of a replica's samples; the error is then
    only a lower bound."""
    return correlated_errors(np.atleast_2d(np.asarray(series, dtype=float))[None], c, shortest)[0]


def correlated_errors(stack: np.ndarray, c: float = WINDOW_C, shortest: float = 2.0) -> list[tuple[float, float, bool]]:
    """correlated_error of each of K observables' (R, n) series, stacked
    (K, R, n): one FFT, one window search and one variance for all (a run's
    end of measurement computes some thirty of them)."""
    x = np.asarray(stack, dtype=float)
    K, n = x.shape[0], x.shape[-1]
    if n * x.shape[-2] < 2:
        return [(0.0, 1.0, False)] * K
    naive = np.std(x.reshape(K, -1), axis=-1, ddof=1) / math.sqrt(x[0].size)
    out = []
    for k, (tau, window) in enumerate(_windows(autocorrelation(x), n, c)):
        reliable = window >= 0 and (2 * window + 1) * shortest < n
        out.append((float(naive[k]) * math.sqrt(tau), tau, reliable))
    return out
