"""The `granf` argument parser: every subcommand and its flags."""

from __future__ import annotations

import argparse
import os
import sys

from ..vocabulary import APPROXIMATIONS, DISCUSSION_MIXTURE, FLOWS
from .commands import (cmd_validity, cmd_compare, cmd_cost, cmd_derive, cmd_dsmc, cmd_figure, cmd_plan, cmd_run,
                       cmd_scenes, cmd_series, cmd_solve, cmd_theory)

__all__ = ["build_parser", "COMMANDS"]

COMMANDS = ("theory", "solve", "validity", "dsmc", "cost", "compare", "series", "derive", "figure", "scenes", "plan",
            "run")


def _terminal_columns() -> int:
    """shutil.get_terminal_size().columns: $COLUMNS, else the terminal's, else 80."""
    try:
        columns = int(os.environ["COLUMNS"])
    except (KeyError, ValueError):
        columns = 0
    if columns > 0:
        return columns
    stdout = sys.__stdout__
    try:
        return (os.get_terminal_size(stdout.fileno()).columns or 80) if stdout is not None else 80
    except (AttributeError, ValueError, OSError):      # closed, detached or not a terminal
        return 80


class _Formatter(argparse.HelpFormatter):
    """argparse's, its width found without importing shutil: argparse makes
    a formatter for every flag it adds, and importing shutil would slow
    every command's start-up."""

    def __init__(self, prog, indent_increment=2, max_help_position=24, width=None):
        super().__init__(prog, indent_increment, max_help_position,
                         _terminal_columns() - 2 if width is None else width)


class _Parser(argparse.ArgumentParser):
    """argparse, but a usage error is one line on stderr and exit status 2, and
    no abbreviated flags: an error names the flag exactly as it was typed."""

    def __init__(self, *args, **kwargs):
        kwargs.setdefault("allow_abbrev", False)
        kwargs.setdefault("formatter_class", _Formatter)
        super().__init__(*args, **kwargs)

    def error(self, message):
        self.exit(2, f"{self.prog}: error: {message}\n")


class _Version(argparse.Action):
    """--version, its metadata read only when asked (granf.__version__)."""

    def __call__(self, parser, namespace, values, option_string=None):
        import sys

        from .. import __version__
        print(f"granf {__version__}", file=sys.stdout)
        parser.exit(0)


def _add_quantities(p, helptext: str, default=None) -> None:
    """--quantities LIST, the scenes' word (observe.quantities)."""
    p.add_argument("--quantities", metavar="LIST", default=default, help=helptext)


def _add_quick(p, what: str = "small, short DSMC runs") -> None:
    """--quick: the same meaning on every command that has it (a smoke version)."""
    p.add_argument("--quick", action="store_true", help=f"a smoke version: {what}")


_RATIOS_TITLE = ("mixture (defaults: the paper's Discussion example; ratios within [1e-6, 1e6], "
                 "the range checked against 50-digit arithmetic)")


def _add_ratio_arguments(g) -> None:
    """--mass-ratio, --concentration-ratio, --size-ratio (defaults: the Discussion mixture)."""
    d = DISCUSSION_MIXTURE
    for flag, key, metavar, what in (("--mass-ratio", "mass_ratio", "MU", "m1/m2"),
                                     ("--concentration-ratio", "concentration_ratio", "DELTA", "n1/n2"),
                                     ("--size-ratio", "size_ratio", "W", "sigma11/sigma22")):
        g.add_argument(flag, type=float, default=d[key], metavar=metavar, help=f"{what} (default {d[key]:g})")


def _add_mixture_arguments(p: argparse.ArgumentParser) -> None:
    g = p.add_argument_group(_RATIOS_TITLE)
    _add_ratio_arguments(g)
    d = DISCUSSION_MIXTURE
    g.add_argument("--alpha", type=float, default=d["alpha"], metavar="A",
                   help=f"restitution coefficient of every pair (default {d['alpha']:g})")
    for pair in ("11", "22", "12"):
        g.add_argument(f"--alpha-{pair}", type=float, default=None, metavar=f"A{pair}",
                       help=f"restitution coefficient alpha_{pair} (overrides --alpha)")


