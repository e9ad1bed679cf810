"""Plain-text tables for the CLI."""

from __future__ import annotations

import math

from .state import is_value
from .vocabulary import DISCUSSION_MIXTURE

__all__ = ["theory_table", "precision_table", "dsmc_table", "compare_table", "series_table", "format_table",
           "with_error", "dsmc_caveats"]


def format_table(header: list[str], rows: list[list[str]]) -> str:
    widths = [max(len(h), *(len(r[i]) for r in rows)) for i, h in enumerate(header)]
    line = lambda cells: "  ".join(c.rjust(w) if i else c.ljust(w) for i, (c, w) in enumerate(zip(cells, widths)))  # noqa: E731
    return "\n".join([line(header), line(["-" * w for w in widths]), *(line(r) for r in rows)])


def num(x: float, places: int = 6) -> str:
    """x with `places` decimals where that shows at least as many significant
    digits (1e-3 <= |x| < 1e6, or 0), else `places` significant digits: a
    small value is never printed as 0 nor a huge one as a 200-digit number."""
    if not math.isfinite(x):
        return str(x)
    if x == 0 or 1e-3 <= abs(x) < 1e6:
        return f"{x:.{places}f}"
    return f"{x:.{places}g}"


def exact(x: float) -> str:
    """The shortest decimal that is the double x (1 - 1e-12 is 0.999999999999, not 1)."""
    text = repr(float(x))
    return text[:-2] if text.endswith(".0") else text


def _mixture_line(m) -> str:
    return (f"mu = {exact(m.mass_ratio)}, delta = {exact(m.concentration_ratio)}, w = {exact(m.size_ratio)}, "
            f"alpha_11 = {exact(m.alpha_11)}, alpha_22 = {exact(m.alpha_22)}, alpha_12 = {exact(m.alpha_12)}")


def theory_table(state) -> str:
    f = num
    head = [f"Steady simple shear, first-Sonine {state.details['approximation']} theory",
            _mixture_line(state.mixture),
            f"gamma = T1/T2 = {num(state.gamma)}   a* = {num(state.a_star)}"
            + (" (prescribed)" if state.details["prescribed_a_star"] else "")
            + f"   T* = {num(state.T_star)}   zeta* = {num(state.zeta_star)}", "", ""]
    s1, s2 = state.species
    rows = [["T_i/T", "1", f(s1.T_over_T), f(s2.T_over_T)],
            ["zeta_i*", f(state.zeta_star), f(s1.zeta), f(s2.zeta)],
            ["P_xx*", f(state.P_xx), f(s1.P_xx), f(s2.P_xx)],
            ["P_yy*", f(state.P_yy), f(s1.P_yy), f(s2.P_yy)],
            ["P_zz*", f(state.P_zz), f(s1.P_zz), f(s2.P_zz)],
            ["P_xy*", f(state.P_xy), f(s1.P_xy), f(s2.P_xy)]]
    text = "\n".join(head) + format_table(["", "total", "species 1", "species 2"], rows) + \
        "\n(partial P_i* = P_i/(x_i p), total P* = P/p)"
    branches = state.details.get("steady_states", ())      # a curve's point lists none
    return text + _steady_states_text(branches, "the one reached from equipartition T1 = T2", "P_xx",
                                      "relaxation")


def _steady_states_text(branches, shown: str, third: str, stability: str) -> str:
    """Several steady states as a table (the one shown marked *); nothing for one."""
    if len(branches) <= 1:
        return ""
    rows = [[("* " if b.selected else "  ") + f"{b.gamma:.6g}", f"{b.a_star:.6g}", f"{b.T_star:.6g}",
             f"{b.P_xy:.6g}", f"{b.P_yy:.6g}", f"{getattr(b, third):.6g}", "stable" if b.stable else "unstable"]
            for b in branches]
    return (f"\n\n{len(branches)} steady states; shown: {shown} (marked *)\n"
            + format_table(["gamma", "a*", "T*", "P_xy*", "P_yy*", f"{third}*", stability], rows))


