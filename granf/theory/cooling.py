"""The homogeneous cooling state of the mixture (zeta_1 = zeta_2)."""

from __future__ import annotations

import math
from dataclasses import dataclass

from ..errors import InputError
from ..mixture import Mixture
from .equations import Lane, cooling_rates, steady_terms
from .roots import illinois, zeta_root
from .shear import TheoryResult

__all__ = ["HomogeneousCooling", "cooling", "sonine_a2"]



@dataclass(frozen=True)
class HomogeneousCooling(TheoryResult):
    """Homogeneous cooling state with Maxwellian reference distributions
    (Garzo & Dufty 1999): zeta_1* = zeta_2* fixes gamma."""

    mixture: Mixture
    gamma: float
    zeta_star: float     # zeta* = zeta_1* = zeta_2*
    species_T_over_T: tuple[float, float]

    @property
    def species(self) -> list[dict[str, float]]:
        return self.as_dict()["species"]

    def as_dict(self) -> dict:
        return {"mixture": self.mixture.as_dict(), "gamma": self.gamma, "zeta_star": self.zeta_star,
                "zeta_1": self.zeta_star, "zeta_2": self.zeta_star,
                "species": [{"T_over_T": g, "zeta": self.zeta_star} for g in self.species_T_over_T]}


def cooling(mixture: Mixture) -> HomogeneousCooling:
    """The cooling state. The bracket is proven as for shear: zeta_1 - zeta_2 is
    -zeta_2 < 0 where zeta_1 = 0 and zeta_1 > 0 where zeta_2 = 0."""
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
    return HomogeneousCooling(mixture, math.exp(lg), z1, (g1, g2))


def sonine_a2(alpha: float) -> float:
    """Fourth cumulant of the one-component homogeneous cooling state in the
    first Sonine approximation (van Noije & Ernst 1998), d = 3; the cooling
    rate is then zeta = zeta_Maxwell (1 + 3 a2 / 16)."""
    return 16 * (1 - alpha) * (1 - 2 * alpha**2) / (81 - 17 * alpha + 30 * alpha**2 * (1 - alpha))
