"""The kernel's debug build: every module of fortran/ (in meson.build's order)
compiled with gfortran's warnings as errors and its run-time checks
(-Wall -Wextra -Werror -fcheck=all -std=f2018, OpenMP on), linked with
tests/fortran/debug_driver.f90 and run: every boundary routine and flow,
bounds, shapes and argument aliasing checked as they execute."""

import re
import shutil
import subprocess
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parents[1]
FLAGS = ["-g", "-O0", "-fcheck=all", "-Wall", "-Wextra", "-Werror", "-std=f2018", "-fopenmp",
         "-fwrapv", "-fno-range-check"]     # the last two as meson.build: xoshiro's wrap-around int64


def kernel_sources() -> list[Path]:
    text = (ROOT / "fortran" / "meson.build").read_text()
    block = re.search(r"kernel_fortran = files\((.*?)\)", text, flags=re.S).group(1)
    return [ROOT / "fortran" / name for name in re.findall(r"'([^']+\.f90)'", block)]


def test_every_kernel_source_is_built():
    listed = {p.name for p in kernel_sources()}
    assert listed == {p.name for p in (ROOT / "fortran").glob("*.f90")}


@pytest.mark.slow
def test_the_debug_build_compiles_clean_and_runs_its_checks(tmp_path):
    fc = shutil.which("gfortran")
    if fc is None:
        pytest.skip("no gfortran here (make test installs it)")
    objects = []
    for src in kernel_sources():
        obj = tmp_path / (src.stem + ".o")
        out = subprocess.run([fc, *FLAGS, "-c", str(src), "-o", str(obj), "-J", str(tmp_path)],
                             capture_output=True, text=True)
        assert out.returncode == 0, f"{src.name}:\n{out.stderr}"
        objects.append(str(obj))
    driver = ROOT / "tests" / "fortran" / "debug_driver.f90"
    exe = tmp_path / "debug_driver"
    out = subprocess.run([fc, *FLAGS, "-I", str(tmp_path), str(driver), *objects, "-o", str(exe)],
                         capture_output=True, text=True)
    assert out.returncode == 0, out.stderr
    run = subprocess.run([str(exe)], capture_output=True, text=True, timeout=120)
    assert run.returncode == 0 and run.stdout.strip() == "ok", run.stdout + run.stderr
