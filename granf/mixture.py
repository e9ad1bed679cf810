"""A binary mixture of inelastic smooth hard spheres at low density.

Parameters are the paper's (Sec. V): mass ratio mu = m1/m2, concentration
ratio delta = n1/n2, size ratio w = sigma11/sigma22 and the three restitution
coefficients alpha_11, alpha_22, alpha_12.
"""

from __future__ import annotations

from dataclasses import dataclass, replace

import math

from .errors import GranfWarning, InputError, bounded_positive, restitution
from .vocabulary import RATIO_RANGE

__all__ = ["Mixture", "RATIO_RANGE", "species_counts", "check_composition"]

# Mass, concentration and size ratios: the range over which the theory is
# checked against 50-digit arithmetic (tests/test_stability.py: every reported
# quantity to 1e-13 relative, corners included). Beyond it the temperature
# ratio of a light, abundant species leaves |log gamma| < 60 and the reduced
# quantities the digits double precision resolves.


@dataclass(frozen=True)
class Mixture:
    mass_ratio: float = 1.0
    concentration_ratio: float = 1.0
    size_ratio: float = 1.0
    alpha_11: float = 1.0
    alpha_22: float = 1.0
    alpha_12: float = 1.0

    def __post_init__(self):
        for name in ("mass_ratio", "concentration_ratio", "size_ratio"):
            object.__setattr__(self, name, bounded_positive(name, getattr(self, name), RATIO_RANGE))
        for name in ("alpha_11", "alpha_22", "alpha_12"):
            object.__setattr__(self, name, restitution(name, getattr(self, name)))

    @classmethod
    def common_alpha(cls, mass_ratio: float = 1.0, concentration_ratio: float = 1.0, size_ratio: float = 1.0,
                     alpha: float = 1.0) -> "Mixture":
        """All three coefficients equal to `alpha` (the paper's Sec. V choice)."""
        a = restitution("alpha", alpha)
        return cls(mass_ratio, concentration_ratio, size_ratio, a, a, a)

    @property
    def alphas(self) -> tuple[float, float, float]:
        return (self.alpha_11, self.alpha_22, self.alpha_12)

    @property
    def elastic(self) -> bool:
        return self.alphas == (1.0, 1.0, 1.0)

    # Derived quantities, in the paper's notation.
    @property
    def x1(self) -> float:
        """Molar fraction of species 1."""
        return self.concentration_ratio / (1.0 + self.concentration_ratio)

    @property
    def x2(self) -> float:
        return 1.0 / (1.0 + self.concentration_ratio)

    @property
    def mu12(self) -> float:
        """mu_12 = m1 / (m1 + m2)."""
        return self.mass_ratio / (1.0 + self.mass_ratio)

    @property
    def mu21(self) -> float:
        return 1.0 / (1.0 + self.mass_ratio)

    @property
    def sigma11_over_sigma12(self) -> float:
        return 2.0 * self.size_ratio / (1.0 + self.size_ratio)

    @property
    def sigma22_over_sigma12(self) -> float:
        return 2.0 / (1.0 + self.size_ratio)

    def swapped(self) -> "Mixture":
        """The same mixture with species 1 and 2 relabelled."""
        return replace(self, mass_ratio=1.0 / self.mass_ratio,
                       concentration_ratio=1.0 / self.concentration_ratio,
                       size_ratio=1.0 / self.size_ratio,
                       alpha_11=self.alpha_22, alpha_22=self.alpha_11)

    def as_dict(self) -> dict:
        return {"mass_ratio": self.mass_ratio, "concentration_ratio": self.concentration_ratio,
                "size_ratio": self.size_ratio, "alpha_11": self.alpha_11,
                "alpha_22": self.alpha_22, "alpha_12": self.alpha_12}


# --- a mixture as a simulation holds it ------------------------------------------------

COMPOSITION_TOLERANCE = 0.01   # relative error of the simulated concentration ratio n1/n2
FEW_PARTICLES = 100            # below this, a species' own observables get a warning


def species_counts(mixture: Mixture, particles: int) -> tuple[int, int]:
    """N1, N2 for N = particles: N1 = round(N x1), at least two of each species."""
    n1 = min(max(int(round(particles * mixture.x1)), 2), particles - 2)
    return n1, particles - n1


def particles_for_composition(mixture: Mixture) -> int:
    """The fewest particles whose N1/N2 meets the concentration ratio within 1%
    (about; check_composition has the last word)."""
    x_min = min(mixture.x1, mixture.x2)
    return int(math.ceil(0.5 / (COMPOSITION_TOLERANCE * x_min * (1 - x_min))))


def check_composition(mixture: Mixture, particles: int, allow_coarse: bool = False) -> tuple[int, int]:
    """The species counts, refused (InputError) when the simulated concentration
    ratio N1/N2 misses the requested one by more than 1%, unless allow_coarse
    (then a GranfWarning); a GranfWarning for a species of fewer than 100
    particles. Nothing is allocated."""
    import warnings
    n1, n2 = species_counts(mixture, particles)
    simulated = n1 / n2
    off = abs(simulated / mixture.concentration_ratio - 1)
    if off > COMPOSITION_TOLERANCE:
        needed = particles_for_composition(mixture)
        message = (f"{{0}} {particles} give N1 = {n1}, N2 = {n2}: a concentration ratio of {simulated:.3g} "
                   f"for the {mixture.concentration_ratio:.3g} asked ({off:.0%} off); within 1% needs about "
                   f"{needed:,} of them")
        if not allow_coarse:
            raise InputError.about(message + " (or {1} for a coarse composition)", "particles", "allow_coarse")
        message = message.replace("{0}", "particles")
        warnings.warn(message + "; running the coarse composition as allowed", GranfWarning, stacklevel=3)
    for i, count in ((1, n1), (2, n2)):
        if count < FEW_PARTICLES:
            warnings.warn(f"species {i} has only {count} particles per replica: its own observables (T_{i}, "
                          f"P_{i}, zeta_{i}, gamma) are noisy and their error bars unreliable", GranfWarning,
                          stacklevel=3)
    return n1, n2
