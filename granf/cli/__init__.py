"""The `granf` command line. Subcommands import what they need lazily, so
`granf --version` never loads SciPy, SymPy or matplotlib.

:mod:`.parser` builds the parser, :mod:`.commands` runs the subcommands;
here is `main`: the error contract (one line, the flag as typed, status 2;
broken pipes and Ctrl-C ended quietly)."""

from __future__ import annotations

import re
import sys

from ..errors import ClusterLost, InputError, WriteError
from .parser import COMMANDS, build_parser

__all__ = ["main", "build_parser"]

# Library parameter names -> the flags a CLI user typed.
_FLAG_NAMES = {
    "mass_ratio": "--mass-ratio", "concentration_ratio": "--concentration-ratio",
    "size_ratio": "--size-ratio", "alpha_11": "--alpha-11", "alpha_22": "--alpha-22",
    "alpha_12": "--alpha-12", "alpha": "--alpha", "a_star": "--a-star", "particles": "--particles",
    "replicas": "--replicas", "seed": "--seed", "order": "--order", "threads": "--threads",
    "digits": "--digits", "arithmetic": "--arithmetic", "measure_time": "--measure-time",
    "allow_coarse": "--allow-coarse", "allow_long": "--allow-long", "checkpoint_every": "--checkpoint-every",
    "figure": "NAME", "output": "--out", "tolerance": "--tolerance", "collision_step": "--collision-step",
    "observables": "--quantities", "quantities": "--quantities", "target": "--target",
}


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
    import signal
    if getattr(signal.getsignal(signal.SIGINT), "__name__", "") == "_interrupted_while_starting":
        signal.signal(signal.SIGINT, signal.default_int_handler)     # from here on, KeyboardInterrupt below
    words = _join_negative_words(sys.argv[1:] if argv is None else list(argv))
    parser = build_parser(words[0] if words and words[0] in COMMANDS else None)
    args = parser.parse_args(words)
    if args.command is None:
        parser.print_help()
        return 0
    _one_line_warnings(args.command)
    if sys.stdout is None:    # started with stdout closed (`granf theory >&-`): nowhere for the result
        print(f"granf {args.command}: error: standard output is closed; nothing was run", file=sys.stderr)
        return 2
    real_stdout, sys.stdout = sys.stdout, _GuardedStdout(sys.stdout)
    try:
        status = args.run(args)
        sys.stdout.flush()    # a full disk or a dead terminal is reported here, not at exit
        return status
    except StdoutError as exc:
        import os
        print(f"granf {args.command}: error: cannot write to standard output ({exc})", file=sys.stderr)
        os.dup2(os.open(os.devnull, os.O_WRONLY), real_stdout.fileno())   # no second error at exit
        return 2
    except WriteError as exc:
        print(f"granf {args.command}: error: {exc}", file=sys.stderr)
        return 2
    except ClusterLost as exc:
        print(f"granf {args.command}: error: {exc}", file=sys.stderr)
        return 1
    except InputError as exc:
        from_scene = type(exc).__name__ == "SceneError" or args.command in ("run", "plan")
        message = str(exc) if from_scene else exc.shown(lambda name: _FLAG_NAMES.get(name, name))
        print(f"granf {args.command}: error: {message}", file=sys.stderr)
        return 2
    except BrokenPipeError:
        # The reader (e.g. `head`) closed the pipe: stop quietly, and keep the
        # interpreter's final flush of stdout from raising again.
        import os
        os.dup2(os.open(os.devnull, os.O_WRONLY), sys.stdout.fileno())
        return 141
    except KeyboardInterrupt as exc:
        signal.signal(signal.SIGINT, signal.SIG_IGN)      # a further Ctrl-C while exiting changes nothing
        detail = f"; {exc}" if str(exc) else ""
        print(f"granf {args.command}: interrupted{detail}", file=sys.stderr)
        return 130
    except Exception as exc:
        if not _raised_by_an_interrupt(exc):
            raise
        # An error raised while a Ctrl-C unwound a library (a half-imported
        # module, Dask's teardown) is the Ctrl-C the user asked for.
        print(f"granf {args.command}: interrupted", file=sys.stderr)
        return 130
    finally:
        sys.stdout = real_stdout


def _raised_by_an_interrupt(exc: BaseException) -> bool:
    """Whether a KeyboardInterrupt is in the chain that led to `exc`."""
    seen = set()
    link: BaseException | None = exc
    while link is not None and id(link) not in seen:
        if isinstance(link, KeyboardInterrupt):
            return True
        seen.add(id(link))
        link = link.__context__ or link.__cause__
    return False


class StdoutError(Exception):
    """Writing the result to standard output failed (a full disk, /dev/full, EIO)."""


class _GuardedStdout:
    """sys.stdout while a command runs: a failed write becomes StdoutError,
    reported in one line (a closed pipe stays BrokenPipeError: quiet, 141)."""

    def __init__(self, stream):
        self._stream = stream

    def _guard(self, call, *args):
        try:
            return call(*args)
        except BrokenPipeError:
            raise
        except OSError as exc:
            raise StdoutError(exc.strerror or str(exc)) from None

    def write(self, text):
        return self._guard(self._stream.write, text)

    def flush(self):
        return self._guard(self._stream.flush)

    def __getattr__(self, name):
        return getattr(self._stream, name)
