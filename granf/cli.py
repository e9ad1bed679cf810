"""The `granf` command line. Subcommands import what they need lazily, so
`granf --version` never loads SciPy, SymPy or matplotlib."""

from __future__ import annotations

import argparse
import json
import math
import os
import re
import sys

from . import __version__
from .errors import ClusterLost, InputError

__all__ = ["main", "build_parser"]

# Library parameter names -> the flags a CLI user typed.
_FLAG_NAMES = {
    "mass_ratio": "--mass-ratio", "concentration_ratio": "--concentration-ratio",
    "size_ratio": "--size-ratio", "alpha_11": "--alpha-11", "alpha_22": "--alpha-22",
    "alpha_12": "--alpha-12", "alpha": "--alpha", "a_star": "--a-star", "particles": "--particles",
    "replicas": "--replicas", "seed": "--seed", "order": "--order", "threads": "--threads",
    "digits": "--digits", "arithmetic": "--arithmetic", "measure_time": "--measure-time",
    "allow a coarse composition": "--allow-coarse", "checkpoint_every": "--checkpoint-every",
    "figure": "NAME", "output": "--out", "tolerance": "--tolerance", "collision_step": "--collision-step",
    "observables": "--observables",
}
# a library name not already part of a flag ("--figure" stays itself)
_FLAG_RE = re.compile(r"(?<![-\w])(" + "|".join(sorted(_FLAG_NAMES, key=len, reverse=True)) + r")\b")


class _Parser(argparse.ArgumentParser):
    """argparse, but a usage error is one line on stderr and exit status 2, and
    no abbreviated flags: an error names the flag exactly as it was typed."""

    def __init__(self, *args, **kwargs):
        kwargs.setdefault("allow_abbrev", False)
        super().__init__(*args, **kwargs)

    def error(self, message):
        self.exit(2, f"{self.prog}: error: {message}\n")


def _add_mixture_arguments(p: argparse.ArgumentParser) -> None:
    g = p.add_argument_group("mixture (defaults: the paper's Discussion example; ratios within [1e-6, 1e6], "
                             "the range checked against 50-digit arithmetic)")
    g.add_argument("--mass-ratio", type=float, default=10.0, metavar="MU", help="m1/m2 (default 10)")
    g.add_argument("--concentration-ratio", type=float, default=1.0, metavar="DELTA", help="n1/n2 (default 1)")
    g.add_argument("--size-ratio", type=float, default=1.0, metavar="W", help="sigma11/sigma22 (default 1)")
    g.add_argument("--alpha", type=float, default=0.75, metavar="A",
                   help="restitution coefficient of every pair (default 0.75)")
    for pair in ("11", "22", "12"):
        g.add_argument(f"--alpha-{pair}", type=float, default=None, metavar=f"A{pair}",
                       help=f"restitution coefficient alpha_{pair} (overrides --alpha)")


def _mixture(args):
    from .mixture import Mixture
    from .errors import restitution
    a = restitution("alpha", args.alpha)
    return Mixture(args.mass_ratio, args.concentration_ratio, args.size_ratio,
                   a if args.alpha_11 is None else args.alpha_11,
                   a if args.alpha_22 is None else args.alpha_22,
                   a if args.alpha_12 is None else args.alpha_12)


def _json_default(x):
    if isinstance(x, float) and not math.isfinite(x):
        return str(x)
    raise TypeError(type(x))


def emit_json(obj) -> None:
    print(json.dumps(obj, indent=2, default=_json_default, allow_nan=False))


# --- granf theory -------------------------------------------------------------------

def _cmd_theory(args) -> int:
    from . import theory
    state = theory.solve(_mixture(args), approximation=args.approximation, a_star=args.a_star)
    precision = None
    if args.check_precision:
        if state.approximation != "two-temperature" or state.prescribed_a_star:
            raise InputError("--check-precision checks the two-temperature steady state (no --a-star, "
                             "no --approximation single-temperature)")
        from . import reference
        precision = reference.relative_errors(state)
    if args.json:
        out = state.as_dict()
        if precision is not None:
            out["relative_error"] = precision
            out["reference_digits"] = 50
        emit_json(out)
        return 0
    from .report import theory_table, precision_table
    print(theory_table(state))
    if precision is not None:
        print(precision_table(precision))
    return 0


