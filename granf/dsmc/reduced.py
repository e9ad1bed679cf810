"""The reduced observables of DSMC samples (Eqs. 2.8.1, 2.14, 2.19 and the
paper's reduced units) and their standard errors over the steady part of a
run, from integrated autocorrelation times."""

from __future__ import annotations

import math

import numpy as np

from ..vocabulary import TENSOR_COMPONENTS
from .units import SimulationUnits, collision_frequency
from .statistics import WINDOW_C, correlated_errors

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
    for i in range(2):      # the partial quantities as a scene's table names them (granf.vocabulary)
        sp = f"species{i + 1}."
        out[sp + "T_over_T"] = gam_i[..., i]
        out[sp + "zeta"] = out[f"zeta_{i + 1}"] = zeta_i[..., i]
        for k, c in enumerate(TENSOR_COMPONENTS):
            out[f"{sp}P_{c}"] = moments[..., i, k] / T          # P_i* = P_i/(x_i p)
        if units.shear_rate > 0:  # partial balance (2.19): a* P_i,xy* + (3/2) gamma_i zeta_i* = 0
            out[f"energy_balance_{i + 1}"] = out["a_star"] * out[f"{sp}P_xy"] + 1.5 * gam_i[..., i] * zeta_i[..., i]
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


def steady_statistics(units: SimulationUnits, flow: str, record, transient: int,
                      slow: dict[str, float] | None = None):   # record: record.SampleRecord
    """Averages over the steady part and standard errors that follow each
    observable's correlation time.

    Each observable is computed per sample of every replica, and its error
    is that of the mean of the R x S correlated samples from the integrated
    autocorrelation time (statistics.correlated_error: Sokal's window, the
    replicas' autocorrelations averaged, corrected for their means).

    slow: a floor on the integrated correlation time (reduced time) of the
    observables the theory knows to relax slowly (T*, a*:
    granf.theory.relaxation), which a short series underestimates. Where the
    series is too short for its own correlation time, the spread of the R
    replica means (R >= 2: unbiased, with R - 1 degrees of freedom) is
    averaged in; with one replica the error is then a lower bound (not
    reliable).

    Returns the values, the errors and per observable (uncorrelated error,
    integrated correlation time in reduced time, reliable)."""
    post_m = record.moments[:, transient:]          # (R, S, 2, 6)
    post_e = record.energy[:, transient:]           # (R, S, 2)
    post_rate = post_e / record.intervals[transient:][None, :, None]
    post_tr = loss_temperatures(flow, record.moments, record.energy, record.steps)[:, transient:]
    R, S = post_m.shape[:2]
    rt = record.reduced_times[transient:]
    interval = float(np.mean(np.diff(rt))) if rt.size > 1 else 1.0
    whole = reduced_observables(units, post_m.mean(axis=(0, 1)), post_rate.mean(axis=(0, 1)),
                                post_tr.mean(axis=(0, 1)))
    per_sample = reduced_observables(units, post_m, post_rate, post_tr)                          # (R, S)
    replica = reduced_observables(units, post_m.mean(axis=1), post_rate.mean(axis=1), post_tr.mean(axis=1))
    values = {k: float(whole[k]) for k in whole}
    errors, estimate = {}, {}
    names = list(values)
    stack = np.stack([np.broadcast_to(per_sample[k], (R, S)) for k in names])
    for k, series, (error, tau, reliable) in zip(names, stack, correlated_errors(stack)):
        floor = (slow or {}).get(k, 0.0) / interval
        if tau < floor:     # then the series must also be long enough for the floor's window
            error, tau = error * math.sqrt(floor / tau), floor
            reliable = reliable and 2 * (2 * WINDOW_C * tau + 1) < S
        if not reliable and R >= 2:
            # The spread of the R replica means is unbiased however long the
            # correlation time, but has R - 1 degrees of freedom; averaging
            # the two variances keeps it unbiased with fewer wild values
            # (over 144 seeds at R = 4, the RMS z of T* is 1.05 against 2.2
            # from the spread alone).
            spread = float(np.std(replica[k], ddof=1)) / math.sqrt(R)
            error = math.sqrt(0.5 * (error * error + spread * spread))
            reliable = True
        errors[k] = error
        estimate[k] = (float(np.std(series, ddof=1)) / math.sqrt(series.size) if series.size > 1 else 0.0,
                       tau * interval, reliable)
    return values, errors, estimate
