"""The reduced observables of DSMC samples (Eqs. 2.8.1, 2.14, 2.19 and the
paper's reduced units) and their standard errors over the steady part of a
run, by reblocking."""

from __future__ import annotations

import math

import numpy as np

from ..vocabulary import TENSOR_COMPONENTS
from .units import SimulationUnits, collision_frequency
from .statistics import batch_means, optimal_block_level

__all__: list[str] = []     # package-private: granf.dsmc.measured and .stepping use these



def reduced_observables(units: SimulationUnits, moments: np.ndarray, energy_rate: np.ndarray,
             rate_temperatures: np.ndarray | None = None) -> dict[str, np.ndarray]:
    """Reduced quantities from (..., 2, 6) averaged moments and (..., 2)
    collisional energy change per particle per unit time. rate_temperatures:
    the partial temperatures the energy was lost at (default: the sampled ones)."""
    x = np.array(units.densities)
    Ti = moments[..., :3].sum(axis=-1) / 3                      # (..., 2)
    T = (x * Ti).sum(axis=-1)
    P = (x[:, None] * moments).sum(axis=-2) / T[..., None]      # (..., 6): P/p
    Tr = Ti if rate_temperatures is None else rate_temperatures
    Tr_mix = (x * Tr).sum(axis=-1)
    nu_r = collision_frequency(Tr_mix, units.masses)
    nu = collision_frequency(T, units.masses)
    zeta_i = -(2.0 / 3.0) * energy_rate / Tr / nu_r[..., None]  # (2.8.1), reduced
    gam_i = Ti / T[..., None]
    out = {f"P_{c}": P[..., k] for k, c in enumerate(TENSOR_COMPONENTS)}
    out["gamma"] = Ti[..., 0] / Ti[..., 1]
    out["zeta_star"] = (x * gam_i * zeta_i).sum(axis=-1)
    if units.shear_rate > 0:
        out["a_star"] = units.shear_rate / nu
        out["T_star"] = (nu / units.shear_rate) ** 2
        # Energy balance (2.14): a* P_xy* + (3/2) zeta* = 0 in the steady state.
        out["energy_balance"] = out["a_star"] * out["P_xy"] + 1.5 * out["zeta_star"]
    for i in range(2):
        out[f"T{i + 1}_over_T"] = gam_i[..., i]
        out[f"zeta_{i + 1}"] = zeta_i[..., i]
        for k, c in enumerate(TENSOR_COMPONENTS):
            out[f"P{i + 1}_{c}"] = moments[..., i, k] / T          # P_i* = P_i/(x_i p)
        if units.shear_rate > 0:  # partial balance (2.19): a* P_i,xy* + (3/2) gamma_i zeta_i* = 0
            out[f"energy_balance_{i + 1}"] = out["a_star"] * out[f"P{i + 1}_xy"] + 1.5 * gam_i[..., i] * zeta_i[..., i]
    return out


def loss_temperatures(flow: str, moments: np.ndarray, energy: np.ndarray, steps: np.ndarray) -> np.ndarray:
    """Partial temperatures at which the sampled collisional energy was lost,
    to second order in dt (midpoint rule; Delta T_i = (2/3) Delta e_i).
    cooling: every step starts at the sampled (rescaled) T_i and loses
    energy/steps; free: T_i falls through the whole interval to the sample;
    shear: heating and cooling balance within the Strang-split step."""
    Ti = moments[..., :3].sum(axis=-1) / 3          # (R, S, 2)
    if flow == "cooling":
        return Ti + energy / steps[None, :, None] / 3
    if flow == "free":
        return Ti - energy / 3
    return Ti


def steady_statistics(units: SimulationUnits, flow: str, record, transient: int):   # record: record.SampleRecord
    """Averages over the steady part and standard errors that follow each
    observable's correlation time, by reblocking.

    The steady samples of every replica are averaged in blocks of 2**l
    samples, l = 0, 1, ... while a replica holds two blocks, each observable
    is computed per block, and its standard error is the spread of the
    R x blocks values (statistics.optimal_block_level picks the plateau).
    Without a plateau, and with R >= 2 replicas, the last level is the whole
    replica: R independent means, an unbiased estimate however long the
    correlation time (with R - 1 degrees of freedom), but never less than
    the largest blocks' error, itself a lower bound there (as the largest
    blocks give with one replica). Returns the values, the errors, the
    smallest block count and per observable (block samples, plateau found,
    the error the samples would have if uncorrelated: level 0)."""
    post_m = record.moments[:, transient:]          # (R, S, 2, 6)
    post_e = record.energy[:, transient:]           # (R, S, 2)
    post_dt = record.intervals[transient:]
    post_tr = loss_temperatures(flow, record.moments, record.energy, record.steps)[:, transient:]
    R, S = post_m.shape[:2]
    whole = reduced_observables(units, post_m.mean(axis=(0, 1)), (post_e / post_dt[None, :, None]).mean(axis=(0, 1)),
                     post_tr.mean(axis=(0, 1)))
    counts = []
    nb = S
    while nb >= 2:
        counts.append(nb)
        nb = S // (2 ** len(counts))
    if R >= 2:
        counts.append(1)                            # the whole replica as one block
    levels = []
    for nb in counts:
        bm = batch_means(np.moveaxis(post_m, 1, -1), nb)                  # (R, 2, 6, nb)
        be = batch_means(np.moveaxis(post_e, 1, -1), nb)                  # (R, 2, nb)
        bdt = batch_means(post_dt, nb)                                    # (nb,)
        btr = batch_means(np.moveaxis(post_tr, 1, -1), nb)                # (R, 2, nb)
        block = reduced_observables(units, np.moveaxis(bm, -1, 1), np.moveaxis(be / bdt, -1, 1), np.moveaxis(btr, -1, 1))
        levels.append({k: float(np.std(arr, ddof=1) / math.sqrt(arr.size)) for k, arr in block.items()})
    values = {k: float(whole[k]) for k in whole}
    errors, estimate = {}, {}
    for k in values:
        se = [lv[k] for lv in levels]
        level, found = optimal_block_level(se[: len(counts) - (1 if R >= 2 else 0)] or se, R * S)
        errors[k] = se[level]
        if not found and R >= 2:
            # The R replica means have only R - 1 degrees of freedom: by
            # chance their spread can fall below what the largest blocks
            # already show, itself a lower bound without a plateau; the
            # larger of the two is kept.
            level = len(se) - 1
            errors[k] = max(se)
        estimate[k] = (S // counts[level], found, se[0])
    return values, errors, min(counts) * R, estimate
