"""One DSMC run with its replicas spread over a Dask cluster.

The replicas of a run are independent except where the driver couples them:
the time step and the sampling interval follow the replica-averaged
temperature, the bounds on |g| are rescaled together, and the transient is
detected on replica-averaged series. So the run is split into blocks of
consecutive replicas, each a :class:`~granf.dsmc.state.Simulation` held by a
Dask actor on its own worker (velocities never travel), and the driver keeps
the coupling: every chunk, each block advances by the same steps and sends
back only its samples and per-replica temperatures. Replica r of a block
draws from stream r of the seed and every per-replica number is computed
from that replica alone, so the gathered samples are the bits one process
running all replicas produces, and so is the result.

Dask is imported only here, and only when a client is passed.
"""

from __future__ import annotations

import numpy as np

from ..errors import InputError
from .state import EFFECTS, Simulation, replica_mean, simulation_units

__all__ = ["ReplicaBlocks", "block_sizes"]


def block_sizes(replicas: int, blocks: int) -> list[int]:
    """Replica counts of `blocks` consecutive blocks, as even as they can be."""
    q, r = divmod(replicas, blocks)
    return [q + (1 if k < r else 0) for k in range(blocks)]


class _Block:
    """A Dask actor: one block of replicas of a run, advanced on its worker."""

    def __init__(self, mixture, flow, particles, replicas, seed, initial_temperature, pressures, threads,
                 first_replica):
        self.sim = Simulation(mixture, flow, particles, replicas, seed, initial_temperature, "fortran", threads,
                              first_replica=first_replica, initial_pressures=pressures)

    def advance(self, nsteps, dt, every, bits):
        s = self.sim
        c0, e0, k0 = s.counters.copy(), s.effects.copy(), s.kernel_seconds
        m, e = s.advance(nsteps, dt, every, bits)
        return m, e, s.replica_temperatures(), s.counters - c0, s.effects - e0, s.kernel_seconds - k0

    def scale_bounds(self, factor):
        self.sim.g_max *= factor

    def replica_temperatures(self):
        return self.sim.replica_temperatures()

    def velocities(self):
        return self.sim.velocities


class _ScaledBounds:
    """`sim.g_max *= f` on every block, as the driver writes it for one process."""

    def __init__(self, blocks):
        self._blocks = blocks

    def __imul__(self, factor):
        for f in [a.scale_bounds(float(factor)) for a in self._blocks.actors]:
            f.result()
        return self


class ReplicaBlocks:
    """The Simulation interface the measured run drives (temperatures,
    time_step, advance, g_max, counters), over replica blocks on a cluster.

    client: a dask.distributed Client; blocks: how many (default: one per
    worker, at most one per replica); each block's kernel uses its worker's
    threads."""

    def __init__(self, client, mixture, flow, particles, replicas, seed, initial_temperature, pressures=None,
                 blocks=None):
        workers = client.scheduler_info()["workers"]
        if not workers:
            raise InputError("the Dask cluster has no workers")
        addresses = sorted(workers)
        blocks = min(replicas, blocks or len(addresses))
        sizes = block_sizes(replicas, blocks)
        firsts = np.concatenate([[0], np.cumsum(sizes)[:-1]]).astype(int)
        futures = []
        for k, (n, first) in enumerate(zip(sizes, firsts)):
            addr = addresses[k % len(addresses)]
            futures.append(client.submit(_Block, mixture, flow, particles, n, seed, initial_temperature, pressures,
                                         int(workers[addr]["nthreads"]), int(first), actor=True, workers=[addr],
                                         allow_other_workers=False, pure=False))
        self.actors = [f.result() for f in futures]
        self._futures = futures            # keep the actors alive
        self.mixture, self.flow, self.engine, self.seed = mixture, flow, "fortran", seed
        self.units = simulation_units(mixture, flow, particles)
        self.replicas = replicas
        self.threads = sum(int(workers[addresses[k % len(addresses)]]["nthreads"]) for k in range(blocks))
        self.counters = np.zeros((3, 3), dtype=np.int64)
        self.effects = np.zeros(len(EFFECTS), dtype=np.int64)
        self.steps, self.time, self.kernel_seconds = 0, 0.0, 0.0
        self._temperatures = np.concatenate([a.replica_temperatures().result() for a in self.actors])

    @property
    def g_max(self):
        return _ScaledBounds(self)

    @g_max.setter
    def g_max(self, value):
        if not isinstance(value, _ScaledBounds):
            raise InputError("the bounds of replica blocks can only be rescaled")

    def replica_temperatures(self) -> np.ndarray:
        return self._temperatures

    def temperatures(self) -> np.ndarray:
        return replica_mean(self._temperatures)

    time_step = Simulation.time_step

    def advance(self, nsteps: int, dt: float, sample_every: int = 1, measure: int = 3):
        results = [f.result() for f in [a.advance(nsteps, dt, sample_every, measure) for a in self.actors]]
        m = np.concatenate([r[0] for r in results])
        e = np.concatenate([r[1] for r in results])
        self._temperatures = np.concatenate([r[2] for r in results])
        for r in results:
            self.counters += r[3]
            self.effects += r[4]
        self.kernel_seconds += max(r[5] for r in results)    # the blocks run at once
        self.steps += nsteps
        self.time += nsteps * dt
        return m, e

    @property
    def velocities(self) -> np.ndarray:
        """All velocities, gathered (only for keep_velocities: they travel)."""
        return np.concatenate([a.velocities().result() for a in self.actors], axis=2)

    def close(self) -> None:
        for f in self._futures:
            f.release()
        self.actors = []
