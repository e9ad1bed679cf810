"""The kernels' debug build: every module of fortran/ (in meson.build's order)
compiled with gfortran's warnings as errors and its run-time checks
(-Wall -Wextra -Werror -fcheck=all -std=f2018, OpenMP on), linked with
tests/fortran/debug_driver.f90 (the DSMC kernel) or
tests/fortran/theory_debug_driver.f90 (the theory's compiled paths) and
run: every boundary routine and flow, bounds, shapes and argument aliasing
checked as they execute."""

import re
import shutil
import subprocess
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parents[1]
FLAGS = ["-g", "-O0", "-fcheck=all", "-Wall", "-Wextra", "-Werror", "-std=f2018", "-fopenmp",
         "-fwrapv", "-fno-range-check"]     # the last two as meson.build: xoshiro's wrap-around int64


def kernel_sources(target: str = "kernel_fortran") -> list[Path]:
    """The sources meson.build lists for one extension (kernel_fortran, theory_fortran)."""
    text = (ROOT / "fortran" / "meson.build").read_text()
    block = re.search(target + r" = files\((.*?)\)", text, flags=re.S).group(1)
    return [ROOT / "fortran" / name for name in re.findall(r"'([^']+\.f90)'", block)]


def test_every_kernel_source_is_built():
    listed = {p.name for p in kernel_sources() + kernel_sources("theory_fortran")}
    assert listed == {p.name for p in (ROOT / "fortran").glob("*.f90")}


@pytest.mark.slow
@pytest.mark.parametrize("target, driver_name", [("kernel_fortran", "debug_driver"),
                                                  ("theory_fortran", "theory_debug_driver")])
def test_the_debug_build_compiles_clean_and_runs_its_checks(tmp_path, target, driver_name):
    fc = shutil.which("gfortran")
    if fc is None:
        pytest.skip("no gfortran here (make test installs it)")
    objects = []
    for src in kernel_sources(target):
        obj = tmp_path / (src.stem + ".o")
        out = subprocess.run([fc, *FLAGS, "-c", str(src), "-o", str(obj), "-J", str(tmp_path)],
                             capture_output=True, text=True)
        assert out.returncode == 0, f"{src.name}:\n{out.stderr}"
        objects.append(str(obj))
    driver = ROOT / "tests" / "fortran" / f"{driver_name}.f90"
    exe = tmp_path / driver_name
    out = subprocess.run([fc, *FLAGS, "-I", str(tmp_path), str(driver), *objects, "-o", str(exe)],
                         capture_output=True, text=True)
    assert out.returncode == 0, out.stderr
    run = subprocess.run([str(exe)], capture_output=True, text=True, timeout=120)
    assert run.returncode == 0 and run.stdout.strip() == "ok", run.stdout + run.stderr
