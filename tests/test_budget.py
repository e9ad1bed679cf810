"""A request this machine cannot finish in the budget (granf.limits) is
refused before it starts, in one line that gives its predicted seconds and
bytes and names --allow-long; the same flags with --allow-long run it; one
beyond the machine's memory is refused whatever the flags."""

import json
import os
import subprocess
import sys

import pytest

from granf.limits import LONG_SECONDS, dsmc_bytes, machine_memory


def _granf(*args, env=None, cwd=None):
    return subprocess.run([sys.executable, "-m", "granf", *args], capture_output=True, text=True, timeout=300,
                          env={**os.environ, **(env or {})}, cwd=cwd)


REFUSED = [  # (argv, what the line names)
    (["dsmc", "--particles", "1000000", "--replicas", "8", "--measure-time", "1000"], "min"),
    (["validity", "--tolerance", "1e-4"], " h "),
    (["series", "--order", "12", "--arithmetic", "exact", "--mass-ratio", "0.001",
      "--concentration-ratio", "1e-6", "--size-ratio", "0.1"], "can take minutes to hours"),
    (["run", "discussion", "--set", "methods.dsmc.tolerance=0", "--set", "methods.dsmc.particles=5000000"], "min"),
]


@pytest.mark.parametrize("argv, what", REFUSED, ids=[a[0] for a, _ in REFUSED])
def test_a_long_request_is_refused_in_one_line_before_it_starts(argv, what, tmp_path):
    out = _granf(*argv, cwd=tmp_path)
    assert out.returncode == 2 and out.stderr.count("\n") == 1, out.stderr
    assert "--allow-long" in out.stderr and what in out.stderr, out.stderr
    assert list(tmp_path.iterdir()) == []      # nothing ran, nothing written


def test_the_same_flags_with_allow_long_run_it(tmp_path):
    argv = ["dsmc", "--particles", "4000", "--replicas", "2", "--measure-time", "30", "--json"]
    low = {"GRANF_LONG_SECONDS": "0.01"}
    refused = _granf(*argv, env=low)
    assert refused.returncode == 2 and "predicted to take" in refused.stderr and "--allow-long" in refused.stderr
    ran = _granf(*argv, "--allow-long", env=low)
    assert ran.returncode == 0, ran.stderr
    assert json.loads(ran.stdout)["settings"]["particles"] == 4000


def test_a_sized_run_past_the_budget_is_refused_after_its_pilot():
    out = _granf("dsmc", "--tolerance", "5e-5", "--quiet")
    assert out.returncode == 2 and "--tolerance 5e-05: the sized run" in out.stderr and "--allow-long" in out.stderr


def test_beyond_the_machines_memory_even_allow_long_is_refused():
    n = int(machine_memory() / (48 * 8)) + 1
    assert dsmc_bytes(n, 8) > machine_memory()
    out = _granf("dsmc", "--particles", str(n), "--replicas", "8", "--allow-long")
    assert out.returncode == 2 and "more than this machine's" in out.stderr and out.stderr.count("\n") == 1


def test_cost_target_never_prints_a_plan_that_cannot_meet_it():
    out = _granf("cost", "--quick", "--quiet", "--json", "--target", "1e-5")
    assert out.returncode == 0, out.stderr
    tg = json.loads(out.stdout)["target"]
    assert not tg["reachable"] and "memory" in tg["why_not"]
    # the bias at the plan's step is below a third of the target
    assert all(b <= 1e-5 / 3 * 1.0001 for b in tg["time_step_bias"].values()), tg
    out = _granf("cost", "--quick", "--quiet", "--json", "--target", "0.001")
    tg = json.loads(out.stdout)["target"]
    assert tg["reachable"] and all(b <= 0.001 / 3 for b in tg["time_step_bias"].values())


def test_plan_of_a_hundred_thousand_points_checks_a_sample_and_lists_a_page(tmp_path):
    """Each DSMC point's check solves the theory: a 100,000-point plan checks
    an evenly spread sample of them (its speed is benchmarks' business)."""
    scene = tmp_path / "big.toml"
    scene.write_text('description = "a big sweep"\n[mixture]\nmass_ratio = { from = 1, to = 10, points = 1000 }\n'
                     'alpha = { from = 0.5, to = 0.95, points = 100 }\n[flow]\nkind = "shear"\n[observe]\n'
                     'quantities = ["gamma"]\n[methods.theory]\nclosures = ["sonine"]\n[methods.dsmc]\n'
                     'particles = 2000\n[output]\nfolder = "out"\n')
    out = _granf("plan", str(scene))
    assert out.returncode == 0, out.stderr
    assert "100100 tasks" in out.stdout and "checked 1000 DSMC points" in out.stdout
    assert len(out.stdout.splitlines()) < 80


def test_the_limit_is_five_minutes_unless_set():
    assert LONG_SECONDS == 300.0
    out = _granf("dsmc", "--quick", env={"GRANF_LONG_SECONDS": "soon"})
    assert out.returncode == 2 and "GRANF_LONG_SECONDS must be a number" in out.stderr
