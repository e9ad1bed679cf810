"""The handlers of the `granf` subcommands: each checks its flags (so an
error names the flag), imports what it needs lazily and prints or emits
JSON."""

from __future__ import annotations

import os
import sys

from ..errors import InputError
from ..vocabulary import DISCUSSION_MIXTURE, MAX_REPLICAS, MAX_THREADS, MAX_TIME, QUICK_MEASURE_TIME, QUICK_PARTICLES


_MIXTURE_KEYS = ("mass_ratio", "concentration_ratio", "size_ratio", "alpha", "alpha_11", "alpha_22", "alpha_12")


def _empty_out(args) -> None:
    if getattr(args, "out", None) is not None and not str(args.out).strip():
        raise InputError("--out: an empty path (give a folder)")


def _mixture(args):
    from ..mixture import Mixture
    from ..errors import restitution
    a = restitution("alpha", args.alpha)
    return Mixture(args.mass_ratio, args.concentration_ratio, args.size_ratio,
                   a if args.alpha_11 is None else args.alpha_11,
                   a if args.alpha_22 is None else args.alpha_22,
                   a if args.alpha_12 is None else args.alpha_12)


def emit_json(obj) -> None:
    from ..jsonio import dumps
    print(dumps(obj, indent=2))


# --- granf theory -------------------------------------------------------------------

def _closure(args) -> str:
    """--closure: a registered theory (granf.methods), its alias resolved."""
    from .. import methods
    theories = [m.name for m in methods.theories(args.flow)]
    aliases = [a for m in methods.theories(args.flow) for a in m.aliases]
    try:
        name = methods.resolve(args.closure, "--closure")
    except InputError:
        name = None
    if name not in theories:
        raise InputError(f"--closure: {args.closure!r} is not a theory of {args.flow} flow; the theories are "
                         f"{', '.join([*theories, *aliases])}")
    return name


def cmd_theory(args) -> int:
    from .. import theory
    from ..vocabulary import CLOSURES
    closure = _closure(args)
    if closure == "single-temperature":         # the same as --approximation single-temperature
        if args.approximation != "two-temperature":
            raise InputError("--approximation: not with --closure single-temperature (it is that approximation)")
        args.approximation, closure = "single-temperature", "sonine"
    if closure not in CLOSURES:                 # a registered theory with no table of its own
        return _theory_state(args, closure)
    if closure != "sonine" or args.flow == "cooling":
        return _theory_closure(args, closure)
    state = theory.solve(_mixture(args), approximation=args.approximation, a_star=args.a_star)
    precision = None
    if args.check_precision:
        if state.details["approximation"] != "two-temperature" or state.details["prescribed_a_star"]:
            raise InputError("--check-precision checks the two-temperature steady state (no --a-star, "
                             "no --approximation single-temperature)")
        from .. import reference
        precision = reference.relative_errors(state)
    method = "single-temperature" if args.approximation == "single-temperature" else "sonine"
    modelled = _model_errors(_mixture(args), method, "shear") if args.a_star is None else None
    if args.json:
        out = {**_theory_json(state), **_model_error_keys(modelled)}
        if precision is not None:
            out["relative_error"] = precision
            out["reference_digits"] = 50
        emit_json(out)
        return 0
    from ..report import theory_table, precision_table
    print(theory_table(state))
    _print_model_errors(modelled)
    if precision is not None:
        print(precision_table(precision))
    return 0


def _model_errors(mixture, method: str, flow: str):
    """The method's State through the registry: its calibrated model errors."""
    from .. import methods
    return methods.solve(mixture, method, flow)


def _model_error_keys(state) -> dict:
    """The JSON keys of a theory's model errors: <name>_err, <name>_err_kind
    beside the table's own keys, N2, and calibrated (with why not)."""
    if state is None:
        return {}
    d = state.as_dict()
    keys = {k: v for k, v in d.items() if k.endswith(("_err", "_err_kind")) or k in ("N2", "calibrated", "calibration")}
    return keys


