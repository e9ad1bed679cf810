"""granf: kinetic theory and Direct Simulation Monte Carlo of low-density
granular gas mixtures (Montanero & Garzo, "Rheological properties in a
low-density granular mixture").

Importing granf is cheap: SymPy and matplotlib are loaded only by the
commands that need them (derivations, figures), Dask only when a cluster is
asked for. The subpackages (``granf.theory``, ``granf.dsmc``,
``granf.series``, ``granf.scenes``, ``granf.accuracy``, ``granf.reference``)
are imported on first attribute access. ``granf.solve(mixture,
method=..., flow=...)`` asks any registered method (``granf.methods.names()``)
and returns a :class:`granf.state.State`. ``granf.run_scene`` and
``granf.load_scene`` are :func:`granf.scenes.run_scene` and
:func:`granf.scenes.load`.
"""

import sys as _sys

if _sys.argv and (_sys.argv[0].endswith("/granf") or _sys.argv[0].endswith("granf/__main__.py")) \
        and "__mp_main__" not in _sys.modules:      # not a worker process multiprocessing spawned
    # Started as the `granf` command: a Ctrl-C while the interpreter is still
    # importing (before granf.cli.main has its error contract in place) ends
    # the command in one line, status 130, instead of an import traceback.
    import signal as _signal

    def _interrupted_while_starting(signum, frame):
        import os
        os.write(2, b"granf: interrupted\n")
        os._exit(130)

    if _signal.getsignal(_signal.SIGINT) is _signal.default_int_handler:
        _signal.signal(_signal.SIGINT, _interrupted_while_starting)

from .errors import InputError
from .mixture import Mixture


def _package_version() -> str:
    """The installed version (from meson.build through the package metadata);
    read on first use of granf.__version__, as importing importlib.metadata
    would slow every command's start-up."""
    from importlib.metadata import PackageNotFoundError, version
    try:
        return version("granf")
    except PackageNotFoundError:  # running from a source tree that is not installed
        return "0+unknown"

SUBMODULES = ("methods", "state", "theory", "dsmc", "series", "scenes", "accuracy", "reference", "report", "errors",
              "mixture")

__all__ = ["InputError", "Mixture", "State", "__version__", "solve", "run_scene", "load_scene", *SUBMODULES]


def __getattr__(name):
    import importlib
    if name == "__version__":
        globals()["__version__"] = value = _package_version()
        return value
    if name in SUBMODULES:
        return importlib.import_module(f".{name}", __name__)
    if name == "solve":
        return importlib.import_module(".methods", __name__).solve
    if name == "State":
        return importlib.import_module(".state", __name__).State
    if name in ("run_scene", "load_scene"):
        scenes = importlib.import_module(".scenes", __name__)
        return scenes.run_scene if name == "run_scene" else scenes.load
    raise AttributeError(f"module 'granf' has no attribute {name!r}")


def __dir__():
    return sorted(set(globals()) | set(__all__))
