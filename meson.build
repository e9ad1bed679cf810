project('granf', 'c', 'fortran',
  version: '0.1.0',
  license: 'BSD-3-Clause',
  meson_version: '>=1.1.0',
  default_options: ['buildtype=release', 'b_ndebug=if-release', 'warning_level=1', 'b_lto=true'],
)

py = import('python').find_installation(pure: false)
py_dep = py.dependency()

# Relative paths, as SciPy does: meson rejects absolute ones into the source
# tree, which is where they point when the virtual environment is ./.venv.
incdir_numpy = run_command(py, ['-c',
  'import os, numpy; print(os.path.relpath(numpy.get_include()))'], check: true).stdout().strip()
incdir_f2py = run_command(py, ['-c',
  'import os, numpy.f2py; print(os.path.relpath(numpy.f2py.get_include()))'], check: true).stdout().strip()
inc_np = include_directories(incdir_numpy, incdir_f2py)

# fortranobject.c once, as SciPy does, linked into the extension.
fortranobject_lib = static_library('_fortranobject',
  incdir_f2py / 'fortranobject.c',
  dependencies: py_dep,
  include_directories: inc_np,
  c_args: ['-DNPY_NO_DEPRECATED_API=NPY_1_7_API_VERSION'],
)
fortranobject_dep = declare_dependency(link_with: fortranobject_lib, include_directories: inc_np)

fc = meson.get_compiler('fortran')
# xoshiro256** and SplitMix64 need wrap-around int64 arithmetic.
# -fno-semantic-interposition: the kernel's module procedures are exported
# from the extension, and without it they may not be inlined across modules
# (every random draw of the collision loop was a call through the PLT).
fortran_args = fc.get_supported_arguments(['-fwrapv', '-fno-range-check', '-funroll-loops',
                                           '-fno-semantic-interposition'])
omp = dependency('openmp', language: 'fortran', required: false)

subdir('fortran')
subdir('granf')