def _with_model_errors(out: dict, state) -> dict:
    """A theory's JSON with its model errors: the top-level keys, and each
    species' (its a2_err, a2_err_kind) beside that species' fields."""
    out = {**out, **_model_error_keys(state)}
    if state is not None and "species" in out:
        modelled = state.as_dict()["species"]
        out["species"] = [{**rec, **{k: v for k, v in m.items() if k.endswith(("_err", "_err_kind"))}}
                          for rec, m in zip(out["species"], modelled)]
    return out


def _print_model_errors(state) -> None:
    if state is None:
        return
    from ..report import model_error_lines
    line = model_error_lines(state)
    if line:
        print(line)


def _refuse_first_sonine_flags(args) -> None:
    """--a-star, --check-precision and --approximation belong to the first-Sonine shear state."""
    for flag, given in (("--a-star", args.a_star is not None), ("--check-precision", args.check_precision),
                        ("--approximation", args.approximation != "two-temperature")):
        if given:
            where = "--flow cooling" if args.flow == "cooling" else f"--closure {args.closure}"
            raise InputError(f"{flag}: only for the first-Sonine shear state (not with {where})")


def _theory_state(args, name: str) -> int:
    """granf theory --closure NAME for any registered theory: its State."""
    _refuse_first_sonine_flags(args)
    from .. import methods
    state = methods.solve(_mixture(args), name, args.flow)
    if args.json:
        emit_json(state.as_dict())
    else:
        from ..report import state_table
        print(state_table(state))
    return 0


def _theory_closure(args, closure: str) -> int:
    """granf theory --closure (beyond sonine) or --flow cooling."""
    _refuse_first_sonine_flags(args)
    from .. import methods
    from ..report import closure_table
    mixture = _mixture(args)
    options = {"every_state": True} if args.flow == "shear" else {}
    state = methods.solve(mixture, closure, args.flow, **options)
    if args.json:
        emit_json(_with_model_errors(_theory_json(state), state))
    else:
        print(closure_table(state))
        _print_model_errors(state)
    return 0


def _theory_json(state) -> dict:
    """granf theory --json of a theory's State: the closure, the totals,
    zeta_1 and zeta_2, per-species records, and (shear) the stability or,
    for first Sonine, the approximation; every steady state where several."""
    sonine = state.method in ("sonine", "single-temperature")
    out: dict = {"closure": "sonine" if sonine else state.method}
    shear = state.flow == "shear"
    if sonine and shear:
        out["approximation"] = state.details["approximation"]
    out["mixture"] = state.mixture.as_dict()
    out["gamma"] = state.gamma
    if shear:
        out.update(a_star=state.a_star, T_star=state.T_star, P_xx=state.P_xx, P_yy=state.P_yy, P_zz=state.P_zz,
                   P_xy=state.P_xy)
    out["zeta_star"] = state.zeta_star
    if shear:
        out["zeta_1"], out["zeta_2"] = (s.zeta for s in state.species)
    else:                 # one cooling rate: zeta_1* = zeta_2*
        out["zeta_1"] = out["zeta_2"] = state.zeta_star
    if sonine and shear:
        out["prescribed_a_star"] = state.details["prescribed_a_star"]
    species = []
    for s in state.species:
        rec = {"T_over_T": s.T_over_T}
        if shear and not sonine:
            rec.update(P_xx=s.P_xx, P_yy=s.P_yy, P_zz=s.P_zz, P_xy=s.P_xy)
            if s.a2 is not None:
                rec["a2"] = s.a2
            rec["zeta"] = s.zeta
        else:
            rec["zeta"] = s.zeta
            if shear:
                rec.update(P_xx=s.P_xx, P_yy=s.P_yy, P_zz=s.P_zz, P_xy=s.P_xy)
            elif s.a2 is not None:
                rec["a2"] = s.a2
        species.append(rec)
    out["species"] = species
    branches = state.details.get("steady_states", ())
    if state.stability is not None:
        out["stable"] = state.stability.stable
        out["growth_rate"] = state.stability.growth_rate
        branches = state.stability.steady_states
    if len(branches) > 1:
        out["steady_states"] = [b.as_dict() for b in branches]
    return out


