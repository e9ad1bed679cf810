"""The next-order trial functions of quadratic-a2, derived through theory/closures.py
on demand and never generated or solved by granf: none of them is closer to DSMC
(docs/guide/closures.md, "What the next order does"). Pass one to the derivation's
functions as it is: closures.pair_moments(VARIANTS["quadratic-a2-b"], True)."""

from theory.closures import CLOSURES, Closure

__all__ = ["VARIANTS", "closure_named"]

VARIANTS = {
    "cubic-a2": Closure("cubic-a2", gaussian=True, a2=True, cubic=True,
                        doc="quadratic-a2 with the Gaussian's third order and the C^3 terms"),
    "quadratic-a2-c2": Closure("quadratic-a2-c2", gaussian=True, a2=True, a2_c2=True,
                               doc="quadratic-a2 with the a2 C^2 terms"),
    "quadratic-a2-metric": Closure("quadratic-a2-metric", gaussian=True, a2=True, metric=True,
                                   doc="quadratic-a2 with S2 in the metric of the anisotropic Gaussian"),
    "quadratic-a2-b": Closure("quadratic-a2-b", gaussian=True, a2=True, b=True,
                              doc="quadratic-a2 with the traceless fourth-moment tensor b_i and its balance"),
    "quadratic-a2-b-squares": Closure("quadratic-a2-b-squares", gaussian=True, a2=True, b=True, squares=True,
                                      doc="quadratic-a2-b with a2^2, b^2, a2 b and a2 C^2 kept"),
    "quadratic-a2-a3": Closure("quadratic-a2-a3", gaussian=True, a2=True, a3=True,
                               doc="quadratic-a2 with the sixth cumulant a3_i S3 and its <V^6> balance"),
    "quadratic-a2-a3-c": Closure("quadratic-a2-a3-c", gaussian=True, a2=True, a3=True, a3_c=True,
                                 doc="quadratic-a2-a3 with the a3 C terms"),
}




def closure_named(name: str) -> Closure:
    """A generated closure or a variant, by name."""
    return CLOSURES[name] if name in CLOSURES else VARIANTS[name]
