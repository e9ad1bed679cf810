"""The `granf` command: version, help, and one-line errors with exit status 2."""

import json
import subprocess
import sys

import pytest

import granf
from granf_cli import granf as run          # a fresh interpreter: version, help, exit status
from granf_cli import granf_in_process
from scene_files import scene_text


def _names(flag: str, line: str) -> bool:
    """The flag appears as a whole word (not as part of another flag)."""
    import re
    return re.search(rf"(?<![\w-]){re.escape(flag)}(?![\w-])", line) is not None


def test_version_is_the_one_in_meson_build():
    """One place for the version: meson.build's project(); the installed
    metadata, granf.__version__ and `granf --version` all read it."""
    import re
    from importlib.metadata import version
    from pathlib import Path
    meson = (Path(__file__).resolve().parents[1] / "meson.build").read_text()
    (declared,) = re.findall(r"^project\(.*?version:\s*'([^']+)'", meson, flags=re.S | re.M)
    out = run("--version")
    assert out.returncode == 0
    assert out.stdout.strip() == f"granf {declared}"
    assert granf.__version__ == version("granf") == declared


def test_help_lists_usage():
    out = run("--help")
    assert out.returncode == 0 and "usage: granf" in out.stdout


def test_unknown_flag_is_one_line_exit_2():
    out = run("--no-such-flag")
    assert out.returncode == 2
    assert out.stderr.count("\n") == 1 and "--no-such-flag" in out.stderr
    assert "Traceback" not in out.stderr


def test_subpackages_load_on_first_use():
    """`import granf` then granf.theory, granf.dsmc, ...: each loads when first
    reached, and not before."""
    code = ("import sys, granf; before = 'granf.theory' in sys.modules; "
            "s = granf.theory.solve(granf.Mixture.common_alpha(10, 1, 1, 0.75)); "
            "print(before, round(s.gamma, 4), callable(granf.dsmc.run), callable(granf.series.expand), "
            "callable(granf.run_scene))")
    out = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, timeout=300)
    assert out.stdout.split() == ["False", "2.9452", "True", "True", "True"], out.stderr
    with pytest.raises(AttributeError, match="no_such"):
        granf.no_such


def test_import_granf_loads_neither_sympy_nor_matplotlib():
    code = "import granf, granf.dsmc, sys; print(any(m.split('.')[0] in ('sympy', 'matplotlib') for m in sys.modules))"
    out = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, timeout=300)
    assert out.stdout.strip() == "False", out.stderr


def test_a_sized_dsmc_command_loads_no_module_it_does_not_use():
    """`granf dsmc --tolerance ...` up to its first kernel call leaves out
    numpy.random (granf.seeds writes SeedSequence out), zipfile (checkpoints
    only) and scipy: its start-up
    (benchmarks/bench_accuracy.py --only cli)."""
    code = ("import sys; import granf.dsmc.state as st\n"
            "def first(self, *a, **k):\n"
            "    print('LOADED', sorted(m for m in ('numpy.random', 'zipfile', 'scipy', 'sympy') if m in sys.modules))\n"
            "    raise SystemExit(0)\n"
            "st.Simulation.advance = first\n"
            "from granf.cli import main; main(['dsmc', '--tolerance', '0.01', '--quiet'])")
    out = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, timeout=300)
    assert out.stdout.strip() == "LOADED []", (out.stdout, out.stderr[-2000:])


SERIES_SCENE = scene_text("series_without_sympy")

NO_SYMPY = """
import sys
from granf.cli import main
status = main(sys.argv[1:])
loaded = sorted({m.split('.')[0] for m in sys.modules} & {'sympy', 'theory'} | {m for m in sys.modules if 'derivation' in m})
print('LOADED', loaded, status)
"""


@pytest.mark.parametrize("argv", [
    ["series", "--order", "3", "--exact"],                       # exact arithmetic in the radical field
    ["series", "--order", "8", "--mass-ratio", "0.3"],           # auto: floating point (mpmath)
    ["cost", "--quick", "--json"],                               # series, Pade, theory and DSMC points
    ["run", "SCENE", "--quiet", "--out", "OUT"],                 # a scene with a series task
])
def test_runtime_commands_never_import_sympy(argv, tmp_path):
    """The series engine runs on granf's own field (granf.series), so only
    `granf derive` loads SymPy or the derivation package."""
    scene = tmp_path / "series-scene.toml"
    scene.write_text(SERIES_SCENE)
    argv = [str(scene) if a == "SCENE" else str(tmp_path / "out") if a == "OUT" else a for a in argv]
    out = subprocess.run([sys.executable, "-c", NO_SYMPY, *argv], capture_output=True, text=True, timeout=300,
                         cwd=tmp_path)
    assert out.stdout.splitlines()[-1] == "LOADED [] 0", (out.stdout[-500:], out.stderr[-2000:])


