"""The bad-input contract, table-driven over every command and option: exit
status 2, one line on stderr naming the flag exactly as the user typed it,
no traceback, nothing written."""

import os
import re

import numpy as np
import pytest

from granf import cli

MIXTURE_FLOATS = ["--mass-ratio", "--concentration-ratio", "--size-ratio", "--alpha", "--alpha-11", "--alpha-22",
                  "--alpha-12"]
BAD_FLOATS = ["nan", "inf", "-inf", "-1", "0", "1e308", "abc", ""]
BAD_COUNTS = ["-1", "0", "abc", "", "1.5", str(10**30)]

CASES = []
for command in ("theory", "dsmc", "compare"):
    for flag in MIXTURE_FLOATS:
        CASES += [([command, flag, v], flag) for v in BAD_FLOATS]
CASES += [(["theory", "--a-star", v], "--a-star") for v in BAD_FLOATS]
for command in ("dsmc", "compare"):
    for flag in ("--particles", "--replicas", "--threads"):
        CASES += [([command, flag, v], flag) for v in BAD_COUNTS]
    CASES += [([command, "--seed", v], "--seed") for v in ("-1", "abc", "", "1.5", str(2**64))]
    CASES += [([command, "--measure-time", v], "--measure-time") for v in BAD_FLOATS]
    CASES += [([command, "--particles", "10000000", "--replicas", "100000"], "--replicas")]   # 24 TB of velocities
for flag in ("--mass-ratio", "--concentration-ratio", "--size-ratio"):
    CASES += [(["series", flag, v], flag) for v in BAD_FLOATS]
CASES += [(["series", "--order", v], "--order") for v in ("-1", "13", "abc", "", "1.5", str(10**30))]
CASES += [(["series", "--digits", v], "--digits") for v in ("0", "5", "100000", "abc")]
CASES += [(["series", "--arithmetic", "fast"], "--arithmetic"), (["dsmc", "--flow", "sideways"], "--flow"),
          (["theory", "--approximation", "three-temperature"], "--approximation"),
          (["theory", "--no-such-flag"], "--no-such-flag"), (["dsmc", "--particle", "5"], "--particle"),
          (["figure", "fig3", "--figure", "/nonexistent/dir/x.png"], "--figure"),
          (["figure", "fig3", "--figure", "x.gif"], "--figure"), (["figure", "fig3"], "--figure"),
          (["figure", "fig3", "--out", "x.png"], "--out"),       # no such flag of granf figure
          (["derive", "--out", "/proc/version/sub"], "--out")]
CASES += [(["run", "fig3", "--quick", "--workers", v], "--workers") for v in BAD_COUNTS]
CASES += [(["dsmc", "--tolerance", v], "--tolerance") for v in BAD_FLOATS + ["1e-9", "0.9"]]
CASES += [(["dsmc", "--collision-step", v], "--collision-step") for v in BAD_FLOATS + ["1"]]
CASES += [(["dsmc", "--tolerance", "0.01", "--quantities", "P_xz"], "--quantities"),
          (["dsmc", "--tolerance", "0.01", "--quantities", ""], "--quantities"),
          (["dsmc", "--quantities", "P_xy"], "--quantities"),
          (["dsmc", "--tolerance", "0.01", "--observables", "P_xz"], "--observables"),   # the old name, as typed
          (["cost", "--quantities", "nonsense"], "--quantities"), (["cost", "--observables", "nonsense"], "--observables"), (["cost", "--figure", "x.gif"], "--figure"),
          (["cost", "--figure", "/nonexistent/dir/x.png"], "--figure"), (["cost", "--seed", "-1"], "--seed")]
CASES += [(["cost", flag, v], flag) for flag in MIXTURE_FLOATS for v in ("nan", "-1", "abc")]
CASES += [(["dsmc", "--tolerance", "0.05", "--concentration-ratio", "1e-6"], "--concentration-ratio"),   # 4.5 GiB pilot
          (["cost", "--quick", "--concentration-ratio", "1e-3"], "--concentration-ratio"),   # N = 1.6e6: minutes
          (["dsmc", "--quick", "--tolerance", "0.01"], "--quick"),
          (["cost", "--quick", "--target", "1e-9"], "--target")]
CASES += [(["dsmc", "--resume", "x.npz", "--tolerance", "0.01"], "--tolerance"),
          (["dsmc", "--resume", "x.npz", "--checkpoint", "/proc/x/y"], "--checkpoint"),
          (["dsmc", "--resume", "/nonexistent/dir/x.npz"], "--resume")]
CASES += [(["cost", "discussion", flag, "5"], flag) for flag in ("--mass-ratio", "--alpha", "--alpha-12")]  # scene + flags
CASES += [(["cost", "--alpha", "1", "--quick"], "--alpha"),                 # refused before the ladder runs
          (["run", "fig3", "--quick", "--out", ""], "--out"), (["run", "fig3", "--quick", "--out", " "], "--out"),
          (["derive", "--out", ""], "--out")]
