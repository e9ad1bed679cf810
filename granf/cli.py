"""The `granf` command line. Subcommands import what they need lazily, so
`granf --version` never loads SciPy, SymPy or matplotlib."""

from __future__ import annotations

import argparse
import sys

from . import __version__
from .errors import InputError

__all__ = ["main"]


class _Parser(argparse.ArgumentParser):
    """argparse, but a usage error is one line on stderr and exit status 2."""

    def error(self, message):
        self.exit(2, f"{self.prog}: error: {message}\n")


def build_parser() -> argparse.ArgumentParser:
    parser = _Parser(prog="granf", description="Kinetic theory and DSMC of low-density granular mixtures.")
    parser.add_argument("--version", action="version", version=f"granf {__version__}")
    parser.add_subparsers(dest="command", metavar="COMMAND", parser_class=_Parser)
    return parser


def main(argv: list[str] | None = None) -> int:
    parser = build_parser()
    args = parser.parse_args(argv)
    if args.command is None:
        parser.print_help()
        return 0
    try:
        return args.run(args)
    except InputError as exc:
        print(f"granf {args.command}: error: {exc}", file=sys.stderr)
        return 2