# --- granf dsmc ---------------------------------------------------------------------

MAX_MEASURE_TIME = 1e5   # reduced times; a run to it takes hours here


def _dsmc_run(args):
    from . import dsmc
    from .errors import bounded_positive, fraction, positive_int, seed64
    every = bounded_positive("checkpoint_every", getattr(args, "checkpoint_every", 5.0), (1e-3, 1e6))
    if getattr(args, "resume", None):
        return dsmc.resume(args.resume, checkpoint=args.checkpoint, checkpoint_every=every)
    if getattr(args, "checkpoint", None):
        _check_writable_file("--checkpoint", args.checkpoint)
    mixture = _mixture(args)
    step = None if args.collision_step is None else fraction("collision_step", args.collision_step)
    if getattr(args, "tolerance", None) is not None:
        from .accuracy import run_to_tolerance
        if args.checkpoint or args.time_series:
            raise InputError("--tolerance sizes its own runs: not with --checkpoint or --time-series")
        obs = [o.strip() for o in ("P_xy" if args.observables is None else args.observables).split(",")
               if o.strip()]
        seed64("seed", args.seed)
        if args.threads is not None:
            positive_int("threads", args.threads, maximum=1024)

        def announce(budget):   # before the long run, on stderr: --json stays clean
            print(f"granf dsmc: tolerance {args.tolerance:g}: {budget.line()}", file=sys.stderr, flush=True)

        return run_to_tolerance(mixture, args.tolerance, obs, flow=args.flow, seed=args.seed,
                                collision_step=step, threads=args.threads, on_prediction=announce,
                                allow_coarse=args.allow_coarse)
    if args.observables is not None:
        raise InputError("--observables: only with --tolerance (which sizes the run for them)")
    measure_time = bounded_positive("measure_time", args.measure_time, (1e-3, MAX_MEASURE_TIME))
    return dsmc.run(mixture, flow=args.flow, particles=args.particles, replicas=args.replicas,
                    seed=args.seed, measure_time=measure_time, threads=args.threads,
                    max_time=max(5000.0, 3 * measure_time), time_series=getattr(args, "time_series", False),
                    allow_coarse=args.allow_coarse, checkpoint=getattr(args, "checkpoint", None),
                    checkpoint_every=every, **({} if step is None else {"collision_step": step}))


def _check_writable_file(flag: str, path: str) -> None:
    """A file we may write atomically: its folder exists and is writable, and
    it is not a folder itself."""
    folder = os.path.dirname(os.path.abspath(path))
    if os.path.isdir(path):
        raise InputError(f"{flag} {path}: is a folder")
    if not os.path.isdir(folder):
        raise InputError(f"{flag} {path}: folder {folder} does not exist")
    if not os.access(folder, os.W_OK | os.X_OK):
        raise InputError(f"{flag} {path}: folder {folder} is not writable")


def _cmd_dsmc(args) -> int:
    result = _dsmc_run(args)
    if args.json:
        emit_json(result.as_dict())
        return 0
    from .report import dsmc_table
    print(dsmc_table(result))
    return 0


def _add_dsmc_arguments(p: argparse.ArgumentParser, *, flow: bool = True) -> None:
    g = p.add_argument_group("simulation")
    if flow:
        g.add_argument("--flow", choices=("shear", "cooling"), default="shear")
    g.add_argument("--particles", type=int, default=10_000, metavar="N", help="N1 + N2 (default 10000)")
    g.add_argument("--replicas", type=int, default=4, metavar="R", help="independent replicas (default 4)")
    g.add_argument("--seed", type=int, default=1, metavar="S", help="64-bit seed (default 1)")
    g.add_argument("--measure-time", type=float, default=100.0, metavar="T",
                   help="reduced time nu t averaged after the transient (default 100)")
    g.add_argument("--threads", type=int, default=None, metavar="K", help="OpenMP threads (default: all cores)")
    g.add_argument("--allow-coarse", action="store_true",
                   help="run a composition N1/N2 more than 1%% off the concentration ratio (too few particles), "
                        "with a warning, instead of refusing it")


