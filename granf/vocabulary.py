"""granf's vocabulary: the one place where the flows, the quantities each
method gives, the species fields, the tensor components, the theory's
approximations, the paper's Discussion mixture and the limits are named.
The CLI, the scenes, the planner, the cost model and the DSMC read them
from here.

One spelling per quantity (the --json keys, the scene `quantities`, the
attribute names of results): gamma = T1/T2, a_star, T_star, zeta_star (the
mixture's reduced cooling rate), P_<ij> (total P/p), and per species i, in
`species[i - 1]`, T_over_T (T_i/T), zeta (zeta_i*) and P_<ij>
(P_i/(x_i p)). The top-level zeta_1, zeta_2 repeat the species' zeta.
Where a species' field stands among the totals, one name: species<i>.<field>
(a scene table's columns, DSMC's reduced observables); a scene asks for both
species with species.<field>. Every method answers with a granf.state.State
(values, errors, species).
"""

from __future__ import annotations

from dataclasses import dataclass

__all__ = ["Flow", "FLOWS", "TENSOR_COMPONENTS", "PRESSURES", "SPECIES_FIELDS", "TIME_SERIES", "APPROXIMATIONS", "CLOSURES", "BEST_CLOSURE", "DSMC_STARTS",
           "DISCUSSION_MIXTURE", "MAX_THREADS", "MAX_TIME", "QUICK_PARTICLES", "QUICK_MEASURE_TIME", "MAX_REPLICAS", "RATIO_RANGE"]

TENSOR_COMPONENTS = ("xx", "yy", "zz", "xy", "xz", "yz")
PRESSURES = tuple(f"P_{c}" for c in TENSOR_COMPONENTS)
SPECIES_FIELDS = ("T_over_T", "zeta", *PRESSURES)


@dataclass(frozen=True)
class Flow:
    """What one flow offers: the quantities a scene may observe, the subsets
    the first-Sonine theory and the low-dissipation series give, and those a
    DSMC run can be sized for (a tolerance on them). A later flow is one
    more entry."""

    name: str
    quantities: tuple[str, ...]
    theory: tuple[str, ...]
    series: tuple[str, ...]
    sizable: tuple[str, ...]


FLOWS = {
    "shear": Flow("shear",
                  quantities=("gamma", "a_star", "T_star", *PRESSURES, "zeta_star", "zeta_1", "zeta_2"),
                  theory=("gamma", "a_star", "T_star", "P_xx", "P_yy", "P_zz", "P_xy", "zeta_star", "zeta_1", "zeta_2"),
                  series=("gamma", "a_star", "T_star", "P_xx", "P_yy", "P_zz", "P_xy", "zeta_star", "zeta_1", "zeta_2"),
                  sizable=("P_xy", "P_xx", "P_yy", "P_zz", "gamma", "T_star", "a_star", "zeta_star")),
    "cooling": Flow("cooling",
                    quantities=("gamma", *PRESSURES, "zeta_star", "zeta_1", "zeta_2"),
                    theory=("gamma", "zeta_star", "zeta_1", "zeta_2"), series=(),
                    sizable=("gamma", "zeta_star")),
}
# Per-sample series a DSMC run can keep.
TIME_SERIES = ("T_star", "gamma", "P_xx", "P_yy", "P_zz", "P_xy", "zeta_star")
# The theory's closures (granf.theory.closures, derived in theory/closures.py):
# the paper's first Sonine (the default), then the ones beyond it; "best" is
# the most accurate against DSMC over the validity map (docs/validity/).
CLOSURES = ("sonine", "quadratic", "quadratic-a2", "quadratic-a2-strict", "scale-mixture-a2")
BEST_CLOSURE = "scale-mixture-a2"
# Where a DSMC run starts (granf.dsmc.measured._starting_state): the best
# closure's state, first Sonine's, or Maxwellians at one temperature (Eq. 4.2).
DSMC_STARTS = ("closure", "sonine", "maxwellian")
APPROXIMATIONS = ("two-temperature", "single-temperature")

# The paper's Sec. VI example, every command's default mixture: mass_ratio,
# concentration_ratio, size_ratio, alpha (all three pairs).
DISCUSSION_MIXTURE = {"mass_ratio": 10.0, "concentration_ratio": 1.0, "size_ratio": 1.0, "alpha": 0.75}

MAX_THREADS = 1024
# The default of the most reduced time a DSMC run steps before it gives up.
MAX_TIME = 5000.0
# --quick, on every command that has it: DSMC runs of at most this many
# particles, one replica, at most this reduced time averaged (a smoke version).
QUICK_PARTICLES = 600
QUICK_MEASURE_TIME = 8.0
MAX_REPLICAS = 1024
# Mass, concentration and size ratios: the range checked against 50-digit arithmetic.
RATIO_RANGE = (1e-6, 1e6)