# --- granf solve --------------------------------------------------------------------

def cmd_solve(args) -> int:
    from ..errors import positive_int, seed64
    from ..methods.choose import check_quantities, choose
    mixture = _mixture(args)
    default = "T_star" if args.flow == "shear" else "gamma"
    qs = check_quantities(args.quantities if args.quantities is not None else default, args.flow)
    seed64("seed", args.seed)
    if args.threads is not None:
        positive_int("threads", args.threads, maximum=MAX_THREADS)

    def announce(budget):
        if not args.quiet:
            print(f"granf solve: DSMC sized to {args.tolerance:g}: {budget.line()}", file=sys.stderr, flush=True)

    choice = choose(mixture, args.flow, args.tolerance, qs, seed=args.seed, threads=args.threads,
                    allow_long=args.allow_long, on_prediction=announce)
    if args.json:
        emit_json(choice.as_dict(qs))
        return 0
    from ..report import choice_table
    print(choice_table(choice, qs, args.tolerance))
    return 0


# --- granf dsmc ---------------------------------------------------------------------

MAX_MEASURE_TIME = 1e5   # reduced times


def _dsmc_run(args):
    from .. import dsmc
    from ..errors import bounded_positive, fraction, positive_int, seed64
    every = bounded_positive("checkpoint_every", getattr(args, "checkpoint_every", 5.0), (1e-3, 1e6))
    if getattr(args, "resume", None):
        if getattr(args, "tolerance", None) is not None:
            raise InputError("--tolerance: not with --resume (a resumed run keeps the settings it started with)")
        _refuse_flags_beside_resume(args)
        # where the resumed run keeps checkpointing: its own file unless --checkpoint says otherwise
        _check_writable_file("--checkpoint" if args.checkpoint else "--resume", args.checkpoint or args.resume)
        return dsmc.resume(args.resume, checkpoint=args.checkpoint, checkpoint_every=every)
    if getattr(args, "checkpoint", None):
        _check_writable_file("--checkpoint", args.checkpoint)
    mixture = _mixture(args)
    step = None if args.collision_step is None else fraction("collision_step", args.collision_step)
    if getattr(args, "tolerance", None) is not None:
        from ..accuracy import run_to_tolerance
        if args.checkpoint or args.time_series:
            raise InputError("--tolerance sizes its own runs: not with --checkpoint or --time-series")
        if getattr(args, "quick", False):
            raise InputError("--quick: not with --tolerance (a run sized to a tolerance chooses its own size)")
        obs = [o.strip() for o in ("P_xy" if args.quantities is None else args.quantities).split(",")
               if o.strip()]
        seed64("seed", args.seed)
        if args.threads is not None:
            positive_int("threads", args.threads, maximum=MAX_THREADS)

        def announce(budget):   # before the long run, on stderr: --json stays clean
            from ..limits import check_budget, dsmc_bytes
            check_budget(f"--tolerance {args.tolerance:g}: the sized run (N = {budget.particles}, R = "
                         f"{budget.replicas}, T = {budget.measure_time:.0f})",
                         budget.predicted_seconds, dsmc_bytes(budget.particles, budget.replicas),
                         args.allow_long)
            if not getattr(args, "quiet", False):
                print(f"granf dsmc: tolerance {args.tolerance:g}: {budget.line()}", file=sys.stderr, flush=True)

        return run_to_tolerance(mixture, args.tolerance, obs, flow=args.flow, seed=args.seed,
                                collision_step=step, threads=args.threads, on_prediction=announce,
                                allow_coarse=args.allow_coarse)
    if args.quantities is not None:
        raise InputError("--quantities: only with --tolerance (which sizes the run for them)")
    measure_time = bounded_positive("measure_time", args.measure_time, (1e-3, MAX_MEASURE_TIME))
    if getattr(args, "quick", False):      # the scenes' smoke version (granf.scenes.planner)
        args.particles, args.replicas = min(positive_int("particles", args.particles, minimum=4), QUICK_PARTICLES), 1
        measure_time = min(measure_time, QUICK_MEASURE_TIME)
    _check_dsmc_budget(args, measure_time)
    return dsmc.run(mixture, flow=args.flow, particles=args.particles, replicas=args.replicas,
                    seed=args.seed, measure_time=measure_time, threads=args.threads,
                    max_time=max(MAX_TIME, 3 * measure_time), time_series=getattr(args, "time_series", False),
                    allow_coarse=args.allow_coarse, checkpoint=getattr(args, "checkpoint", None),
                    checkpoint_every=every, **({} if step is None else {"collision_step": step}))


