"""`granf cost`: what accuracy costs in time, measured for one mixture.

* DSMC statistical error over a ladder of budgets (particles x replicas x
  averaging time, each twice as much work as the last), against kernel and
  wall seconds, fitted as error = C work^p (p should be -1/2) and against
  the error model of granf.accuracy.model (its constants, the integrated
  autocorrelation time of each observable and the equilibrium-fluctuation
  prior of Hadjiconstantinou et al. 2003);
* the DSMC biases: a ladder of collision_step fitted as X0 (1 + c step)
  (first order here), and a ladder of N at equal statistical error fitted as
  X_inf (1 + b/N);
* the transient, in reduced time and seconds;
* theory: the low-dissipation series at orders 0..K and its Pade
  approximants against the exact first-Sonine solution (error and seconds per
  point), the first-Sonine solver against its 50-digit reference, and the
  first-Sonine *model* error against the best DSMC estimate of the ladder:
  a floor no theory precision removes.
"""

from __future__ import annotations

import math
import statistics
import time
from dataclasses import dataclass, field

import numpy as np

from ..dsmc.measured import DEFAULT_COLLISION_STEP, error_or_bound
from ..errors import InputError
from ..mixture import Mixture
from ..vocabulary import MAX_TIME

__all__ = ["CostReport", "measure_cost", "budget", "time_step_bias", "ladder_scale", "fit_power_law", "fit_linear", "MAX_SCALE"]

# (particles, replicas, measure_time): each rung four times the work of the last
LADDER = [(1000, 4, 25.0), (2000, 4, 50.0), (4000, 4, 100.0), (8000, 4, 200.0), (16000, 4, 400.0),
          (32000, 4, 800.0)]
# quick: each rung eight times the work, two seeds, so that three rungs still
# span enough of the law to fit its exponent
QUICK_LADDER = [(1000, 4, 20.0), (2000, 4, 80.0), (8000, 4, 160.0)]
STEPS = [0.2, 0.1, 0.05, 0.025]
QUICK_STEPS = [0.2, 0.05]
SIZES = [250, 500, 1000, 2000, 4000]
QUICK_SIZES = [500, 2000]


def fit_power_law(x, y) -> dict:
    """Least squares of log y = log C + p log x: C, p and the standard error of p."""
    lx, ly = np.log(np.asarray(x, float)), np.log(np.asarray(y, float))
    A = np.vstack([np.ones_like(lx), lx]).T
    coef, res, *_ = np.linalg.lstsq(A, ly, rcond=None)
    n = len(lx)
    resid = ly - A @ coef
    s2 = float(resid @ resid) / max(n - 2, 1)
    cov = s2 * np.linalg.inv(A.T @ A)
    return {"law": "error = C * x^p", "constant": float(math.exp(coef[0])), "exponent": float(coef[1]),
            "exponent_err": float(math.sqrt(cov[1, 1])) if n > 2 else math.nan}


def fit_linear(x, y, w=None) -> tuple[float, float, float, float]:
    """Weighted least squares y = a + b x: (a, b, se_a, se_b)."""
    x, y = np.asarray(x, float), np.asarray(y, float)
    w = np.ones_like(x) if w is None else np.asarray(w, float)
    A = np.vstack([np.ones_like(x), x]).T * np.sqrt(w)[:, None]
    coef, *_ = np.linalg.lstsq(A, y * np.sqrt(w), rcond=None)
    cov = np.linalg.inv(A.T @ A)
    return float(coef[0]), float(coef[1]), float(math.sqrt(cov[0, 0])), float(math.sqrt(cov[1, 1]))


