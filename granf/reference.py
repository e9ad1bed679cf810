"""A high-precision reference for the first-Sonine steady states (mpmath).

The same derived equations as :mod:`granf.theory`, evaluated at `digits`
significant digits (50 by default, with 20 guard digits) and solved
independently of the double-precision solver:

* the coefficients are the generated *generic* flavour of the derivation
  (granf/_sonine.py), the cooling rates in the form the derivation gives
  them (not the small-quantity form the fast solver uses);
* no relabelling of the species, mu_21 = 1 - mu_12 and x_2 = 1 - x_1 formed
  in working precision;
* its own roots of zeta_1, zeta_2 and its own scan of R(gamma) for every
  steady state, refined by a bracketing solver to the working precision;
* a*^2 from the partial balance (2.19) of species 1, where the fast solver
  uses the total balance (2.28): at the root the two agree, and at 70 digits
  the cancellation of the partial one costs nothing.

The inputs are the mixture's double-precision numbers, taken exactly. Used
by the stability tests and by ``granf theory --check-precision``. mpmath is
imported only here (it comes with SymPy but is a separate, light package).
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from typing import TYPE_CHECKING

import mpmath

from . import _sonine
from .errors import InputError
from .mixture import Mixture

if TYPE_CHECKING:
    from .state import State

__all__ = ["ReferenceState", "steady_states", "solve", "cooling_gamma", "relative_errors", "DIGITS"]

DIGITS = 50
_GUARD = 20
_SCAN = 96           # points of the scan of R over the physical range
_LOG_GAMMA_LIMIT = 80


class _Ops:
    """The `ops` of the generated generic formulas, in mpmath."""

    sqrt = staticmethod(mpmath.sqrt)

    @staticmethod
    def rat(p, q):
        return mpmath.mpf(p) / q

    @staticmethod
    def halfpow(x, p):
        return mpmath.sqrt(x) ** p


@dataclass(frozen=True)
class ReferenceState:
    """One steady state at high precision (mpmath numbers)."""

    gamma: mpmath.mpf
    a_star: mpmath.mpf
    T_star: mpmath.mpf
    zeta_star: mpmath.mpf
    P_xx: mpmath.mpf
    P_yy: mpmath.mpf
    P_xy: mpmath.mpf
    species: tuple[dict, dict]   # T_over_T, zeta, P_xx, P_yy, P_xy
    stable: bool
    selected: bool

    def as_floats(self) -> dict:
        out: dict[str, object] = {k: float(getattr(self, k)) for k in _TOTALS}
        out["species"] = [{k: float(v) for k, v in s.items()} for s in self.species]
        return out

    def as_strings(self, digits: int) -> dict:
        """Every quantity to `digits` significant digits (for a stored reference)."""
        out: dict[str, object] = {k: mpmath.nstr(getattr(self, k), digits, min_fixed=1, max_fixed=0) for k in _TOTALS}
        out["species"] = [{k: mpmath.nstr(v, digits, min_fixed=1, max_fixed=0) for k, v in s.items()}
                          for s in self.species]
        return out

    @classmethod
    def from_strings(cls, d: dict) -> "ReferenceState":
        """The state of as_strings (stable and selected: what solve returns)."""
        with mpmath.workdps(DIGITS + _GUARD):
            totals = {k: mpmath.mpf(d[k]) for k in _TOTALS}
            s1, s2 = ({k: mpmath.mpf(v) for k, v in s.items()} for s in d["species"])
        return cls(**totals, species=(s1, s2), stable=True, selected=True)


_TOTALS = ("gamma", "a_star", "T_star", "zeta_star", "P_xx", "P_yy", "P_xy")


class _Problem:
    def __init__(self, m: Mixture):
        f = mpmath.mpf
        mu, delta, w = f(m.mass_ratio), f(m.concentration_ratio), f(m.size_ratio)
        self.mu12, self.x1 = mu / (1 + mu), delta / (1 + delta)
        self.mu21, self.x2 = 1 - self.mu12, 1 - self.x1
        self.args = (self.mu12, self.x1, 2 * w / (1 + w), 2 / (1 + w), f(m.alpha_11), f(m.alpha_22), f(m.alpha_12))

    def terms(self, lg):
        gamma = mpmath.exp(lg)
        g2 = 1 / (1 + self.x1 * (gamma - 1))
        g1 = gamma * g2
        th1, th2 = 1 / (g1 * self.mu21), 1 / (g2 * self.mu12)
        c = _sonine.collision_coefficients_generic(th1, th2, *self.args, _Ops)
        z1, z2, F11, G11, F12, G12, H12, F22, G22, F21, G21, H21 = c
        # (2.26)-(2.27) written out again, not imported: nothing numeric is shared with the solver.
        G1, G2, H1, H2, F1, F2 = G11 + G12, G22 + G21, H12, H21, F11 + F12, F22 + F21
        det = G1 * G2 - H1 * H2
        Pyy1 = -(G2 * F1 - H1 * F2) / det
        Pyy2 = -(G1 * F2 - H2 * F1) / det
        U1 = (G2 * Pyy1 - H1 * Pyy2) / det
        U2 = (G1 * Pyy2 - H2 * Pyy1) / det
        return g1, g2, z1, z2, Pyy1, Pyy2, U1, U2

    def zeta(self, lg, which):
        return self.terms(lg)[2 + which]

    def residual(self, lg):
        g1, g2, z1, z2, _, _, U1, U2 = self.terms(lg)
        return g1 * z1 * U2 - g2 * z2 * U1


def _root(f, a, b):
    """A root of f in [a, b] (f(a), f(b) of opposite signs) to working
    precision: the Illinois variant of regula falsi (superlinear, never leaves
    the bracket), stopped when successive estimates agree to working precision."""
    fa, fb = f(a), f(b)
    if fa == 0:
        return a
    if fb == 0:
        return b
    eps = mpmath.mpf(10) ** (-mpmath.mp.dps + 3)
    side, c_old = 0, None
    for _ in range(8 * mpmath.mp.prec):
        c = (a * fb - b * fa) / (fb - fa)
        fc = f(c)
        if fc == 0 or (c_old is not None and abs(c - c_old) <= eps * max(1, abs(c))):
            return c
        c_old = c
        if (fc > 0) == (fb > 0):
            b, fb = c, fc
            if side == -1:
                fa /= 2
            side = -1
        else:
            a, fa = c, fc
            if side == 1:
                fb /= 2
            side = 1
    raise ArithmeticError("reference root did not converge")


def _zeta_root(p: _Problem, which: int):
    sign = 1 if which == 0 else -1
    L = mpmath.mpf(1)
    while sign * p.zeta(-L, which) >= 0 or sign * p.zeta(L, which) <= 0:
        L *= 2
        if L > _LOG_GAMMA_LIMIT:
            raise InputError(f"reference: no temperature ratio balances the energy of species {which + 1}")
    return _root(lambda x: p.zeta(x, which), -L, L)


def _state(p: _Problem, m: Mixture, lg, stable: bool, selected: bool) -> ReferenceState:
    g1, g2, z1, z2, Pyy1, Pyy2, U1, U2 = p.terms(lg)
    a2 = -mpmath.mpf(3) / 2 * g1 * z1 / U1                       # (2.19), species 1
    a = mpmath.sqrt(a2)
    species = []
    for g, z, Pyy, U in ((g1, z1, Pyy1, U1), (g2, z2, Pyy2, U2)):
        species.append({"T_over_T": g, "zeta": z, "P_xx": 3 * g - 2 * Pyy, "P_yy": Pyy, "P_xy": a * U})
    x = (p.x1, p.x2)
    tot = {k: x[0] * species[0][k] + x[1] * species[1][k] for k in ("P_xx", "P_yy", "P_xy")}
    return ReferenceState(gamma=mpmath.exp(lg), a_star=a, T_star=1 / a2, zeta_star=x[0] * g1 * z1 + x[1] * g2 * z2,
                          species=(species[0], species[1]), stable=stable, selected=selected, **tot)


def steady_states(mixture: Mixture, digits: int = DIGITS) -> list[ReferenceState]:
    """Every steady state in the physical range (both zeta_i >= 0), sorted by
    gamma; the one reached from equipartition is marked `selected` (the rule
    of granf.theory.solve)."""
    if mixture.elastic:
        raise InputError("alpha = 1 for every pair: no steady shear state")
    with mpmath.workdps(digits + _GUARD):
        p = _Problem(mixture)
        lo, hi = _zeta_root(p, 0), _zeta_root(p, 1)
        if not lo < hi:
            raise InputError("reference: no temperature ratio keeps both cooling rates positive")
        grid = [lo + (hi - lo) * k / (_SCAN - 1) for k in range(_SCAN)]
        r = [mpmath.mpf(1)] + [p.residual(x) for x in grid[1:-1]] + [mpmath.mpf(-1)]
        roots = []
        for k in range(_SCAN - 1):
            if (r[k] > 0) != (r[k + 1] > 0):
                a, b = grid[k], grid[k + 1]
                roots.append((_root(p.residual, a, b), bool(r[k] > 0)))
        # The state reached from gamma = 1: first sign change in the direction of sign R.
        lg0 = min(max(mpmath.mpf(0), lo), hi)
        r0 = mpmath.mpf(1) if lg0 == lo else mpmath.mpf(-1) if lg0 == hi else p.residual(lg0)
        tol = mpmath.mpf(10) ** (-digits)   # a root at gamma = 1 itself (equivalent species)
        if r0 == 0:
            chosen = min((x for x, _ in roots), key=lambda x: abs(x - lg0), default=None)
        elif r0 > 0:
            chosen = min((x for x, st in roots if st and x >= lg0 - tol), default=None)
        else:
            chosen = max((x for x, st in roots if st and x <= lg0 + tol), default=None)
        return [_state(p, mixture, x, st, x == chosen) for x, st in sorted(roots)]


def solve(mixture: Mixture, digits: int = DIGITS) -> ReferenceState:
    """The selected steady state at high precision."""
    for s in steady_states(mixture, digits):
        if s.selected:
            return s
    raise InputError("reference: no steady state is reached from equipartition")


def cooling_gamma(mixture: Mixture, digits: int = DIGITS) -> mpmath.mpf:
    """gamma of the homogeneous cooling state (zeta_1 = zeta_2)."""
    with mpmath.workdps(digits + _GUARD):
        p = _Problem(mixture)
        lg = _root(lambda x: p.zeta(x, 0) - p.zeta(x, 1), _zeta_root(p, 0), _zeta_root(p, 1))
        return +mpmath.exp(lg)


def relative_errors(state: State, digits: int = DIGITS,
                    reference: ReferenceState | None = None) -> dict[str, float]:
    """|double / reference - 1| for every reported quantity of a
    first-Sonine State (two-temperature, steady a*). reference: the
    reference state if it is at hand (a stored one), else solved here."""
    ref = solve(state.mixture, digits) if reference is None else reference
    mine = {"gamma": state.gamma, "a_star": state.a_star, "T_star": state.T_star,
            "zeta_star": state.zeta_star, "P_xx": state.P_xx, "P_yy": state.P_yy, "P_xy": state.P_xy}
    out = {}
    with mpmath.workdps(digits + _GUARD):
        for k, v in mine.items():
            out[k] = float(abs(mpmath.mpf(v) / getattr(ref, k) - 1))
        for i, s in enumerate(state.species):
            for k, v in (("T_over_T", s.T_over_T), ("zeta", s.zeta), ("P_xx", s.P_xx),
                         ("P_yy", s.P_yy), ("P_xy", s.P_xy)):
                r = ref.species[i][k]
                out[f"species_{i + 1}.{k}"] = float(abs(mpmath.mpf(v) / r - 1)) if r != 0 else float(abs(v))
    return out


def digits_of(error: float) -> float:
    """Correct significant digits of a relative error."""
    return math.inf if error == 0 else -math.log10(error)