# What a checkpoint fixes: given beside --resume, each would be ignored, so it is refused.
_FIXED_BY_CHECKPOINT = ("mass_ratio", "concentration_ratio", "size_ratio", "alpha", "alpha_11", "alpha_22",
                        "alpha_12", "flow", "particles", "replicas", "seed", "measure_time", "collision_step",
                        "allow_coarse", "time_series", "quick", "quantities")


def _refuse_flags_beside_resume(args) -> None:
    defaults = args.flag_defaults
    for key in _FIXED_BY_CHECKPOINT:
        if key in defaults and getattr(args, key, defaults[key]) != defaults[key]:
            flag = "--" + key.replace("_", "-")
            raise InputError(f"{flag}: not with --resume (the run continues with the mixture and settings its "
                             "checkpoint holds)")


def _check_dsmc_budget(args, measure_time: float) -> None:
    """A fixed run's predicted seconds and bytes, refused beyond the budget (granf.limits)."""
    from ..errors import positive_int
    from ..limits import check_budget, dsmc_bytes
    from ..scenes.planner import dsmc_seconds
    n = positive_int("particles", args.particles, minimum=4, maximum=10**9)
    r = positive_int("replicas", args.replicas, maximum=MAX_REPLICAS)
    cores = args.threads or os.cpu_count() or 1
    check_budget(f"--particles {n} --replicas {r} --measure-time {measure_time:g}",
                 dsmc_seconds(n, r, measure_time, cores), dsmc_bytes(n, r, int(measure_time / 0.25) + 200),
                 getattr(args, "allow_long", False))


def _check_writable_file(flag: str, path: str) -> None:
    from ..errors import writable_file
    writable_file(flag, path)


def cmd_dsmc(args) -> int:
    result = _dsmc_run(args)
    if args.json:
        emit_json(result.as_dict())
        return 0
    from ..report import dsmc_table
    print(dsmc_table(result))
    return 0


# --- granf compare (the main job) ---------------------------------------------------

