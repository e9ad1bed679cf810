"""One result type for every method and both flows: :class:`State`.

A theory's state and a DSMC run's carry the same fields under the paper's
names: the temperature ratio gamma = T1/T2, the reduced shear rate a* = a/nu
and temperature T* = nu^2/a^2 (shear only), the reduced cooling rate zeta*,
the total pressure tensor P (3x3, reduced by p = nT) and, per species,
:class:`Species` (T_i/T, zeta_i*, the partial tensor P_i/(x_i p), a2_i).
`errors` maps an observable to an :class:`Error` (a standard error, or a
model error, with its kind); it is empty for an exact theory. A curve is a
sequence of States.

The flat names (`State.values`, a scene table's columns, `--json` keys) are
the vocabulary's: the totals by their own names, a species' field as
``species<i>.<field>``. They are spelled here and nowhere else.
"""

from __future__ import annotations

import math
from collections.abc import Mapping
from dataclasses import dataclass, field
from typing import Any

from .mixture import Mixture
from .vocabulary import TENSOR_COMPONENTS

__all__ = ["Error", "Species", "Stability", "State", "ERROR_KINDS", "tensor", "species_key", "is_value"]

ERROR_KINDS = ("statistical", "model")
_INDEX = {"x": 0, "y": 1, "z": 2}


def tensor(xx: float, yy: float, zz: float, xy: float = 0.0, xz: float = 0.0, yz: float = 0.0) -> tuple:
    """A symmetric 3x3 tensor from its six components, as nested tuples."""
    return ((xx, xy, xz), (xy, yy, yz), (xz, yz, zz))


def _component(P, c: str) -> float:
    return P[_INDEX[c[0]]][_INDEX[c[1]]]


def is_value(v) -> bool:
    """Whether v is a number a method gave: not None (no such field) and not
    NaN (not measured, or not what it claims)."""
    return v is not None and not (isinstance(v, float) and math.isnan(v))


def species_key(i: int, name: str) -> str:
    """The flat name of species i's (1 or 2) field `name`: species1.P_xy."""
    return f"species{i}.{name}"


@dataclass(frozen=True)
class Error:
    """The error of one value: `value` in the observable's own units, `kind`
    statistical (a standard error) or model (an estimated bound on a
    theory's departure from the Boltzmann equation's answer)."""

    value: float
    kind: str

    def __post_init__(self):
        if self.kind not in ERROR_KINDS:
            raise ValueError(f"an error's kind is one of {', '.join(ERROR_KINDS)}, got {self.kind!r}")


@dataclass(frozen=True)
class Species:
    """The partial quantities of one species: T_over_T = T_i/T, zeta =
    zeta_i*, P = P_i/(x_i p) (3x3), a2 its fourth cumulant (None where the
    method has none)."""

    T_over_T: float
    zeta: float
    P: tuple
    a2: float | None = None

    def __getattr__(self, name: str) -> float:
        if name.startswith("P_") and name[2:] in TENSOR_COMPONENTS:
            return _component(self.P, name[2:])
        raise AttributeError(f"'Species' object has no attribute {name!r}")

    def __getitem__(self, name: str) -> float:
        """species[0]["P_xy"], as attributes."""
        return getattr(self, name)

    def values(self) -> dict[str, float]:
        out = {"T_over_T": self.T_over_T, "zeta": self.zeta}
        out.update({f"P_{c}": _component(self.P, c) for c in TENSOR_COMPONENTS})
        if self.a2 is not None:
            out["a2"] = self.a2
        return out


@dataclass(frozen=True)
class Stability:
    """The linear stability of a steady state: the largest real part of the
    linearised moment equations' eigenvalues (in units of nu), and every
    steady state found (method-specific records, the reported one among them)."""

    growth_rate: float
    steady_states: tuple = ()

    @property
    def stable(self) -> bool:
        return self.growth_rate < 0


