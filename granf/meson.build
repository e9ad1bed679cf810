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
  'cli.py',
  'dsmc.py',
  'errors.py',
  'mixture.py',
  subdir: 'granf',
)