def cmd_compare(args) -> int:
    """The paper's Discussion: a thin front-end of the built-in scene `discussion`."""
    from .. import scenes
    from ..errors import bounded_positive, positive_int, seed64
    m = _mixture(args)   # the flags are checked here, so an error names the flag
    positive_int("particles", args.particles, minimum=8)
    positive_int("replicas", args.replicas, maximum=MAX_REPLICAS)
    seed64("seed", args.seed)
    bounded_positive("measure_time", args.measure_time, (1e-3, MAX_MEASURE_TIME))
    if args.threads is not None:
        positive_int("threads", args.threads, maximum=MAX_THREADS)
    overrides = [(f"mixture.{k}", v) for k, v in m.as_dict().items()] + [("mixture.alpha", m.alpha_12)]
    overrides += [("methods.dsmc.particles", args.particles), ("methods.dsmc.replicas", args.replicas),
                  ("methods.dsmc.seed", args.seed), ("methods.dsmc.seed_per_task", False),
                  ("methods.dsmc.measure_time", float(args.measure_time)),
                  ("methods.dsmc.threads", args.threads or 0),
                  # the scene's figure sizes its point to 0.2% and draws the closures' curves;
                  # compare runs its flags' budget and solves the closures at its one alpha
                  ("methods.dsmc.tolerance", 0.0), ("methods.theory.closures", ["sonine"]),
                  ("methods.dsmc.allow_coarse", bool(args.allow_coarse))]
    result = scenes.run_scene(scenes.load("discussion", overrides=overrides), quick=args.quick, progress=False,
                              write=False, allow_long=args.allow_long)
    (dsmc_result,) = result.dsmc_results.values()
    two = next(r for r in result.rows if r["method"] == "theory:two-temperature")
    one = next(r for r in result.rows if r["method"] == "theory:single-temperature")
    keys = ("gamma", "a_star", "T_star", "P_xx", "P_yy", "P_zz", "P_xy", "zeta_star")
    from .. import methods
    # every registered theory beyond the two first-Sonine columns, which the scene gave
    closures = {t.name: t.solve(m, "shear").values for t in methods.theories("shear")
                if t.name not in ("sonine", "single-temperature")}
    if args.json:
        emit_json({"dsmc": dsmc_result.as_dict(), "two_temperature": {k: two[k] for k in keys},
                   "single_temperature": {k: one.get(k) for k in keys},
                   "closures": {name: {k: c[k] for k in keys} for name, c in closures.items()}})
        return 0
    from ..report import compare_table
    print(compare_table(dsmc_result, two, one, closures))
    return 0


# --- granf validity --------------------------------------------------------------------

def cmd_validity(args) -> int:
    """The built-in scene validity at --tolerance and --seed (every closure
    against DSMC sized to it over the grid; granf.scenes.validity), and its summary."""
    from .. import scenes
    from ..errors import bounded_positive, seed64, writable_folder
    _empty_out(args)
    tol = bounded_positive("tolerance", args.tolerance, (1e-4, 0.05))
    seed64("seed", args.seed)
    writable_folder("--out", args.out)
    scene = scenes.load("validity", overrides=[("methods.dsmc.tolerance", tol), ("methods.dsmc.seed", args.seed)])
    result = _execute(scene, args.out, quiet=args.quiet, workers=args.workers, scheduler=args.scheduler,
                      fresh=args.fresh, allow_long=args.allow_long)
    for path in result.outputs:
        print(f"wrote {path}")
    from ..report import format_table
    from ..scenes.validity import ALPHA_MIN, OBSERVABLES, points, summary
    rows = [[c] + [f"{100 * v:.1f}%" for v in row.values()] for c, row in summary(points(result.rows)).items()]
    print(f"largest |theory/DSMC - 1| at alpha >= {ALPHA_MIN:g} over the grid (N2: of P_zz - P_yy):")
    print(format_table(["closure", *OBSERVABLES, "N2"], rows))
    return 0


# --- granf cost ------------------------------------------------------------------------

