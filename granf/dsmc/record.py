"""The samples of a measured run (growing by doubling) and where stepping
to the steady state stands: what a checkpoint keeps besides the Simulation."""

from __future__ import annotations

import numpy as np

__all__ = ["SampleRecord", "LoopState"]


class SampleRecord:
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

    def restore(self, moments, energy, intervals, steps, reduced_times, times) -> None:
        """Refill an empty record with the samples of a snapshot."""
        self.append(moments, energy, 0.0, 0, reduced_times, times)
        self._dt, self._steps = list(intervals), list(steps)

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


class LoopState:
    """Where stepping to the steady state stands: with the Simulation, all a
    checkpoint needs to continue the run to exactly the uninterrupted result."""

    def __init__(self, record=None, reduced_time=0.0, t_ref=None, histograms=None, initial_moments=None):
        self.record = record if record is not None else SampleRecord()
        self.reduced_time = reduced_time
        self.t_ref = t_ref
        self.histograms = histograms if histograms is not None else []
        # (replicas, 2, 6) second moments m_i <V V>_i of the velocities at t = 0,
        # kept for a time series, whose first row is then the starting state
        self.initial_moments = initial_moments

    def snapshot(self) -> tuple[dict, dict]:
        """(header, arrays) for a checkpoint (granf.dsmc.checkpoint.write)."""
        r = self.record
        header = {"reduced_time": self.reduced_time, "t_ref": self.t_ref, "samples": r.n,
                  "histograms": len(self.histograms)}
        arrays: dict[str, np.ndarray] = {}
        if r.n:
            arrays.update(moments=r.moments, energy=r.energy, intervals=r.intervals, sample_steps=r.steps,
                          reduced_times=r.reduced_times, times=r.times)
        if self.initial_moments is not None:
            arrays["initial_moments"] = self.initial_moments
        for k, (t, counts, sums) in enumerate(self.histograms):
            arrays[f"hist_{k}_time"] = np.array(t)
            arrays[f"hist_{k}_counts"] = counts
            arrays[f"hist_{k}_sums"] = sums
        return header, arrays

    @classmethod
    def restore(cls, header: dict, arrays: dict) -> "LoopState":
        """The loop state of a snapshot (raises KeyError/ValueError when incomplete)."""
        record = SampleRecord()
        if header["samples"]:
            record.restore(arrays["moments"], arrays["energy"], arrays["intervals"], arrays["sample_steps"],
                           arrays["reduced_times"], arrays["times"])
            if record.n != header["samples"]:
                raise ValueError("sample count")
        from .distribution import MOMENTS
        histograms = [(float(arrays[f"hist_{k}_time"]), arrays[f"hist_{k}_counts"], arrays[f"hist_{k}_sums"])
                      for k in range(header["histograms"])]
        if any(np.shape(h[2])[1:2] != (MOMENTS,) for h in histograms):
            raise ValueError("histogram moments")
        return cls(record, header["reduced_time"], header["t_ref"], histograms, arrays.get("initial_moments"))
