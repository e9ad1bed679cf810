"""Velocity distributions of a DSMC run: marginal histograms of the reduced
peculiar velocity per species and the fourth cumulants a2_i."""

from __future__ import annotations

import math

import numpy as np

__all__ = ["HIST_EDGES", "A2_BLOCKS", "velocity_histograms", "fourth_cumulants", "distribution"]

HIST_EDGES = np.linspace(-5.0, 5.0, 81)        # reduced velocity c = V / sqrt(2 T_i / m_i)


def velocity_histograms(sim):
    """Counts of the reduced peculiar velocity components c = V/sqrt(2 T_i/m_i)
    of each species (2, 3, bins) over all replicas, and the means of V^2 and
    V^4 over each species' particles, per replica (2, 2, R)."""
    u, v = sim.units, sim.velocities
    counts = np.empty((2, 3, len(HIST_EDGES) - 1))
    sums = np.empty((2, 2, v.shape[2]))
    for i, sl in enumerate((slice(0, u.n1), slice(u.n1, u.n1 + u.n2))):
        vi = v[:, sl, :]
        v2 = np.sum(vi**2, axis=0)                     # (N_i, R)
        T = u.masses[i] * v2.mean() / 3
        c = vi / math.sqrt(2 * T / u.masses[i])
        for k in range(3):
            counts[i, k] = np.histogram(c[k], bins=HIST_EDGES)[0]
        sums[i] = (v2.mean(axis=0), (v2**2).mean(axis=0))
    return counts, sums


# Blocks of snapshots per replica for a2's error (snapshots are a chunk, five
# reduced times, apart: blocks of several are independent of each other).
A2_BLOCKS = 8


def _a2(v2, v4):
    return 0.6 * v4 / v2**2 - 1


def fourth_cumulants(sums) -> tuple[list[float], list[float]]:
    """a2_i = (3/5) <V^4>/<V^2>^2 - 1 of each species from the snapshots'
    per-replica means `sums` (S, 2, 2, R), and its standard error: the
    jackknife over blocks (each replica's snapshots in up to A2_BLOCKS runs
    of consecutive ones), NaN with fewer than two blocks."""
    sums = np.asarray(sums, dtype=float)
    S, R = sums.shape[0], sums.shape[-1]
    per = max(1, S // A2_BLOCKS)
    nb = S // per
    blocks = sums[: nb * per].reshape(nb, per, 2, 2, R).mean(axis=1)        # (nb, 2, 2, R)
    blocks = np.moveaxis(blocks, -1, 1).reshape(nb * R, 2, 2)              # (blocks, species, moment)
    total = blocks.mean(axis=0)
    values = [float(_a2(*total[i])) for i in range(2)]
    n = blocks.shape[0]
    if n < 2:
        return values, [math.nan, math.nan]
    leave_out = (blocks.sum(axis=0)[None] - blocks) / (n - 1)               # (blocks, 2, 2)
    jack = _a2(leave_out[:, :, 0], leave_out[:, :, 1])                      # (blocks, 2)
    errors = np.sqrt((n - 1) / n * np.sum((jack - jack.mean(axis=0)) ** 2, axis=0))
    return values, [float(e) for e in errors]


def distribution(kept) -> dict:
    """Marginal densities of c_x, c_y, c_z per species and the fourth cumulant
    a2_i = (3/5) <V^4>/<V^2>^2 - 1 (zero for a Maxwellian; the first Sonine
    approximation assumes it small), with its standard error (a2_err), over
    the steady snapshots."""
    if not kept:
        return {"edges": HIST_EDGES.tolist(), "density": [], "a2": [math.nan, math.nan],
                "a2_err": [math.nan, math.nan], "snapshots": 0}
    counts = np.sum([h[1] for h in kept], axis=0)
    width = np.diff(HIST_EDGES)
    density = counts / (counts.sum(axis=-1, keepdims=True) * width)
    a2, a2_err = fourth_cumulants([h[2] for h in kept])
    return {"edges": HIST_EDGES.tolist(), "density": density.tolist(), "a2": a2, "a2_err": a2_err,
            "snapshots": len(kept)}
