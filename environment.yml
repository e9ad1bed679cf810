# conda users (conda-forge), from a source checkout:
#   conda env create -f environment.yml
#   conda activate granf
#   pip install --no-build-isolation --no-deps -e .      # builds the Fortran kernel
#   granf compare
# Every run-time, build and test dependency of pyproject.toml is here (a test
# in tests/test_packaging.py checks the names), and the compilers come from
# conda-forge, so no system compiler is used.
name: granf
channels:
  - conda-forge
  - nodefaults
dependencies:
  - python>=3.11
  # build
  - fortran-compiler
  - c-compiler
  - meson-python>=0.22
  - meson>=1.12
  - ninja
  - pip
  # run time
  - numpy>=2.4
  - scipy>=1.17
  - sympy>=1.14,<1.15
  - mpmath>=1.3
  - matplotlib-base>=3.11
  - tqdm>=4.67
  # tests and granf run --workers
  - pytest>=9.0
  - hypothesis>=6.170
  - pytest-timeout>=2.3
  - pytest-xdist>=3.6
  - mypy>=1.18
  - dask-core>=2026.11
  - distributed>=2026.11
  # make docs
  - sphinx>=7.0
  - myst-parser>=2.0
