"""The units of a simulation and its collision frequency, without the
kernel (the reduced observables, the error model and the planner use them).

Units of a simulation: sigma_12 = 1, n = n1 + n2 = 1, m1 + m2 = 1 and, in
shear, a = 1 (see granf.dsmc).
"""

from __future__ import annotations

import math
from collections.abc import Sequence
from dataclasses import dataclass

import numpy as np
from numpy.typing import ArrayLike

from ..mixture import Mixture, species_counts

__all__ = ["SimulationUnits", "simulation_units", "collision_frequency"]


def collision_frequency(T: ArrayLike, masses: tuple[float, float]) -> np.ndarray:
    """nu = sqrt(pi) n sigma_12^2 v0, v0 = sqrt(2T(m1+m2)/(m1 m2)), in simulation
    units (n = sigma_12 = 1); T may be an array."""
    m1, m2 = masses
    return math.sqrt(math.pi) * np.sqrt(2 * np.asarray(T, dtype=float) * (m1 + m2) / (m1 * m2))


@dataclass(frozen=True)
class SimulationUnits:
    """The physical parameters of a simulation in its own units."""

    n1: int
    n2: int
    masses: tuple[float, float]
    densities: tuple[float, float]         # n_i = N_i / N
    diameters: tuple[float, float, float]  # sigma_11, sigma_22, sigma_12
    shear_rate: float

    @property
    def rates(self) -> np.ndarray:
        """pi sigma_ij^2 n_j for pairs 11, 22, 12: collision frequency per unit relative speed."""
        s11, s22, s12 = self.diameters
        return np.array([math.pi * s11**2 * self.densities[0], math.pi * s22**2 * self.densities[1],
                         math.pi * s12**2 * self.densities[1]])

    def collision_frequency(self, temperatures: Sequence[float] | np.ndarray) -> float:
        """nu = sqrt(pi) n sigma_12^2 v0 at the mixture temperature."""
        T = self.densities[0] * temperatures[0] + self.densities[1] * temperatures[1]
        return float(collision_frequency(T, self.masses))

    def pair_frequencies(self, temperatures: Sequence[float] | np.ndarray) -> np.ndarray:
        """Mean collision frequency of one particle of i with species j,
        pi sigma_ij^2 n_j <g_ij>, <g_ij> = sqrt(8/pi (T_i/m_i + T_j/m_j))."""
        (T1, T2), (m1, m2) = temperatures, self.masses
        speeds = np.sqrt(8 / math.pi * np.array([2 * T1 / m1, 2 * T2 / m2, T1 / m1 + T2 / m2]))
        r = self.rates
        # the unlike pair as seen from species 2 collides at pi sigma_12^2 n_1 <g>
        return np.array([r[0] * speeds[0], r[1] * speeds[1], r[2] * speeds[2],
                         r[2] * self.densities[0] / self.densities[1] * speeds[2]])


def simulation_units(mixture: Mixture, flow: str, particles: int) -> SimulationUnits:
    """The units of a simulation of `particles` particles (see the module docstring)."""
    n1, n2 = species_counts(mixture, particles)
    w = mixture.size_ratio
    return SimulationUnits(n1, n2, (mixture.mu12, mixture.mu21), (n1 / particles, n2 / particles),
                           (2 * w / (1 + w), 2 / (1 + w), 1.0), 1.0 if flow == "shear" else 0.0)
