"""Velocity distributions of a DSMC run: marginal histograms of the reduced
peculiar velocity per species and the fourth cumulants a2_i.

a2_i is the fourth cumulant beyond the anisotropic Gaussian's part, the
closures' own (granf.theory.closures):

    a2 = (3/5) (<V^4> - G(M)) / <V^2>^2,   G(M) = (tr M)^2 + 2 tr(M.M),

M = <V V> the species' second-moment tensor; an anisotropic Gaussian of that
M has <V^4> = G(M). Where M is isotropic (homogeneous cooling) it is
(3/5) <V^4>/<V^2>^2 - 1, van Noije and Ernst's."""

from __future__ import annotations

import math

import numpy as np

__all__ = ["HIST_EDGES", "A2_BLOCKS", "MOMENTS", "velocity_histograms", "fourth_cumulants", "distribution"]

HIST_EDGES = np.linspace(-5.0, 5.0, 81)        # reduced velocity c = V / sqrt(2 T_i / m_i)


#: The moments a snapshot keeps per species and replica: V^2, V^4 and M's xx, yy, zz, xy, xz, yz.
MOMENTS = 8
_PAIRS = ((0, 0), (1, 1), (2, 2), (0, 1), (0, 2), (1, 2))


def velocity_histograms(sim):
    """Counts of the reduced peculiar velocity components c = V/sqrt(2 T_i/m_i)
    of each species (2, 3, bins) over all replicas, and the means over each
    species' particles of V^2, V^4 and V_k V_l (MOMENTS), per replica (2, 8, R)."""
    u, v = sim.units, sim.velocities
    counts = np.empty((2, 3, len(HIST_EDGES) - 1))
    sums = np.empty((2, MOMENTS, v.shape[2]))
    for i, sl in enumerate((slice(0, u.n1), slice(u.n1, u.n1 + u.n2))):
        vi = v[:, sl, :]
        v2 = np.sum(vi**2, axis=0)                     # (N_i, R)
        T = u.masses[i] * v2.mean() / 3
        c = vi / math.sqrt(2 * T / u.masses[i])
        for k in range(3):
            counts[i, k] = np.histogram(c[k], bins=HIST_EDGES)[0]
        sums[i] = (v2.mean(axis=0), (v2**2).mean(axis=0), *((vi[k] * vi[l]).mean(axis=0) for k, l in _PAIRS))
    return counts, sums


# Blocks of snapshots per replica for a2's error (snapshots are a chunk, five
# reduced times, apart: blocks of several are independent of each other).
A2_BLOCKS = 8


def _a2(m):
    """a2 from mean moments m (..., MOMENTS): see the module's docstring."""
    v2, v4, xx, yy, zz, xy, xz, yz = np.moveaxis(m, -1, 0)
    gaussian = (xx + yy + zz) ** 2 + 2 * (xx * xx + yy * yy + zz * zz + 2 * (xy * xy + xz * xz + yz * yz))
    return 0.6 * (v4 - gaussian) / v2**2


def fourth_cumulants(sums) -> tuple[list[float], list[float]]:
    """a2_i of each species (the module's docstring) from the snapshots'
    per-replica means `sums` (S, 2, MOMENTS, R), and its standard error: the
    jackknife over blocks (each replica's snapshots in up to A2_BLOCKS runs
    of consecutive ones), NaN with fewer than two blocks."""
    sums = np.asarray(sums, dtype=float)
    S, R = sums.shape[0], sums.shape[-1]
    per = max(1, S // A2_BLOCKS)
    nb = S // per
    blocks = sums[: nb * per].reshape(nb, per, 2, MOMENTS, R).mean(axis=1)  # (nb, 2, MOMENTS, R)
    blocks = np.moveaxis(blocks, -1, 1).reshape(nb * R, 2, MOMENTS)        # (blocks, species, moment)
    total = blocks.mean(axis=0)
    values = [float(_a2(total[i])) for i in range(2)]
    n = blocks.shape[0]
    if n < 2:
        return values, [math.nan, math.nan]
    leave_out = (blocks.sum(axis=0)[None] - blocks) / (n - 1)               # (blocks, 2, MOMENTS)
    jack = _a2(leave_out)                                                   # (blocks, 2)
    errors = np.sqrt((n - 1) / n * np.sum((jack - jack.mean(axis=0)) ** 2, axis=0))
    return values, [float(e) for e in errors]


def distribution(kept) -> dict:
    """Marginal densities of c_x, c_y, c_z per species and the fourth cumulant
    a2_i beyond the anisotropic Gaussian's part (the module's docstring; zero
    for a Gaussian; the first Sonine approximation assumes it small), with
    its standard error (a2_err), over the steady snapshots."""
    if not kept:
        return {"edges": HIST_EDGES.tolist(), "density": [], "a2": [math.nan, math.nan],
                "a2_err": [math.nan, math.nan], "snapshots": 0}
    counts = np.sum([h[1] for h in kept], axis=0)
    width = np.diff(HIST_EDGES)
    density = counts / (counts.sum(axis=-1, keepdims=True) * width)
    a2, a2_err = fourth_cumulants([h[2] for h in kept])
    return {"edges": HIST_EDGES.tolist(), "density": density.tolist(), "a2": a2, "a2_err": a2_err,
            "snapshots": len(kept)}
