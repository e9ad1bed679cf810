"""Steady shear and homogeneous cooling beyond first Sonine: the closures
derived in theory/closures.py (generated as granf/_closures.py).

quadratic     the anisotropic Gaussian to second order in C_i = P_i*/gamma_i - I;
              the collisional moments keep every quadratic term, so P_zz != P_yy.
quadratic-a2  the same plus the fourth cumulant a2_i of each species and the
              balance of <V^4>_i (Eqs. Q1-Q4 of docs/formulas/closures.md).
quadratic-a2-strict
              quadratic-a2 to one order throughout (a2_i counted as C^2): its
              a2 C terms dropped. The same cooling state.
scale-mixture-a2
              each species a scale mixture of two anisotropic Gaussians whose
              share follows from a2_i (an inverse-gamma law's two-point rule),
              the pair integrals exact at every order in C (scale_mixture.py,
              gaussian_pairs.py, compiled in fortran/granf_gaussian_pairs.f90);
              from the first-Sonine state, else through quadratic-a2-strict's.
              best: the closest to DSMC over the validity map.

The generated closures' shear equations are 8 (10) polynomial equations in C_1, C_2 (xx, yy,
xy), a2_1, a2_2, a* and log gamma, solved by Newton's method from the
first-Sonine state, with the derived Jacobian in every unknown (log gamma's
column the chain through theta_i, zeta_i and the pair coefficients, written
out by the generator; scale-mixture-a2's Jacobian is batched differences of
its pair integrals). A state is returned only when Newton has
converged to the last bits and the pressure tensors are positive definite;
otherwise InputError says which.
"""

from __future__ import annotations

import math
from dataclasses import asdict, dataclass
from typing import Sequence

import numpy as np
from numpy.typing import ArrayLike

from .. import _closures, _sonine
from . import scale_mixture
from ..errors import InputError
from ..mixture import Mixture
from ..state import Species, Stability, State, tensor
from ..vocabulary import BEST_CLOSURE, CLOSURES
from .equations import LOG_GAMMA_LIMIT, Lane, kinematics, steady_terms
from .unknowns import Unknowns, unknowns
from .shear import curve_alphas, points_of, solve, solve_curve
from .roots import SCAN_POINTS, illinois, physical_range

__all__ = ["A2_RANGE", "CLOSURES", "BEST", "Closure", "closure_of", "ClosureBranch", "steady_shear", "shear_curve",
           "steady_shear_given_a2", "closure_steady_states", "growth_rate", "cooling_state"]

BEST = BEST_CLOSURE
_MAX_ITERATIONS = 40
_TOL = 1e-9   # a relative Newton step this small is followed by one last step, which resolves the root
_START_TOL = 1e-4   # the same for a state that only starts another closure's Newton


def _named(z):
    """(the closure's unknowns, log gamma): z holds log gamma last."""
    *unknowns, log_gamma = z
    return unknowns, log_gamma


def _scale(z):
    """Per-unknown scale of a Newton step: |z_k|, floored at 1e-3 of the
    largest anisotropy for C, a2 and a* (a component can vanish by symmetry),
    and at 1e-6 for log gamma (an absolute step of 1e-15 there is round-off in gamma)."""
    unknowns, log_gamma = _named(np.abs(np.asarray(z)))
    floor = 1e-3 * np.max(unknowns, axis=0)
    return np.array([*(np.maximum(u, floor) for u in unknowns), np.maximum(log_gamma, 1e-6)])


# --- the closures as data ---------------------------------------------------------------