@dataclass
class CostReport:
    mixture: Mixture
    observables: tuple[str, ...]
    methods: list[dict]
    biases: dict
    transient: dict
    error_model: dict
    model_error: dict
    seconds: float
    quick: bool = False
    notes: list[str] = field(default_factory=list)
    series_radius: dict | None = None       # the series' estimated radius and where this mixture is
    seconds_model: dict = field(default_factory=dict)   # wall seconds = start-up + cost per unit of work
    target: dict | None = None              # the run that reaches a requested error (--target)

    def as_dict(self) -> dict:
        return {"mixture": self.mixture.as_dict(), "observables": list(self.observables), "quick": self.quick,
                "methods": self.methods, "biases": self.biases, "transient": self.transient,
                "error_model": self.error_model, "first_sonine_model_error": self.model_error,
                "series_radius": self.series_radius, "seconds_model": self.seconds_model, "target": self.target,
                "seconds": self.seconds, "notes": self.notes}

    def seconds_for(self, observable: str, error: float) -> float:
        """Wall seconds the DSMC model gives for a relative standard error:
        work = (C / error)^2 from the -1/2 law over work (dsmc's fit_half),
        then start-up + cost per unit of work (seconds_model)."""
        m = next(x for x in self.methods if x["name"] == "dsmc" and x["observable"] == observable)
        work = (m["fit_half"]["constant"] / error) ** 2
        return self.seconds_model["startup_seconds"] + self.seconds_model["seconds_per_work"] * work


def _dsmc_point(mixture, observables, particles, replicas, measure_time, seed, collision_step=None, *,
                allow_coarse=False, **kw):
    from .. import dsmc
    from .sized import measure_for
    r = dsmc.run(mixture, "shear", particles=particles, replicas=replicas, seed=seed, measure_time=measure_time,
                 collision_step=collision_step, measure=measure_for(observables), allow_coarse=allow_coarse, **kw,
                 max_time=max(MAX_TIME, 3 * measure_time),
                 chunk_time=max(5.0, measure_time / 100))   # the driver's per-chunk work grows with the run
    return r


# A scarce species scales every rung's particle count; beyond this factor
# (a ladder ten times its usual length) the budget is refused.
MAX_SCALE = 10
# Kernel seconds per particle and reduced time on one core (benchmarks/bench_dsmc.py:
# about 7e-8 at N = 1e4-1e5 here), for the budget announced before the ladder runs.
_SECONDS_PER_PARTICLE_TIME = 1e-7


def ladder_scale(mixture: Mixture, allow_coarse: bool = False) -> int:
    """The factor every rung's particle count is scaled by so that the scarce
    species meets its concentration within 1% (1 with allow_coarse)."""
    from ..mixture import particles_for_composition
    return 1 if allow_coarse else max(1, math.ceil(particles_for_composition(mixture) / 250))


def budget(mixture: Mixture, quick: bool = False, allow_coarse: bool = False) -> dict:
    """The work the ladder and the bias runs will do (particles x replicas x
    reduced time, transients included) and the seconds it predicts on one
    core; refused (InputError naming concentration_ratio) when a scarce
    species would scale it past MAX_SCALE times the usual."""
    scale = ladder_scale(mixture, allow_coarse)
    seeds = 2 if quick else 3
    work = sum(n * scale * R * (T + 30.0) * seeds for n, R, T in (QUICK_LADDER if quick else LADDER))
    n_b, R_b, T_b = (4000, 4, 100.0) if quick else (16000, 4, 800.0)
    work += len(QUICK_STEPS if quick else STEPS) * n_b * scale * R_b * (T_b + 30.0)
    work += sum(n * scale * R_b * (T_b * n_b / n / 4 + 30.0) for n in (QUICK_SIZES if quick else SIZES))
    seconds = work * _SECONDS_PER_PARTICLE_TIME
    if scale > MAX_SCALE:
        raise InputError.about(f"{{0}} {mixture.concentration_ratio:g}: meeting it within 1% scales every "
                               f"rung's size by {scale}, about {seconds:.3g} s of kernel time in all; give a larger "
                               "ratio, or {1} to measure the coarse composition at the usual sizes",
                               "concentration_ratio", "allow_coarse")
    return {"scale": scale, "particle_time": work, "predicted_seconds": seconds}


