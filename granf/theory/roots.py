"""Every steady state: the physical range between the zeros of zeta_1 and
zeta_2, the scan of R over it, the selection of the state reached from
equipartition, and the refinement of each root."""

from __future__ import annotations

import numpy as np

from ..errors import InputError
from ..mixture import Mixture
from .equations import LOG_GAMMA_LIMIT, Lane, cooling_rates, residual


def illinois(f, lo, hi):
    """The root of f in [lo, hi] (opposite signs at the ends) to the last bits:
    the Illinois variant of regula falsi (Dowell & Jarratt, BIT 11 (1971) 168),
    superlinear and never leaving the bracket, with a bisection step whenever
    the bracket fails to halve. Ten lines instead of importing scipy.optimize,
    which is most of the start-up of `granf theory`. Raises ValueError when the
    signs at the ends do not differ (as scipy's brentq does)."""
    a, b, fa, fb = lo, hi, f(lo), f(hi)
    if fa == 0.0 or fb == 0.0:
        return a if fa == 0.0 else b
    if (fa > 0) == (fb > 0):
        raise ValueError("f(a) and f(b) must have different signs")
    side = 0
    for _ in range(400):
        width = abs(b - a)
        c = (a * fb - b * fa) / (fb - fa)
        if not min(a, b) < c < max(a, b):
            c = 0.5 * (a + b)
        fc = f(c)
        if fc == 0.0:
            return c
        if (fc > 0) == (fb > 0):
            b, fb = c, fc
            if side == -1:
                fa *= 0.5
            side = -1
        else:
            a, fa = c, fc
            if side == 1:
                fb *= 0.5
            side = 1
        if abs(b - a) <= 4.5e-16 * max(abs(a), abs(b)) + 1e-300:   # two ulps: resolved
            return 0.5 * (a + b)
        if abs(b - a) > 0.5 * width:       # slow progress: bisect once
            m = 0.5 * (a + b)
            if not min(a, b) < m < max(a, b):
                return m
            fm = f(m)
            if fm == 0.0:
                return m
            if (fm > 0) == (fb > 0):
                b, fb = m, fm
            else:
                a, fa = m, fm
            side = 0
    return 0.5 * (a + b)


def bisect(f, lo, hi, iterations=64, max_iterations=1100):
    """Vectorised bisection with f(lo) and f(hi) of opposite signs elementwise:
    at least `iterations` halvings, then on until every bracket is resolved to
    the last bit (a root near 0 in a wide bracket needs more than 64)."""
    f_lo = f(lo)
    for done in range(max_iterations):
        if done >= iterations and np.all(np.abs(hi - lo) <= 4 * np.finfo(float).eps * np.maximum(np.abs(lo), np.abs(hi))):
            break
        mid = 0.5 * (lo + hi)
        f_mid = f(mid)
        same = np.sign(f_mid) == np.sign(f_lo)
        lo = np.where(same, mid, lo)
        f_lo = np.where(same, f_mid, f_lo)
        hi = np.where(same, hi, mid)
    return 0.5 * (lo + hi)


def zeta_root(lane: Lane, which: int) -> float:
    """log gamma where zeta_which* = 0: zeta_1 < 0 as gamma -> 0 (species 1
    only gains energy) and > 0 as gamma -> infinity; zeta_2 the reverse."""
    def z(lg):
        return cooling_rates(lane, lg, True)[which]

    sign = 1.0 if which == 0 else -1.0
    L = 1.0
    while sign * z(-L) >= 0.0 or sign * z(L) <= 0.0:
        L *= 2.0
        if L > LOG_GAMMA_LIMIT:
            raise InputError(f"no temperature ratio balances the energy of species {which + 1}")
    return illinois(z, -L, L)


def zeta_roots_vectorised(lane: Lane, shape):
    """The same roots for arrays of restitution coefficients (bisection)."""
    L = np.full(shape, LOG_GAMMA_LIMIT)
    lo = bisect(lambda lg: -cooling_rates(lane, lg, False)[0], -L, L)   # zeta_1 = 0
    hi = bisect(lambda lg: cooling_rates(lane, lg, False)[1], -L, L)    # zeta_2 = 0
    return lo, hi


def no_steady_state(m: Mixture):
    if m.elastic:
        raise InputError.about("{0} = 1 for every pair: an elastic mixture has no steady shear state "
                               "(viscous heating is never balanced); give {0} < 1", "alpha")


SCAN_POINTS = 128  # grid points in log gamma on which every steady state is sought