def test_theory_json_has_the_stable_keys_and_values(capsys):
    import json
    out = granf_in_process(capsys, "theory", "--mass-ratio", "10", "--concentration-ratio", "1", "--size-ratio", "1",
              "--alpha", "0.75", "--json")
    assert out.returncode == 0, out.stderr
    d = json.loads(out.stdout)
    for k in ("gamma", "a_star", "T_star", "P_xx", "P_yy", "P_zz", "P_xy", "zeta_1", "zeta_2", "species"):
        assert k in d, k
    assert round(-d["P_xy"], 3) == 0.498 and round(d["P_yy"], 3) == 0.743
    assert len(d["species"]) == 2 and {"P_xx", "P_yy", "P_xy", "T_over_T"} <= set(d["species"][0])
    # Every value as the 50-digit reference has it (an independent solution of the same equations).
    from granf import Mixture, reference
    ref = reference.solve(Mixture.common_alpha(10, 1, 1, 0.75)).as_floats()
    for k in ("gamma", "a_star", "T_star", "P_xx", "P_yy", "P_xy"):
        assert abs(d[k] / ref[k] - 1) < 1e-13, k
    for i in range(2):
        for k in ("P_xy", "P_yy", "T_over_T"):
            assert abs(d["species"][i][k] / ref["species"][i][k] - 1) < 1e-13, (i, k)


def test_theory_per_pair_flags_override_alpha(capsys):
    import json
    a = json.loads(granf_in_process(capsys, "theory", "--alpha", "0.75", "--alpha-12", "0.9", "--json").stdout)
    b = json.loads(granf_in_process(capsys, "theory", "--alpha-11", "0.75", "--alpha-22", "0.75", "--alpha-12", "0.9",
                       "--alpha", "0.3", "--json").stdout)
    assert a["mixture"]["alpha_12"] == 0.9 and a["gamma"] == b["gamma"]


def test_theory_single_temperature_at_prescribed_a_star(capsys):
    import json
    d = json.loads(granf_in_process(capsys, "theory", "--approximation", "single-temperature", "--a-star", "0.4798063643821987",
                       "--json").stdout)
    assert round(-d["P_xy"], 3) == 0.456 and round(d["P_yy"], 3) == 0.815


@pytest.mark.parametrize("args,flag", [
    (("--alpha", "1.5"), "--alpha"), (("--alpha-12", "0"), "--alpha-12"),
    (("--mass-ratio", "-1"), "--mass-ratio"), (("--size-ratio", "nan"), "--size-ratio"),
    (("--concentration-ratio", "inf"), "--concentration-ratio"), (("--a-star", "-0.1"), "--a-star"),
    (("--alpha", "1"), "--alpha"), (("--approximation", "bogus"), "--approximation"),
    (("--frobnicate",), "--frobnicate"),
])
def test_theory_bad_input_is_one_line_exit_2(args, flag, capsys):
    out = granf_in_process(capsys, "theory", *args)
    assert out.returncode == 2
    assert out.stdout == ""
    lines = out.stderr.strip().splitlines()
    assert len(lines) == 1 and _names(flag, lines[0]) and "Traceback" not in out.stderr, out.stderr


def test_elastic_mixture_says_there_is_no_steady_state(capsys):
    out = granf_in_process(capsys, "theory", "--alpha", "1")
    assert out.returncode == 2 and "no steady shear state" in out.stderr


