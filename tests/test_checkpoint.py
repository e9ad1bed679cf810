"""Checkpoint and resume: a run stopped by Ctrl-C or killed outright
continues from its checkpoint to exactly the values and errors of the
uninterrupted run with the same seed; a damaged or foreign file is refused."""

import json
import signal
import subprocess
import sys
import time

import numpy as np
import pytest

from granf import InputError, Mixture, dsmc
from granf.dsmc.record import SampleRecord
from granf_cli import granf

ARGS = ["dsmc", "--particles", "20000", "--replicas", "2", "--seed", "7", "--measure-time", "500", "--json"]




@pytest.fixture(scope="module")
def uninterrupted():
    out = granf(*ARGS)
    assert out.returncode == 0, out.stderr
    return json.loads(out.stdout)


def _same_result(a, b):
    timing = ("kernel_seconds", "wall_seconds", "threads")
    assert {k: v for k, v in a.items() if k != "counters"} == {k: v for k, v in b.items() if k != "counters"}
    assert {k: v for k, v in a["counters"].items() if k not in timing} == \
        {k: v for k, v in b["counters"].items() if k not in timing}


@pytest.mark.parametrize("sig", [signal.SIGINT, signal.SIGKILL], ids=["SIGINT", "SIGKILL"])
def test_stopped_run_resumes_to_the_uninterrupted_result(tmp_path, uninterrupted, sig):
    ck = tmp_path / "run.ck"
    p = subprocess.Popen([sys.executable, "-m", "granf", *ARGS, "--checkpoint", str(ck), "--checkpoint-every", "0.2"],
                         stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True)
    deadline = time.monotonic() + 120
    while not ck.exists() and time.monotonic() < deadline and p.poll() is None:
        time.sleep(0.05)
    time.sleep(0.4)
    assert p.poll() is None, "the run ended before it could be stopped: make it longer"
    p.send_signal(sig)
    out, err = p.communicate(timeout=120)
    if sig == signal.SIGINT:
        assert p.returncode == 130 and out == ""
        assert err == f"granf dsmc: interrupted; checkpoint written to {ck}\n"
    else:
        assert p.returncode == -signal.SIGKILL
    # Atomic: the checkpoint is whole whenever the process stopped. Ctrl-C also
    # leaves no temporary file; SIGKILL during a write may leave one, which the
    # next successful write removes (test_a_later_write_removes_what_a_kill_left).
    if sig == signal.SIGINT:
        assert not list(tmp_path.glob(".*.tmp"))
    dsmc.MeasuredRun.load(ck)
    resumed = granf("dsmc", "--resume", str(ck), "--json")
    assert resumed.returncode == 0, resumed.stderr
    _same_result(json.loads(resumed.stdout), uninterrupted)


def test_a_later_write_removes_what_a_kill_left(tmp_path):
    """A temporary file of a writer that died (SIGKILL mid-write) goes with the
    next successful write; one of a writer still alive stays."""
    import os
    from granf.dsmc import checkpoint
    dead = subprocess.Popen([sys.executable, "-c", "pass"])
    dead.wait()
    stale = tmp_path / f".run.ck.{dead.pid}.tmp"
    live = tmp_path / f".run.ck.{os.getppid()}.tmp"
    stale.write_bytes(b"half")
    live.write_bytes(b"busy")
    checkpoint.write(tmp_path / "run.ck", {"x": 1}, {"a": np.zeros(3)})
    assert not stale.exists() and live.exists()
    assert checkpoint.read(tmp_path / "run.ck")[0]["x"] == 1


def test_simulation_save_and_load_continue_bit_for_bit(tmp_path):
    m = Mixture.common_alpha(4, 1 / 3, 1, 0.8)
    a = dsmc.Simulation(m, "shear", 600, 2, seed=11)
    dt = a.time_step(0.05, 0.02)
    a.advance(20, dt, 5)
    a.save(tmp_path / "sim.ck")
    b = dsmc.Simulation.load(tmp_path / "sim.ck")
    ma, _ = a.advance(30, dt, 5)
    mb, _ = b.advance(30, dt, 5)
    assert np.array_equal(a.velocities, b.velocities) and np.array_equal(ma, mb)
    assert np.array_equal(a.counters, b.counters) and a.steps == b.steps and repr(a) == repr(b)


