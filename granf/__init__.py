"""granf: kinetic theory and Direct Simulation Monte Carlo of low-density
granular gas mixtures (Montanero & Garzo, "Rheological properties in a
low-density granular mixture").

Importing granf is cheap: SymPy and matplotlib are loaded only by the
commands that need them (derivations, figures), Dask only when a cluster is
asked for. ``granf.run_scene`` and ``granf.load_scene`` are
:func:`granf.scenes.run_scene` and :func:`granf.scenes.load`, imported on
first use.
"""

from importlib.metadata import PackageNotFoundError, version as _version

from .errors import InputError
from .mixture import Mixture

try:
    __version__ = _version("granf")
except PackageNotFoundError:  # running from a source tree that is not installed
    __version__ = "0+unknown"

__all__ = ["InputError", "Mixture", "__version__", "run_scene", "load_scene"]


def __getattr__(name):
    if name in ("run_scene", "load_scene"):
        from . import scenes
        return scenes.run_scene if name == "run_scene" else scenes.load
    raise AttributeError(f"module 'granf' has no attribute {name!r}")
