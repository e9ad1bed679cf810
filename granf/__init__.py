"""granf: kinetic theory and Direct Simulation Monte Carlo of low-density
granular gas mixtures (Montanero & Garzo, "Rheological properties in a
low-density granular mixture").

Importing granf is cheap: SymPy and matplotlib are loaded only by the
commands that need them (derivations, figures).
"""

from importlib.metadata import PackageNotFoundError, version as _version

from .errors import InputError
from .mixture import Mixture

try:
    __version__ = _version("granf")
except PackageNotFoundError:  # running from a source tree that is not installed
    __version__ = "0+unknown"

__all__ = ["InputError", "Mixture", "__version__"]
