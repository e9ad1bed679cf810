"""Direct Simulation Monte Carlo of the Boltzmann equation for a binary
granular mixture (Sec. IV of the paper), driving the Fortran kernel.

The rooms of this package:

* :mod:`.units`: the units of a simulation and its collision frequency
  (no kernel);
* :mod:`.state`: random streams and `Simulation`, the state the kernel
  advances (velocities, generator states, bounds, carries), with
  `snapshot()` and `restore()` for checkpoints;
* :mod:`.measured`: `RunSettings` (how a run steps, samples and averages),
  `MeasuredRun` (start, measure, extend, save, load) and `run`, the
  measured run in one call (to the steady state, the transient detected,
  the steady part averaged), which answers with a :class:`granf.State`;
* :mod:`.stepping`: stepping in chunks to the steady state;
* :mod:`.record`: the samples of a run and where its loop stands;
* :mod:`.reduced`: the reduced observables of the samples and their
  standard errors by reblocking;
* :mod:`.statistics`: the end of the transient (MSER) and batch means;
* :mod:`.distribution`: velocity histograms and fourth cumulants;
* :mod:`.checkpoint`: checkpoint files (a header and arrays, atomic);
* :mod:`.blocks`: one run's replicas in blocks over a Dask cluster;
* :mod:`.numpy_engine`: the same algorithm in plain NumPy (the cross-check).

Units of a simulation: sigma_12 = 1, n = n1 + n2 = 1, m1 + m2 = 1 and, in
shear, a = 1. Results are reported in the paper's reduced form: P* = P/p,
a* = a/nu, T* = nu^2/a^2, zeta* = zeta/nu with nu = sqrt(pi) n sigma_12^2 v0,
v0 = sqrt(2 T (m1 + m2)/(m1 m2)). "Reduced time" s = integral of nu dt; one
unit is about two collisions per particle.
"""

from .measured import CLOSURE_START_OFFSET, STARTS, MeasuredRun, error_or_bound, RunSettings, resume, run, start_state
from .state import (ENGINES, FLOW_CODES, MEASURE_ALL, MEASURE_ENERGY, MEASURE_TENSOR, PAIRS, GranfWarning, RandomStreams,
                    Simulation, check_composition, max_threads, species_counts)
from .units import SimulationUnits

__all__ = ["RandomStreams", "Simulation", "SimulationUnits", "RunSettings", "MeasuredRun", "error_or_bound", "run",
           "resume", "start_state", "STARTS", "CLOSURE_START_OFFSET", "FLOW_CODES", "ENGINES", "PAIRS",
           "MEASURE_TENSOR", "MEASURE_ENERGY", "MEASURE_ALL", "max_threads", "species_counts", "check_composition",
           "GranfWarning"]

