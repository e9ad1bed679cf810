"""What accuracy costs: the DSMC error model and runs sized to a tolerance
(:mod:`.model`, :mod:`.sized`), and the measurements of `granf cost`
(:mod:`.cost`) with their figure (:mod:`.figure`, the only module that
imports matplotlib)."""

from .model import Budget, ErrorModel, TIME_STEP_BIAS, prior_variance, time_step_bias_floor
from .sized import OBSERVABLES, run_to_tolerance

__all__ = ["Budget", "ErrorModel", "TIME_STEP_BIAS", "prior_variance", "time_step_bias_floor", "OBSERVABLES",
           "run_to_tolerance"]
