"""Stepping a Simulation to its steady state in chunks, the end of the
transient found by MSER on the replica-averaged series (the samples and
where the loop stands are granf.dsmc.record's)."""

from __future__ import annotations

import math

import numpy as np

from ..errors import InputError
from .distribution import velocity_histograms
from .record import LoopState
from ..theory.relaxation import shortest_transient
from .reduced import loss_temperatures, reduced_observables
from .state import MEASURE_ENERGY, Simulation, replica_mean
from .statistics import mser_truncation

__all__ = ["run_to_steady"]


def second_moments(sim: Simulation) -> np.ndarray:
    """(replicas, 2, 6) m_i <V_a V_b>_i of each species, components in
    vocabulary.TENSOR_COMPONENTS order: what the kernel accumulates, of the
    velocities as they are now."""
    v = sim.velocities                     # (3, N, replicas)
    n1 = sim.units.n1
    out = np.empty((v.shape[2], 2, 6))
    for i, (sl, m) in enumerate(((slice(0, n1), sim.units.masses[0]), (slice(n1, None), sim.units.masses[1]))):
        vs = v[:, sl, :]
        for k, (a, b) in enumerate(((0, 0), (1, 1), (2, 2), (0, 1), (0, 2), (1, 2))):
            out[:, i, k] = m * np.mean(vs[a] * vs[b], axis=0)
    return out


class _Series:
    """The replica-averaged reduced series of a record, extended by each
    chunk's new samples only (every quantity is per sample, so this is the
    whole record's series, bit for bit): the reduction is O(chunk) a chunk;
    what is watched (one or two keys) is joined into one array for MSER,
    which reads the whole series anyway."""

    def __init__(self, units, flow: str):
        self.units, self.flow, self.n = units, flow, 0
        self.parts: list[dict[str, np.ndarray]] = []

    def extend(self, record) -> None:
        if record.n == self.n:
            return
        new = slice(self.n, record.n)
        m, e = record.moments[:, new], record.energy[:, new]
        rate_t = loss_temperatures(self.flow, m, e, record.steps[new])
        self.parts.append(reduced_observables(self.units, m.mean(axis=0),
                                              (e / record.intervals[new][None, :, None]).mean(axis=0),
                                              rate_t.mean(axis=0)))
        self.n = record.n

    def __getitem__(self, key: str) -> np.ndarray:
        return np.concatenate([p[key] for p in self.parts])

    def whole(self) -> dict[str, np.ndarray]:
        return {k: self[k] for k in self.parts[0]}


def run_to_steady(sim: Simulation, settings, loop: LoopState, *, progress=None, after_chunk=None):
    """Advance in chunks until MSER finds the end of the transient, the slow
    temperature mode has had the time it needs (granf.theory.relaxation), and
    settings.measure_time (a measured.RunSettings) has been averaged after
    it. Returns the record, the index of the first steady sample, the
    reduced series and the histograms. after_chunk(loop) runs at every chunk
    boundary (checkpoints, stops)."""
    units, flow, bits = sim.units, sim.flow, settings.bits
    measure_time, max_time = settings.measure_time, settings.max_time
    # The temperatures: from each chunk's last sample (three passes over the
    # velocities per chunk were 2.5% of a run's wall time), and so from the
    # record's last sample when a run continues (resumed from a checkpoint, or
    # extended), which is the state it continues from: the same bits as if
    # it had never stopped. Only a run with no sample yet reads the velocities.
    record = loop.record
    temps = replica_mean(record.moments[:, -1, :, :3].sum(axis=2) / 3) if record.n else sim.temperatures()
    if loop.t_ref is None:
        loop.t_ref = float(temps.max())
    if settings.time_series and loop.reduced_time == 0.0 and loop.initial_moments is None \
            and getattr(sim, "velocities", None) is not None:     # (replica blocks on a cluster keep theirs)
        loop.initial_moments = second_moments(sim)
    energy_on = bool(bits & MEASURE_ENERGY)
    slowest = shortest_transient(sim.mixture, flow, settings.initial_temperature, settings.start_offset)
    reduced = _Series(units, flow)
    while True:
        if record.n:
            reduced.extend(record)
            watch = [reduced["T_star"]] if flow == "shear" else \
                ([reduced["gamma"], reduced["zeta_star"]] if energy_on else [reduced["gamma"]])
            cuts = [mser_truncation(w) for w in watch]
            rt = record.reduced_times
            if all(c is not None for c in cuts) and rt[-1] >= slowest:
                # not before the slow temperature mode has relaxed (granf.dsmc.relaxation)
                transient = max(int(np.searchsorted(rt, slowest)), *(c for c in cuts if c is not None))
                if rt[-1] - rt[transient] >= measure_time:
                    return record, transient, reduced.whole(), loop.histograms
            if loop.reduced_time > max_time:
                raise InputError(f"no steady state detected within max_time = {max_time:g} reduced times; "
                                 "raise max_time or check the parameters")
        nu = units.collision_frequency(temps)
        dt = sim.time_step(settings.collision_step, settings.shear_step, temps)
        every = max(1, int(round(settings.sample_interval / (nu * dt))))
        nsteps = every * max(1, int(math.ceil(settings.chunk_time / (nu * dt * every))))
        m, e = sim.advance(nsteps, dt, every, bits)
        # The chunk ends on a sample, so its last sample is the state now: its
        # trace gives the temperatures without another pass over the
        # velocities, which no thread shares (2% of a two-thread run's wall).
        temps = replica_mean(m[:, -1, :, :3].sum(axis=2) / 3)
        # Bounds follow the thermal speed through a transient, so they (and the
        # rejection rate) do not stay at their initial height; within 25% of
        # the last reference they are left to the kernel's own raising.
        t_now = float(temps.max())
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
        if settings.distribution:
            loop.histograms.append((loop.reduced_time, *velocity_histograms(sim)))
        if after_chunk is not None:
            after_chunk(loop)