def closure_table(state) -> str:
    """A theory's State beyond first Sonine (and first Sonine's cooling) as text."""
    f = num
    s1, s2 = state.species
    carries_a2 = s1.a2 is not None
    if state.flow == "cooling":
        head = [f"Homogeneous cooling state, {state.method} closure", _mixture_line(state.mixture),
                f"gamma = T1/T2 = {num(state.gamma)}   zeta* = {num(state.zeta_star)}", "", ""]
        rows = [["T_i/T", f(s1.T_over_T), f(s2.T_over_T)]]
        if carries_a2:
            rows.append(["a2_i", f(s1.a2), f(s2.a2)])
        return "\n".join(head) + format_table(["", "species 1", "species 2"], rows)
    head = [f"Steady simple shear, {state.method} closure", _mixture_line(state.mixture),
            f"gamma = T1/T2 = {num(state.gamma)}   a* = {num(state.a_star)}   T* = {num(state.T_star)}"
            f"   zeta* = {num(state.zeta_star)}", "", ""]
    rows = [["T_i/T", "1", f(s1.T_over_T), f(s2.T_over_T)],
            ["zeta_i*", f(state.zeta_star), f(s1.zeta), f(s2.zeta)]]
    rows += [[k + "*", f(getattr(state, k)), f(s1[k]), f(s2[k])] for k in ("P_xx", "P_yy", "P_zz", "P_xy")]
    if carries_a2:
        rows.append(["a2_i", "", f(s1.a2), f(s2.a2)])
    rate = state.stability.growth_rate
    text = ("\n".join(head) + format_table(["", "total", "species 1", "species 2"], rows)
            + "\n(partial P_i* = P_i/(x_i p), total P* = P/p)\n"
            + (f"linearly stable: the slowest perturbation decays at the rate {-rate:.3g} nu"
               if state.stability.stable else f"linearly UNSTABLE: a perturbation grows at the rate {rate:.3g} "
               "nu, so a simulation leaves this state"))
    return text + _steady_states_text(state.stability.steady_states, "the one continued from the first-Sonine state "
                                      "reached from equipartition", "P_zz", "linear stability")


def state_table(state) -> str:
    """Any method's granf.state.State as text: each value with its error
    where it has one (a model error marked ~, a standard error plain)."""
    def cell(name: str, value) -> str:
        if not is_value(value):
            return ""
        e = state.errors.get(name)
        if e is None:
            return num(value)
        return ("~" if e.kind == "model" else "") + with_error(value, e.value)

    s1, s2 = state.species
    v = state.values
    if state.flow == "cooling":
        head = [f"Homogeneous cooling state, {state.method}", _mixture_line(state.mixture),
                f"gamma = T1/T2 = {cell('gamma', state.gamma)}   zeta* = {cell('zeta_star', state.zeta_star)}", "", ""]
        rows = [["T_i/T", cell("species1.T_over_T", s1.T_over_T), cell("species2.T_over_T", s2.T_over_T)]]
        if s1.a2 is not None:
            rows.append(["a2_i", cell("species1.a2", s1.a2), cell("species2.a2", s2.a2)])
        return "\n".join(head) + format_table(["", "species 1", "species 2"], rows)
    head = [f"Steady simple shear, {state.method}", _mixture_line(state.mixture),
            f"gamma = T1/T2 = {cell('gamma', state.gamma)}   a* = {cell('a_star', state.a_star)}   "
            f"T* = {cell('T_star', state.T_star)}   zeta* = {cell('zeta_star', state.zeta_star)}", "", ""]
    rows = [["T_i/T", "1", cell("species1.T_over_T", s1.T_over_T), cell("species2.T_over_T", s2.T_over_T)],
            ["zeta_i*", cell("zeta_star", v["zeta_star"]), cell("species1.zeta", s1.zeta), cell("species2.zeta", s2.zeta)]]
    rows += [[k + "*", cell(k, v[k]), cell(f"species1.{k}", v[f"species1.{k}"]), cell(f"species2.{k}", v[f"species2.{k}"])]
             for k in ("P_xx", "P_yy", "P_zz", "P_xy")]
    if s1.a2 is not None:
        rows.append(["a2_i", "", cell("species1.a2", s1.a2), cell("species2.a2", s2.a2)])
    text = "\n".join(head) + format_table(["", "total", "species 1", "species 2"], rows)
    text += "\n(partial P_i* = P_i/(x_i p), total P* = P/p)"
    if any(e.kind == "model" for e in state.errors.values()):
        text += "\n(~: the method's estimated model error)"
    if state.stability is not None:
        text += "\n" + (f"linearly stable: the slowest perturbation decays at the rate {-state.stability.growth_rate:.3g} nu"
                        if state.stability.stable else
                        f"linearly UNSTABLE: a perturbation grows at the rate {state.stability.growth_rate:.3g} nu")
    return text