def cmd_cost(args) -> int:
    from ..accuracy import cost
    from ..accuracy.sized import OBSERVABLES
    from ..errors import seed64
    seed64("seed", args.seed)
    if args.figure:
        ext = os.path.splitext(args.figure)[1].lower().lstrip(".")
        if ext not in ("png", "pdf", "svg"):
            raise InputError(f"--figure must end in .png, .pdf or .svg, got {args.figure!r}")
        _check_writable_file("--figure", args.figure)
    typed = [f"--{k.replace('_', '-')}" for k in _MIXTURE_KEYS if getattr(args, k) is not None]
    if args.scene:
        if typed:
            raise InputError(f"{typed[0]}: the mixture comes from the scene {args.scene}; give a scene or mixture "
                             "flags, not both")
        from .. import scenes
        from ..scenes.planner import mixture_of
        sc = scenes.load(args.scene)
        p = scenes.plan(sc, quick=True)
        if sc.flow != "shear":
            raise InputError(f"{args.scene}: granf cost measures steady shear flow, the scene is {sc.flow}")
        mixture = mixture_of(p.points[0])
        default = [q for q in sc.observe.quantities if q in OBSERVABLES["shear"]] or ["P_xy", "gamma"]
    else:
        for k, v in DISCUSSION_MIXTURE.items():
            if getattr(args, k) is None:
                setattr(args, k, v)
        mixture, default = _mixture(args), ["P_xy", "gamma"]
    from .. import theory
    theory.solve(mixture)     # a mixture with no steady state is refused before the ladder runs
    obs = [o.strip() for o in args.quantities.split(",")] if args.quantities else default
    try:
        cost.budget(mixture, args.quick, args.allow_coarse)      # a budget beyond its limit, before anything runs
    except InputError as exc:
        raise (exc.prefixed(f"{args.scene}: ") if args.scene else exc) from None
    from ..errors import bounded_positive
    target = None if args.target is None else bounded_positive("target", args.target, (1e-5, 0.5))
    report = cost.measure_cost(mixture, obs, quick=args.quick, seed=args.seed, allow_coarse=args.allow_coarse,
                               target=target,
                               progress=None if args.quiet else
                               lambda m: print(f"granf cost: {m}", file=sys.stderr, flush=True))
    if args.figure:
        from ..accuracy.figure import draw
        from ..atomic import write_atomic
        from pathlib import Path
        write_atomic(Path(args.figure), draw(report, os.path.splitext(args.figure)[1].lstrip(".").lower()))
    if args.json:
        emit_json(report.as_dict())
    else:
        from ..report import cost_table
        print(cost_table(report))
    if args.figure:
        print(f"wrote {args.figure}", file=sys.stderr if args.json else sys.stdout)
    return 0


# --- granf series / granf derive ---------------------------------------------------------

def cmd_series(args) -> int:
    from .. import series
    s = series.expand(args.mass_ratio, args.concentration_ratio, args.size_ratio, args.order, exact=args.exact,
                      arithmetic=args.arithmetic, digits=args.digits, allow_long=args.allow_long)
    if args.json:
        emit_json(s.as_dict(exact=args.exact))
        return 0
    from ..report import series_table
    print(series_table(s, exact=args.exact))
    return 0


def cmd_derive(args) -> int:
    """--out DIR works from any install (the derivation ships as
    granf.derivation); --check and rewriting in place need a source checkout."""
    import time
    _empty_out(args)
    from ..derivation import codegen
    if args.out:
        from ..errors import writable_folder
        out = writable_folder("--out", args.out)
    else:
        try:
            out = codegen.source_root()
        except FileNotFoundError as exc:
            raise InputError(f"{exc}; from an installed granf, give --out DIR") from None
    if args.check:
        problems = codegen.check(out if not args.out else codegen.source_root())
        for p in problems:
            print(p, file=sys.stderr)
        print("generated files up to date" if not problems else f"{len(problems)} generated file(s) out of date")
        return 1 if problems else 0
    t0 = time.perf_counter()

    def progress(rel):
        if not args.quiet:
            print(f"deriving {rel} ({time.perf_counter() - t0:.0f} s so far)", file=sys.stderr, flush=True)

    try:
        for p in codegen.generate(out, progress=progress):
            print(f"wrote {p}", flush=True)
        if not args.out:
            print(f"wrote {codegen.write_lock(out)}", flush=True)
    except OSError as exc:
        raise InputError(f"--out {out}: cannot write ({exc.strerror})") from None
    return 0


# --- scenes: granf scenes / plan / run / figure ------------------------------------------

def _scene(args):
    from .. import scenes
    return scenes.load(args.scene, overrides=args.set or ())


def cmd_scenes(args) -> int:
    from .. import scenes
    if args.show:
        print(scenes.builtin_text(args.show), end="")
        return 0
    names = scenes.builtin_names()
    width = max(map(len, names))
    for n in names:
        print(f"{n.ljust(width)}  {scenes.describe(n)}")
    return 0