# Output paths, a class: every command's file or folder, checked before any work (by a probe file, the only
# test /proc and /sys answer truly as root), nothing left behind.
LONG = "a" * 300
for argv, flag in ((["run", "fig3", "--quick", "--out"], "--out"), (["derive", "--out"], "--out"),
                   (["figure", "fig3", "--quick", "--figure"], "--figure"), (["cost", "--quick", "--figure"], "--figure"),
                   (["dsmc", "--checkpoint"], "--checkpoint")):
    file_like = flag != "--out"
    for bad in ("/proc/granf", "/sys/granf", LONG, "dangling", f"{LONG}/x", "/dev/null/x"):
        CASES.append(([*argv, bad + (".png" if file_like and argv[0] in ("figure", "cost") else "")], flag))
CASES += [(["run", "fig3", "--quick", "--scheduler", "tcp://127.0.0.1:1"], "--scheduler"),   # nobody listens
          (["run", "fig3", "--quick", "--scheduler", "nonsense://x"], "--scheduler"),
          (["run", "fig3", "--quick", "--scheduler", "ucx://127.0.0.1:8786"], "--scheduler"),
          (["run", "fig3", "--quick", "--scheduler", "tls://127.0.0.1:1"], "--scheduler")]


def _call(argv, capsys):
    try:
        code = cli.main(argv)
    except SystemExit as exc:      # argparse's own errors
        code = exc.code
    out = capsys.readouterr()
    return code, out.out, out.err


@pytest.mark.parametrize("argv,flag", CASES, ids=[" ".join(a) or "-" for a, _ in CASES])
def test_bad_input_is_one_line_naming_the_flag(argv, flag, capsys, tmp_path, monkeypatch):
    monkeypatch.chdir(tmp_path)
    links = [a for a in argv if a.startswith("dangling")]
    for name in links:                      # a symbolic link to nothing, made here
        os.symlink("/nonexistent/dir/x", tmp_path / name)
    code, out, err = _call(argv, capsys)
    assert code == 2, (argv, out, err)
    assert out == "" and err.count("\n") == 1 and "Traceback" not in err, err
    assert err.startswith(f"granf {argv[0]}: error: ") or err.startswith("granf: error: "), err
    assert re.search(rf"(?<![\w-]){re.escape(flag)}(?![\w-])", err), (flag, err)
    assert sorted(p.name for p in tmp_path.iterdir()) == links   # nothing written
    assert _flags_named(err) <= _flags_of(argv[0]) | set(argv), (err, _flags_named(err) - _flags_of(argv[0]))


def _flags_named(message: str) -> set[str]:
    """Every --flag a message names (advice included)."""
    return set(re.findall(r"(?<![\w-])--[a-z][a-z0-9-]*", message))


def _flags_of(command: str) -> set[str]:
    """The flags the command's parser has: a message may advise only these."""
    from granf.cli.parser import COMMANDS, build_parser
    if command not in COMMANDS:
        return set()
    parser = build_parser(command)
    sub = next(a for a in parser._actions if a.__class__.__name__ == "_SubParsersAction").choices[command]
    return {o for a in sub._actions for o in a.option_strings}


@pytest.mark.parametrize("value", ["abc", "1.5", "0", "-2", "2000", "1e3"])
def test_a_bad_granf_threads_is_named_as_the_variable(value, capsys, tmp_path, monkeypatch):
    monkeypatch.chdir(tmp_path)
    monkeypatch.setenv("GRANF_THREADS", value)
    code, out, err = _call(["dsmc", "--particles", "2000", "--replicas", "2", "--measure-time", "5"], capsys)
    assert code == 2 and out == "" and err.count("\n") == 1 and "Traceback" not in err, err
    assert err.startswith("granf dsmc: error: GRANF_THREADS must be a whole number") and repr(value) in err, err
    assert list(tmp_path.iterdir()) == []


def test_a_good_granf_threads_is_the_default_thread_count(monkeypatch):
    from granf.dsmc.state import default_threads
    monkeypatch.setenv("GRANF_THREADS", " 3 ")
    assert default_threads() == 3
    monkeypatch.delenv("GRANF_THREADS")
    assert default_threads() >= 1


def _server(reply: bytes | None):
    """A loopback server on a free port that answers every connection with
    `reply` (None: accepts and stays silent, as an HTTP server waiting for a
    request line). Bounded: it stops when its socket is closed."""
    import socket
    import threading
    srv = socket.socket()
    srv.bind(("127.0.0.1", 0))
    srv.listen(8)
    held = []

    def serve():
        while True:
            try:
                conn, _ = srv.accept()
            except OSError:
                break
            held.append(conn)
            if reply is not None:
                try:
                    conn.sendall(reply)
                except OSError:
                    pass

    threading.Thread(target=serve, daemon=True).start()

    def close():
        srv.close()
        for c in held:
            c.close()
    return f"tcp://127.0.0.1:{srv.getsockname()[1]}", close