_MODEL_OBSERVABLES = ("gamma", "a_star", "T_star", "zeta_star", "P_xx", "P_yy", "P_zz", "P_xy", "N2",
                      "species1.a2", "species2.a2")


def model_error_lines(state) -> str:
    """A theory's model errors in one block: each observable's relative error
    (N2 = P_zz* - P_yy* and the fourth cumulants a2_i: absolute), what they mean, and where the calibration
    does not cover the mixture, that it does not."""
    parts = []
    for k in _MODEL_OBSERVABLES:
        e = state.errors.get(k)
        if e is None or e.kind != "model":
            continue
        if k == "N2":
            parts.append(f"N2 +-{e.value:.2g}")
        elif k.endswith(".a2"):
            parts.append(f"a2_{k[7]} +-{e.value:.2g}")
        else:
            v = state.values[k]
            parts.append(f"{k} {100 * e.value / abs(v):.2g}%" if v else f"{k} +-{e.value:.2g}")
    if not parts:
        return ""
    head = ("model errors (a bound at 90% of mixtures, calibrated against DSMC: docs/validity/calibration.md): "
            if state.calibrated else
            f"model errors NOT CALIBRATED here ({state.details.get('calibration', '')}); extrapolated: ")
    return head + ", ".join(parts)


def choice_table(choice, quantities, tolerance: float) -> str:
    """granf solve: every method considered with its predicted errors and
    seconds, the one chosen and why, and its answer with errors."""
    rows = []
    for c in choice.considered:
        pe = c["predicted_errors"]
        errs = ", ".join(f"{q} {100 * v:.2g}%" for q, v in pe.items()) if pe else "-"
        secs = "-" if c["predicted_seconds"] is None else f"{c['predicted_seconds']:.3g}"
        rows.append([c["method"], errs, secs, ("yes: " if c["meets"] else "no: ") + c["why"]])
    m = choice.state.mixture
    lines = [f"granf solve: {', '.join(quantities)} to {100 * tolerance:g}% ({choice.state.flow}), "
             + _mixture_line(m), "",
             format_table(["method", "predicted error", "seconds", "meets the tolerance"], rows), "",
             f"chosen: {choice.reason}"]
    for q in quantities:
        v = choice.values([q])[q]
        e = choice.state.errors.get(q)
        kind = f" ({e.kind})" if e is not None else ""
        lines.append(f"  {q} = {with_error(v, e.value) if e is not None else num(v)}{kind}")
    lines.append(f"answered in {choice.seconds:.3g} s")
    return "\n".join(lines)


def precision_table(errors: dict) -> str:
    """Relative errors against the 50-digit reference, in correct digits."""
    rows = [[k, f"{v:.1e}", "all" if v == 0 else f"{-math.log10(v):.1f}"] for k, v in errors.items()]
    return ("\nagainst 50-digit arithmetic (granf.reference):\n"
            + format_table(["quantity", "relative error", "correct digits"], rows))