def test_a_damaged_or_foreign_checkpoint_is_one_line(tmp_path):
    bad = tmp_path / "bad.ck"
    bad.write_bytes(b"not a checkpoint")
    out = granf("dsmc", "--resume", str(bad))
    assert out.returncode == 2 and out.stderr == f"granf dsmc: error: checkpoint {bad}: not a granf checkpoint " \
                                                "(damaged or another kind of file)\n"
    sim = dsmc.Simulation(Mixture.common_alpha(4, 1 / 3, 1, 0.8), "shear", 200, 1, seed=1)
    sim.save(tmp_path / "sim.ck")
    data = dict(np.load(tmp_path / "sim.ck"))
    header = json.loads(bytes(data["header"]).decode())
    header["granf"] = "0.0.1"
    data["header"] = np.frombuffer(json.dumps(header).encode(), dtype=np.uint8)
    with open(tmp_path / "old.ck", "wb") as fh:
        np.savez(fh, **data)
    out = granf("dsmc", "--resume", str(tmp_path / "old.ck"))
    assert out.returncode == 2 and "written by granf 0.0.1" in out.stderr and out.stderr.count("\n") == 1
    out = granf("dsmc", "--resume", str(tmp_path / "sim.ck"))
    assert out.returncode == 2 and "holds a Simulation, not a measured run" in out.stderr


