"""The low-dissipation series of steady shear flow (Appendix C) at run time,
without SymPy:

* :mod:`.expansion`: the public API: `leading` (the generated closed forms
  of order 0), `expand` (orders 0..K), `evaluate`, `pade`, `accuracy_map`;
* :mod:`.solve`: the order-by-order solve on the generated coefficients,
  the re-expansion in 1 - alpha^2, exact and floating-point arithmetic;
* :mod:`.power`: truncated power series;
* :mod:`.field`: the coefficient domains (an exact radical field, mpmath floats).

The derivation (theory/series.py, installed as granf.derivation.series) runs
the same solve on SymPy's domains for the closed forms of the appendix.
"""

from .expansion import (ARITHMETICS, MAX_ORDER, LeadingCoefficients, SeriesExpansion, accuracy_map, evaluate, expand,
                        leading, pade)

__all__ = ["ARITHMETICS", "MAX_ORDER", "LeadingCoefficients", "SeriesExpansion", "leading", "expand", "evaluate",
           "pade", "accuracy_map"]
