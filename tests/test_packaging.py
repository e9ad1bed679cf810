"""The release configuration, read as the installers read it: conda's
environment.yml names every dependency of pyproject.toml with the same
bounds, and cibuildwheel's test command runs files that exist. (The wheel and
the sdist themselves are built and installed by `make check-install`, in CI.)"""

import re
import shlex
import tomllib
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
PYPROJECT = tomllib.loads((ROOT / "pyproject.toml").read_text())
# PyPI name -> conda-forge names (the extra [distributed] is two packages there).
CONDA_NAMES = {"matplotlib": ["matplotlib-base"], "dask": ["dask-core", "distributed"]}


def _requirements():
    project = PYPROJECT["project"]
    reqs = list(project["dependencies"]) + list(PYPROJECT["build-system"]["requires"])
    for extra in project["optional-dependencies"].values():
        reqs += extra
    for req in reqs:
        name, bounds = re.fullmatch(r"([A-Za-z0-9_.-]+)(?:\[[^\]]*\])?\s*(.*)", req.split(";")[0].strip()).groups()
        yield name.lower(), bounds.replace(" ", "")


def _conda_dependencies():
    lines = (ROOT / "environment.yml").read_text().splitlines()
    start = lines.index("dependencies:")
    deps = {}
    for line in lines[start + 1:]:
        m = re.fullmatch(r"\s+-\s+([A-Za-z0-9_.-]+)\s*([^#]*?)\s*(#.*)?", line)
        if m:
            deps[m.group(1).lower()] = m.group(2)
    return deps


def test_environment_yml_has_every_dependency_with_its_bounds():
    conda = _conda_dependencies()
    assert {"fortran-compiler", "c-compiler"} <= conda.keys()      # the compilers from conda-forge
    for name, bounds in _requirements():
        for conda_name in CONDA_NAMES.get(name, [name]):
            assert conda_name in conda, f"environment.yml lacks {conda_name} (pyproject: {name}{bounds})"
            assert conda[conda_name] == bounds, (conda_name, conda[conda_name], bounds)


def test_cibuildwheel_tests_files_that_exist():
    cfg = PYPROJECT["tool"]["cibuildwheel"]
    words = shlex.split(cfg["test-command"])
    files = [w.replace("{project}/", "") for w in words if w.startswith("{project}/")]
    assert files and all((ROOT / f).is_file() for f in files), files
    assert cfg["test-extras"] == ["test"]
