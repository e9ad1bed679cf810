"""Direct Simulation Monte Carlo of the Boltzmann equation for a binary
granular mixture (Sec. IV of the paper), driving the Fortran kernel.

Arguments are checked here, on the Python side of the f2py boundary, so bad
input raises :class:`granf.InputError` instead of reaching Fortran.
"""

from __future__ import annotations

import numpy as np

from . import _kernel
from .errors import InputError, positive_finite, positive_int, seed64

__all__ = ["RandomStreams"]

_api = _kernel.granf_api
_KERNEL_ERRORS = {1: "particle count", 2: "mass", 3: "temperature", 4: "parameter"}


def _check_ierr(ierr: int, where: str) -> None:
    if ierr != 0:  # the Python checks should make this unreachable
        raise InputError(f"{where}: kernel rejected the {_KERNEL_ERRORS.get(int(ierr), 'input')}")


class RandomStreams:
    """Independent xoshiro256** streams, one per replica.

    Stream ``r`` of ``seed`` is the seed's SplitMix64 state advanced by ``r``
    jumps of 2**128 draws, so streams never overlap and a replica's numbers do
    not depend on how many replicas run or on which thread runs them.
    """

    def __init__(self, seed: int, replicas: int = 1):
        self.seed = seed
        self.replicas = positive_int("replicas", replicas)
        self.state = np.asfortranarray(_api.seed_streams(seed64("seed", seed), self.replicas))

    def _column(self, replica: int) -> np.ndarray:
        r = positive_int("replica", replica, minimum=0, maximum=self.replicas - 1)
        return self.state[:, r]  # a contiguous view: the kernel advances it in place

    def uniform(self, n: int, replica: int = 0) -> np.ndarray:
        """n doubles uniform in [0, 1)."""
        n = positive_int("n", n)
        return _api.uniform_draws(self._column(replica), n)

    def unit_vectors(self, n: int, replica: int = 0) -> np.ndarray:
        """n unit vectors uniform on the sphere, shape (n, 3)."""
        n = positive_int("n", n)
        return np.ascontiguousarray(_api.unit_vector_draws(self._column(replica), n).T)

    def maxwellian(self, n: int, mass: float, temperature: float, replica: int = 0) -> np.ndarray:
        """Velocities (n, 3) of one species from the Maxwellian (Eq. 4.2),
        with the species' total momentum subtracted."""
        n = positive_int("particles", n)
        mass = positive_finite("mass", mass)
        temperature = positive_finite("temperature", temperature)
        v, ierr = _api.maxwellian_init(self._column(replica), n, mass, temperature)
        _check_ierr(ierr, "maxwellian")
        return np.ascontiguousarray(v.T)