def test_dsmc_json_pairs_every_value_with_its_error(capsys):
    import json
    out = granf_in_process(capsys, "dsmc", "--particles", "2000", "--replicas", "2", "--measure-time", "20", "--json", "--time-series")
    assert out.returncode == 0, out.stderr
    d = json.loads(out.stdout)
    for k in ("gamma", "a_star", "T_star", "P_xx", "P_yy", "P_zz", "P_xy"):
        assert k in d and k + "_err" in d and d[k + "_err"] > 0, k
    assert len(d["species"]) == 2 and "P_xy_err" in d["species"][0]
    c = d["counters"]
    assert c["candidates"]["12"] >= c["collisions"]["12"] > 0 and c["kernel_seconds"] > 0
    assert len(d["time_series"]["T_star"]) == len(d["time_series"]["reduced_time"]) > 10


def test_dsmc_cooling_json_has_zeta_star(capsys):
    import json
    d = json.loads(granf_in_process(capsys, "dsmc", "--flow", "cooling", "--alpha", "0.8", "--particles", "2000", "--replicas", "2",
                       "--measure-time", "20", "--json").stdout)
    assert d["zeta_star"] > 0 and d["zeta_star_err"] > 0 and "a_star" not in d


@pytest.mark.parametrize("args,flag", [
    (("--particles", "3"), "--particles"), (("--replicas", "0"), "--replicas"), (("--seed", "-2"), "--seed"),
    (("--alpha", "0"), "--alpha"), (("--flow", "sideways"), "--flow"), (("--threads", "0"), "--threads"),
    (("--particles", "ten"), "--particles"), (("--alpha", "1"), "--alpha"),
])
def test_dsmc_bad_input_is_one_line_exit_2(args, flag, capsys):
    out = granf_in_process(capsys, "dsmc", *args)
    assert out.returncode == 2 and out.stdout == ""
    lines = out.stderr.strip().splitlines()
    assert len(lines) == 1 and _names(flag, lines[0]), out.stderr


def test_compare_table_shows_all_three_columns(capsys):
    out = granf_in_process(capsys, "compare", "--particles", "2000", "--replicas", "2", "--measure-time", "20")
    assert out.returncode == 0, out.stderr
    assert "two-temperature" in out.stdout and "single-temperature" in out.stdout and "DSMC" in out.stdout
    row = next(line for line in out.stdout.splitlines() if line.startswith("-P_xy*"))
    dsmc_value = float(row.split()[1].split("(")[0])
    assert abs(dsmc_value - 0.498) < 0.03  # a small run, still near the paper's simulation
    assert row.split()[2] == "0.4984" and row.split()[3] == "0.4564"


def test_figure_is_written_atomically_as_a_png(tmp_path, capsys):
    out = tmp_path / "fig3.png"
    r = granf_in_process(capsys, "figure", "fig3", "--figure", str(out))
    assert r.returncode == 0, r.stderr
    data = out.read_bytes()
    assert data[:8] == b"\x89PNG\r\n\x1a\n" and len(data) > 10_000
    # the figure's data and caption beside it, and no temporary left behind
    assert sorted(p.name for p in tmp_path.iterdir()) == ["fig3-caption.txt", "fig3.csv", "fig3.png"]
    assert (tmp_path / "fig3.csv").read_text().startswith("method,mass_ratio,")
    # no DSMC drawn (no --dsmc): the caption and the legend say nothing of it
    caption = (tmp_path / "fig3-caption.txt").read_text()
    assert caption.strip() and "DSMC" not in caption and "{" not in caption
    r = granf_in_process(capsys, "figure", "fig3", "--figure", str(tmp_path / "fig3.svg"))
    svg = (tmp_path / "fig3.svg").read_text()
    assert r.returncode == 0 and "lines: theory" in svg and "DSMC" not in svg


@pytest.mark.parametrize("args,needle", [
    (("fig9", "--figure", "x.png"), "fig9"), (("fig3", "--figure", "x.jpg"), ".png"),
    (("fig3", "--figure", "/nonexistent/dir/x.png"), "--figure"),
])
def test_figure_bad_input_is_one_line_exit_2(args, needle, capsys):
    r = granf_in_process(capsys, "figure", *args)
    assert r.returncode == 2 and r.stderr.count("\n") == 1 and needle in r.stderr, r.stderr


def test_output_piped_into_a_closed_reader_ends_quietly():
    """`granf theory | head -1`: the reader goes away; no BrokenPipeError traceback."""
    p = subprocess.Popen([sys.executable, "-m", "granf", "theory"], stdout=subprocess.PIPE, stderr=subprocess.PIPE)
    p.stdout.close()
    err = p.stderr.read()
    p.wait(timeout=120)
    assert b"Traceback" not in err and b"Exception ignored" not in err, err
    assert p.returncode == 141


