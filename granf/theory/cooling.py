"""The homogeneous cooling state of the mixture (zeta_1 = zeta_2)."""

from __future__ import annotations

import math

from ..errors import InputError
from ..mixture import Mixture
from ..state import Species, State, tensor
from .equations import Lane, cooling_rates, steady_terms
from .roots import illinois, zeta_root

__all__ = ["cooling", "sonine_a2"]


def cooling(mixture: Mixture) -> State:
    """The homogeneous cooling state with Maxwellian reference distributions
    (Garzo & Dufty 1999), a State of method "sonine": zeta_1* = zeta_2* fixes
    gamma. The bracket is proven as for shear: zeta_1 - zeta_2 is -zeta_2 < 0
    where zeta_1 = 0 and zeta_1 > 0 where zeta_2 = 0."""
    if not isinstance(mixture, Mixture):
        raise InputError(f"mixture must be a granf.Mixture, got {type(mixture).__name__}")
    if mixture.elastic:
        raise InputError("alpha = 1 for every pair: an elastic mixture does not cool")
    lane = Lane(mixture, *mixture.alphas)

    def difference(lg):
        z1, z2, _ = cooling_rates(lane, lg, True)
        return z1 - z2

    lg = illinois(difference, zeta_root(lane, 0), zeta_root(lane, 1))
    g1, g2, z1, *_ = steady_terms(lane, lg, True)
    species = tuple(Species(g, z1, tensor(g, g, g)) for g in (g1, g2))
    return State("sonine", "cooling", mixture, math.exp(lg), z1, tensor(1.0, 1.0, 1.0), species)  # type: ignore[arg-type]


def sonine_a2(alpha: float) -> float:
    """Fourth cumulant of the one-component homogeneous cooling state in the
    first Sonine approximation (van Noije & Ernst 1998), d = 3; the cooling
    rate is then zeta = zeta_Maxwell (1 + 3 a2 / 16)."""
    return 16 * (1 - alpha) * (1 - 2 * alpha**2) / (81 - 17 * alpha + 30 * alpha**2 * (1 - alpha))
