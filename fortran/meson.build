# The kernel: one module per file, the f2py boundary in granf_api.f90.
kernel_fortran = files(
  'granf_kinds.f90',
  'granf_codes.f90',
  'granf_rng.f90',
  'granf_maxwell.f90',
  'granf_collide.f90',
  'granf_stream.f90',
  'granf_measure.f90',
  'granf_dsmc.f90',
  'granf_api.f90',
)

# f2py reads only the boundary module and writes exactly these two files.
kernel_wrappers = custom_target('_kernelmodule',
  input: ['granf_api.f90', '.f2py_f2cmap'],
  output: ['_kernelmodule.c', '_kernel-f2pywrappers2.f90'],
  command: [py, '-m', 'numpy.f2py', '@INPUT0@', '-m', '_kernel', '--lower',
            '--build-dir', '@OUTDIR@', '--f2cmap', '@INPUT1@'],
)

# The theory's compiled paths (the scale-mixture closure's pair integrals):
# another extension, so that neither boundary carries the other's concern.
# granf_pair_integrands.f90 is generated from theory/gaussian_pairs.py.
theory_fortran = files(
  'granf_kinds.f90',
  'granf_pair_integrands.f90',
  'granf_gaussian_pairs.f90',
  'granf_theory_api.f90',
)
theory_wrappers = custom_target('_theory_kernelmodule',
  input: ['granf_theory_api.f90', '.f2py_f2cmap'],
  output: ['_theory_kernelmodule.c', '_theory_kernel-f2pywrappers2.f90'],
  command: [py, '-m', 'numpy.f2py', '@INPUT0@', '-m', '_theory_kernel', '--lower',
            '--build-dir', '@OUTDIR@', '--f2cmap', '@INPUT1@'],
)
py.extension_module('_theory_kernel',
  [theory_fortran, theory_wrappers],
  fortran_args: fortran_args,
  dependencies: [py_dep, fortranobject_dep],
  install: true,
  subdir: 'granf',
)
