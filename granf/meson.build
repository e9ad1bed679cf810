py.extension_module('_kernel',
  [kernel_fortran, kernel_wrappers],
  fortran_args: fortran_args,
  dependencies: [py_dep, fortranobject_dep, omp],
  install: true,
  subdir: 'granf',
)

# Every installed .py is listed: an undeclared module fails loudly in the
# editable install instead of silently missing from a wheel.
py.install_sources(
  '__init__.py',
  '__main__.py',
  'atomic.py',
  'errors.py',
  'figure_bytes.py',
  'jsonio.py',
  'limits.py',
  'mixture.py',
  'py.typed',
  'reference.py',
  'report.py',
  'seeds.py',
  'state.py',
  'vocabulary.py',
  subdir: 'granf',
)

py.install_sources(
  'methods/__init__.py',
  'methods/builtin.py',
  'methods/choose.py',
  subdir: 'granf/methods',
)

py.install_sources(
  'series/__init__.py',
  'series/expansion.py',
  'series/field.py',
  'series/power.py',
  'series/solve.py',
  subdir: 'granf/series',
)

py.install_sources(
  'cli/__init__.py',
  'cli/commands.py',
  'cli/parser.py',
  subdir: 'granf/cli',
)

py.install_sources(
  'theory/__init__.py',
  'theory/closures.py',
  'theory/cooling.py',
  'theory/equations.py',
  'theory/gaussian_pairs.py',
  'theory/relaxation.py',
  'theory/scale_mixture.py',
  'theory/roots.py',
  'theory/shear.py',
  'theory/unknowns.py',
  subdir: 'granf/theory',
)

py.install_sources(
  'accuracy/__init__.py',
  'accuracy/calibrate.py',
  'accuracy/cost.py',
  'accuracy/figure.py',
  'accuracy/model.py',
  'accuracy/model_error.py',
  'accuracy/model_errors.json',
  'accuracy/sized.py',
  subdir: 'granf/accuracy',
)

py.install_sources(
  'dsmc/__init__.py',
  'dsmc/blocks.py',
  'dsmc/checkpoint.py',
  'dsmc/distribution.py',
  'dsmc/measured.py',
  'dsmc/numpy_engine.py',
  'dsmc/record.py',
  'dsmc/reduced.py',
  'dsmc/state.py',
  'dsmc/statistics.py',
  'dsmc/stepping.py',
  'dsmc/units.py',
  subdir: 'granf/dsmc',
)

py.install_sources(
  'scenes/__init__.py',
  'scenes/cache.py',
  'scenes/caption.py',
  'scenes/defaults.toml',
  'scenes/distributed.py',
  'scenes/figures.py',
  'scenes/planner.py',
  'scenes/run.py',
  'scenes/schema.py',
  'scenes/spec.py',
  'scenes/tasks.py',
  'scenes/validity.py',
  subdir: 'granf/scenes',
)

py.install_sources(
  'scenes/builtin/discussion.toml',
  'scenes/builtin/fig1.toml',
  'scenes/builtin/fig2.toml',
  'scenes/builtin/fig3.toml',
  'scenes/builtin/fig4.toml',
  'scenes/builtin/fig5.toml',
  'scenes/builtin/fig6.toml',
  'scenes/builtin/fig7.toml',
  'scenes/builtin/validity.toml',
  subdir: 'granf/scenes/builtin',
)

py.install_sources(
  '_closures.py',
  '_gaussian_pairs.py',
  '_series.py',
  '_sonine.py',
  subdir: 'granf',
)

# The SymPy derivations (theory/) ship as granf.derivation, for `granf derive`
# and the exact series; granf itself never imports them.
py.install_sources(
  '../theory/__init__.py',
  '../theory/closures.py',
  '../theory/codegen.py',
  '../theory/gaussian_pairs.py',
  '../theory/printed.py',
  '../theory/series.py',
  '../theory/sonine.py',
  subdir: 'granf/derivation',
)
