"""Stepping a Simulation to its steady state in chunks: the record of the
samples (growing by doubling), the loop state a checkpoint keeps, and the
end of the transient (MSER on the replica-averaged series)."""

from __future__ import annotations

import math

import numpy as np

from ..errors import InputError
from .distribution import velocity_histograms
from .reduced import _rate_temperatures, _reduced
from .state import MEASURE_ENERGY, Simulation
from .statistics import mser_truncation

__all__: list[str] = []     # package-private: granf.dsmc.measured and .checkpoint use these


class _Record:
    """The samples of a run, chunk by chunk. Arrays grow by doubling, so
    appending a chunk costs O(chunk) however long the run (no re-concatenation
    of everything after every chunk)."""

    def __init__(self):
        self._m = self._e = None
        self.n = 0
        self._dt, self._steps, self._rt, self._t = [], [], [], []

    def append(self, m, e, interval, every, reduced_times, times):
        S = m.shape[1]
        if self._m is None:
            self._m = np.empty((m.shape[0], max(64, 2 * S)) + m.shape[2:])
            self._e = np.empty((e.shape[0], max(64, 2 * S)) + e.shape[2:])
        if self.n + S > self._m.shape[1]:
            cap = 2 * (self.n + S)
            self._m = np.concatenate([self._m[:, : self.n], np.empty((m.shape[0], cap - self.n) + m.shape[2:])], 1)
            self._e = np.concatenate([self._e[:, : self.n], np.empty((e.shape[0], cap - self.n) + e.shape[2:])], 1)
        self._m[:, self.n: self.n + S] = m
        self._e[:, self.n: self.n + S] = e
        self.n += S
        self._dt.extend([interval] * S)
        self._steps.extend([every] * S)
        self._rt.extend(reduced_times)
        self._t.extend(times)

    @property
    def moments(self):          # (R, S, 2, 6)
        return self._m[:, : self.n]

    @property
    def energy(self):           # (R, S, 2)
        return self._e[:, : self.n]

    @property
    def intervals(self):
        return np.asarray(self._dt)

    @property
    def steps(self):
        return np.asarray(self._steps)

    @property
    def reduced_times(self):
        return np.asarray(self._rt)

    @property
    def times(self):
        return np.asarray(self._t)


class _Loop:
    """Where stepping to the steady state stands: with the Simulation, all a
    checkpoint needs to continue the run to exactly the uninterrupted result."""

    def __init__(self, record=None, reduced_time=0.0, t_ref=None, histograms=None):
        self.record = record if record is not None else _Record()
        self.reduced_time = reduced_time
        self.t_ref = t_ref
        self.histograms = histograms if histograms is not None else []


def _run_to_steady(sim: Simulation, flow: str, bits: int, *, collision_step, shear_step, sample_interval,
                   chunk_time, measure_time, max_time, progress, distribution, loop: _Loop | None = None,
                   after_chunk=None):
    """Advance in chunks until MSER finds the end of the transient and
    `measure_time` has been averaged after it. Returns the record, the index
    of the first steady sample, the reduced series and the histograms.
    after_chunk(loop) runs at every chunk boundary (checkpoints, stops)."""
    units = sim.units
    loop = loop or _Loop()
    if loop.t_ref is None:
        loop.t_ref = float(sim.temperatures().max())
    record = loop.record
    energy_on = bool(bits & MEASURE_ENERGY)
    while True:
        if record.n:
            rate_t = _rate_temperatures(flow, record.moments, record.energy, record.steps)
            series = _reduced(units, record.moments.mean(axis=0),
                              (record.energy / record.intervals[None, :, None]).mean(axis=0), rate_t.mean(axis=0))
            watch = [series["T_star"]] if flow == "shear" else \
                ([series["gamma"], series["zeta_star"]] if energy_on else [series["gamma"]])
            cuts = [mser_truncation(w) for w in watch]
            if all(c is not None for c in cuts):
                transient = max(cuts)
                rt = record.reduced_times
                if rt[-1] - rt[transient] >= measure_time:
                    return record, transient, series, loop.histograms
            if loop.reduced_time > max_time:
                raise InputError(f"no steady state detected within max_time = {max_time:g} reduced times; "
                                 "raise max_time or check the parameters")
        nu = units.collision_frequency(sim.temperatures())
        dt = sim.time_step(collision_step, shear_step)
        every = max(1, int(round(sample_interval / (nu * dt))))
        nsteps = every * max(1, int(math.ceil(chunk_time / (nu * dt * every))))
        m, e = sim.advance(nsteps, dt, every, bits)
        # Bounds follow the thermal speed through a transient, so they (and the
        # rejection rate) do not stay at their initial height; within 25% of
        # the last reference they are left to the kernel's own raising.
        t_now = float(sim.temperatures().max())
        if not 0.8 < t_now / loop.t_ref < 1.25:
            sim.g_max *= math.sqrt(t_now / loop.t_ref)
            loop.t_ref = t_now
        S = m.shape[1]
        back = np.arange(S)[::-1]
        loop.reduced_time += nsteps * dt * nu
        record.append(m, e, every * dt, every, loop.reduced_time - back * every * dt * nu,
                      sim.time - back * every * dt)
        if progress is not None:
            progress(loop.reduced_time)
        if distribution:
            loop.histograms.append((loop.reduced_time, *velocity_histograms(sim)))
        if after_chunk is not None:
            after_chunk(loop)