def _damaged(path, how):
    import json as _json
    data = dict(np.load(path))
    if how == "empty":
        path.write_bytes(b"")
        return
    if how == "truncated":
        path.write_bytes(path.read_bytes()[: path.stat().st_size // 2])
        return
    if how == "list header":
        data["header"] = np.frombuffer(_json.dumps([1, 2]).encode(), dtype=np.uint8)
    elif how == "nan velocity":
        data["velocities"][0, 0, 0] = np.nan
    elif how == "zero bound":
        data["g_max"][:] = 0.0
    with open(path, "wb") as fh:
        np.savez(fh, **data)


@pytest.mark.parametrize("how", ["empty", "truncated", "list header", "nan velocity", "zero bound"])
def test_a_damaged_checkpoint_is_one_line_exit_2(tmp_path, capsys, how):
    """Every way a checkpoint file can be damaged is refused by granf dsmc
    --resume in one line naming the file (an empty file was an EOFError,
    NaN velocities a ValueError)."""
    from granf_cli import granf_in_process
    run = dsmc.MeasuredRun.start(Mixture.common_alpha(10, 1, 1, 0.75), "shear", 2000, 2, seed=3,
                                 settings=dsmc.RunSettings(measure_time=10), threads=1)
    run.measure()
    ck = tmp_path / "run.ck"
    run.save(ck)
    _damaged(ck, how)
    out = granf_in_process(capsys, "dsmc", "--resume", str(ck))
    assert out.returncode == 2 and out.stderr.count("\n") == 1 and "Traceback" not in out.stderr, out.stderr
    assert out.stderr.startswith(f"granf dsmc: error: checkpoint {ck}: "), out.stderr


def _same(a, b, where):
    """Two attribute values equal bit for bit (arrays, containers, scalars)."""
    if isinstance(a, np.ndarray) or isinstance(b, np.ndarray):
        assert np.array_equal(np.asarray(a), np.asarray(b)) and np.asarray(a).dtype == np.asarray(b).dtype, where
    elif isinstance(a, (list, tuple)):
        assert len(a) == len(b), where
        for k, (x, y) in enumerate(zip(a, b)):
            _same(x, y, f"{where}[{k}]")
    elif isinstance(a, SampleRecord):    # buffers grown by doubling: the samples are what is held
        for name in ("n", "moments", "energy", "intervals", "steps", "reduced_times", "times"):
            _same(getattr(a, name), getattr(b, name), f"{where}.{name}")
    elif hasattr(a, "__dict__") and not isinstance(a, type):
        _same_state(a, b, where)
    else:
        assert a == b, (where, a, b)


def _same_state(a, b, where):
    assert set(vars(a)) == set(vars(b)), (where, set(vars(a)) ^ set(vars(b)))
    for name in vars(a):
        if name == "kernel_seconds":
            continue        # timing, not state
        _same(getattr(a, name), getattr(b, name), f"{where}.{name}")


@pytest.mark.parametrize("flow", ["shear", "cooling"])
def test_every_piece_of_a_runs_state_survives_the_checkpoint(tmp_path, flow):
    """The class of defect, not one instance: a snapshot that drops any
    attribute of the Simulation, the loop state or the sample record (the
    bounds' rescaling reference, the thermostat's energy, the fractional
    candidates, ...) gives a restored run that differs here, attribute by
    attribute, before any step shows it."""
    m = Mixture.common_alpha(4, 1 / 3, 1, 0.8)
    run = dsmc.MeasuredRun.start(m, flow, particles=600, replicas=2, seed=5,
                                 settings=dsmc.RunSettings(measure_time=2.0, max_time=60.0, distribution=True))
    run.measure()
    run.save(tmp_path / "run.ck")
    back = dsmc.MeasuredRun.load(tmp_path / "run.ck")
    assert run.loop.t_ref is not None and run.loop.record.n > 0 and run.loop.histograms
    if flow == "cooling":
        assert np.all(run.sim.thermostat > 0)
    _same_state(run.sim, back.sim, "sim")
    _same_state(run.loop, back.loop, "loop")
    assert run.settings == back.settings and run.time_unit == back.time_unit


def test_a_second_ctrl_c_keeps_a_whole_checkpoint(tmp_path):
    """Ctrl-C twice, at four gaps: the second stops the run at once, and the
    checkpoint on disk is whole (the last complete one, or the one the first
    Ctrl-C asked for); the message says which."""
    for attempt, gap in enumerate((0.0, 0.001, 0.003, 0.01)):
        ck = tmp_path / f"run{attempt}.ck"
        p = subprocess.Popen([sys.executable, "-m", "granf", *ARGS, "--checkpoint", str(ck), "--checkpoint-every",
                              "0.05"], stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True)
        deadline = time.monotonic() + 60
        while time.monotonic() < deadline and p.poll() is None and not (ck.exists() and _stepping(p.pid)):
            time.sleep(0.02)
        p.send_signal(signal.SIGINT)
        time.sleep(gap)
        p.send_signal(signal.SIGINT)
        _, err = p.communicate(timeout=120)
        assert p.returncode == 130 and err.count("\n") == 1, (gap, err)
        assert "checkpoint written to" in err or "holds the last one, whole" in err, (gap, err)
        dsmc.MeasuredRun.load(ck)
        assert not list(tmp_path.glob(".*.tmp"))


def test_a_second_ctrl_c_before_any_checkpoint_says_so(tmp_path):
    ck = tmp_path / "run.ck"
    p = subprocess.Popen([sys.executable, "-m", "granf", *ARGS, "--checkpoint", str(ck), "--checkpoint-every",
                          "1000"], stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True)
    deadline = time.monotonic() + 60
    while time.monotonic() < deadline and p.poll() is None and not _stepping(p.pid):
        time.sleep(0.02)
    p.send_signal(signal.SIGINT)
    p.send_signal(signal.SIGINT)
    _, err = p.communicate(timeout=120)
    assert p.returncode == 130 and err.count("\n") == 1
    assert ("no checkpoint had been written yet" in err and not ck.exists()) or "checkpoint written to" in err, err


def _stepping(pid: int) -> bool:
    """The process has started its run (its CPU time passed a second: import and start-up are less)."""
    with open(f"/proc/{pid}/stat") as fh:
        fields = fh.read().rsplit(")", 1)[1].split()
    return (int(fields[11]) + int(fields[12])) / __import__("os").sysconf("SC_CLK_TCK") > 1.0


@pytest.fixture(scope="module")
def a_checkpoint(tmp_path_factory):
    ck = tmp_path_factory.mktemp("ck") / "c.npz"
    out = granf("dsmc", "--particles", "2000", "--replicas", "2", "--measure-time", "20", "--checkpoint", str(ck),
                "--checkpoint-every", "0.01", "--json")
    assert out.returncode == 0, out.stderr
    return ck


def _rewritten(src, dst, edit, checksum: bool):
    from granf.dsmc import checkpoint as ckm
    with np.load(src) as z:
        arrays = {k: z[k] for k in z.files}
    header = json.loads(bytes(arrays.pop("header")).decode())
    edit(header)
    if checksum:                 # a header forged with its checksum made anew
        header["checksum"] = ckm._checksum(header, arrays)
    np.savez(dst, header=np.frombuffer(json.dumps(header).encode(), dtype=np.uint8), **arrays)
    return dst


@pytest.mark.parametrize("edit, checksum, message", [
    (lambda h: h["mixture"].update(mass_ratio=2.0), False, "changed after it was written"),
    (lambda h: h["mixture"].update(mass_ratio=2.0), True, "inconsistent"),
    (lambda h: h["mixture"].update(size_ratio=3.0), True, "inconsistent"),
    (lambda h: h["units"].update(n1=h["units"]["n1"] - 1, n2=h["units"]["n2"] + 1), True, "inconsistent"),
    (lambda h: h.update(seed=8), False, "changed after it was written"),
], ids=["mass ratio", "mass ratio, checksum forged", "size ratio, forged", "composition, forged", "seed"])
def test_an_edited_checkpoint_is_refused(a_checkpoint, tmp_path, edit, checksum, message):
    bad = _rewritten(a_checkpoint, tmp_path / "bad.npz", edit, checksum)
    out = granf("dsmc", "--resume", str(bad), "--json")
    assert out.returncode == 2 and out.stdout == "" and out.stderr.count("\n") == 1 and message in out.stderr


@pytest.mark.parametrize("flags", [["--mass-ratio", "3"], ["--alpha", "0.9"], ["--particles", "500"],
                                   ["--seed", "2"], ["--flow", "cooling"], ["--measure-time", "5"]])
def test_flags_beside_resume_that_the_checkpoint_fixes_are_refused(a_checkpoint, flags):
    out = granf("dsmc", "--resume", str(a_checkpoint), *flags)
    assert out.returncode == 2 and out.stderr.count("\n") == 1 and flags[0] in out.stderr and "--resume" in out.stderr


def test_a_checkpoint_whose_snapshots_lack_the_second_moments_is_refused(tmp_path):
    """A distribution's snapshots keep V^2, V^4 and each species' V_k V_l
    (granf.dsmc.distribution.MOMENTS); one that holds V^2 and V^4 alone
    (forged with its checksum) cannot give a2 and is refused, not resumed."""
    ck = tmp_path / "d.npz"
    dsmc.run(Mixture.common_alpha(2, 1, 1, 0.8), "cooling", 1000, 1, measure_time=30, distribution=True,
             checkpoint=ck, checkpoint_every=0.001)

    def old_layout(path, dst):
        from granf.dsmc import checkpoint as ckm
        with np.load(path) as z:
            arrays = {k: z[k] for k in z.files}
        header = json.loads(bytes(arrays.pop("header")).decode())
        sums = [k for k in arrays if k.startswith("hist_") and k.endswith("_sums")]
        assert sums
        for k in sums:
            arrays[k] = arrays[k][:, :2]
        header["checksum"] = ckm._checksum(header, arrays)
        np.savez(dst, header=np.frombuffer(json.dumps(header).encode(), dtype=np.uint8), **arrays)
        return dst

    assert dsmc.resume(ck).details["distribution"]["snapshots"] > 0
    with pytest.raises(InputError, match="incomplete or inconsistent"):
        dsmc.resume(old_layout(ck, tmp_path / "old.npz"))