def with_error(value: float, error: float, lower_bound: bool = False) -> str:
    """value(error) with the error's two significant digits, e.g. 0.4951(5);
    value(>error) when the error is only a lower bound."""
    import math
    if not (error > 0 and math.isfinite(error)):
        return num(value)
    digits = max(0, 1 - int(math.floor(math.log10(error))))
    scaled = round(error * 10**digits)
    return f"{value:.{digits}f}({'>' if lower_bound else ''}{scaled})"


def dsmc_caveats(counters: dict) -> list[str]:
    """What a DSMC result's numbers are not (counters' unrelaxed and
    too_short_for), one line each; empty when every number is what it says."""
    lines = []
    if counters.get("unrelaxed"):
        lines.append(f"not relaxed: {', '.join(counters['unrelaxed'])} (the temperature relaxes over 1/zeta* = "
                     f"{counters['relaxation_reduced_time']:.3g} reduced times and the run stepped "
                     f"{counters['transient_reduced_time'] + counters['measured_reduced_time']:.3g}: the "
                     "starting state held, not a measurement)")
    tol = counters.get("tolerance")
    if tol and not tol.get("met", True):
        lines.append(f"tolerance {tol['requested']:g} not met after {tol['extensions']} extensions (the most a "
                     "sized run makes): " + ", ".join(f"{k} {v:.3%}" for k, v in tol["achieved"].items()
                                                     if v > tol["requested"])
                     + "; the error bars are right, ask for a smaller tolerance to run longer")
    if counters.get("too_short_for"):
        lines.append(f"(>e): error bar a lower bound for {', '.join(counters['too_short_for'])} (one replica, "
                     f"shorter than its correlation time allows: use two or more replicas or measure longer)")
    return lines


def _counters_line(c) -> str:
    col = sum(c["collisions"].values())
    return (f"{col:,} collisions in {c['kernel_seconds']:.2f} s of kernel time on {c['threads']} thread(s) "
            f"({col / max(c['kernel_seconds'], 1e-12):.3g} per second); steady after nu t = "
            f"{c['transient_reduced_time']:.1f}, averaged over {c['measured_reduced_time']:.1f}")


def dsmc_table(result) -> str:
    """A DSMC run's State as text: each value with its standard error."""
    from .dsmc import error_or_bound
    d, st = result.details, result.details["settings"]
    v = dict(result.values, **{k: x for k, (x, _) in d["diagnostics"].items()})
    e = {k: x for k, (_, x) in d["diagnostics"].items()}
    head = [f"DSMC, {result.flow} flow: {st['particles']} particles (N1 = {st['N1']}, N2 = {st['N2']}), "
            f"{st['replicas']} replicas, seed {st['seed']}", _mixture_line(result.mixture), ""]
    keys = ["gamma", "a_star", "T_star", "zeta_star", "P_xx", "P_yy", "P_zz", "P_xy", "energy_balance"] \
        if result.flow == "shear" else ["gamma", "zeta_star", "zeta_1", "zeta_2", "P_xx", "P_yy", "P_zz", "P_xy"]
    c = d["counters"]
    held, short = d["held"], d["error_lower_bounds"]
    rows = [[k, "not relaxed" if k in held else with_error(v[k], e.get(k, error_or_bound(result, k)), k in short)]
            for k in keys if k in held or is_value(v.get(k))]
    s1, s2 = result.species
    srows = [[k, with_error(s1[k], result.error(f"species1.{k}")), with_error(s2[k], result.error(f"species2.{k}"))]
             for k in ("T_over_T", "zeta", "P_xx", "P_yy", "P_zz", "P_xy", "a2") if is_value(s1.values().get(k))]
    out = ("\n".join(head) + format_table(["quantity", "value(error)"], rows) + "\n\n"
           + format_table(["partial", "species 1", "species 2"], srows) + "\n" + _counters_line(c))
    for line in dsmc_caveats(c):
        out += "\n" + line
    tol = c.get("tolerance")
    if tol:
        achieved = ", ".join(f"{k} {v:.3%}" for k, v in tol["achieved"].items())
        out += (f"\ntolerance {tol['requested']:g} requested; achieved {achieved} in "
                f"{c['wall_seconds']:.2f} s (predicted {tol['prediction']['predicted_seconds']:.2g} s, "
                f"{tol['extensions']} extension(s)) "
                + ("continuing its pilot" if tol["pilot"].get("reused") else
                   f"after a pilot of {tol['pilot']['wall_seconds']:.2f} s"))
    return out


