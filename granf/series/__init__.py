"""The low-dissipation series of steady shear flow (Appendix C) at run time,
without SymPy:

* :mod:`.expansion`: the public API: `leading` (the generated closed forms
  of order 0), `expand` (orders 0..K), `evaluate`, `at_alpha` (every
  quantity at one alpha, inside the estimated `radius` only), `pade`,
  `accuracy_map`;
* :mod:`.solve`: the order-by-order solve on the generated coefficients,
  the re-expansion in 1 - alpha^2, exact and floating-point arithmetic;
* :mod:`.power`: truncated power series;
* :mod:`.field`: the coefficient domains (an exact radical field, mpmath floats).

The derivation (theory/series.py, installed as granf.derivation.series) runs
the same solve on SymPy's domains for the closed forms of the appendix.
"""

from .expansion import (ARITHMETICS, MAX_ORDER, LeadingCoefficients, SeriesExpansion, SeriesPoint, accuracy_map,
                        at_alpha, evaluate, expand, leading, pade, radius)

__all__ = ["ARITHMETICS", "MAX_ORDER", "LeadingCoefficients", "SeriesExpansion", "SeriesPoint", "leading", "expand",
           "evaluate", "at_alpha", "radius", "pade", "accuracy_map"]