# --- granf compare (the main job) ---------------------------------------------------

def _cmd_compare(args) -> int:
    """The paper's Discussion: a thin front-end of the built-in scene `discussion`."""
    from . import scenes
    from .errors import bounded_positive, positive_int, seed64
    m = _mixture(args)   # the flags are checked here, so an error names the flag
    positive_int("particles", args.particles, minimum=8)
    positive_int("replicas", args.replicas, maximum=1024)
    seed64("seed", args.seed)
    bounded_positive("measure_time", args.measure_time, (1e-3, MAX_MEASURE_TIME))
    if args.threads is not None:
        positive_int("threads", args.threads, maximum=1024)
    overrides = [(f"mixture.{k}", v) for k, v in m.as_dict().items()] + [("mixture.alpha", m.alpha_12)]
    overrides += [("methods.dsmc.particles", args.particles), ("methods.dsmc.replicas", args.replicas),
                  ("methods.dsmc.seed", args.seed), ("methods.dsmc.measure_time", float(args.measure_time)),
                  ("methods.dsmc.threads", args.threads or 0)]
    result = scenes.run_scene(scenes.load("discussion", overrides=overrides), progress=False, write=False)
    (dsmc_result,) = result.dsmc_results.values()
    two = next(r for r in result.rows if r["method"] == "theory:two-temperature")
    one = next(r for r in result.rows if r["method"] == "theory:single-temperature")
    keys = ("gamma", "a_star", "T_star", "P_xx", "P_yy", "P_zz", "P_xy", "zeta_star")
    if args.json:
        emit_json({"dsmc": dsmc_result.as_dict(), "two_temperature": {k: two[k] for k in keys},
                   "single_temperature": {k: one[k] for k in keys}})
        return 0
    from .report import compare_table
    print(compare_table(dsmc_result, two, one))
    return 0


# --- granf cost ------------------------------------------------------------------------

def _cmd_cost(args) -> int:
    from .accuracy import cost
    from .accuracy.sized import OBSERVABLES
    from .errors import seed64
    seed64("seed", args.seed)
    if args.figure:
        ext = os.path.splitext(args.figure)[1].lower().lstrip(".")
        if ext not in ("png", "pdf", "svg"):
            raise InputError(f"--figure must end in .png, .pdf or .svg, got {args.figure!r}")
        _check_writable_file("--figure", args.figure)
    if args.scene:
        from . import scenes
        from .scenes.planner import mixture_of
        sc = scenes.load(args.scene)
        p = scenes.plan(sc, quick=True)
        if sc.flow != "shear":
            raise InputError(f"{args.scene}: granf cost measures steady shear flow, the scene is {sc.flow}")
        mixture = mixture_of(p.points[0])
        default = [q for q in sc.data["observe"]["quantities"] if q in OBSERVABLES["shear"]] or ["P_xy", "gamma"]
    else:
        mixture, default = _mixture(args), ["P_xy", "gamma"]
    obs = [o.strip() for o in args.observables.split(",")] if args.observables else default
    report = cost.measure_cost(mixture, obs, quick=args.quick, seed=args.seed,
                               progress=lambda m: print(f"granf cost: {m}", file=sys.stderr, flush=True))
    if args.figure:
        from .accuracy.figure import draw
        from .scenes.run import write_atomic
        from pathlib import Path
        write_atomic(Path(args.figure), draw(report, os.path.splitext(args.figure)[1].lstrip(".").lower()))
    if args.json:
        from .scenes.run import json_ready
        emit_json(json_ready(report.as_dict()))
    else:
        from .report import cost_table
        print(cost_table(report))
    if args.figure:
        print(f"wrote {args.figure}", file=sys.stderr if args.json else sys.stdout)
    return 0