def scan(lane: Lane, lo, hi):
    """R on SCAN_POINTS points spaced evenly over the physical range [lo, hi]
    (zeta_1 >= 0 and zeta_2 >= 0, so a*^2 >= 0), grid shape (P,) + lo.shape."""
    lo, hi = np.asarray(lo, dtype=float), np.asarray(hi, dtype=float)
    t = np.linspace(0.0, 1.0, SCAN_POINTS).reshape((SCAN_POINTS,) + (1,) * lo.ndim)
    grid = lo + (hi - lo) * t
    r = residual(lane, grid, False)
    r[0], r[-1] = 1.0, -1.0   # the proven signs at the zeta roots
    return grid, r


def selected_bracket(lane: Lane, grid, r):
    """The bracket (lo, hi) of the selected steady state: the one the mixture
    reaches from equipartition (gamma = 1, where a DSMC run starts). R > 0
    makes gamma grow, so from gamma = 1 (clipped to the physical range) the
    state reached is the first sign change of R in the direction of sign R,
    always a crossing from R > 0 to R < 0 with growing gamma (stable for the
    relaxation of gamma). For an ordinary mixture it is the only root."""
    P = grid.shape[0]
    lg0 = np.clip(0.0, grid[0], grid[-1])
    r0 = residual(lane, lg0, False)
    r0 = np.where(lg0 == grid[0], 1.0, np.where(lg0 == grid[-1], -1.0, r0))
    j0 = np.asarray((grid[1:-1] <= lg0).sum(axis=0))          # cell [j0, j0 + 1] holds lg0
    k = np.arange(P - 1).reshape((P - 1,) + (1,) * (grid.ndim - 1))
    down = (r[:-1] > 0) & (r[1:] <= 0)
    above, below = down & (k > j0), down & (k < j0)
    first_above = above.argmax(axis=0)
    last_below = (P - 2) - below[::-1].argmax(axis=0)
    take = lambda idx: np.take_along_axis(grid, np.asarray(idx)[None, ...], axis=0)[0]  # noqa: E731
    r_next = np.take_along_axis(r, (j0 + 1)[None, ...], axis=0)[0]
    r_here = np.take_along_axis(r, j0[None, ...], axis=0)[0]
    upward = r0 > 0
    lo = np.where(upward, np.where(r_next <= 0, lg0, take(first_above)),
                  np.where(r_here > 0, take(j0), take(last_below)))
    hi = np.where(upward, np.where(r_next <= 0, take(j0 + 1), take(first_above + 1)),
                  np.where(r_here > 0, lg0, take(last_below + 1)))
    exact = r0 == 0
    return np.where(exact, lg0, lo), np.where(exact, lg0, hi)


def physical_range(lane: Lane):
    """[log gamma where zeta_1 = 0, where zeta_2 = 0]: the steady states lie inside."""
    lo, hi = zeta_root(lane, 0), zeta_root(lane, 1)
    if not lo < hi:
        raise InputError("the Sonine solution has no steady shear state for this mixture "
                         "(no temperature ratio keeps both cooling rates positive)")
    return lo, hi


def all_roots(lane: Lane) -> tuple[list[tuple[float, bool]], float]:
    """Every root of R in the physical range as (log gamma of the lane, stable),
    and the selected one."""
    lo, hi = physical_range(lane)
    grid, r = scan(lane, lo, hi)
    s_lo, s_hi = selected_bracket(lane, grid, r)
    selected = float(s_lo) if s_lo == s_hi else _refine(lane, float(s_lo), float(s_hi))
    positive = r > 0
    cells = np.flatnonzero(positive[:-1] != positive[1:])
    if cells.size == 1 and grid[cells[0]] <= selected <= grid[cells[0] + 1]:
        return [(selected, True)], selected      # an ordinary mixture: the one root is the selected one
    roots = [(_refine(lane, float(grid[k]), float(grid[k + 1])), bool(positive[k])) for k in cells]
    # The selected root is the same root as one of these, found from a
    # sub-bracket; keep one copy (two roots inside one cell are both kept).
    roots = [(lg, st) for lg, st in roots if abs(lg - selected) > 1e-9 * max(1.0, abs(selected))]
    roots.append((selected, True))
    return sorted(roots), selected


def _refine(lane: Lane, a: float, b: float) -> float:
    """The root of R in a bracket of the scan: Brent on the scalar residual; where
    its rounding differs in sign from the scan's at an end (R within a few ulps
    of zero), bisection on the scan's own (NumPy) residual."""
    try:
        return illinois(lambda lg: residual(lane, lg, True), a, b)
    except ValueError:
        return float(bisect(lambda lg: residual(lane, lg, False), np.float64(a), np.float64(b)))