def _closure_help() -> str:
    """--closure's help: the registered theories, each with its one line."""
    from .. import methods
    names = []
    for m in methods.theories():
        alias = f" (or {', '.join(m.aliases)})" if m.aliases else ""
        names.append(f"{m.name}{alias}: {m.description}")
    return "a registered theory; " + "; ".join(names) + ". Default sonine, the paper's"


def _add_allow_long(p) -> None:
    """--allow-long: the same on every command that can start a long run (granf.limits)."""
    p.add_argument("--allow-long", action="store_true",
                   help="run even when predicted to take longer than granf runs without asking (5 min; "
                        "$GRANF_LONG_SECONDS)")


def _add_quiet(p: argparse.ArgumentParser, what: str) -> None:
    """--quiet: the same meaning on every command that has it (no progress on stderr)."""
    p.add_argument("--quiet", action="store_true", help=f"no progress on stderr ({what}); results and errors as usual")


def _add_dsmc_arguments(p: argparse.ArgumentParser, *, flow: bool = True) -> None:
    g = p.add_argument_group("simulation")
    if flow:
        g.add_argument("--flow", choices=tuple(FLOWS), default="shear")
    g.add_argument("--particles", type=int, default=10_000, metavar="N", help="N1 + N2 (default 10000)")
    g.add_argument("--replicas", type=int, default=4, metavar="R", help="independent replicas (default 4)")
    g.add_argument("--seed", type=int, default=1, metavar="S", help="64-bit seed (default 1)")
    g.add_argument("--measure-time", type=float, default=100.0, metavar="T",
                   help="reduced time nu t averaged after the transient (default 100)")
    g.add_argument("--threads", type=int, default=None, metavar="K", help="OpenMP threads (default: all cores)")
    _add_allow_long(g)
    g.add_argument("--allow-coarse", action="store_true",
                   help="run a composition N1/N2 more than 1%% off the concentration ratio (too few particles), "
                        "with a warning, instead of refusing it")


def _defaults_of(p) -> dict:
    """Every flag's default (dest -> value) of a built subparser."""
    if isinstance(p, _Unbuilt):
        return {}
    return {a.dest: a.default for a in p._actions if a.dest != "help"}


class _Unbuilt:
    """The parser of a subcommand the command line does not name: whatever is
    asked of it (flags, groups, defaults) is not built."""

    def __getattr__(self, name):
        return lambda *args, **kwargs: self