# --- granf series / granf derive ---------------------------------------------------------

def _cmd_series(args) -> int:
    from . import series
    s = series.expand(args.mass_ratio, args.concentration_ratio, args.size_ratio, args.order, exact=args.exact,
                      arithmetic=args.arithmetic, digits=args.digits)
    if args.json:
        emit_json(s.as_dict(exact=args.exact))
        return 0
    from .report import series_table
    print(series_table(s, exact=args.exact))
    return 0


def _cmd_derive(args) -> int:
    """--out DIR works from any install (the derivation ships as
    granf.derivation); --check and rewriting in place need a source checkout."""
    import time
    from .derivation import codegen
    if args.out:
        from .errors import writable_folder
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
        print(f"deriving {rel} ({time.perf_counter() - t0:.0f} s so far)", file=sys.stderr, flush=True)

    try:
        for p in codegen.generate(out, progress=progress):
            print(f"wrote {p}", flush=True)
    except OSError as exc:
        raise InputError(f"--out {out}: cannot write ({exc.strerror})") from None
    return 0


# --- scenes: granf scenes / plan / run / figure ------------------------------------------

def _scene(args):
    from . import scenes
    return scenes.load(args.scene, overrides=args.set or ())


def _cmd_scenes(args) -> int:
    from . import scenes
    if args.show:
        print(scenes.builtin_text(args.show), end="")
        return 0
    names = scenes.builtin_names()
    width = max(map(len, names))
    for n in names:
        print(f"{n.ljust(width)}  {scenes.describe(n)}")
    return 0


def _cmd_plan(args) -> int:
    from . import scenes
    p = scenes.plan(_scene(args), quick=args.quick)
    if args.json:
        emit_json(p.as_dict())
        return 0
    from .report import format_table
    def effects(t):
        return ", ".join((v if k == "streaming" else k) for k, v in t.effects.items() if v) or "-"

    rows = [[t.kind, str(len(t.points)), effects(t),
             f"{t.predicted_seconds:.3g}", t.key[:70]] for t in p.tasks]
    print(f"scene {p.scene.name}: {len(p.tasks)} tasks, {len(p.points)} points, "
          f"predicted {p.predicted_seconds:.3g} s")
    print(format_table(["task", "points", "effects", "seconds", "computes"], rows))
    return 0


def _cmd_run(args) -> int:
    from . import scenes
    scene = _scene(args)
    if args.workers is None and args.scheduler is None:   # as always: no Dask
        result = scenes.run_scene(scene, quick=args.quick, out=args.out, progress=not args.quiet, fresh=args.fresh)
    else:
        from .scenes.distributed import connect
        scenes.plan(scene, quick=args.quick)   # a bad scene is refused before a cluster starts
        from .scenes.distributed import cluster_failures, cluster_lost
        try:
            with connect(workers=args.workers, scheduler=args.scheduler) as client:
                result = scenes.run_scene(scene, quick=args.quick, out=args.out, progress=not args.quiet,
                                          client=client, fresh=args.fresh)
        except cluster_failures() as exc:
            raise cluster_lost(exc, args.out or scene.data["output"]["folder"]) from None
    if args.json:
        from .scenes.run import json_ready
        emit_json(json_ready(result.as_dict()))
    for path in result.outputs:
        print(f"wrote {path}", file=sys.stderr if args.json else sys.stdout)
    return 0


def _cmd_figure(args) -> int:
    """The paper's Fig. N: a thin front-end of the built-in scene figN."""
    import os
    from . import scenes
    ext = os.path.splitext(args.out)[1].lower().lstrip(".")
    if ext not in ("png", "pdf", "svg"):
        raise InputError(f"--out must end in .png, .pdf or .svg, got {args.out!r}")
    _check_writable_file("--out", args.out)
    folder = os.path.dirname(os.path.abspath(args.out))
    overrides = [f"output.figure.format={ext}"]
    scene = scenes.load(args.name, overrides=overrides)
    if not args.dsmc and args.name != "fig1":
        del scene.data["methods"]["dsmc"]
    result = scenes.run_scene(scene, quick=args.quick, out=folder, progress=False, write=False)
    from .scenes.figures import draw
    from .scenes.run import write_atomic
    from pathlib import Path
    write_atomic(Path(args.out), draw(result))
    write_atomic(Path(args.out).with_suffix(".csv"), result.table_csv())
    print(args.out)
    return 0