@dataclass(frozen=True)
class State:
    """The answer of one method for one mixture and flow.

    Attributes: method, flow, mixture, gamma, a_star and T_star (None in
    cooling), zeta_star, P (3x3; P_xx ... P_yz name its components),
    species (two :class:`Species`), errors (observable -> :class:`Error`),
    stability (:class:`Stability` or None), calibrated (a theory's: whether
    its model errors come from where they were calibrated, with `details`'
    "calibration" saying why not; None for DSMC) and `details`, what the
    method adds of its own (a DSMC run's counters, a first-Sonine state's
    branches).
    """

    method: str
    flow: str
    mixture: Mixture
    gamma: float
    zeta_star: float
    P: tuple
    species: tuple[Species, Species]
    a_star: float | None = None
    T_star: float | None = None
    errors: Mapping[str, Error] = field(default_factory=dict)
    stability: Stability | None = None
    details: Mapping[str, Any] = field(default_factory=dict, repr=False, compare=False)
    calibrated: bool | None = None

    @classmethod
    def from_values(cls, method: str, flow: str, mixture: Mixture, values: Mapping[str, float],
                    errors: Mapping[str, float] | None = None, kind: str = "statistical",
                    details: Mapping[str, Any] | None = None) -> "State":
        """The State whose `values` are `values` (flat names; one missing is
        NaN, a missing a2 None) and whose errors are `errors` (flat names, of
        `kind`): the inverse of `values`, for results that travel as plain
        mappings (a scene's task payload)."""
        nan = math.nan

        def P(prefix: str) -> tuple:
            return tensor(*(values.get(f"{prefix}P_{c}", nan) for c in ("xx", "yy", "zz", "xy", "xz", "yz")))
        def species(i: int) -> Species:
            return Species(values.get(species_key(i, "T_over_T"), nan), values.get(species_key(i, "zeta"), nan),
                           P(species_key(i, "")), values.get(species_key(i, "a2")))
        shear = flow == "shear"
        return cls(method, flow, mixture, values.get("gamma", nan), values.get("zeta_star", nan), P(""),
                   (species(1), species(2)),
                   a_star=values.get("a_star", nan) if shear else None,
                   T_star=values.get("T_star", nan) if shear else None,
                   errors={k: Error(e, kind) for k, e in (errors or {}).items()}, details=dict(details or {}))

    def __getattr__(self, name: str) -> float:
        if name.startswith("P_") and name[2:] in TENSOR_COMPONENTS:
            return _component(self.P, name[2:])
        raise AttributeError(f"'State' object has no attribute {name!r}")

    @property
    def values(self) -> dict[str, float]:
        """Every observable by its flat name: the totals, zeta_1 and zeta_2,
        then each species' fields as species<i>.<field>."""
        out: dict[str, float] = {"gamma": self.gamma}
        if self.flow == "shear":
            out["a_star"] = self.a_star    # type: ignore[assignment]
            out["T_star"] = self.T_star    # type: ignore[assignment]
        out["zeta_star"] = self.zeta_star
        out.update({f"P_{c}": _component(self.P, c) for c in TENSOR_COMPONENTS})
        out["zeta_1"], out["zeta_2"] = self.species[0].zeta, self.species[1].zeta
        for i, s in enumerate(self.species, 1):
            out.update({species_key(i, k): v for k, v in s.values().items()})
        return out

    def __getitem__(self, name: str) -> float:
        return self.values[name]

    def error(self, name: str) -> float:
        """The error of observable `name` (NaN where the method gives none)."""
        e = self.errors.get(name)
        return e.value if e is not None else math.nan

    def as_dict(self) -> dict:
        """The JSON form: values, `<name>_err` and `<name>_err_kind` beside each
        value that has an error, and the stability where known.

        A value that is NaN is not one: it is left out (a quantity the
        method did not measure), or written null with a null error where it
        is listed in details["held"] (a run's starting state held, not
        measured). An error in details["error_lower_bounds"] is written as
        `<name>_err_lower_bound` beside a null `<name>_err`. A run's
        diagnostics (details["diagnostics"]: name -> (value, standard
        error)) follow the values, and its counters, settings, time series
        and velocity distribution close the record."""
        held = set(self.details.get("held", ()))
        bounds = self.details.get("error_lower_bounds", {})
        out: dict[str, Any] = {"method": self.method, "flow": self.flow, "mixture": self.mixture.as_dict()}

        def put(rec: dict, name: str, key: str, v: float) -> None:
            if key in held:
                rec[name], rec[name + "_err"] = None, None
                return
            if not is_value(v):
                return
            rec[name] = v
            if key in self.errors:
                rec[name + "_err"] = self.errors[key].value
                rec[name + "_err_kind"] = self.errors[key].kind
            elif key in bounds:
                rec[name + "_err"], rec[name + "_err_lower_bound"] = None, bounds[key]
        for k, v in self.values.items():
            if not k.startswith("species"):
                put(out, k, k, v)
        for k, (v, e) in self.details.get("diagnostics", {}).items():
            out[k], out[k + "_err"], out[k + "_err_kind"] = v, e, "statistical"
        species = []
        for i, s in enumerate(self.species, 1):
            rec: dict[str, Any] = {}
            for k, v in s.values().items():
                put(rec, k, species_key(i, k), v)
            species.append(rec)
        out["species"] = species
        if "N2" in self.errors:      # the normal stress difference P_zz* - P_yy*, with its model error
            out["N2"] = self.P_zz - self.P_yy
            out["N2_err"], out["N2_err_kind"] = self.errors["N2"].value, self.errors["N2"].kind
        if self.calibrated is not None:
            out["calibrated"] = self.calibrated
            if not self.calibrated:
                out["calibration"] = self.details.get("calibration", "")
        if self.stability is not None:
            out["growth_rate"] = self.stability.growth_rate
            out["stable"] = self.stability.stable
        for k in ("counters", "settings", "time_series", "distribution"):
            if self.details.get(k) is not None:
                v = self.details[k]
                out[k] = {n: list(map(float, x)) for n, x in v.items()} if k == "time_series" else v
        return out
