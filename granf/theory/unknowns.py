"""A closure's unknowns by name: the order the derivation generates them in
(granf/_closures.py's UNKNOWNS: C_1, C_2 (xx, yy, xy), a2_1, a2_2 where the
closure has them, a*), then log gamma. The solvers index the vector z of
unknowns through these names, never by position."""

from __future__ import annotations

from dataclasses import dataclass, field
from functools import lru_cache

from .. import _closures

__all__ = ["Unknowns", "unknowns"]

_COMPONENTS = ("xx", "yy", "xy")


@dataclass(frozen=True)
class Unknowns:
    """The names of z, log gamma last, and the positions of each."""

    names: tuple[str, ...]
    _at: dict = field(init=False, repr=False, compare=False)

    def __post_init__(self):
        object.__setattr__(self, "_at", {n: k for k, n in enumerate(self.names)})

    def __len__(self) -> int:
        return len(self.names)

    def at(self, name: str) -> int:
        return self._at[name]

    @property
    def has_a2(self) -> bool:
        """The fourth cumulants are unknowns (and <V^4> balances residuals)."""
        return "a2_1" in self._at

    def c(self, i: int) -> list[int]:
        """Positions of species i's C_i (xx, yy, xy), i = 1 or 2."""
        return [self._at[f"c{i}_{k}"] for k in _COMPONENTS]

    def a2(self, i: int) -> int:
        return self._at[f"a2_{i}"]

    @property
    def a_star(self) -> int:
        return self._at["a_star"]

    @property
    def log_gamma(self) -> int:
        return self._at["log_gamma"]

    def vector(self, values: dict) -> list:
        """z from values by name (a2's default 0 where the closure has them)."""
        return [values.get(n, 0.0) if n.startswith("a2_") else values[n] for n in self.names]


@lru_cache(maxsize=None)
def unknowns(closure: str) -> Unknowns:
    """The unknowns of a generated closure's shear equations, log gamma last
    (granf.theory.closures.closure_of(name).unknowns for any closure)."""
    return Unknowns((*_closures.UNKNOWNS[closure], "log_gamma"))