def cost_table(report) -> str:
    """granf cost as text: each method's points and fit, the biases and floors."""
    m = report.mixture
    lines = [f"What accuracy costs: {_mixture_line(m)}", ""]
    for k in report.observables:
        lines.append(f"{k}:")
        rows = []
        for meth in (x for x in report.methods if x["observable"] == k):
            f = meth["fit"]
            fit = "-" if not f else f"{f['law'].split('=')[1].strip()}: C = {f['constant']:.3g}, " \
                                    f"p = {f['exponent']:.3f} +- {f['exponent_err']:.3f}"
            for p in meth["points"]:
                budget = (f"N={p['particles']} R={p['replicas']} T={p['measure_time']:g}" if meth["name"] == "dsmc"
                          else (f"order {p['order']}" if "order" in p else "solver"))
                err = "-" if p["error"] is None else f"{p['error']:.3g}"
                sec = "-" if p["seconds"] is None else f"{p['seconds']:.3g}"
                rows.append([meth["name"], budget, sec, err, fit])
                fit = ""
        lines.append(format_table(["method", "budget / order", "seconds", "rel. error", "fit"], rows))
        em, b, me = report.error_model[k], report.biases[k], report.model_error[k]
        prior = "-" if not em["variance_over_prior"] else f"{em['variance_over_prior']:.2f}"
        lines.append(f"  error model: se/|X| = sqrt(K/(N R T)), K = {em['K']:.3g}; integrated autocorrelation "
                     f"time {em['tau_int']:.3g}; variance per particle / equilibrium prior = {prior}")
        ts, fn = b["time_step"], b["particles"]
        lines.append(f"  time-step bias: c = {ts['c']:.3g} +- {ts['c_err']:.2g} per unit collision_step "
                     f"({ts['at_default_step']:.2g} at 0.01); finite-N bias: b = {fn['b']:.3g} +- {fn['b_err']:.2g} "
                     f"({fn['at_N_1e4']:.2g} at N = 1e4)")
        lines.append(f"  first-Sonine model error: {me['relative']:+.3%} +- {me['relative_err']:.3%} against DSMC "
                     f"{me['dsmc']:.5g}: a floor no theory precision removes")
        lines.append("")
    sm = report.seconds_model
    if sm:
        lines.append(f"seconds = {sm['startup_seconds']:.3g} s start-up + {sm['seconds_per_work']:.3g} s per unit "
                     f"of N R T (fitted over the ladder, {sm['measured_seconds'][0]:.2g}-"
                     f"{sm['measured_seconds'][1]:.2g} s measured)")
    if report.target and not report.target["reachable"]:
        tg = report.target
        lines.append(f"target {tg['error']:g}: not reachable here: N = {tg['particles']}, R = {tg['replicas']}, "
                     f"T = {tg['measure_time']:g} at collision_step {tg['collision_step']:.3g}: {tg['why_not']}")
    elif report.target:
        tg = report.target
        lines.append(f"target {tg['error']:g}: N = {tg['particles']}, R = {tg['replicas']}, T = "
                     f"{tg['measure_time']:g}, collision_step = {tg['collision_step']:.3g}: about "
                     f"{tg['predicted_seconds']:.3g} s (time-step bias "
                     + ", ".join(f"{k} {v:.2g}" for k, v in tg["time_step_bias"].items()) + ")")
    t = report.transient
    lines.append(f"transient: median {t['reduced_time_median']:.1f} reduced times (max {t['reduced_time_max']:.1f}); "
                 f"measured in {report.seconds:.1f} s")
    lines += [f"note: {n}" for n in report.notes]
    return "\n".join(lines)


