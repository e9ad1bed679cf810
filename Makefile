# Quick start: `make demo` runs the main job, `make test` runs the test suite.
# Each sets up what it needs (Debian's gfortran, ./.venv, an editable build)
# and does nothing more once that is in place. Editable installs rebuild the
# Fortran kernel on import when a source changes.

PYTHON ?= python3
VENV   := .venv
BIN    := $(CURDIR)/$(VENV)/bin
STAMP  := $(VENV)/.granf-installed
SUDO   := $(shell [ "$$(id -u)" = 0 ] || echo sudo)
# meson and ninja live in the venv; the editable rebuild looks for them on PATH.
export PATH := $(BIN):$(PATH)

.PHONY: demo test test-slow bench derive check-generated clean setup wheel sdist check-install golden check-golden docs gallery

demo: $(STAMP)
	$(BIN)/granf compare

# One worker per core; a test file stays on one worker, so a module's
# fixtures are built once. The exhaustive checks (re-deriving with SymPy,
# 50-digit solves, the full grids, seed scatter) are marked slow: `make
# test-slow` runs them, and CI runs both.
test: $(STAMP)
	$(BIN)/python -m pytest -q -p no:cacheprovider -n auto --dist loadfile -m "not slow"

test-slow: $(STAMP)
	$(BIN)/python -m pytest -q -p no:cacheprovider -n auto --dist loadfile -m slow

bench: $(STAMP)
	$(BIN)/python benchmarks/bench_theory.py
	$(BIN)/python benchmarks/bench_dsmc.py
	$(BIN)/python benchmarks/bench_series.py
	$(BIN)/python benchmarks/bench_effects.py
	$(BIN)/python benchmarks/bench_distributed.py
	$(BIN)/python benchmarks/bench_accuracy.py
	$(BIN)/python benchmarks/bench_plan.py
	$(BIN)/python benchmarks/bench_scalar.py

# The documentation site (docs/_build/html), warnings as errors; CI builds it.
docs: $(STAMP)
	$(BIN)/python -m sphinx -W --keep-going -q -b html docs docs/_build/html

# The gallery's figures and page: every built-in scene, run (about 20 s here).
gallery: $(STAMP)
	$(BIN)/python docs/make_gallery.py

derive: $(STAMP)
	$(BIN)/granf derive

# The stability grid's 50-digit reference states (tests/golden/reference.json):
# regenerate after changing granf/reference.py or the grid; check all of them
# (the suite checks a sample).
golden: $(STAMP)
	$(BIN)/python tests/golden.py --write

check-golden: $(STAMP)
	$(BIN)/python tests/golden.py --check

setup: $(STAMP)

$(STAMP): pyproject.toml meson.build fortran/meson.build granf/meson.build
	@command -v gfortran >/dev/null 2>&1 || { \
	  echo "granf: installing Debian's gfortran"; \
	  $(SUDO) apt-get update -qq && DEBIAN_FRONTEND=noninteractive $(SUDO) apt-get install -y -qq gfortran >/dev/null; }
	@$(PYTHON) -c 'import venv, ensurepip' 2>/dev/null || { \
	  echo "granf: installing Debian's python3-venv"; \
	  $(SUDO) apt-get update -qq && DEBIAN_FRONTEND=noninteractive $(SUDO) apt-get install -y -qq python3-venv >/dev/null; }
	@[ -x $(BIN)/python ] || $(PYTHON) -m venv $(VENV)
	$(BIN)/python -m pip install -q --disable-pip-version-check "meson-python>=0.22" "meson>=1.12" ninja "numpy>=2.4"
	$(BIN)/python -m pip install -q --disable-pip-version-check --no-build-isolation -e '.[test,distributed,docs]'
	@touch $@

# A self-contained manylinux wheel in dist/: meson-python builds it with the
# flags of meson.build (-O3, LTO, the kernel's speed flags), auditwheel copies
# the compiler runtimes it links (libgomp; libgfortran and libquadmath when
# referenced) into granf.libs and retags it.
RELEASE_TOOLS := "auditwheel>=6.8" "patchelf>=0.17" "build>=1.3"

wheel: $(STAMP)
	$(BIN)/python -m pip install -q --disable-pip-version-check $(RELEASE_TOOLS)
	rm -rf build/wheel dist/granf-*.whl
	$(BIN)/python -m pip wheel -q --disable-pip-version-check --no-build-isolation --no-deps -w build/wheel .
	$(BIN)/auditwheel repair -w dist build/wheel/granf-*.whl
	$(BIN)/auditwheel show dist/granf-*.whl

sdist: $(STAMP)
	$(BIN)/python -m pip install -q --disable-pip-version-check $(RELEASE_TOOLS)
	rm -f dist/granf-*.tar.gz
	$(BIN)/python -m build --sdist --no-isolation --outdir dist .

# The wheel in a fresh environment with no Fortran or OpenMP runtime reachable,
# and the sdist built and installed (CI runs this after the suite).
check-install: wheel sdist
	bash .ci/check-install

clean:
	rm -rf build dist $(VENV)