def build_parser() -> argparse.ArgumentParser:
    parser = _Parser(prog="granf", description="Kinetic theory and DSMC of low-density granular mixtures.")
    parser.add_argument("--version", action="version", version=f"granf {__version__}")
    sub = parser.add_subparsers(dest="command", metavar="COMMAND", parser_class=_Parser)

    p = sub.add_parser("theory", help="first-Sonine steady shear state (Sec. III)",
                       description="Steady simple shear flow of the mixture in the first-Sonine approximation.")
    _add_mixture_arguments(p)
    p.add_argument("--approximation", choices=("two-temperature", "single-temperature"), default="two-temperature")
    p.add_argument("--a-star", type=float, default=None, metavar="X",
                   help="evaluate the pressure tensor at this reduced shear rate a* = a/nu, in [1e-100, 1e100]")
    p.add_argument("--check-precision", action="store_true",
                   help="also solve at 50 digits (mpmath) and report the relative error of every quantity")
    p.add_argument("--json", action="store_true", help="print one JSON object")
    p.set_defaults(run=_cmd_theory)

    p = sub.add_parser("dsmc", help="Direct Simulation Monte Carlo (Sec. IV)",
                       description="DSMC of the mixture in simple shear flow or homogeneous cooling, "
                                   "with standard errors.")
    _add_mixture_arguments(p)
    _add_dsmc_arguments(p)
    p.add_argument("--json", action="store_true", help="print one JSON object")
    p.add_argument("--time-series", action="store_true", help="include T*(t), gamma(t), P*(t) in --json")
    p.add_argument("--checkpoint", metavar="FILE",
                   help="write the whole state to FILE (atomically) every --checkpoint-every seconds and on Ctrl-C")
    p.add_argument("--checkpoint-every", type=float, default=5.0, metavar="S",
                   help="seconds of wall time between checkpoints (default 5)")
    p.add_argument("--resume", metavar="FILE",
                   help="continue the run saved in FILE (its settings come from the file; the mixture and "
                        "simulation flags are ignored) to exactly the uninterrupted result")
    p.add_argument("--collision-step", type=float, default=None, metavar="F",
                   help="dt as a fraction of the fastest pair's mean free time, in (0, 1) (default 0.01; "
                        "its bias is first order: granf cost measures it)")
    g = p.add_argument_group("sized to a tolerance")
    g.add_argument("--tolerance", type=float, default=None, metavar="TOL",
                   help="relative standard error to reach on every --observables, in [1e-5, 0.5]: a short pilot "
                        "predicts the particles, replicas and averaging time (printed on stderr), then the run "
                        "reports the achieved error (overrides --particles, --replicas, --measure-time)")
    g.add_argument("--observables", metavar="LIST",
                   help="comma-separated, for --tolerance (default P_xy; shear: P_xy, P_xx, P_yy, P_zz, gamma, "
                        "T_star, a_star, zeta_star; cooling: gamma, zeta_star)")
    p.set_defaults(run=_cmd_dsmc)

    p = sub.add_parser("cost", help="what accuracy costs in time: error against seconds for every method",
                       description="For one mixture (or a scene's first point): DSMC statistical error over a "
                                   "ladder of budgets with its fit, the time-step and finite-N biases, the "
                                   "transient, the series and Pade against the exact first-Sonine solution, and "
                                   "the first-Sonine model error against DSMC. Default ladder a few minutes, "
                                   "--quick about 10 s.")
    p.add_argument("scene", nargs="?", metavar="SCENE", help="take the mixture and observables from this scene")
    _add_mixture_arguments(p)
    p.add_argument("--observables", metavar="LIST", default=None,
                   help="comma-separated (default P_xy,gamma; or the scene's quantities)")
    p.add_argument("--figure", metavar="FILE", help="write the log-log figure of error against seconds (.png, .pdf, .svg)")
    p.add_argument("--quick", action="store_true", help="a short ladder (about 10 s here)")
    p.add_argument("--seed", type=int, default=1, metavar="S", help="64-bit seed (default 1)")
    p.add_argument("--json", action="store_true", help="print one JSON object")
    p.set_defaults(run=_cmd_cost)

    p = sub.add_parser("compare", help="DSMC beside the two- and single-temperature theories (the main job)",
                       description="The paper's Discussion comparison: DSMC with error bars beside the "
                                   "two-temperature and single-temperature (same a*) first-Sonine theories.")
    _add_mixture_arguments(p)
    _add_dsmc_arguments(p, flow=False)
    p.add_argument("--json", action="store_true", help="print one JSON object")
    p.set_defaults(run=_cmd_compare)

    p = sub.add_parser("series", help="low-dissipation series to any order (Appendix C)",
                       description="Coefficients of the steady shear state in powers of a* = a/nu near the "
                                   "elastic limit, common alpha, computed exactly (decimal inputs are read as "
                                   "the rationals they spell).")
    p.add_argument("--mass-ratio", type=float, default=10.0, metavar="MU", help="m1/m2 in [1e-6, 1e6] (default 10)")
    p.add_argument("--concentration-ratio", type=float, default=1.0, metavar="DELTA",
                   help="n1/n2 in [1e-6, 1e6] (default 1)")
    p.add_argument("--size-ratio", type=float, default=1.0, metavar="W",
                   help="sigma11/sigma22 in [1e-6, 1e6] (default 1)")
    p.add_argument("--order", type=int, default=4, metavar="K", help="orders k = 0..K (default 4, at most 12)")
    p.add_argument("--arithmetic", choices=("auto", "exact", "float"), default="auto",
                   help="exact (number field), float (--digits digits, correct digits measured) or auto: "
                        "exact while cheap (order <= 4, short ratios), float otherwise (default)")
    p.add_argument("--digits", type=int, default=50, metavar="D", help="digits of the float arithmetic (default 50)")
    p.add_argument("--exact", action="store_true", help="also print the exact coefficients (exact arithmetic)")
    p.add_argument("--json", action="store_true", help="print one JSON object")
    p.set_defaults(run=_cmd_series)

    p = sub.add_parser("derive", help="regenerate everything SymPy produces (code, appendix formulas)",
                       description="Rerun the derivations in theory/ and rewrite the generated code and "
                                   "docs/formulas/; --check only reports stale files.")
    p.add_argument("--check", action="store_true", help="exit 1 when a committed generated file is out of date")
    p.add_argument("--out", metavar="DIR", help="write under DIR instead of the source tree")
    p.set_defaults(run=_cmd_derive)

    p = sub.add_parser("figure", help="draw one of the paper's figures (fig1 ... fig7; the built-in scenes)",
                       description="The paper's Figs. 1-7 (the built-in scenes fig1-fig7): first-Sonine curves, "
                                   "DSMC symbols with --dsmc (fig1 is DSMC only). The data go next to FILE as CSV.")
    p.add_argument("name", choices=("fig1", "fig2", "fig3", "fig4", "fig5", "fig6", "fig7"))
    p.add_argument("--out", required=True, metavar="FILE", help="output file (.png, .pdf or .svg)")
    p.add_argument("--dsmc", action="store_true", help="add the scene's DSMC points")
    p.add_argument("--quick", action="store_true", help="a smoke version: small, short DSMC runs")
    p.set_defaults(run=_cmd_figure)

    p = sub.add_parser("scenes", help="list the built-in scenes (the paper's figures and its Discussion)",
                       description="List the built-in scenes with a one-line description; --show NAME prints "
                                   "one as TOML, to copy and edit.")
    p.add_argument("--show", metavar="NAME", help="print this built-in scene's TOML")
    p.set_defaults(run=_cmd_scenes)

    for name, helptext in (("plan", "print what a scene would run, with its predicted cost"),
                           ("run", "run a scene: tables (CSV, JSON) and its figure")):
        p = sub.add_parser(name, help=helptext, description=helptext[0].upper() + helptext[1:] +
                           ". SCENE is a built-in scene's name (granf scenes) or a TOML file.")
        p.add_argument("scene", metavar="SCENE")
        p.add_argument("--set", action="append", metavar="KEY=VALUE",
                       help="override a scene key (e.g. methods.dsmc.particles=2000); repeatable")
        p.add_argument("--quick", action="store_true", help="a smoke version: small, short DSMC runs")
        p.add_argument("--json", action="store_true", help="print one JSON object")
        if name == "run":
            p.add_argument("--out", metavar="DIR", help="output folder (default: the scene's output.folder)")
            p.add_argument("--quiet", action="store_true", help="no progress bars")
            p.add_argument("--fresh", action="store_true",
                           help="recompute every DSMC task instead of reusing the results cached in DIR/.granf-cache")
            g = p.add_argument_group("on Dask distributed (pip install 'granf[distributed]')")
            g.add_argument("--workers", type=int, metavar="N",
                           help="run the DSMC tasks on a local cluster of N worker processes")
            g.add_argument("--scheduler", metavar="ADDRESS", nargs="?", const="",
                           help="submit to a running Dask scheduler, tcp://HOST:PORT "
                                "(without ADDRESS: $DASK_SCHEDULER_ADDRESS)")
            p.set_defaults(run=_cmd_run)
        else:
            p.set_defaults(run=_cmd_plan)
    return parser