def compare_table(result, two: dict, one: dict, closures: dict | None = None) -> str:
    """DSMC beside the two theories and the closures beyond first Sonine;
    two, one and each closures[name]: values by --json name."""
    closures = closures or {}
    v, st = result.values, result.details["settings"]
    head = ["Steady simple shear flow: DSMC against the first-Sonine theories (the paper's Sec. VI)"
            + (" and the closures beyond them" if closures else ""),
            _mixture_line(result.mixture),
            f"DSMC: {st['particles']} particles, {st['replicas']} replicas, seed {st['seed']}; "
            f"single-temperature theory at the two-temperature a* = {num(two['a_star'], 4)}", ""]
    rows = []
    for label, k in (("gamma = T1/T2", "gamma"), ("a*", "a_star"), ("T*", "T_star"), ("-P_xy*", "P_xy"),
                     ("P_xx*", "P_xx"), ("P_yy*", "P_yy"), ("P_zz*", "P_zz")):
        sign = -1 if k == "P_xy" else 1
        rows.append([label, with_error(sign * v[k], result.error(k)), num(sign * two[k], 4),
                     num(sign * one[k], 4) if k in one else "-"]
                    + [num(sign * c[k], 4) for c in closures.values()])
    text = ("\n".join(head) + format_table(["", "DSMC", "two-temperature", "single-temperature", *closures], rows)
            + "\n" + _counters_line(result.details["counters"]))
    if _is_discussion(result.mixture):
        text += "\npaper (Sec. VI): DSMC -P_xy* = 0.498, P_yy* = 0.723; two-T 0.498, 0.743; single-T 0.456, 0.815"
    return text


def _is_discussion(m) -> bool:
    d = DISCUSSION_MIXTURE
    return (m.mass_ratio, m.concentration_ratio, m.size_ratio, m.alphas) == \
        (d["mass_ratio"], d["concentration_ratio"], d["size_ratio"], (d["alpha"],) * 3)


def series_table(s, exact: bool = False) -> str:
    arith = ("exact arithmetic" if s.arithmetic == "exact"
             else f"floating point, {s.correct_digits:.0f} correct digits (measured)")
    head = [f"Low-dissipation series, common alpha: mu = {s.mass_ratio:g}, delta = {s.concentration_ratio:g}, "
            f"w = {s.size_ratio:g}; {arith}",
            "alpha = 1 + sum_k alpha_k a*^(2k+2),  gamma = 1 + sum_k gamma_k a*^(2k+2),",
            "P_i,yy = 1 + sum_k P_yy a*^(2k+2),  P_i,xy = sum_k P_xy a*^(2k+1)",
            f"a0 = 1/sqrt(-2 alpha_0) = {s.a0:.10g}", ""]
    g = lambda x: f"{x:.8g}"  # noqa: E731
    rows = [[str(k), g(s.alpha[k]), g(s.gamma[k]), g(s.P_xy[0, k]), g(s.P_xy[1, k]), g(s.P_yy[0, k]),
             g(s.P_yy[1, k]), g(s.P_xx[0, k]), g(s.P_xx[1, k])] for k in range(s.order + 1)]
    out = "\n".join(head) + format_table(["k", "alpha_k", "gamma_k", "P1_xy", "P2_xy", "P1_yy", "P2_yy",
                                           "P1_xx", "P2_xx"], rows)
    from .series import radius
    r = radius(s)
    out += ("\n\nradius of convergence in 1 - alpha^2: " + (
        f"about {r:.3g} (ratio test on the last two orders): the truncated series holds for alpha > "
        f"{math.sqrt(max(0.0, 1 - r)):.4g}" if math.isfinite(r) else "not estimated (one order; use --order 1 or more)"))
    if exact and s.exact is not None:
        out += "\n\nexact:"
        for k in range(s.order + 1):
            out += f"\n  alpha_{k} = {s.exact['alpha'][k]}\n  gamma_{k} = {s.exact['gamma'][k]}"
    return out