class Closure:
    """A closure's shear equations as data: its unknowns by name (log gamma
    last), its residuals, how both are evaluated, its trial function's
    fourth moment and its cooling state. The solvers below ask it, never
    its name."""

    name: str
    unknowns: Unknowns
    residuals: tuple[str, ...]
    chord = False                 # Newton keeps its last Jacobian once the steps are below 1e-3
    continued_from: str | None = None    # where Newton fails from first Sonine: through this one's state

    @property
    def carries_a2(self) -> bool:
        """The fourth cumulants are unknowns (and <V^4> balances residuals)."""
        return self.unknowns.has_a2

    def evaluate(self, lane: Lane, z, scalar: bool, jacobian: bool = True):
        """Residuals R (n) and their Jacobian in the unknowns but log gamma
        (n x n-1, flattened; None without `jacobian`) at z."""
        raise NotImplementedError

    def jacobian(self, lane: Lane, z: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
        """Residuals and their n x n Jacobian at a point z."""
        raise NotImplementedError

    def jacobian_batch(self, lane: Lane, z: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
        """Residuals (n, points) and Jacobians (points, n, n) at the points z (n, points)."""
        raise NotImplementedError

    def stability_jacobian(self, lane: Lane, z: np.ndarray, jac: np.ndarray | None) -> np.ndarray:
        """dR/dz at a steady state z for its linear stability (jac: Newton's last one, when known)."""
        return self.jacobian(lane, z)[1] if jac is None else jac

    def fourth_moment(self, theta, cxx, cyy, cxy, a2):
        """<V^4>_i of the trial function (docs/formulas/closures.md)."""
        raise NotImplementedError

    def fourth_moment_gradient(self, theta, cxx, cyy, cxy, a2):
        """d<V^4>_i / d(C_xx, C_yy, C_xy) (an array) and d<V^4>_i / d a2_i."""
        raise NotImplementedError

    def measured_a2(self, a2, cxx, cyy, cxy):
        """The fourth cumulant as DSMC measures it, (3/5) (<V^4> - G(M)) / <V^2>^2
        (granf.dsmc.distribution), from the closure's own a2."""
        return a2

    def near_elastic(self, lane: Lane):
        """Where the closure is not evaluated (an array for a curve): nowhere."""
        return False

    def cooling(self, mixture: Mixture) -> State:
        """The homogeneous cooling state (a State of method `name`)."""
        raise NotImplementedError


class SonineClosure(Closure):
    """A closure of the Sonine family (quadratic, quadratic-a2,
    quadratic-a2-strict): generated code for R and its derived Jacobian in
    every unknown, log gamma included (the chain through theta_i, zeta_i
    and the pair coefficients, written out by the generator)."""

    def __init__(self, name: str):
        self.name = name
        self.unknowns = unknowns(name)
        self.residuals = _closures.RESIDUALS[name]
        suffix = name.replace("-", "_")
        self._shear = getattr(_closures, "shear_" + suffix), getattr(_closures, "shear_" + suffix + "_scalar")
        self._column = (getattr(_closures, "shear_" + suffix + "_dlog_gamma"),
                        getattr(_closures, "shear_" + suffix + "_dlog_gamma_scalar"))

    def _arguments(self, lane: Lane, z, scalar: bool):
        """The generated shear function's arguments at z, and log gamma's kinematics."""
        m = lane.m
        unknown_values, lg = _named(z)
        g1, g2, th1, th2, d1, d2 = kinematics(lane, lg, scalar)
        small = (th1, th2, *lane.small_args, d1, d2)
        rates = _sonine.cooling_rates_small_scalar if scalar else _sonine.cooling_rates_small
        z1, z2, _ = rates(*small)
        args = (th1, th2, m.x1, m.x2, m.sigma11_over_sigma12, m.sigma22_over_sigma12, z1, z2,
                *_pairs(lane, th1, th2, scalar), *unknown_values)
        return args, (lg, g1, g2, small)

    def evaluate(self, lane: Lane, z, scalar: bool, jacobian: bool = True):
        out = self._shear[scalar](*self._arguments(lane, z, scalar)[0])
        n = len(self.residuals)
        return out[:n], (out[n:] if jacobian else None)

    def _log_gamma_column(self, lane: Lane, args, kinematic, scalar: bool):
        """dR/d log gamma (n), exact: the generated chain, given the
        derivatives in log gamma of theta_i, zeta_i and the pair coefficients."""
        m = lane.m
        lg, g1, g2, small = kinematic
        th1, th2 = small[0], small[1]
        xp = math if scalar else np
        # d ln gamma_1 = x_2 gamma_2, d ln gamma_2 = -x_1 gamma_1 (Eq. 2.25), theta_i = 1/(gamma_i mu_ji),
        # d_1 = 1 - 1/gamma, d_2 = 1 - gamma
        dth1, dth2 = -th1 * m.x2 * g2, th2 * m.x1 * g1
        drates = _sonine.cooling_rates_small_dlog_gamma_scalar if scalar else _sonine.cooling_rates_small_dlog_gamma
        dz1, dz2 = drates(*(list(small) + [dth1, dth2, xp.exp(-lg), -xp.exp(lg)]))
        return self._column[scalar](*args, dth1, dth2, dz1, dz2,
                                    *_pair_derivatives(lane, th1, th2, dth1, dth2, scalar))

    def jacobian(self, lane: Lane, z: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
        n = z.size
        args, kinematic = self._arguments(lane, z, True)
        out = self._shear[True](*args)
        jac = np.empty((n, n))
        jac[:, :-1] = np.reshape(out[n:], (n, n - 1))
        jac[:, -1] = self._log_gamma_column(lane, args, kinematic, True)
        return np.array(out[:n]), jac

    def jacobian_batch(self, lane: Lane, z: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
        n, points = z.shape
        args, kinematic = self._arguments(lane, z, False)
        out = np.array([np.broadcast_to(v, (points,)) for v in self._shear[False](*args)])
        jac = np.empty((points, n, n))
        jac[:, :, :-1] = np.moveaxis(out[n:].reshape(n, n - 1, points), -1, 0)
        column = self._log_gamma_column(lane, args, kinematic, False)
        jac[:, :, -1] = np.array([np.broadcast_to(v, (points,)) for v in column]).T
        return out[:n], jac

    def fourth_moment(self, theta, cxx, cyy, cxy, a2):
        """The anisotropic Gaussian's (tr M)^2 + 2 tr(M.M), M = (I + C)/(2 theta),
        plus (15/4) a2 / theta^2 (the a2 S2 term)."""
        return (3.75 * a2 + cxx * cxx + cxx * cyy + cxy * cxy + cyy * cyy + 3.75) / theta**2

    def fourth_moment_gradient(self, theta, cxx, cyy, cxy, a2):
        return np.array([2 * cxx + cyy, cxx + 2 * cyy, 2 * cxy]) / theta**2, 3.75 / theta**2

    def cooling(self, mixture: Mixture) -> State:
        """zeta_1* = zeta_2* with the a2's of (Q4) at each gamma; without a2
        (C = 0 in cooling) first Sonine's state. The bracket of the
        first-Sonine root is widened until the difference changes sign."""
        from .cooling import cooling
        base = cooling(mixture)
        if not self.carries_a2:
            return State(self.name, "cooling", mixture, base.gamma, base.zeta_star, base.P, base.species)
        lane = Lane(mixture, *mixture.alphas)

        def difference(lg):
            z1, z2, *_ = _cooling_terms(lane, lg)
            return z1 - z2

        lg0 = math.log(base.gamma)
        width = 0.05
        for _ in range(60):
            lo, hi = lg0 - width, lg0 + width
            if difference(lo) * difference(hi) < 0:
                break
            width *= 2
        else:
            raise InputError(f"the {self.name} closure has no homogeneous cooling state for this mixture")
        lg = illinois(difference, lo, hi)
        z1, z2, a1, a2, g1, g2 = _cooling_terms(lane, lg)
        return _checked_cooling(_cooling_result(mixture, self.name, lg, (g1, g2), (z1, z2), (a1, a2)))


class ScaleMixtureClosure(Closure):
    """scale-mixture-a2 (granf.theory.scale_mixture): quadratic-a2's unknowns,
    the pair integrals exact in C, R and every column of its Jacobian from
    one batch of them; Newton from the first-Sonine state, else through
    quadratic-a2-strict's."""

    name = "scale-mixture-a2"
    residuals = scale_mixture.RESIDUALS
    chord = True
    continued_from = "quadratic-a2-strict"

    def __init__(self):
        self.unknowns = unknowns("quadratic-a2")      # the same unknowns, solved with other equations

    def evaluate(self, lane: Lane, z, scalar: bool, jacobian: bool = True):
        if not jacobian:
            return scale_mixture.residuals(lane, z), None
        R, J = scale_mixture.residuals_and_jacobian(lane, z)
        return R, J.reshape((-1,) + J.shape[2:])

    def jacobian(self, lane: Lane, z: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
        return scale_mixture.residuals_and_jacobian(lane, z, log_gamma=True)

    def jacobian_batch(self, lane: Lane, z: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
        R, full = scale_mixture.residuals_and_jacobian(lane, z, log_gamma=True)
        return R, np.moveaxis(full, -1, 0)

    def stability_jacobian(self, lane: Lane, z: np.ndarray, jac: np.ndarray | None) -> np.ndarray:
        """At z itself: Newton's last Jacobian is the chord's, from an earlier iterate."""
        return scale_mixture.stability_jacobian(lane, z)

    def fourth_moment(self, theta, cxx, cyy, cxy, a2):
        """The anisotropic Gaussian's times (1 + a2)."""
        return (1 + a2) * (3.75 + cxx * cxx + cxx * cyy + cyy * cyy + cxy * cxy) / theta**2

    def fourth_moment_gradient(self, theta, cxx, cyy, cxy, a2):
        dc = np.array([2 * cxx + cyy, cxx + 2 * cyy, 2 * cxy]) / theta**2
        return dc * (1 + a2), (3.75 + cxx * cxx + cxx * cyy + cyy * cyy + cxy * cxy) / theta**2

    def measured_a2(self, a2, cxx, cyy, cxy):
        """<V^4> = (1 + a2) G(M): (3/5) (<V^4> - G)/<V^2>^2 = a2 (1 + 2 tr(C.C)/15)."""
        return a2 * (1 + 4 * (cxx * cxx + cxx * cyy + cyy * cyy + cxy * cxy) / 15)

    def near_elastic(self, lane: Lane):
        return scale_mixture.too_near_elastic(lane)

    def cooling(self, mixture: Mixture) -> State:
        """Continued from quadratic-a2's state (the same to first order in a2)."""
        lane = Lane(mixture, *mixture.alphas)
        _refuse_near_elastic(lane, self)
        try:
            linear = closure_of("quadratic-a2").cooling(mixture)
        except InputError as exc:
            raise InputError(f"the {self.name} closure has no homogeneous cooling state for this mixture: it is "
                             f"continued from quadratic-a2's, and {exc}") from None
        a1, a2 = (s.a2 for s in linear.species)
        assert a1 is not None and a2 is not None        # quadratic-a2 carries them
        start = (math.log(linear.gamma), a1, a2)
        u, ok = scale_mixture.cooling_state(lane, start)
        if not ok:
            raise InputError(f"the {self.name} closure has no homogeneous cooling state continued from "
                             "quadratic-a2's for this mixture (Newton's method did not converge)")
        g1, g2, *_ = kinematics(lane, float(u[0]), True)
        z1, z2, _, _ = scale_mixture.cooling_balances(lane, *u)
        return _checked_cooling(_cooling_result(mixture, self.name, float(u[0]), (g1, g2), (z1, z2), (u[1], u[2])))


_CLOSURES: dict[str, Closure] = {c.name: c for c in (SonineClosure("quadratic"), SonineClosure("quadratic-a2"),
                                                     SonineClosure("quadratic-a2-strict"), ScaleMixtureClosure())}


def closure_of(name: str) -> Closure:
    """The closure `name` (quadratic, quadratic-a2, quadratic-a2-strict, scale-mixture-a2)."""
    _check_closure(name)
    return _CLOSURES[name]


def _pairs(lane: Lane, th1, th2, scalar: bool):
    """L1, X1, L2, X2 coefficients (species 1's like and unlike pair, then 2's)."""
    m = lane.m
    a11, a22, a12 = lane.coefficient_args[6:]
    like = _closures.pair_like_scalar if scalar else _closures.pair_like
    unlike = _closures.pair_unlike_scalar if scalar else _closures.pair_unlike
    return (*like(th1, a11), *unlike(th1, th2, m.mu21, a12), *like(th2, a22), *unlike(th2, th1, m.mu12, a12))


def _pair_derivatives(lane: Lane, th1, th2, dth1, dth2, scalar: bool) -> list:
    """d/d log gamma of _pairs' coefficients, from the generated d/d theta
    and dtheta_i = d theta_i / d log gamma."""
    m = lane.m
    a11, a22, a12 = lane.coefficient_args[6:]
    like = _closures.pair_like_dtheta_scalar if scalar else _closures.pair_like_dtheta
    unlike = _closures.pair_unlike_dtheta_scalar if scalar else _closures.pair_unlike_dtheta
    n = len(_closures.UNLIKE_NAMES)
    out: list = []
    for th_i, th_j, d_i, d_j, mu, a_ii in ((th1, th2, dth1, dth2, m.mu21, a11), (th2, th1, dth2, dth1, m.mu12, a22)):
        out += [d * d_i for d in like(th_i, a_ii)]
        both = unlike(th_i, th_j, mu, a12)
        out += [di * d_i + dj * d_j for di, dj in zip(both[:n], both[n:])]
    return out


def _start(state: State | Sequence[State], name: str):
    """Unknowns from a first-Sonine State, or (arrays) from a curve of them."""
    curve = not isinstance(state, State)
    states = list(state) if curve else [state]         # type: ignore[arg-type]
    column = lambda get: np.array([get(s) for s in states]) if curve else get(states[0])  # noqa: E731
    values = {}
    for i in range(2):
        g = column(lambda s: s.species[i].T_over_T)
        values[f"c{i + 1}_xx"] = column(lambda s: s.species[i].P_xx) / g - 1
        values[f"c{i + 1}_yy"] = column(lambda s: s.species[i].P_yy) / g - 1
        values[f"c{i + 1}_xy"] = column(lambda s: s.species[i].P_xy) / g
    zero = np.zeros(len(states)) if curve else 0.0
    values.update(a2_1=zero, a2_2=zero, a_star=column(lambda s: s.a_star), log_gamma=np.log(column(lambda s: s.gamma)))
    return closure_of(name).unknowns.vector(values)


def _start_at(lane: Lane, lg: float | np.ndarray, name: str) -> list:
    """Unknowns of the first-Sonine state at log gamma lg (a steady state of
    it when lg is one of its roots), a* from the total balance (2.28)."""
    m = lane.m
    g1, g2, _, _, zt, Pyy1, Pyy2, U1, U2 = steady_terms(lane, lg, np.ndim(lg) == 0)
    a_star = np.sqrt(-1.5 * zt / (m.x1 * U1 + m.x2 * U2))
    return closure_of(name).unknowns.vector({
        "c1_xx": 1 - 2 * Pyy1 / g1, "c1_yy": Pyy1 / g1 - 1, "c1_xy": a_star * U1 / g1,
        "c2_xx": 1 - 2 * Pyy2 / g2, "c2_yy": Pyy2 / g2 - 1, "c2_xy": a_star * U2 / g2,
        "a_star": a_star, "log_gamma": lg})


def _newton_scalar(lane: Lane, name: str, start: list, hold_a2: bool = False,
                   tol: float = _TOL) -> tuple[np.ndarray, bool, np.ndarray]:
    """_newton at one point (the scalar generated code): (z, converged, the
    Jacobian of the last step, which growth_rate reuses)."""
    z, ok, jac = _newton(lane, name, np.array(start, dtype=float)[:, None], scalar=True, hold_a2=hold_a2, tol=tol)
    return z[:, 0], bool(ok[0]), jac[0]


def _moments(lane: Lane, name: str, z: np.ndarray, a_star: float) -> np.ndarray:
    """The dynamical variables of the moment equations at fixed shear rate a,
    in the order of RESIDUALS: per species T <V_k V_l>_i (xx, yy, zz, xy) and
    T^2 <V^4>_i, with T = (a_star / a*)^2 the temperature in units of the
    steady one (a* = a/nu and nu grows as T^1/2)."""
    c = closure_of(name)
    u = c.unknowns
    _, _, th1, th2, _, _ = kinematics(lane, z[u.log_gamma], True)
    T = (a_star / z[u.a_star]) ** 2
    out = []
    for i, th in ((1, th1), (2, th2)):
        cxx, cyy, cxy = z[u.c(i)]
        out += [T * v / (2 * th) for v in (1 + cxx, 1 + cyy, 1 - cxx - cyy, cxy)]
        if c.carries_a2:
            out.append(T * T * c.fourth_moment(th, cxx, cyy, cxy, z[u.a2(i)]))
    return np.array(out)


def _moment_jacobian(lane: Lane, name: str, z: np.ndarray) -> np.ndarray:
    """d_moments/dz at the steady state z (T = 1 there), differentiated by hand
    (tests/test_closures_stability.py checks it against differences of _moments)."""
    m = lane.m
    cl = closure_of(name)
    u = cl.unknowns
    g1, _, th1, th2, _, _ = kinematics(lane, z[u.log_gamma], True)
    dlog_g = (1 - m.x1 * g1, -m.x1 * g1)            # d ln gamma_i / d ln gamma, from (2.25)
    n = z.size
    Y = _moments(lane, name, z, z[u.a_star])
    out = np.zeros((n, n))
    out[:, u.a_star] = -2 / z[u.a_star] * Y          # T = (a*_s/a*)^2
    per = 5 if cl.carries_a2 else 4
    for i, th in ((1, th1), (2, th2)):
        rows = slice(per * (i - 1), per * (i - 1) + 4)
        c = u.c(i)
        cxx, cyy, cxy = z[c]
        out[rows, c] = np.array([[1, 0, 0], [0, 1, 0], [-1, -1, 0], [0, 0, 1]]) / (2 * th)
        out[rows, u.log_gamma] = Y[rows] * dlog_g[i - 1]      # 1/theta_i is proportional to gamma_i
        if cl.carries_a2:
            r = per * (i - 1) + 4
            out[r, c], out[r, u.a2(i)] = cl.fourth_moment_gradient(th, cxx, cyy, cxy, z[u.a2(i)])
            out[r, u.a_star] *= 2                    # T^2
            out[r, u.log_gamma] = 2 * Y[r] * dlog_g[i - 1]
    return out


def growth_rate(lane: Lane, name: str, z: np.ndarray, jac: np.ndarray | None = None) -> float:
    """The largest real part of the eigenvalues of the moment equations
    (Q1, Q2 in time) linearised at the steady state z, in units of nu there;
    negative means linearly stable (perturbations of the shear-plane
    components and <V^4>; the xz, yz components decouple by symmetry).
    jac: dR/dz at z when the caller has it (_newton_scalar's last one).

    In time, d(T M_i)/dt = -nu T R_i,kl / (2 theta_i) and
    d(T^2 <V^4>_i)/dt = -nu T^2 R_i,4 / theta_i^2 (the residuals' own
    scaling, shear_system), at a fixed dimensional shear rate; at the steady
    state R = 0, so the Jacobian is -D (dR/dz) (dz/dY) with D those factors."""
    c = closure_of(name)
    _, _, th1, th2, _, _ = kinematics(lane, z[c.unknowns.log_gamma], True)
    per = 5 if c.carries_a2 else 4
    D = np.concatenate([[1 / (2 * th)] * 4 + [1 / th**2] * (per - 4) for th in (th1, th2)])
    jac = c.stability_jacobian(lane, z, jac)
    A = -D[:, None] * np.linalg.solve(_moment_jacobian(lane, name, z).T, jac.T).T
    return float(np.max(np.linalg.eigvals(A).real))


def _solve_each(jac: np.ndarray, rhs: np.ndarray) -> np.ndarray:
    """jac[p] x[p] = rhs[p] for every point p; a singular point gets NaN
    (so it ends not converged) instead of stopping the whole curve."""
    try:
        return np.linalg.solve(jac, rhs[..., None])[..., 0]
    except np.linalg.LinAlgError:
        out = np.full(rhs.shape, np.nan)
        for p in range(rhs.shape[0]):
            try:
                out[p] = np.linalg.solve(jac[p], rhs[p])
            except np.linalg.LinAlgError:
                pass
        return out


def _newton_vector(lane: Lane, name: str, start: list, drop: int | None = None) -> tuple[np.ndarray, np.ndarray]:
    """_newton at every point of arrays `start` (NumPy): (z, ok), shaped as start."""
    shape = np.shape(start[-1])
    z = np.array([np.broadcast_to(np.asarray(v, dtype=float), shape).ravel() for v in start])  # (n, points)
    z, ok, _ = _newton(lane, name, z, scalar=False, drop=drop)
    return z.reshape((z.shape[0], *shape)), ok.reshape(shape)


def _newton(lane: Lane, name: str, z: np.ndarray, *, scalar: bool, hold_a2: bool = False, drop: int | None = None,
            tol: float = _TOL) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """Newton's method on the closure's whole system at the points z (n,
    points), each converged when a step within `tol` is followed by one
    more, so that the last Jacobian is at the root to round-off; a point
    whose step is not finite, or whose log gamma leaves LOG_GAMMA_LIMIT,
    ends not converged. Returns (z, converged per point, the Jacobians of
    the last step (points, n, n)).

    scalar: one point through the scalar generated code; there a closure
    with `chord` keeps the Jacobian from where the steps fell below 1e-3 and
    each further step costs one residual. hold_a2: the a2's stay at their
    start and the <V^4> balances are left out (a given-a2 state). drop (an
    index of RESIDUALS): log gamma stays fixed and that residual is left
    out, the reduced system of the scan, whose left-out residual is then
    R(gamma). tol: a looser one where the root is only a start (one step
    past a relative step of 1e-4 leaves ~1e-8)."""
    c = closure_of(name)
    u = c.unknowns
    n, points = z.shape
    held = {u.a2(1), u.a2(2)} if hold_a2 else set()
    rows = [k for k, r in enumerate(c.residuals) if not (hold_a2 and r.endswith("_4")) and k != drop]
    cols = [k for k in range(n) if k not in held and not (drop is not None and k == u.log_gamma)]
    done, final, converged = (np.zeros(points, bool) for _ in range(3))
    jac = np.full((points, n, n), np.nan)
    chord = False
    for _ in range(_MAX_ITERATIONS):
        if scalar and chord:        # the last Jacobian kept (growth_rate takes its own there)
            R = np.asarray(c.evaluate(lane, list(z[:, 0]), True, jacobian=False)[0])[:, None]
        elif scalar:
            R1, J1 = c.jacobian(lane, z[:, 0])
            R, jac = np.asarray(R1)[:, None], J1[None]
        elif drop is None:
            R, jac = c.jacobian_batch(lane, z)
        else:                       # log gamma fixed: the unknowns' columns alone
            R0, J = c.evaluate(lane, z, False)
            R = np.array([np.broadcast_to(r, (points,)) for r in R0])
            jac[:, :, :-1] = np.moveaxis(np.array([np.broadcast_to(j, (points,)) for j in J]).reshape(n, n - 1, points),
                                         -1, 0)
        step = np.zeros_like(z)
        with np.errstate(all="ignore"):
            step[cols] = _solve_each(jac[:, rows][:, :, cols], -R[rows].T).T
        step[:, done] = 0.0
        z = z + step
        bad = ~np.all(np.isfinite(z), axis=0) | (np.abs(z[u.log_gamma]) > LOG_GAMMA_LIMIT)   # exp(log gamma) overflows
        converged |= final & ~bad
        done |= final | bad
        if done.all():
            break
        small = np.abs(step) <= _scale(z) * np.array([[tol]])
        final = np.all(small, axis=0) & ~done
        chord = scalar and c.chord and bool(np.all(np.abs(step) <= 1e-3 * _scale(z)))
    return z, converged, jac


def _state(lane: Lane, name: str, z):
    """Reported quantities from the unknowns: P_i* = gamma_i (I + C_i), a2_i
    as DSMC measures it (Closure.measured_a2)."""
    m = lane.m
    c = closure_of(name)
    u = c.unknowns
    lg = z[u.log_gamma]
    g1, g2, *_ = kinematics(lane, lg, np.ndim(lg) == 0)
    a_star = z[u.a_star]
    a2 = (z[u.a2(1)], z[u.a2(2)]) if c.carries_a2 else (0.0 * a_star, 0.0 * a_star)
    species = []
    for i, g in ((0, g1), (1, g2)):
        cxx, cyy, cxy = z[u.c(i + 1)]
        a2 = a2[:i] + (c.measured_a2(a2[i], cxx, cyy, cxy),) + a2[i + 1:]
        pxx, pyy, pzz, pxy = g * (1 + cxx), g * (1 + cyy), g * (1 - cxx - cyy), g * cxy
        species.append(dict(T_over_T=g, P_xx=pxx, P_yy=pyy, P_zz=pzz, P_xy=pxy, a2=a2[i],
                            zeta=-2 * a_star * pxy / (3 * g)))     # the partial balance (2.19)
    tot = {k: m.x1 * species[0][k] + m.x2 * species[1][k] for k in ("P_xx", "P_yy", "P_zz", "P_xy")}
    zeta = m.x1 * g1 * species[0]["zeta"] + m.x2 * g2 * species[1]["zeta"]
    return dict(gamma=np.exp(lg), a_star=a_star, T_star=1 / a_star**2, zeta_star=zeta, species=species, **tot)


# The fourth cumulants a velocity distribution admits: a2 >= -2/5 for any
# (Cauchy-Schwarz, <V^4> >= <V^2>^2, and <V^4>/<V^2>^2 = 5/3 for a Maxwellian),
# and a2 <= 4/5, above which the first-Sonine trial function f_M (1 + a2 S2)
# is negative at c^2 = 5/2 (S2 = -5/4). Every closure is held to the same range.
A2_RANGE = (-0.4, 0.8)


def _realizable(q) -> np.ndarray:
    """a* > 0 and, for every species, a positive definite pressure tensor
    (P_xy^2 < P_xx P_yy) and a2 within A2_RANGE; all finite."""
    ok = np.asarray((q["a_star"] > 0) & np.isfinite(q["gamma"]) & (q["gamma"] > 0))
    for s in q["species"]:
        ok = ok & (s["P_xx"] > 0) & (s["P_yy"] > 0) & (s["P_zz"] > 0) & (s["P_xx"] * s["P_yy"] > s["P_xy"] ** 2)
        ok = ok & (s["a2"] >= A2_RANGE[0]) & (s["a2"] <= A2_RANGE[1])
    return ok


def _why_unrealizable(q) -> str:
    """What makes a scalar state unrealizable, in words."""
    for i, s in enumerate(q["species"], 1):
        if not (s["P_xx"] > 0 and s["P_yy"] > 0 and s["P_zz"] > 0 and s["P_xx"] * s["P_yy"] > s["P_xy"] ** 2):
            return f"species {i}'s pressure tensor is not positive definite"
        if not A2_RANGE[0] <= s["a2"] <= A2_RANGE[1]:
            return (f"species {i}'s fourth cumulant a2 = {s['a2']:.4g} is outside [{A2_RANGE[0]:g}, {A2_RANGE[1]:g}], "
                    "the range a velocity distribution admits")
    return "a* or gamma is not positive and finite"


@dataclass(frozen=True)
class ClosureBranch:
    """One steady shear state of a closure (several can coexist)."""

    gamma: float
    a_star: float
    T_star: float
    P_xx: float
    P_yy: float
    P_zz: float
    P_xy: float
    growth_rate: float    # the largest real part of the linearised equations' eigenvalues, in units of nu
    stable: bool          # growth_rate < 0
    selected: bool        # the state steady_shear reports

    def as_dict(self) -> dict:
        return asdict(self)


def _check_closure(closure: str) -> None:
    if not isinstance(closure, str) or closure not in CLOSURES[1:]:
        why = " (first Sonine is granf.theory.solve, or granf.solve(mixture, 'sonine'))" if closure == "sonine" else ""
        raise InputError(f"closure must be one of {', '.join(CLOSURES[1:])}, got {closure!r}{why}")


def _refuse_near_elastic(lane: Lane, c: Closure) -> None:
    if c.near_elastic(lane):
        raise InputError(f"the {c.name} closure is not evaluated within {scale_mixture.NEAR_ELASTIC:g} of "
                         "elastic (every 1 - alpha_ij): in floating point its collision integrals would lose "
                         f"their digits there; {c.continued_from}, within (1 - alpha)^1/2 of it, is exact there")


def _selected(mixture: Mixture, name: str) -> tuple[Lane, np.ndarray, np.ndarray]:
    """Newton's method from the first-Sonine state that `solve` selects and,
    where it does not converge from there, through the state of the
    closure's continued_from (scale-mixture-a2 through quadratic-a2-strict's:
    over 1035 grid mixtures, mass ratios 0.01-1000, alphas 0.5-0.99999, each
    path converged where the other did not for some, and both to the same
    root wherever both did)."""
    c = closure_of(name)
    start = solve(mixture)
    lane = Lane(mixture, *mixture.alphas)
    _refuse_near_elastic(lane, c)
    z, ok, jac = _newton_scalar(lane, name, _start(start, name))
    if not ok and c.continued_from is not None:
        via = c.continued_from
        z, ok, jac = _newton_scalar(lane, via, _start(start, via), tol=_START_TOL)
        if ok:
            z, ok, jac = _newton_scalar(lane, name, list(z))
    if not ok:
        raise InputError(f"the {name} closure has no steady shear state continued from the first-Sonine one "
                         "for this mixture (Newton's method did not converge)")
    q = _state(lane, name, z)
    if not _realizable(q):
        raise InputError(f"the {name} steady shear state of this mixture is not realizable: {_why_unrealizable(q)}")
    return lane, z, jac


def steady_shear(mixture: Mixture, closure: str = BEST, *, every_state: bool = False) -> State:
    """The steady shear state of `mixture` in `closure` (quadratic,
    quadratic-a2, quadratic-a2-strict or scale-mixture-a2), a State of method
    `closure`, continued by Newton's method from the first-Sonine state that
    `solve` selects (the one reached from equipartition; scale-mixture-a2,
    where Newton does not converge from there, through quadratic-a2-strict's
    state), with its linear stability (State.stability). every_state=True
    also scans for every other steady state (closure_steady_states, a scan
    that costs tens of solves; State.stability.steady_states). Raises
    InputError when Newton does not converge or the state is not realizable
    (a pressure tensor not positive definite)."""
    lane, z, jac = _selected(mixture, closure)
    branches = _every_state(lane, closure, z) if every_state else ()
    return _shear_result(mixture, closure, lane, z, Stability(growth_rate(lane, closure, z, jac), branches))


def _shear_result(mixture: Mixture, closure: str, lane: Lane, z: np.ndarray, stability: Stability | None = None,
                  **details) -> State:
    q = _state(lane, closure, z)
    return _shear_state(mixture, closure, {k: v for k, v in q.items() if k != "species"}, q["species"], stability,
                        details)


def _shear_state(mixture: Mixture, closure: str, q, species, stability, details) -> State:
    """A State from the quantities of _state at one point."""
    f = float
    carries_a2 = closure_of(closure).carries_a2
    sp = tuple(Species(f(s["T_over_T"]), f(s["zeta"]), tensor(f(s["P_xx"]), f(s["P_yy"]), f(s["P_zz"]), f(s["P_xy"])),
                       f(s["a2"]) if carries_a2 else None) for s in species)
    return State(closure, "shear", mixture, f(q["gamma"]), f(q["zeta_star"]),
                 tensor(f(q["P_xx"]), f(q["P_yy"]), f(q["P_zz"]), f(q["P_xy"])), sp,  # type: ignore[arg-type]
                 a_star=f(q["a_star"]), T_star=f(q["T_star"]), stability=stability, details=details)


def steady_shear_given_a2(mixture: Mixture, a2: tuple[float, float], closure: str = BEST) -> State:
    """The steady shear state of an a2 closure with each species' fourth
    cumulant a2_i given (from DSMC, say) instead of from its <V^4>_i balance:
    the pressure-tensor balances (Q1) alone, by Newton's method from the
    closure's own state. A diagnostic: it tells what (Q1) gets wrong at the
    right a2 from what (Q2) gets wrong about a2. With a2 = (0, 0) it is the
    quadratic closure. No stability: a2 is held, not dynamical; details["given_a2"]
    is the pair held."""
    if not (isinstance(closure, str) and closure in _CLOSURES and _CLOSURES[closure].carries_a2):
        raise InputError(f"closure must carry a2 ({', '.join(n for n, c in _CLOSURES.items() if c.carries_a2)}), "
                         f"got {closure!r}")
    if not (isinstance(a2, (tuple, list)) and len(a2) == 2):
        raise InputError(f"a2 must be a pair (a2_1, a2_2), got {a2!r}")
    a2 = (_real_a2("a2[0]", a2[0]), _real_a2("a2[1]", a2[1]))
    lane, z, _ = _selected(mixture, closure)
    u = _CLOSURES[closure].unknowns
    z[u.a2(1)], z[u.a2(2)] = a2
    z, ok, _ = _newton_scalar(lane, closure, list(z), hold_a2=True)
    if not ok:
        raise InputError(f"the {closure} pressure-tensor balances have no steady state at a2 = {a2} "
                         "continued from the closure's own (Newton's method did not converge)")
    q = _state(lane, closure, z)
    if not _realizable(q):
        raise InputError(f"the {closure} steady shear state at a2 = {a2} is not realizable: {_why_unrealizable(q)}")
    return _shear_result(mixture, closure, lane, z, given_a2=a2)


def _real_a2(name: str, value) -> float:
    from ..errors import finite_real
    x = finite_real(name, value)
    if not A2_RANGE[0] <= x <= A2_RANGE[1]:
        raise InputError(f"{name} must lie in [{A2_RANGE[0]:g}, {A2_RANGE[1]:g}] (a fourth cumulant a velocity "
                         f"distribution admits), got {value!r}")
    return x


def _branch(lane: Lane, closure: str, z: np.ndarray, selected: bool) -> ClosureBranch:
    q = _state(lane, closure, z)
    rate = growth_rate(lane, closure, z)
    return ClosureBranch(gamma=float(q["gamma"]), a_star=float(q["a_star"]), T_star=float(q["T_star"]),
                         P_xx=float(q["P_xx"]), P_yy=float(q["P_yy"]), P_zz=float(q["P_zz"]),
                         P_xy=float(q["P_xy"]), growth_rate=rate, stable=rate < 0, selected=selected)


def _find_states(lane: Lane, name: str, selected: np.ndarray) -> list[np.ndarray]:
    """The scan of roots.all_roots for a closure: on SCAN_POINTS values of
    log gamma over the first-Sonine physical range, every equation but
    R2_zz is solved at fixed gamma (vectorised Newton from the first-Sonine
    state there); R2_zz is then R(gamma), the trace of species 2's balance,
    > 0 where gamma grows. Each sign change is refined by Newton on the
    whole system; realizable states, one copy each, with the selected one.
    A closure with a continued_from (scale-mixture-a2: no generated reduced
    system) continues each of that closure's states instead."""
    c = closure_of(name)
    if c.continued_from is not None:
        via = c.continued_from
        base = _newton_scalar(lane, via, list(selected))[0]
        found = [selected]
        for y in _find_states(lane, via, base):
            x, converged, _ = _newton_scalar(lane, name, list(y))
            if (converged and _realizable(_state(lane, name, x))
                    and all(abs(x[-1] - v[-1]) > 1e-9 * max(1.0, abs(v[-1])) for v in found)):
                found.append(x)
        return found
    lo, hi = physical_range(lane)
    grid = np.linspace(lo, hi, SCAN_POINTS)[1:-1]      # a* = 0 at the ends
    drop = c.residuals.index("R2_zz")
    with np.errstate(all="ignore"):
        z, ok = _newton_vector(lane, name, _start_at(lane, grid, name), drop=drop)
        r = np.asarray(c.evaluate(lane, z, False)[0][drop])
    found = [selected]
    u = c.unknowns
    for k in np.flatnonzero(ok[:-1] & ok[1:] & ((r[:-1] > 0) != (r[1:] > 0))):
        near = k if abs(r[k]) < abs(r[k + 1]) else k + 1
        x, converged, _ = _newton_scalar(lane, name, list(z[:, near]))
        if converged and x[u.a_star] < 0:   # the equations are even in (a*, C_xy): report a* > 0
            x[[u.c(1)[2], u.c(2)[2], u.a_star]] *= -1
        if (converged and _realizable(_state(lane, name, x))
                and all(abs(x[-1] - y[-1]) > 1e-9 * max(1.0, abs(y[-1])) for y in found)):
            found.append(x)
    return found


def _every_state(lane: Lane, closure: str, selected: np.ndarray) -> tuple[ClosureBranch, ...]:
    branches = [_branch(lane, closure, x, x is selected) for x in _find_states(lane, closure, selected)]
    return tuple(sorted(branches, key=lambda b: b.gamma))


def closure_steady_states(mixture: Mixture, closure: str = BEST) -> tuple[ClosureBranch, ...]:
    """Every steady shear state of `closure` found on the scan of R(gamma)
    (_find_states), each with its linear stability; `selected` marks the one
    steady_shear reports."""
    lane, z, _ = _selected(mixture, closure)
    return _every_state(lane, closure, z)


def shear_curve(mixture: Mixture, alpha: ArrayLike | None = None, *, closure: str = BEST,
                alpha_11: ArrayLike | None = None, alpha_22: ArrayLike | None = None,
                alpha_12: ArrayLike | None = None) -> tuple[State | None, ...]:
    """Vectorised steady_shear (the arguments of solve_curve): a State per
    point (C order), None where no realizable state is found (never a
    number); no stability (growth_rate per point costs a solve each)."""
    c = closure_of(closure)
    a11, a22, a12 = curve_alphas(mixture, alpha, alpha_11, alpha_22, alpha_12)
    start = solve_curve(mixture, alpha_11=a11, alpha_22=a22, alpha_12=a12)
    lane = Lane(mixture, a11.ravel(), a22.ravel(), a12.ravel())
    with np.errstate(all="ignore"):      # a point that diverges ends not ok, said by None
        # as _selected: from first Sonine, else through the continued_from's state
        far = np.broadcast_to(~np.asarray(c.near_elastic(lane)), (len(start),))
        z, ok = _newton_vector(lane, closure, [np.where(far, v, np.nan) for v in _start(start, closure)])
        ok = ok & far
        if c.continued_from is not None and not ok[far].all():
            via = c.continued_from
            base, via_ok = _newton_vector(lane, via, _start(start, via))
            retry = far & ~ok & via_ok
            again, again_ok = _newton_vector(lane, closure, list(np.where(retry, base, np.nan)))
            z = np.where(retry & again_ok, again, z)
            ok = ok | (retry & again_ok)
        q = _state(lane, closure, z)
        ok = ok & _realizable(q)
    points = points_of(q, ok.shape)
    return tuple(_shear_state(first.mixture, closure, p, p["species"], None, {}) if good else None
                 for first, p, good in zip(start, points, ok.tolist()))


# --- homogeneous cooling --------------------------------------------------------------

def _cooling_result(mixture: Mixture, closure: str, lg: float, gammas, zetas, a2) -> State:
    f = float
    species = tuple(Species(f(g), f(z), tensor(f(g), f(g), f(g)), f(a)) for g, z, a in zip(gammas, zetas, a2))
    return State(closure, "cooling", mixture, math.exp(lg), f(zetas[0]), tensor(1.0, 1.0, 1.0), species)  # type: ignore[arg-type]


def _cooling_terms(lane: Lane, lg: float):
    """(zeta_1*, zeta_2*, a2_1, a2_2) at log gamma lg: the a2's from the linear
    (Q4), the cooling rates from (Q3)."""
    m = lane.m
    g1, g2, th1, th2, d1, d2 = kinematics(lane, lg, True)
    z1, z2, _ = _sonine.cooling_rates_small_scalar(th1, th2, *lane.small_args, d1, d2)
    z11, z12, r10, r11, r12, z21, z22, r20, r21, r22 = _closures.cooling_a2_scalar(
        th1, th2, m.x1, m.x2, m.sigma11_over_sigma12, m.sigma22_over_sigma12, z1, z2, *_pairs(lane, th1, th2, True))
    det = r11 * r22 - r12 * r21
    a1 = (-r10 * r22 + r12 * r20) / det
    a2 = (-r20 * r11 + r21 * r10) / det
    return z1 + z11 * a1 + z12 * a2, z2 + z21 * a1 + z22 * a2, a1, a2, g1, g2


def cooling_state(mixture: Mixture, closure: str = BEST) -> State:
    """The homogeneous cooling state in `closure` (Closure.cooling): C = 0,
    zeta_1* = zeta_2*, with each species' a2 where the closure has them."""
    return closure_of(closure).cooling(mixture)


def _checked_cooling(c: State) -> State:
    """The cooling state, or InputError when it is not one: gamma and the
    cooling rates positive and finite, zeta_1* = zeta_2* (to 1e-8), each a2
    within A2_RANGE."""
    z1, z2 = (s.zeta for s in c.species)
    why = None
    if not (math.isfinite(c.gamma) and c.gamma > 0 and all(math.isfinite(s.T_over_T) for s in c.species)):
        why = f"gamma = {c.gamma:.4g} is not a finite positive temperature ratio"
    elif not (math.isfinite(z1) and math.isfinite(z2) and z1 > 0 and z2 > 0 and abs(z1 - z2) <= 1e-8 * abs(z1)):
        why = f"the cooling rates zeta_1* = {z1:.6g} and zeta_2* = {z2:.6g} are not one positive rate"
    else:
        for i, s in enumerate(c.species, 1):
            if not A2_RANGE[0] <= s.a2 <= A2_RANGE[1]:       # type: ignore[operator]
                why = (f"species {i}'s fourth cumulant a2 = {s.a2:.4g} is outside [{A2_RANGE[0]:g}, "
                       f"{A2_RANGE[1]:g}], the range a velocity distribution admits")
                break
    if why is not None:
        raise InputError(f"the {c.method} homogeneous cooling state of this mixture is not realizable: {why}")
    return c