def measure_cost(mixture: Mixture, observables=("P_xy", "gamma"), *, quick: bool = False, seed: int = 1,
                 series_order: int | None = None, progress=None, allow_coarse: bool = False,
                 target: float | None = None) -> CostReport:
    """Measure everything `granf cost` reports (see the module docstring).
    progress(message): called as each stage starts (the first: the budget).
    allow_coarse: a scarce species is run at the usual particle counts, its
    composition coarse, instead of every rung scaled up to meet it.
    target: a relative standard error; the report then holds the run that
    reaches it (N, R, T, step from the error model) and its predicted
    seconds (start-up + cost per unit of work)."""
    from .. import reference, series, theory
    from ..seeds import derived_seed
    from .model import ErrorModel
    from .sized import check_observables
    t_start = time.perf_counter()
    obs = check_observables(observables, "shear")
    say = progress or (lambda message: None)
    plan = budget(mixture, quick, allow_coarse)
    scale = plan["scale"]     # a scarce species needs more particles: every rung scaled by the same factor
    say(f"budget: {plan['particle_time']:.3g} particle-times (particles x replicas x reduced time), about "
        f"{plan['predicted_seconds']:.2g} s of kernel time on one core")
    ladder = [(n * scale, R, T) for n, R, T in (QUICK_LADDER if quick else LADDER)]
    seeds = (1, 2) if quick else (1, 2, 3)
    methods: list[dict] = []
    # --- DSMC statistical error ------------------------------------------------------------
    runs = []
    for n, R, T in ladder:
        for s in seeds:
            say(f"DSMC ladder: N = {n}, R = {R}, measure_time = {T:g}, seed {s}")
            r = _dsmc_point(mixture, obs, n, R, T, derived_seed(seed, f"ladder/{n}/{R}/{T}/{s}"),
                            allow_coarse=allow_coarse)
            runs.append((n, R, T, r))
    for k in obs:
        points = []
        for n, R, T, r in runs:
            c = r.details["counters"]
            points.append({"particles": n, "replicas": R, "measure_time": T,
                           "work": n * R * c["measured_reduced_time"], "seconds": c["wall_seconds"],
                           "kernel_seconds": c["kernel_seconds"], "error": error_or_bound(r, k) / abs(r.values[k]),
                           "value": r.values[k]})
        fit_work = fit_power_law([p["work"] for p in points], [p["error"] for p in points])
        # the statistical law, exponent fixed at -1/2: C from the geometric mean of error sqrt(work)
        logs = [math.log(p["error"]) + 0.5 * math.log(p["work"]) for p in points]
        fit_half = {"law": "error = C * (N R T)^(-1/2)", "constant": math.exp(statistics.mean(logs)),
                    "relative_scatter": statistics.stdev(logs) if len(logs) > 1 else math.nan}
        fit_sec = fit_power_law([p["seconds"] for p in points], [p["error"] for p in points])
        fit_sec["law"] = "error = C * seconds^p"
        fit_work["law"] = "error = C * (N R T)^p"
        methods.append({"name": "dsmc", "observable": k, "points": points, "fit": fit_sec, "fit_work": fit_work,
                        "fit_half": fit_half,
                        "fit_kernel": dict(fit_power_law([p["kernel_seconds"] for p in points],
                                                         [p["error"] for p in points]),
                                           law="error = C * kernel_seconds^p")})
    # Wall seconds as start-up plus cost per unit of work (N R T): the power
    # law against seconds bends where the fixed cost dominates the small rungs.
    works = [n * R * r.details["counters"]["measured_reduced_time"] for n, R, T, r in runs]
    walls = [r.details["counters"]["wall_seconds"] for n, R, T, r in runs]
    s0, c1, s0_err, c1_err = fit_linear(works, walls)
    # unweighted: the standard errors scale with the residuals' own spread
    spread = math.sqrt(sum((w - s0 - c1 * x) ** 2 for x, w in zip(works, walls)) / max(len(works) - 2, 1))
    s0_err, c1_err = s0_err * spread, c1_err * spread
    seconds_model = {"law": "seconds = startup + per_work * N R T", "startup_seconds": s0,
                     "startup_seconds_err": s0_err, "seconds_per_work": c1, "seconds_per_work_err": c1_err,
                     "measured_seconds": [min(walls), max(walls)], "measured_work": [min(works), max(works)]}
    # the error model from the largest rungs (the best estimates of tau and sigma)
    best = [r for n, R, T, r in runs if (n, R, T) == ladder[-1]]
    models = [ErrorModel.from_run(r, obs) for r in best]
    error_model = {}
    for k in obs:
        K = statistics.mean(m.K[k] for m in models)
        tau = statistics.mean(m.tau_int[k] for m in models)
        var = statistics.mean(m.variance[k] for m in models)
        prior = models[0].prior[k]
        error_model[k] = {"K": K, "tau_int": tau, "variance_per_particle": var, "prior_variance": prior,
                          "variance_over_prior": var / prior if prior else None}
    # --- biases ------------------------------------------------------------------------------
    n_b, R_b, T_b = (4000 * scale, 4, 100.0) if quick else (16000 * scale, 4, 800.0)
    step_runs = []
    for step in (QUICK_STEPS if quick else STEPS):
        say(f"time-step ladder: collision_step = {step:g}")
        # shear_step 0.99: the collision step alone sets dt
        r = _dsmc_point(mixture, obs, n_b, R_b, T_b, derived_seed(seed, f"step/{step}"), collision_step=step,
                        shear_step=0.99, allow_coarse=allow_coarse)
        step_runs.append((step, r))
    size_runs = []
    for n in (n * scale for n in (QUICK_SIZES if quick else SIZES)):
        T = T_b * n_b / n / 4            # the same work at every N: equal statistical errors
        say(f"particle-number ladder: N = {n}")
        r = _dsmc_point(mixture, obs, n, R_b, T, derived_seed(seed, f"size/{n}"), allow_coarse=allow_coarse)
        size_runs.append((n, r))
    biases: dict[str, dict] = {}
    for k in obs:
        xs = [1 / n for n, _ in size_runs]
        ys = [r.values[k] for _, r in size_runs]
        ws = [1 / error_or_bound(r, k) ** 2 for _, r in size_runs]
        a2, b2, sa2, sb2 = fit_linear(xs, ys, ws)
        biases[k] = {
            "time_step": time_step_bias([(s, r.values[k], error_or_bound(r, k)) for s, r in step_runs]),
            "particles": {"law": "X = X_inf (1 + b / N)", "X_inf": a2, "b": b2 / a2, "b_err": sb2 / abs(a2),
                          "at_N_1e4": b2 / a2 / 1e4,
                          "points": [{"particles": n, "value": r.values[k], "error": error_or_bound(r, k)}
                                     for n, r in size_runs]}}
    # --- the transient ------------------------------------------------------------------------
    tr = [(r.details["counters"]["transient_reduced_time"], r.details["counters"]["kernel_seconds"] * r.details["counters"]["transient_reduced_time"]
           / (r.details["counters"]["transient_reduced_time"] + r.details["counters"]["measured_reduced_time"])) for *_, r in runs]
    transient = {"reduced_time_median": statistics.median(t for t, _ in tr),
                 "reduced_time_max": max(t for t, _ in tr),
                 "kernel_seconds_of_largest_rung": statistics.median(
                     s for (t, s), (n, R, T, _) in zip(tr, runs) if (n, R, T) == ladder[-1])}
    # --- theory ---------------------------------------------------------------------------------
    say("theory: first-Sonine solver, its 50-digit reference, series and Pade")
    exact = theory.solve(mixture)
    t_solve = _median_seconds(lambda: theory.solve(mixture), 7)
    ref = reference.solve(mixture)
    K = series_order if series_order is not None else (4 if quick else 8)
    common_alpha = len(set(mixture.alphas)) == 1   # the series is in 1 - alpha^2 of a common alpha
    t0 = time.perf_counter()
    expansion = series.expand(mixture.mass_ratio, mixture.concentration_ratio, mixture.size_ratio, K)
    t_expand = time.perf_counter() - t0
    e = 1 - mixture.alpha_12 ** 2
    dsmc_best = {k: (statistics.mean(r.values[k] for r in best),
                     math.sqrt(sum(error_or_bound(r, k) ** 2 for r in best)) / len(best)) for k in obs}
    model_error = {}
    from .. import methods as registry
    # every registered theory beyond first Sonine (timed above, with its 50-digit reference)
    # (timed without the model errors, which solve the best closure again)
    closure_states = {t.name: (registry.solve(mixture, t.name, "shear"),
                               _median_seconds(lambda t=t: t.solve(mixture, "shear"), 5))
                      for t in registry.theories("shear") if t.name not in ("sonine", "single-temperature")}
    sonine_state = registry.solve(mixture, "sonine", "shear")      # its model errors
    for k in obs:
        x_exact = _theory_value(exact, k)
        x_ref = float(getattr(ref, k)) if hasattr(ref, k) else None
        series_pts, pade_pts = [], []
        for order in range(K + 1 if common_alpha else 0):
            d_k = dsmc_best[k][0]
            val, sec = _series_value(expansion, k, order, e, pade=False, mixture=mixture)
            if val is not None:
                series_pts.append({"order": order, "value": val, "seconds": sec, "full_seconds": sec + t_expand,
                                   "error": abs(val / x_exact - 1), "error_vs_dsmc": abs(val / d_k - 1)})
            if order >= 2:
                val, sec = _series_value(expansion, k, order, e, pade=True, mixture=mixture)
                if val is not None and math.isfinite(val):
                    pade_pts.append({"order": order, "value": val, "seconds": sec, "full_seconds": sec + t_expand,
                                     "error": abs(val / x_exact - 1), "error_vs_dsmc": abs(val / d_k - 1)})
        for name, pts in (("series", series_pts), ("pade", pade_pts)):
            if not pts:      # Pade of P_xy: a series in half-integer powers, none here
                continue
            good = [p for p in pts if p["error"] > 0]
            fit = None
            if len(good) >= 3:
                a, b, sa, sb = fit_linear([p["order"] for p in good], [math.log(p["error"]) for p in good])
                fit = {"law": "error = C * exp(p * order)", "constant": math.exp(a), "exponent": b,
                       "exponent_err": sb}
            methods.append({"name": name, "observable": k, "points": pts, "fit": fit,
                            "setup_seconds": t_expand})
        methods.append({"name": "theory", "observable": k,
                        "points": [{"value": x_exact, "seconds": t_solve, "full_seconds": t_solve,
                                    "error": abs(x_exact / x_ref - 1) if x_ref else None,
                                    "error_vs_dsmc": abs(x_exact / dsmc_best[k][0] - 1),
                                    **_model_error_point(sonine_state, k)}],
                        "fit": None, "reference": "granf.reference (mpmath, 50 digits)"})
        for name, (state, sec) in closure_states.items():
            value = _theory_value(state, k)
            methods.append({"name": name, "observable": k,
                            "points": [{"value": value, "seconds": sec, "full_seconds": sec, "error": None,
                                        "error_vs_dsmc": abs(value / dsmc_best[k][0] - 1),
                                        **_model_error_point(state, k)}],
                            "fit": None, "reference": f"granf.methods: {registry.get(name).description}"})
        d, de = dsmc_best[k]
        model_error[k] = {"first_sonine": x_exact, "dsmc": d, "dsmc_err": de,
                          "relative": x_exact / d - 1, "relative_err": abs(x_exact / d) * de / abs(d)}
    r = series.radius(expansion)
    radius = {"radius_in_dissipation": r if math.isfinite(r) else None, "dissipation": e, "inside": e < r}
    notes = [] if e < r or not common_alpha else [
        f"the truncated series is not shown: 1 - alpha^2 = {e:.3g} is beyond its estimated radius of convergence "
        f"{r:.3g} (alpha > {math.sqrt(max(0.0, 1 - r)):.3g}); its Pade approximants are"]
    report = CostReport(mixture, obs, methods, biases, transient, error_model, model_error,
                        time.perf_counter() - t_start, quick, notes, radius, seconds_model)
    if target is not None:
        report.target = _target_plan(target, obs, models[-1], biases, report)
    return report


