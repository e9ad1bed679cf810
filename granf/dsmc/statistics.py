"""Statistics of simulation time series: the end of the transient (MSER) and
batch means."""

from __future__ import annotations

import numpy as np

__all__ = ["mser_truncation", "batch_means", "optimal_block_level"]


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