_NEGATIVE_WORD = re.compile(r"-(inf|infinity|nan)", re.IGNORECASE)


def _join_negative_words(argv: list[str]) -> list[str]:
    """argparse takes "-inf" after a flag for another flag ("expected one
    argument"); glue it to its flag so the value reaches the checks, which
    then name the flag (e.g. "--mass-ratio must be finite")."""
    out: list[str] = []
    for token in argv:
        if out and out[-1].startswith("--") and "=" not in out[-1] and _NEGATIVE_WORD.fullmatch(token):
            out[-1] = f"{out[-1]}={token}"
        else:
            out.append(token)
    return out


def _one_line_warnings(command: str):
    """granf's own warnings as one line on stderr, named after the command."""
    import warnings

    def show(message, category, filename, lineno, file=None, line=None):
        print(f"granf {command}: warning: {message}", file=sys.stderr)

    warnings.showwarning = show


def main(argv: list[str] | None = None) -> int:
    parser = build_parser()
    args = parser.parse_args(_join_negative_words(sys.argv[1:] if argv is None else list(argv)))
    if args.command is None:
        parser.print_help()
        return 0
    _one_line_warnings(args.command)
    try:
        return args.run(args)
    except ClusterLost as exc:
        print(f"granf {args.command}: error: {exc}", file=sys.stderr)
        return 1
    except InputError as exc:
        from_scene = type(exc).__name__ == "SceneError" or args.command in ("run", "plan")
        message = str(exc) if from_scene else _FLAG_RE.sub(lambda m: _FLAG_NAMES[m.group(1)], str(exc))
        print(f"granf {args.command}: error: {message}", file=sys.stderr)
        return 2
    except BrokenPipeError:
        # The reader (e.g. `head`) closed the pipe: stop quietly, and keep the
        # interpreter's final flush of stdout from raising again.
        import os
        os.dup2(os.open(os.devnull, os.O_WRONLY), sys.stdout.fileno())
        return 141
    except KeyboardInterrupt as exc:
        detail = f"; {exc}" if str(exc) else ""
        print(f"granf {args.command}: interrupted{detail}", file=sys.stderr)
        return 130
