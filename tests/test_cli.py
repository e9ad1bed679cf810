"""The `granf` command: version, help, and one-line errors with exit status 2."""

import subprocess
import sys

import granf


def run(*args):
    return subprocess.run([sys.executable, "-m", "granf", *args], capture_output=True, text=True, timeout=300)


def test_version_is_the_package_version():
    out = run("--version")
    assert out.returncode == 0
    assert out.stdout.strip() == f"granf {granf.__version__}"
    assert granf.__version__ == "0.1.0"


def test_help_lists_usage():
    out = run("--help")
    assert out.returncode == 0 and "usage: granf" in out.stdout


def test_unknown_flag_is_one_line_exit_2():
    out = run("--no-such-flag")
    assert out.returncode == 2
    assert out.stderr.count("\n") == 1 and "--no-such-flag" in out.stderr
    assert "Traceback" not in out.stderr


def test_import_granf_loads_neither_sympy_nor_matplotlib():
    code = "import granf, granf.dsmc, sys; print(any(m.split('.')[0] in ('sympy', 'matplotlib') for m in sys.modules))"
    out = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, timeout=300)
    assert out.stdout.strip() == "False", out.stderr
