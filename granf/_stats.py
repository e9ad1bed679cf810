"""Statistics of simulation time series: the end of the transient (MSER) and
batch means."""

from __future__ import annotations

import numpy as np

__all__ = ["mser_truncation", "batch_means"]


def mser_truncation(series: np.ndarray, batch: int = 5) -> int | None:
    """Marginal Standard Error Rule (White 1997, MSER-5): the truncation point
    d minimising the squared standard error of the mean of series[d:].
    Returns None while the minimum falls in the second half (the run is still
    drifting, or too short to tell)."""
    x = np.asarray(series, dtype=float)
    nb = len(x) // batch
    if nb < 10:
        return None
    y = x[: nb * batch].reshape(nb, batch).mean(axis=1)
    # suffix sums give sum((y[d:] - mean)^2) for every d in O(n)
    s1 = np.cumsum(y[::-1])[::-1]
    s2 = np.cumsum((y**2)[::-1])[::-1]
    k = np.arange(nb, 0, -1, dtype=float)
    sse = s2 - s1**2 / k
    stat = sse / k**2
    stop = nb - 5  # at least five batches after truncation
    d = int(np.argmin(stat[:stop]))
    return d * batch if d <= nb // 2 else None


def batch_means(values: np.ndarray, batches: int) -> np.ndarray:
    """Split axis -1 into `batches` equal contiguous blocks and average each."""
    n = values.shape[-1] // batches
    v = values[..., : n * batches]
    return v.reshape(*v.shape[:-1], batches, n).mean(axis=-1)