@pytest.mark.parametrize("argv,flag", [
    (["theory", "--mass-ratio", "-inf"], "--mass-ratio"), (["theory", "--alpha", "-nan"], "--alpha"),
    (["dsmc", "--measure-time", "-inf"], "--measure-time"), (["dsmc", "--measure-time", "0"], "--measure-time"),
    (["dsmc", "--measure-time", "1e12"], "--measure-time"), (["compare", "--measure-time", "1e12"], "--measure-time"),
    (["theory", "--a-star", "-Infinity"], "--a-star"),
])
def test_negative_words_and_out_of_range_times_name_the_flag(argv, flag, capsys):
    out = granf_in_process(capsys, *argv)
    assert out.returncode == 2 and out.stderr.count("\n") == 1, out.stderr
    assert out.stderr.startswith(f"granf {argv[0]}: error: {flag} "), out.stderr


def test_a_composition_off_by_more_than_one_percent_is_refused_or_run_coarse_with_a_warning():
    out = run("dsmc", "--concentration-ratio", "1e-6", "--particles", "2000")
    assert out.returncode == 2 and out.stderr.count("\n") == 1, out.stderr
    assert out.stderr.startswith("granf dsmc: error: --particles 2000 give N1 = 2, N2 = 1998") and \
        "50,000,101 of them (or --allow-coarse for a coarse composition)" in out.stderr
    out = run("dsmc", "--concentration-ratio", "1e-3", "--particles", "300", "--replicas", "1", "--measure-time", "5",
              "--allow-coarse", "--json")
    assert out.returncode == 0, out.stderr
    d = json.loads(out.stdout)
    st = d["settings"]
    assert (st["N1"], st["N2"]) == (2, 298) and st["x1_simulated"] == 2 / 300 and st["x1_requested"] == 1e-3 / 1.001
    warnings = out.stderr.splitlines()
    assert any("concentration ratio of 0.00671" in w and "coarse composition as allowed" in w for w in warnings)
    assert any(w.startswith("granf dsmc: warning: species 1 has only 2 particles") for w in warnings)


def test_granf_theory_needs_no_scipy():
    """The steady-state solve imports nothing heavy (start-up)."""
    code = "import sys; from granf import cli; cli.main(['theory']); print('scipy' in sys.modules)"
    out = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, timeout=120)
    assert out.stdout.strip().splitlines()[-1] == "False", out.stderr


@pytest.mark.parametrize("argv", [
    ["dsmc", "--tolerance", "0.05", "--quantities", "P_xy", "--json"],      # the prediction line
    ["cost", "--quick", "--json"],                                           # the ladder's progress lines
])
def test_quiet_silences_progress_and_nothing_else(argv, capsys):
    loud = granf_in_process(capsys, *argv)
    quiet = granf_in_process(capsys, *argv, "--quiet")
    assert loud.returncode == quiet.returncode == 0, quiet.stderr
    assert loud.stderr.strip() and quiet.stderr == ""
    assert json.loads(quiet.stdout).keys() == json.loads(loud.stdout).keys()


def test_every_command_that_reports_progress_takes_quiet():
    from granf.cli.parser import build_parser
    sub = next(a for a in build_parser()._actions if a.dest == "command").choices
    for name in ("dsmc", "cost", "derive", "run"):
        assert "--quiet" in sub[name]._option_string_actions, name


def test_a_command_line_builds_only_its_command_and_parses_the_same():
    """main() builds only the subcommand the command line names (start-up):
    that parser's help and parse are the full parser's, and the full one
    lists exactly COMMANDS."""
    from granf.cli.parser import COMMANDS, build_parser

    def sub(parser):
        return next(a for a in parser._actions if a.dest == "command").choices

    full = sub(build_parser())
    assert tuple(full) == COMMANDS
    for name in COMMANDS:
        alone = sub(build_parser(name))
        assert list(alone) == [name]
        assert alone[name].format_help() == full[name].format_help(), name
    argv = ["dsmc", "--tolerance", "0.001", "--quantities", "P_xy", "--seed", "9", "--quiet"]
    assert vars(build_parser("dsmc").parse_args(argv)) == vars(build_parser().parse_args(argv))


