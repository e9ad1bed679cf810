"""A write that fails is one line with status 2, never a traceback, and
leaves what was there before: a file-size limit (ulimit -f), a folder where
a file belongs, for figures, scene outputs and checkpoints; in Python,
granf.errors.WriteError."""

import resource
import subprocess
import sys

import pytest

from granf.atomic import write_atomic
from granf.errors import WriteError


def _limited(args, cwd, limit_bytes):
    def limit():
        resource.setrlimit(resource.RLIMIT_FSIZE, (limit_bytes, limit_bytes))
    return subprocess.run([sys.executable, "-m", "granf", *args], cwd=cwd, capture_output=True, text=True,
                          timeout=300, preexec_fn=limit)


CASES = [  # (what, argv, the limit in bytes, the file named)
    ("figure", ["figure", "fig3", "--figure", "f.png"], 20_000, "f.png"),
    ("scene outputs", ["run", "fig3", "--quick", "--quiet", "--out", "out"], 2_000, "out/"),
    ("checkpoint", ["dsmc", "--particles", "20000", "--replicas", "2", "--measure-time", "40",
                    "--checkpoint", "c.npz", "--checkpoint-every", "0.001"], 100_000, "c.npz"),
]


@pytest.mark.parametrize("what, argv, limit, named", CASES, ids=[c[0] for c in CASES])
def test_a_file_size_limit_is_one_line(what, argv, limit, named, tmp_path):
    out = _limited(argv, tmp_path, limit)
    assert out.returncode == 2, out.stderr
    lines = [line for line in out.stderr.splitlines() if "warning" not in line]
    assert len(lines) == 1 and "cannot write" in lines[0] and "File too large" in lines[0], out.stderr
    assert named in lines[0] and "Traceback" not in out.stderr
    assert not list(tmp_path.rglob(".*.tmp"))                  # no temporary left behind


def test_a_folder_where_the_figures_data_go_is_refused_before_drawing(tmp_path):
    (tmp_path / "f.csv").mkdir()
    out = subprocess.run([sys.executable, "-m", "granf", "figure", "fig3", "--figure", "f.png"], cwd=tmp_path,
                         capture_output=True, text=True, timeout=300)
    assert out.returncode == 2 and out.stderr.count("\n") == 1 and "f.csv" in out.stderr
    assert not (tmp_path / "f.png").exists()                    # nothing half-written


def test_write_atomic_keeps_the_old_file_and_raises_write_error(tmp_path):
    target = tmp_path / "t.txt"
    target.write_text("old")
    (tmp_path / "d").mkdir()
    with pytest.raises(WriteError, match="cannot write .*d"):
        write_atomic(tmp_path / "d", "new")
    import os
    pid = os.fork()
    if pid == 0:                                             # a child under a 1-byte limit
        resource.setrlimit(resource.RLIMIT_FSIZE, (1, 1))
        try:
            write_atomic(target, "a longer text")
        except WriteError:
            os._exit(0)
        os._exit(1)
    assert os.waitpid(pid, 0)[1] == 0
    assert target.read_text() == "old" and sorted(p.name for p in tmp_path.iterdir()) == ["d", "t.txt"]
