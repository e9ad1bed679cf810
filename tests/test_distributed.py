"""Scenes and replicas on Dask distributed: bit-identical to the serial run,
surviving a killed worker, and resumable from the output folder's cache.
A real LocalCluster of worker processes on the loopback interface."""

import json
import os
import signal
import subprocess
import sys
import threading
import time

import pytest

from granf import Mixture, dsmc, scenes
from scene_files import scene_text

distributed = pytest.importorskip("distributed")

SWEEP = scene_text("seeded_sweep")


def _scene(tmp_path, particles=1000, measure=10, name="sweep"):
    path = tmp_path / f"{name}.toml"
    path.write_text(SWEEP.replace("PARTICLES", str(particles)).replace("MEASURE", str(measure))
                    .replace("OUT", str(tmp_path / "out")))
    return path


@pytest.fixture(scope="module")
def client():
    with distributed.LocalCluster(n_workers=2, threads_per_worker=1, processes=True, host="127.0.0.1",
                                  dashboard_address=":0", silence_logs=50, env={"GRANF_THREADS": "1"}) as cluster, \
            distributed.Client(cluster) as c:
        yield c


def _table(result):
    return result.table_csv()


def test_a_scene_on_two_workers_gives_the_serial_table_bit_for_bit(tmp_path, client):
    scene = scenes.load(_scene(tmp_path))
    serial = scenes.run_scene(scene, progress=False, out=str(tmp_path / "serial"))
    spread = scenes.run_scene(scene, progress=False, out=str(tmp_path / "spread"), client=client)
    assert (tmp_path / "serial" / "sweep.csv").read_bytes() == (tmp_path / "spread" / "sweep.csv").read_bytes()
    assert _table(serial) == _table(spread)
    ran_on = {t["ran_on"] for t in spread.manifest["tasks"] if t["kind"] == "dsmc"}
    assert len(ran_on) == 2 and all(r.startswith("tcp://127.0.0.1:") for r in ran_on)   # both workers used
    assert spread.manifest["computed"] == 6 and spread.manifest["cluster"]["workers"] == 2
    # the table holds results only: no timings, no host names
    csv_text = _table(spread)
    assert "tcp://" not in csv_text and "seconds" not in csv_text


def test_tasks_have_their_own_seeds_from_the_scene_seed(tmp_path):
    p = scenes.plan(scenes.load(_scene(tmp_path)))
    seeds = [t.settings["seed"] for t in p.tasks if t.kind == "dsmc"]
    assert len(set(seeds)) == len(seeds) == 6
    again = scenes.plan(scenes.load(_scene(tmp_path)))
    assert seeds == [t.settings["seed"] for t in again.tasks if t.kind == "dsmc"]
    # keyed by what the task computes: a wider sweep keeps the seeds of the points it shares
    wider = scenes.plan(scenes.load(_scene(tmp_path), overrides=["methods.dsmc.alpha=[0.5, 0.6, 0.75, 0.9]"]))
    by_key = {t.key: t.settings["seed"] for t in wider.tasks if t.kind == "dsmc"}
    assert all(by_key[t.key] == t.settings["seed"] for t in p.tasks if t.kind == "dsmc")
    other = scenes.plan(scenes.load(_scene(tmp_path), overrides=["methods.dsmc.seed=12"]))
    assert not set(seeds) & {t.settings["seed"] for t in other.tasks if t.kind == "dsmc"}


def test_replica_blocks_on_the_cluster_merge_into_the_one_process_run(client):
    m = Mixture(10, 1, 1, 0.75, 0.75, 0.75)
    one = dsmc.run(m, particles=1500, replicas=5, seed=3, measure_time=15)
    spread = dsmc.run(m, particles=1500, replicas=5, seed=3, measure_time=15, client=client)
    assert spread.values == one.values and spread.errors == one.errors and spread.species == one.species
    for k in ("steps", "collisions", "candidates", "bound_exceeded", "shear_updates", "accumulations"):
        assert spread.details["counters"][k] == one.details["counters"][k], k
    three = dsmc.run(m, particles=1500, replicas=5, seed=3, measure_time=15, client=client, blocks=3)
    assert three.values == one.values and three.errors == one.errors


def test_a_single_task_scene_is_spread_in_replica_blocks(tmp_path, client):
    scene = scenes.load(_scene(tmp_path), overrides=["methods.dsmc.alpha=[0.75]", "mixture.concentration_ratio=1"])
    serial = scenes.run_scene(scene, progress=False, out=str(tmp_path / "serial"))
    spread = scenes.run_scene(scene, progress=False, out=str(tmp_path / "spread"), client=client)
    assert _table(serial) == _table(spread)
    (task,) = [t for t in spread.manifest["tasks"] if t["kind"] == "dsmc"]
    assert task["ran_on"] == "replica blocks on the cluster"