def test_numbers_keep_their_significant_digits(capsys):
    """Text tables never round a small value to 0, a huge one into hundreds
    of digits, or 1 - 1e-12 to 1 (fixed decimals only where they show as many
    significant digits)."""
    from granf.report import exact, num
    assert num(4.519e-6) == "4.519e-06" and num(0.5) == "0.500000" and num(0.0) == "0.000000"
    assert num(1e200) == "1e+200" and num(1234567.0, 4) == "1.235e+06" and num(123456.7, 1) == "123456.7" and num(-0.0012, 4) == "-0.0012"
    assert exact(1 - 1e-12) == "0.999999999999" and exact(10.0) == "10" and exact(1e-6) == "1e-06"
    out = granf_in_process(capsys, "theory", "--a-star", "1e-100", "--alpha-12", "0.999999999999")
    assert out.returncode == 0 and "T* = 1e+200" in out.stdout and "alpha_12 = 0.999999999999" in out.stdout


def test_a_stdout_that_cannot_be_written_is_one_line_exit_2():
    """`granf theory > /dev/full` and `granf theory >&-`: one line naming
    standard output, status 2, no traceback (a full disk was a traceback, a
    closed stdout exit 0 with the result lost)."""
    import os
    with open("/dev/full", "w") as full:
        p = subprocess.run([sys.executable, "-m", "granf", "theory", "--json"], stdout=full, stderr=subprocess.PIPE,
                           text=True, timeout=120)
    assert p.returncode == 2 and p.stderr == "granf theory: error: cannot write to standard output " \
                                             "(No space left on device)\n", p.stderr
    p = subprocess.run([sys.executable, "-m", "granf", "theory"], stderr=subprocess.PIPE, text=True, timeout=120,
                       preexec_fn=lambda: os.close(1))
    assert p.returncode == 2 and p.stderr == "granf theory: error: standard output is closed; nothing was run\n"


def test_a_seed_means_the_same_run_in_granf_compare_and_granf_dsmc(capsys):
    """One seed meaning: `granf compare --seed S` runs the DSMC of
    `granf dsmc --seed S` (not a scene seed the task's is derived from)."""
    args = ["--particles", "2000", "--replicas", "2", "--measure-time", "20", "--seed", "5", "--json"]
    compare = json.loads(granf_in_process(capsys, "compare", *args).stdout)["dsmc"]
    run = json.loads(granf_in_process(capsys, "dsmc", *args).stdout)
    for k in ("gamma", "T_star", "P_xy", "P_yy"):
        assert compare[k] == run[k] and compare[k + "_err"] == run[k + "_err"], k
    assert compare["settings"]["seed"] == run["settings"]["seed"] == 5


def test_quick_means_the_same_smoke_run_on_every_command(capsys):
    """--quick: 600 particles, one replica, 8 reduced times, for granf dsmc
    and granf compare as for the scenes."""
    from granf.vocabulary import QUICK_MEASURE_TIME, QUICK_PARTICLES
    for command in ("dsmc", "compare"):
        res = granf_in_process(capsys, command, "--quick", "--json")
        assert res.returncode == 0, res.stderr
        d = json.loads(res.stdout)
        st = (d["dsmc"] if command == "compare" else d)["settings"]
        assert (st["particles"], st["replicas"], st["measure_time"]) == (QUICK_PARTICLES, 1, QUICK_MEASURE_TIME)


def test_compare_leaves_an_unrealizable_single_temperature_column_empty_and_says_why(capsys):
    """At delta = 0.013 the single-temperature theory has no pressure tensor
    at the two-temperature a* (1.149 > 0.509): its column is '-', its JSON
    null, a warning says why; the rest of the table stands."""
    from granf_cli import granf
    args = ("compare", "--concentration-ratio", "0.013", "--particles", "1000", "--allow-coarse", "--quick")
    out = granf(*args)
    assert out.returncode == 0, out.stderr
    assert "no distribution has" in out.stderr and "left empty in the table" in out.stderr
    row = next(line for line in out.stdout.splitlines() if line.startswith("T* "))
    assert row.split()[3] == "-" and len(row.split()) == 8      # label, DSMC, 2T, 1T, four closures
    d = json.loads(granf_in_process(capsys, *args, "--json").stdout)
    assert d["single_temperature"]["T_star"] is None and d["two_temperature"]["T_star"] > 0