def _target_plan(target: float, obs, model, biases: dict, report) -> dict:
    """The run that reaches relative error `target` on every observable: its
    collision step small enough that the time-step bias (linear in the step)
    stays below a third of the target, and whether this machine can hold it."""
    from ..limits import dsmc_bytes, human_bytes, machine_memory
    default = DEFAULT_COLLISION_STEP["shear"]
    at_default = {k: abs(float(biases[k]["time_step"]["at_default_step"])) for k in obs}
    worst = max(at_default.values())
    step = default if worst <= target / 3 else default * target / (3 * worst)
    sized = model.budget(target, obs, cores=1, collision_step=step)
    nbytes = dsmc_bytes(sized.particles, sized.replicas)
    plan = {"error": target, "particles": sized.particles, "replicas": sized.replicas,
            "measure_time": sized.measure_time, "collision_step": step,
            "predicted_seconds": max(report.seconds_for(k, target) for k in obs),
            "time_step_bias": {k: v * step / default for k, v in at_default.items()},
            "predicted_bytes": nbytes, "reachable": nbytes <= machine_memory()}
    if not plan["reachable"]:
        plan["why_not"] = (f"it would need {human_bytes(nbytes)} of memory, more than this machine's "
                           f"{human_bytes(machine_memory())}")
    return plan