def test_a_killed_worker_does_not_change_the_result(tmp_path, client):
    """SIGKILL one worker process while it runs a task: Dask reruns the task
    elsewhere (the nanny restarts the worker) and the table is the same."""
    scene = scenes.load(_scene(tmp_path, particles=2000, measure=30))
    serial = scenes.run_scene(scene, progress=False, out=str(tmp_path / "serial"))
    killed = {}

    def kill_a_busy_worker():
        deadline = time.monotonic() + 60
        while time.monotonic() < deadline and not killed:
            busy = [w for w, keys in client.processing().items() if any("granf-dsmc" in str(k) for k in keys)]
            if busy:
                pids = client.run(os.getpid, workers=[busy[0]])
                os.kill(pids[busy[0]], signal.SIGKILL)
                killed["worker"] = busy[0]
                return
            time.sleep(0.02)

    killer = threading.Thread(target=kill_a_busy_worker)
    killer.start()
    spread = scenes.run_scene(scene, progress=False, out=str(tmp_path / "spread"), client=client)
    killer.join()
    assert killed, "no worker was running a task to kill"
    assert _table(spread) == _table(serial)
    client.wait_for_workers(2, timeout=60)   # the nanny brings it back for the next test


def _interruptible():
    """A child's Ctrl-C as a terminal's, whatever this process was started
    with: a background job of a non-interactive shell inherits SIGINT
    ignored, and Python then leaves it ignored."""
    signal.signal(signal.SIGINT, signal.SIG_DFL)


def test_an_interrupted_run_resumes_with_only_the_missing_tasks(tmp_path):
    path = _scene(tmp_path, particles=2000, measure=40)
    cache = tmp_path / "out" / ".granf-cache"
    proc = subprocess.Popen([sys.executable, "-m", "granf", "run", str(path), "--quiet"],
                            stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True, preexec_fn=_interruptible)
    deadline = time.monotonic() + 120
    while time.monotonic() < deadline and not (cache.is_dir() and any(cache.glob("*.json"))):
        time.sleep(0.01)
    proc.send_signal(signal.SIGINT)
    out, err = proc.communicate(timeout=120)
    assert proc.returncode == 130, err
    assert err.strip().splitlines()[-1] == "granf run: interrupted"
    done = len(list(cache.glob("*.json")))
    assert 1 <= done < 6
    assert not (tmp_path / "out" / "sweep.csv").exists()          # nothing half-written
    again = subprocess.run([sys.executable, "-m", "granf", "run", str(path), "--quiet"], capture_output=True,
                           text=True, timeout=300)
    assert again.returncode == 0, again.stderr
    manifest = json.loads((tmp_path / "out" / "sweep-manifest.json").read_text())
    assert (manifest["cached"], manifest["computed"]) == (done, 6 - done)
    whole = scenes.run_scene(scenes.load(path), progress=False, out=str(tmp_path / "whole"))
    assert (tmp_path / "out" / "sweep.csv").read_text() == _table(whole)


@pytest.mark.slow
def test_ctrl_c_with_workers_is_one_line_and_keeps_the_finished_tasks(tmp_path):
    """A terminal's Ctrl-C goes to the whole process group: the workers used
    to print a traceback each. Their SIGINT is blocked from the cluster's
    start (they inherit the mask); granf stops them and says one line."""
    path = _scene(tmp_path, particles=4000, measure=200)
    cache = tmp_path / "out" / ".granf-cache"
    proc = subprocess.Popen([sys.executable, "-m", "granf", "run", str(path), "--workers", "2", "--quiet"],
                            stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True, start_new_session=True,
                            preexec_fn=_interruptible)
    deadline = time.monotonic() + 120
    while time.monotonic() < deadline and not (cache.is_dir() and any(cache.glob("*.json"))):
        time.sleep(0.01)
    os.killpg(proc.pid, signal.SIGINT)
    out, err = proc.communicate(timeout=120)
    assert proc.returncode == 130 and err == "granf run: interrupted\n", err
    assert 1 <= len(list(cache.glob("*.json"))) < 6 and not (tmp_path / "out" / "sweep.csv").exists()


def test_a_cached_result_is_the_computed_one_and_fresh_recomputes(tmp_path):
    scene = scenes.load(_scene(tmp_path))
    first = scenes.run_scene(scene, progress=False)
    second = scenes.run_scene(scene, progress=False)
    assert second.manifest["cached"] == 6 and second.manifest["computed"] == 0
    assert _table(first) == _table(second)
    for key, r in first.dsmc_results.items():
        assert second.dsmc_results[key].values == r.values and second.dsmc_results[key].details["counters"] == r.details["counters"]
    third = scenes.run_scene(scene, progress=False, fresh=True)
    assert third.manifest["computed"] == 6 and _table(third) == _table(first)
    # a damaged entry is computed again, not trusted
    entry = next((tmp_path / "out" / ".granf-cache").glob("*.json"))
    entry.write_text("{ not json")
    fourth = scenes.run_scene(scene, progress=False)
    assert fourth.manifest["computed"] == 1 and _table(fourth) == _table(first)


