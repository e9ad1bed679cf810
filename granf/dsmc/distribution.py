"""Velocity distributions of a DSMC run: marginal histograms of the reduced
peculiar velocity per species and the fourth cumulants a2_i."""

from __future__ import annotations

import math

import numpy as np

__all__ = ["HIST_EDGES", "velocity_histograms", "distribution"]

HIST_EDGES = np.linspace(-5.0, 5.0, 81)        # reduced velocity c = V / sqrt(2 T_i / m_i)


def velocity_histograms(sim):
    """Counts of the reduced peculiar velocity components c = V/sqrt(2 T_i/m_i)
    of each species (2, 3, bins) over all replicas, and sums of V^2, V^4 (2, 2)."""
    u, v = sim.units, sim.velocities
    counts = np.empty((2, 3, len(HIST_EDGES) - 1))
    sums = np.empty((2, 2))
    for i, sl in enumerate((slice(0, u.n1), slice(u.n1, u.n1 + u.n2))):
        vi = v[:, sl, :]
        v2 = np.sum(vi**2, axis=0)                     # (N_i, R)
        T = u.masses[i] * v2.mean() / 3
        c = vi / math.sqrt(2 * T / u.masses[i])
        for k in range(3):
            counts[i, k] = np.histogram(c[k], bins=HIST_EDGES)[0]
        sums[i] = (v2.mean(), (v2**2).mean())
    return counts, sums


def distribution(kept) -> dict:
    """Marginal densities of c_x, c_y, c_z per species and the fourth cumulant
    a2_i = (3/5) <V^4>/<V^2>^2 - 1 (zero for a Maxwellian; the first Sonine
    approximation assumes it small), over the steady snapshots."""
    if not kept:
        return {"edges": HIST_EDGES.tolist(), "density": [], "a2": [math.nan, math.nan], "snapshots": 0}
    counts = np.sum([h[1] for h in kept], axis=0)
    sums = np.mean([h[2] for h in kept], axis=0)
    width = np.diff(HIST_EDGES)
    density = counts / (counts.sum(axis=-1, keepdims=True) * width)
    a2 = [float(0.6 * sums[i, 1] / sums[i, 0] ** 2 - 1) for i in range(2)]
    return {"edges": HIST_EDGES.tolist(), "density": density.tolist(), "a2": a2, "snapshots": len(kept)}