@pytest.mark.parametrize("reply,needle", [(b"\xff" * 64, "does not answer as a Dask scheduler"),
                                          (None, "cannot reach a Dask scheduler")], ids=["garbage", "silent"])
def test_a_service_that_is_not_a_dask_scheduler_is_one_line(reply, needle, capsys, tmp_path, monkeypatch):
    """Garbage (was a MemoryError of '3.07 EiB' or a raw Dask error) and a
    server that never answers the handshake (was a hang): one line, status 2."""
    pytest.importorskip("distributed")
    from granf.scenes import distributed as d
    monkeypatch.setattr(d, "CONNECT_SECONDS", 2.0)
    monkeypatch.chdir(tmp_path)
    address, close = _server(reply)
    try:
        code, out, err = _call(["run", "fig3", "--quick", "--scheduler", address], capsys)
    finally:
        close()
    assert code == 2 and err.count("\n") == 1 and needle in err and "Traceback" not in err, err
    assert list(tmp_path.iterdir()) == []


# --- the Python API: the same one-line InputError, naming the parameter ----------------------

def _api_cases():
    import granf
    from granf import Mixture, dsmc, theory
    from granf.theory import closures
    m = Mixture.common_alpha(10, 1, 1, 0.75)
    return [
        ("Mixture(10**400)", lambda: Mixture(10**400), "mass_ratio must be finite in double precision"),
        ("Mixture(nan)", lambda: Mixture(float("nan")), "mass_ratio must be finite"),
        ("Mixture(alpha '0.5')", lambda: Mixture(1, 1, 1, "0.5"), "alpha_11 must be a real number"),
        ("theory.solve(dict)", lambda: theory.solve({"mass_ratio": 10}), "mixture must be a granf.Mixture, got dict"),
        ("theory.solve(None)", lambda: theory.solve(None), "mixture must be a granf.Mixture, got NoneType"),
        ("theory.cooling(None)", lambda: theory.cooling(None), "mixture must be a granf.Mixture"),
        ("granf.solve(None)", lambda: granf.solve(None), "mixture must be a granf.Mixture"),
        ("a2 a 1-tuple", lambda: closures.steady_shear_given_a2(m, (0.1,), "quadratic-a2"), "a2 must be a pair"),
        ("a2 = -2", lambda: closures.steady_shear_given_a2(m, (-2, 0.1), "quadratic-a2"), r"a2\[0\] must lie in"),
        ("closure sonine", lambda: closures.steady_shear(m, "sonine"), "first Sonine is granf.theory.solve"),
        ("tensor='false'", lambda: dsmc.run(m, tensor="false"), "tensor must be True or False, got 'false'"),
        ("measure tensor 'yes'", lambda: dsmc.run(m, measure={"tensor": "yes"}), "tensor must be True or False"),
        ("allow_coarse 1", lambda: dsmc.run(m, allow_coarse=1), "allow_coarse must be True or False"),
        ("checkpoint nodir/x", lambda: dsmc.run(m, checkpoint="nodir/x"), "does not exist"),
        ("dsmc.run(dict)", lambda: dsmc.run({}, particles=100), "mixture must be a granf.Mixture"),
        ("checkpoint 5", lambda: dsmc.run(m, checkpoint=5), "checkpoint must be a path"),
        ("granf.solve bogus option", lambda: granf.solve(m, method="best", bogus=1),
         "method scale-mixture-a2 takes no option 'bogus'"),
        ("granf.solve dsmc bogus option", lambda: granf.solve(m, method="dsmc", particle=100),
         "method dsmc takes no option 'particle'"),
        ("initial_pressures shape", lambda: dsmc.Simulation(m, particles=100, replicas=1, initial_pressures=[[1]]),
         r"initial_pressures must be two 3x3 arrays, got shape \(1, 1\)"),
        ("initial_pressures not positive", lambda: dsmc.Simulation(m, particles=100, replicas=1,
                                                                     initial_pressures=[-np.eye(3), np.eye(3)]),
         "initial_pressures must be positive definite"),
        ("initial_pressures not symmetric", lambda: dsmc.Simulation(
            m, particles=100, replicas=1, initial_pressures=[np.eye(3), [[1, 0.5, 0], [0, 1, 0], [0, 0, 1]]]),
         "initial_pressures must be finite and symmetric"),
    ]


@pytest.mark.parametrize("index", range(21))
def test_the_api_refuses_bad_input_in_one_line_before_running(index):
    from granf import InputError
    name, call, message = _api_cases()[index]
    with pytest.raises(InputError, match=message) as info:
        call()
    assert "\n" not in str(info.value), name