def test_granf_run_without_cluster_flags_never_imports_dask(tmp_path):
    code = ("import sys; from granf.cli import main; rc = main(['run', sys.argv[1], '--quiet']); "
            "print('distributed' in sys.modules, 'dask' in sys.modules); sys.exit(rc)")
    out = subprocess.run([sys.executable, "-c", code, str(_scene(tmp_path))], capture_output=True, text=True,
                         timeout=300)
    assert out.returncode == 0, out.stderr
    assert out.stdout.strip().splitlines()[-1] == "False False"


@pytest.mark.parametrize("flag", [["--workers", "2"], ["--scheduler", "tcp://127.0.0.1:1"]])
def test_cluster_flags_without_dask_say_how_to_install_it(tmp_path, flag):
    code = ("import sys; sys.modules['distributed'] = None; from granf.cli import main; "
            "sys.exit(main(['run', sys.argv[1], *sys.argv[2:]]))")
    out = subprocess.run([sys.executable, "-c", code, str(_scene(tmp_path)), *flag], capture_output=True,
                         text=True, timeout=60)
    assert out.returncode == 2
    assert out.stderr == (f"granf run: error: {flag[0]} needs Dask distributed, which is not installed: "
                          "pip install 'granf[distributed]' (or pip install 'dask[distributed]')\n")
    assert not (tmp_path / "out").exists()


@pytest.mark.parametrize("args,message", [
    (["--workers", "0"], "--workers must be an integer in [1, "),
    (["--workers", "100000"], "--workers must be an integer in [1, "),
    (["--workers", "2", "--scheduler", "tcp://127.0.0.1:1"], "--workers and --scheduler: give one of them"),
    (["--scheduler"], "--scheduler: give an address (tcp://HOST:PORT) or set DASK_SCHEDULER_ADDRESS"),
])
def test_bad_cluster_flags_get_one_line(tmp_path, args, message):
    out = subprocess.run([sys.executable, "-m", "granf", "run", str(_scene(tmp_path)), "--quiet", *args],
                         capture_output=True, text=True, timeout=120, env={**os.environ, "DASK_SCHEDULER_ADDRESS": ""})
    assert out.returncode == 2
    assert out.stderr.startswith(f"granf run: error: {message}") and out.stderr.count("\n") == 1, out.stderr
    assert not (tmp_path / "out").exists()


def test_a_lost_scheduler_keeps_the_finished_tasks(tmp_path):
    """A scheduler and a worker of their own (the dask commands); the
    scheduler is killed after the first task has landed: one line, status 1,
    the finished tasks kept, and the rerun (serial) computes only the rest."""
    path = _scene(tmp_path, particles=3000, measure=60)
    cache = tmp_path / "out" / ".granf-cache"
    dask = [sys.executable, "-m", "distributed.cli.dask_scheduler"]
    port = 8700 + os.getpid() % 200
    address = f"tcp://127.0.0.1:{port}"
    quiet = dict(stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
    scheduler = subprocess.Popen([*dask, "--host", "127.0.0.1", "--port", str(port), "--dashboard-address", ":0"],
                                 **quiet)
    worker = subprocess.Popen([sys.executable, "-m", "distributed.cli.dask_worker", address, "--nthreads", "1"],
                              **quiet)
    try:
        with distributed.Client(address, timeout="30s") as c:
            c.wait_for_workers(1, timeout=30)
        run = subprocess.Popen([sys.executable, "-m", "granf", "run", str(path), "--quiet", "--scheduler", address],
                               stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True)
        deadline = time.monotonic() + 120
        while time.monotonic() < deadline and not (cache.is_dir() and any(cache.glob("*.json"))):
            time.sleep(0.01)
        scheduler.kill()
        out, err = run.communicate(timeout=120)
    finally:
        for p in (scheduler, worker):
            p.kill()
            p.wait()
    assert run.returncode == 1, err
    assert err == ("granf run: error: the Dask cluster failed (lost the connection to the scheduler); every "
                   f"finished task is kept in {tmp_path / 'out'}/.granf-cache: run the same command again to "
                   "continue\n")
    done = len(list(cache.glob("*.json")))
    assert 1 <= done < 6
    result = scenes.run_scene(scenes.load(path), progress=False)
    assert (result.manifest["cached"], result.manifest["computed"]) == (done, 6 - done)