def time_step_bias(points) -> dict:
    """The law X = X0 (1 + c collision_step) fitted (weighted by 1/error^2)
    to points (collision_step, value, error): X0, the signed relative bias c
    per unit step with its error, and c at the default step."""
    a, b, sa, sb = fit_linear([p[0] for p in points], [p[1] for p in points], [1 / p[2] ** 2 for p in points])
    return {"law": "X = X0 (1 + c collision_step)", "X0": a, "c": b / a, "c_err": sb / abs(a),
            "at_default_step": b / a * DEFAULT_COLLISION_STEP["shear"],
            "points": [{"collision_step": s, "value": v, "error": e} for s, v, e in points]}


def _median_seconds(fn, repeats):
    times = []
    for _ in range(repeats):
        t = time.perf_counter()
        fn()
        times.append(time.perf_counter() - t)
    return statistics.median(times)


def _model_error_point(state, k) -> dict:
    """A theory point's calibrated model error (relative) at the mixture, and
    whether the mixture lies where it was calibrated."""
    e = state.errors.get(k)
    if e is None or e.kind != "model":
        return {}
    return {"model_error": e.value / abs(_theory_value(state, k)), "calibrated": bool(state.calibrated)}


def _theory_value(state, k):
    return {"P_xy": state.P_xy, "P_xx": state.P_xx, "P_yy": state.P_yy, "P_zz": state.P_zz, "gamma": state.gamma,
            "T_star": state.T_star, "a_star": state.a_star, "zeta_star": state.zeta_star}[k]


def _series_value(s, k, order, e, *, pade, mixture):
    """The series (or its [L/M] Pade, L + M = order) of observable k with
    orders 0..order of each series in e = 1 - alpha^2 (series.at_alpha),
    and the median seconds of one evaluation; None where at_alpha gives no
    value (beyond the radius, a pole, unrealizable)."""
    from .. import series
    if pade and order < 2:
        return None, None
    alpha = math.sqrt(1.0 - e)

    def value():
        return series.at_alpha(s, alpha, mixture.x1, terms=order + 1, pade=pade).values.get(k)

    if pade and k not in ("gamma", "P_xx", "P_yy", "P_zz"):
        return None, None
    try:
        v = value()
    except (ZeroDivisionError, ValueError, IndexError):
        return None, None
    if v is None:
        return None, None
    return v, _median_seconds(value, 5)