def cmd_plan(args) -> int:
    from .. import scenes
    p = scenes.plan(_scene(args), quick=args.quick, check_sample=PLAN_CHECKS)
    if args.json:
        emit_json(p.as_dict())
        return 0
    from ..report import format_table
    def effects(t):
        return ", ".join((v if k == "streaming" else k) for k, v in t.effects.items() if v) or "-"

    rows = [[t.kind, str(len(t.points)), effects(t),
             f"{t.predicted_seconds:.3g}", t.key[:70]] for t in p.tasks[:PLAN_ROWS]]
    print(f"scene {p.scene.name}: {len(p.tasks)} tasks, {len(p.points)} points, "
          f"predicted {p.predicted_seconds:.3g} s wall, {p.predicted_cpu_seconds:.3g} s CPU")
    print(format_table(["task", "points", "effects", "seconds", "computes"], rows))
    if len(p.tasks) > PLAN_ROWS:
        print(f"... and {len(p.tasks) - PLAN_ROWS} more tasks (--json lists every one)")
    if p.checked is not None:
        print(f"checked {p.checked} DSMC points, spread over the sweep (granf run checks every one)")
    return 0


PLAN_CHECKS = 1000      # DSMC points granf plan checks at most (each check solves the theory)
PLAN_ROWS = 60          # tasks granf plan lists as a table


def _execute(scene, out, *, quick=False, quiet=False, workers=None, scheduler=None, fresh=False, allow_long=False):
    """run_scene, serially or on a Dask cluster (--workers, --scheduler)."""
    from .. import scenes
    if workers is None and scheduler is None:   # as always: no Dask
        return scenes.run_scene(scene, quick=quick, out=out, progress=not quiet, fresh=fresh, allow_long=allow_long)
    from ..scenes.distributed import connect
    scenes.plan(scene, quick=quick)   # a bad scene is refused before a cluster starts
    from ..scenes.distributed import cluster_failures, cluster_lost
    try:
        with connect(workers=workers, scheduler=scheduler) as client:
            return scenes.run_scene(scene, quick=quick, out=out, progress=not quiet, client=client, fresh=fresh,
                                    allow_long=allow_long)
    except cluster_failures() as exc:
        raise cluster_lost(exc, out or scene.output.folder) from None


def cmd_run(args) -> int:
    from ..errors import writable_folder
    _empty_out(args)
    if args.out is not None:
        writable_folder("--out", args.out)
    scene = _scene(args)
    result = _execute(scene, args.out, quick=args.quick, quiet=args.quiet, workers=args.workers,
                      scheduler=args.scheduler, fresh=args.fresh, allow_long=args.allow_long)
    if args.json:
        emit_json(result.as_dict())
    for path in result.outputs:
        print(f"wrote {path}", file=sys.stderr if args.json else sys.stdout)
    return 0


def cmd_figure(args) -> int:
    """The paper's Fig. N: a thin front-end of the built-in scene figN."""
    import os
    from .. import scenes
    if not args.figure:
        raise InputError("--figure: give the figure's file (.png, .pdf or .svg)")
    ext = os.path.splitext(args.figure)[1].lower().lstrip(".")
    if ext not in ("png", "pdf", "svg"):
        raise InputError(f"--figure must end in .png, .pdf or .svg, got {args.figure!r}")
    _check_writable_file("--figure", args.figure)
    from pathlib import Path
    figure = Path(args.figure)
    beside = (figure.with_suffix(".csv"), figure.with_name(f"{figure.stem}-caption.txt"))   # its data and caption
    for path in beside:
        _check_writable_file("--figure", str(path))
    folder = os.path.dirname(os.path.abspath(args.figure))
    overrides = [f"output.figure.format={ext}"]
    scene = scenes.load(args.name, overrides=overrides)
    if not args.dsmc and args.name != "fig1":
        scene = scene.without_method("dsmc")
    result = scenes.run_scene(scene, quick=args.quick, out=folder, progress=False, write=False)
    from ..scenes.caption import of_result
    from ..scenes.figures import draw
    from ..atomic import write_atomic
    write_atomic(figure, draw(result))
    write_atomic(beside[0], result.table_csv())
    write_atomic(beside[1], of_result(result) + "\n")
    print(args.figure)
    return 0
