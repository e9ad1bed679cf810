"""How the tests call the `granf` command.

* :func:`granf`: in a fresh interpreter, as a shell does (start-up, imports,
  signals, exit status of the process);
* :func:`granf_in_process`: the same parser, commands and error contract
  through granf.cli.main, without the interpreter's start-up, where a
  subprocess would prove nothing more.
"""

import subprocess
import sys
from types import SimpleNamespace


def granf(*args, cwd=None, timeout=300) -> subprocess.CompletedProcess:
    return subprocess.run([sys.executable, "-m", "granf", *args], capture_output=True, text=True, timeout=timeout,
                          cwd=cwd)


def granf_in_process(capsys, *args) -> SimpleNamespace:
    """returncode, stdout and stderr of `granf ARGS` run in this process."""
    from granf import cli
    capsys.readouterr()                      # what earlier code printed is not this call's
    try:
        code = cli.main(list(args))
    except SystemExit as exc:                # argparse's own exits (--help, --version, bad flags)
        code = exc.code
    out = capsys.readouterr()
    return SimpleNamespace(returncode=code, stdout=out.out, stderr=out.err)