def build_parser(command: str | None = None) -> argparse.ArgumentParser:
    """The whole parser, or with `command` (one of COMMANDS) only that
    subcommand's: building the dozen subparsers would slow every command's
    start-up, and a command line names one."""
    parser = _Parser(prog="granf", description="Kinetic theory and DSMC of low-density granular mixtures.")
    parser.add_argument("--version", action=_Version, nargs=0, help="print granf's version and exit")
    sub = parser.add_subparsers(dest="command", metavar="COMMAND", parser_class=_Parser)

    def add_parser(name: str, **kwargs):
        return sub.add_parser(name, **kwargs) if command in (None, name) else _Unbuilt()

    p = add_parser("theory", help="steady shear or cooling state of the kinetic theory (Sec. III and beyond)",
                       description="Steady simple shear flow (or the homogeneous cooling state) of the mixture "
                                   "in the first-Sonine approximation or a closure beyond it.")
    _add_mixture_arguments(p)
    p.add_argument("--flow", choices=tuple(FLOWS), default="shear")
    p.add_argument("--closure", default="sonine", metavar="NAME", help=_closure_help())
    p.add_argument("--approximation", choices=APPROXIMATIONS, default=APPROXIMATIONS[0])
    p.add_argument("--a-star", type=float, default=None, metavar="X",
                   help="evaluate the pressure tensor at this reduced shear rate a* = a/nu, in [1e-100, 1e100]")
    p.add_argument("--check-precision", action="store_true",
                   help="also solve at 50 digits (mpmath) and report the relative error of every quantity")
    p.add_argument("--json", action="store_true", help="print one JSON object")
    p.set_defaults(run=cmd_theory)

    p = add_parser("solve", help="the cheapest answer that meets a tolerance: a theory, else DSMC sized to it",
                   description="Every theory with its calibrated model error (docs/validity/calibration.md); "
                               "the cheapest whose error meets --tolerance on every quantity asked at a mixture "
                               "inside its calibration, else DSMC sized to the tolerance (statistical error and "
                               "time-step bias); which methods were considered, with their predicted errors and "
                               "seconds, and why.")
    _add_mixture_arguments(p)
    p.add_argument("--flow", choices=tuple(FLOWS), default="shear")
    p.add_argument("--tolerance", type=float, default=0.01, metavar="TOL",
                   help="relative error on every quantity, in [1e-4, 0.5] (default 0.01)")
    _add_quantities(p, "comma-separated (default T_star in shear, gamma in cooling): gamma, a_star, T_star, "
                       "P_xx, P_yy, P_zz, P_xy, N2 (P_zz* - P_yy*), zeta_star")
    p.add_argument("--seed", type=int, default=1, metavar="S", help="64-bit seed of a DSMC run (default 1)")
    p.add_argument("--threads", type=int, default=None, metavar="K", help="OpenMP threads of a DSMC run")
    _add_allow_long(p)
    p.add_argument("--json", action="store_true", help="print one JSON object")
    _add_quiet(p, "a DSMC run's announcement")
    p.set_defaults(run=cmd_solve)

    p = add_parser("validity", help="every closure against DSMC over a grid of mixtures",
                       description="The validity map, the built-in scene validity (granf scenes --show "
                                   "validity): DSMC sized to a tolerance on gamma, T*, P_xy*, P_yy*, P_zz* at "
                                   "every grid point, each closure's relative error beside it (docs/validity/ "
                                   "holds the committed run).")
    p.add_argument("--tolerance", type=float, default=0.002, metavar="TOL",
                   help="relative standard error of every observable, in [1e-4, 0.05] (default 0.002)")
    p.add_argument("--seed", type=int, default=1, metavar="S",
                   help="the scene's seed; each point's streams derive from it (default 1)")
    _add_allow_long(p)
    p.add_argument("--out", default="docs/validity", metavar="DIR", help="folder (default docs/validity)")
    p.add_argument("--workers", type=int, default=None, metavar="N", help="a local Dask cluster of N workers")
    p.add_argument("--scheduler", default=None, metavar="ADDRESS", help="a running Dask scheduler")
    p.add_argument("--quiet", action="store_true", help="no progress on stderr")
    p.add_argument("--fresh", action="store_true", help="ignore the cached DSMC results under --out")
    p.set_defaults(run=cmd_validity)

    p = add_parser("dsmc", help="Direct Simulation Monte Carlo (Sec. IV)",
                       description="DSMC of the mixture in simple shear flow or homogeneous cooling, "
                                   "with standard errors.")
    _add_mixture_arguments(p)
    _add_dsmc_arguments(p)
    p.add_argument("--json", action="store_true", help="print one JSON object")
    p.add_argument("--time-series", action="store_true", help="include T*(t), gamma(t), P*(t) in --json")
    p.add_argument("--checkpoint", metavar="FILE",
                   help="write the whole state to FILE (atomically) every --checkpoint-every seconds and on Ctrl-C "
                        "(a run that ends sooner writes none: its result is printed)")
    p.add_argument("--checkpoint-every", type=float, default=5.0, metavar="S",
                   help="seconds of wall time between checkpoints (default 5)")
    p.add_argument("--resume", metavar="FILE",
                   help="continue the run saved in FILE to exactly the uninterrupted result (its mixture and "
                        "settings come from the file; giving them beside --resume is refused)")
    p.add_argument("--collision-step", type=float, default=None, metavar="F",
                   help="dt as a fraction of the fastest pair's mean free time, in (0, 1) (default 0.01; "
                        "its bias is first order: granf cost measures it)")
    g = p.add_argument_group("sized to a tolerance")
    g.add_argument("--tolerance", type=float, default=None, metavar="TOL",
                   help="relative standard error to reach on every --quantities, in [1e-5, 0.5]: a short pilot "
                        "predicts the particles, replicas and averaging time (printed on stderr), then the run "
                        "reports the achieved error (overrides --particles, --replicas, --measure-time)")
    _add_quantities(g, "comma-separated, for --tolerance (default P_xy; shear: P_xy, P_xx, P_yy, P_zz, gamma, "
                       "T_star, a_star, zeta_star; cooling: gamma, zeta_star)")
    _add_quick(p, "600 particles, one replica, 8 reduced times")
    _add_quiet(p, "the --tolerance prediction")
    # what --resume must not be given beside: the flags whose values differ from these
    p.set_defaults(run=cmd_dsmc, flag_defaults=_defaults_of(p))

    p = add_parser("cost", help="what accuracy costs in time: error against seconds for every method",
                       description="For one mixture (or a scene's first point): DSMC statistical error over a "
                                   "ladder of budgets with its fit, the time-step and finite-N biases, the "
                                   "transient, the series and Pade against the exact first-Sonine solution, and "
                                   "the first-Sonine model error against DSMC; --quick for a short ladder.")
    p.add_argument("scene", nargs="?", metavar="SCENE", help="take the mixture and observables from this scene")
    _add_mixture_arguments(p)
    # None: not typed (a scene's mixture may not be mixed with flags; cmd_cost fills the defaults)
    p.set_defaults(mass_ratio=None, concentration_ratio=None, size_ratio=None, alpha=None)
    _add_quantities(p, "comma-separated (default P_xy,gamma; or the scene's quantities)")
    p.add_argument("--figure", metavar="FILE", help="write the log-log figure of error against seconds (.png, .pdf, .svg)")
    p.add_argument("--target", type=float, default=None, metavar="ERR",
                   help="a relative standard error in [1e-5, 0.5]: print the run (N, R, T, step) that reaches it "
                        "and its predicted seconds")
    _add_quick(p, "a short ladder")
    p.add_argument("--seed", type=int, default=1, metavar="S", help="64-bit seed (default 1)")
    p.add_argument("--allow-coarse", action="store_true",
                   help="a scarce species at the usual particle counts, its composition coarse (else the ladder "
                        "is scaled up to meet it, and refused beyond 10x its usual length)")
    p.add_argument("--json", action="store_true", help="print one JSON object")
    _add_quiet(p, "the ladder's progress lines")
    _add_allow_long(p)
    p.set_defaults(run=cmd_cost)

    p = add_parser("compare", help="DSMC beside the two- and single-temperature theories (the main job)",
                       description="The paper's Discussion comparison: DSMC with error bars beside the "
                                   "two-temperature and single-temperature (same a*) first-Sonine theories.")
    _add_mixture_arguments(p)
    _add_dsmc_arguments(p, flow=False)
    _add_quick(p, "600 particles, one replica, 8 reduced times")
    p.add_argument("--json", action="store_true", help="print one JSON object")
    p.set_defaults(run=cmd_compare)

    p = add_parser("series", help="low-dissipation series to any order (Appendix C)",
                       description="Coefficients of the steady shear state in powers of a* = a/nu near the "
                                   "elastic limit, common alpha, computed exactly (decimal inputs are read as "
                                   "the rationals they spell).")
    _add_ratio_arguments(p.add_argument_group(_RATIOS_TITLE))
    p.add_argument("--order", type=int, default=4, metavar="K", help="orders k = 0..K (default 4, at most 12)")
    p.add_argument("--arithmetic", choices=("auto", "exact", "float"), default="auto",
                   help="exact (number field), float (--digits digits, correct digits measured) or auto: "
                        "exact while cheap (order <= 4, short ratios), float otherwise (default)")
    p.add_argument("--digits", type=int, default=50, metavar="D", help="digits of the float arithmetic (default 50)")
    p.add_argument("--exact", action="store_true", help="also print the exact coefficients (exact arithmetic)")
    p.add_argument("--json", action="store_true", help="print one JSON object")
    _add_allow_long(p)
    p.set_defaults(run=cmd_series)

    p = add_parser("derive", help="regenerate everything SymPy produces (code, appendix formulas)",
                       description="Rerun the derivations in theory/ and rewrite the generated code and "
                                   "docs/formulas/; --check only reports stale files.")
    p.add_argument("--check", action="store_true", help="exit 1 when a committed generated file is out of date")
    p.add_argument("--out", metavar="DIR", help="write under DIR instead of the source tree")
    _add_quiet(p, "the per-file progress")
    p.set_defaults(run=cmd_derive)

    p = add_parser("figure", help="draw one of the paper's figures (fig1 ... fig7; the built-in scenes)",
                       description="The paper's Figs. 1-7 (the built-in scenes fig1-fig7): first-Sonine curves, "
                                   "DSMC symbols with --dsmc (fig1 is DSMC only). The data go next to FILE "
                                   "as CSV, the caption (from the data drawn) as FILE-caption.txt.")
    p.add_argument("name", choices=("fig1", "fig2", "fig3", "fig4", "fig5", "fig6", "fig7"))
    p.add_argument("--figure", metavar="FILE", help="the figure's file (.png, .pdf or .svg), as for granf cost")
    p.add_argument("--dsmc", action="store_true", help="add the scene's DSMC points")
    _add_quick(p)
    p.set_defaults(run=cmd_figure)

    p = add_parser("scenes", help="list the built-in scenes (the paper's figures and its Discussion)",
                       description="List the built-in scenes with a one-line description; --show NAME prints "
                                   "one as TOML, to copy and edit.")
    p.add_argument("--show", metavar="NAME", help="print this built-in scene's TOML")
    p.set_defaults(run=cmd_scenes)

    for name, helptext in (("plan", "print what a scene would run, with its predicted cost"),
                           ("run", "run a scene: tables (CSV, JSON) and its figure")):
        p = add_parser(name, help=helptext, description=helptext[0].upper() + helptext[1:] +
                           ". SCENE is a built-in scene's name (granf scenes) or a TOML file.")
        p.add_argument("scene", metavar="SCENE")
        p.add_argument("--set", action="append", metavar="KEY=VALUE",
                       help="override a scene key (e.g. methods.dsmc.particles=2000); repeatable")
        _add_quick(p)
        p.add_argument("--json", action="store_true", help="print one JSON object")
        if name == "run":
            _add_allow_long(p)
            p.add_argument("--out", metavar="DIR", help="output folder (default: the scene's output.folder)")
            _add_quiet(p, "the progress bars")
            p.add_argument("--fresh", action="store_true",
                           help="recompute every DSMC task instead of reusing the results cached in DIR/.granf-cache")
            g = p.add_argument_group("on Dask distributed (pip install 'granf[distributed]')")
            g.add_argument("--workers", type=int, metavar="N",
                           help="run the DSMC tasks on a local cluster of N worker processes")
            g.add_argument("--scheduler", metavar="ADDRESS", nargs="?", const="",
                           help="submit to a running Dask scheduler, tcp://HOST:PORT "
                                "(without ADDRESS: $DASK_SCHEDULER_ADDRESS)")
            p.set_defaults(run=cmd_run)
        else:
            p.set_defaults(run=cmd_plan)
    return parser
