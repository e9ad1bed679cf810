"""Executing a plan: tasks in order, a results table, outputs written atomically."""

from __future__ import annotations

import csv
import io
import math
import sys
import time
import warnings
from typing import Any
from dataclasses import dataclass, field
from pathlib import Path

import numpy as np

from ..atomic import write_atomic
from ..jsonio import dumps
from ..errors import GranfWarning, InputError, writable_folder
from ..report import dsmc_caveats
from .planner import Plan, Task, resolve_point, mixture_of, plan
from .schema import Scene

__all__ = ["SceneResult", "run_scene", "write_atomic"]

_MIXTURE_COLUMNS = ("mass_ratio", "concentration_ratio", "size_ratio", "alpha_11", "alpha_22", "alpha_12")


@dataclass
class SceneResult:
    plan: Plan
    rows: list[dict]
    time_series: list[dict] = field(default_factory=list)
    distributions: list[dict] = field(default_factory=list)
    outputs: list[str] = field(default_factory=list)
    dsmc_results: dict = field(default_factory=dict, repr=False)   # task key -> the run's granf.State
    manifest: dict = field(default_factory=dict, repr=False)       # where and how long each task ran

    @property
    def scene(self) -> Scene:
        return self.plan.scene

    def columns(self) -> list[str]:
        cols = ["method", *_MIXTURE_COLUMNS, "initial_temperature"]
        for q in self.scene.observe.quantities:
            names = [q.replace("species.", "species1."), q.replace("species.", "species2.")] \
                if q.startswith("species.") else [q]
            for n in names:
                cols += [n, n + "_err"]
        return cols

    def table_csv(self) -> str:
        buf = io.StringIO()
        w = csv.DictWriter(buf, fieldnames=self.columns(), lineterminator="\n", extrasaction="ignore")
        w.writeheader()
        for r in self.rows:
            w.writerow({k: ("" if r.get(k) is None else (repr(r[k]) if isinstance(r[k], float) else r[k]))
                        for k in self.columns()})
        return buf.getvalue()

    def as_dict(self) -> dict:
        out = self.plan.as_dict()
        out["rows"] = self.rows
        out["outputs"] = self.outputs
        if self.distributions:
            out["distributions"] = self.distributions
        return out


# --- quantities of each method --------------------------------------------------------------

def _run_closure(task: Task, flow: str) -> list[dict]:
    """A closure beyond first Sonine at every point of the task; a point
    where it has no converged, realizable state is left empty and said once."""
    from .. import methods
    name = task.settings["closure"]
    solve = methods.get(name).solve      # the values alone: a table has no column for the model errors
    out: list[dict] = []
    failed, unstable = [], []
    for p in task.points:
        m = mixture_of(p)
        try:
            state = solve(m, flow)
            out.append(state.values)
            if state.stability is not None and not state.stability.stable:
                unstable.append(resolve_point(p)["alpha_12"])
        except InputError as exc:
            failed.append((resolve_point(p)["alpha_12"], str(exc)))
            out.append({})
    if failed:
        alphas = sorted(a for a, _ in failed)
        warnings.warn(f"{task.key}: {failed[0][1]}: {len(failed)} point(s), alpha = {alphas[0]:.6g}"
                      f"{'' if len(failed) == 1 else f' to {alphas[-1]:.6g}'}, left empty in the table",
                      GranfWarning, stacklevel=2)
    if unstable:
        warnings.warn(f"{task.key}: the steady state is linearly unstable at {len(unstable)} point(s), "
                      f"alpha = {', '.join(f'{a:.6g}' for a in sorted(unstable))} (a simulation leaves it)",
                      GranfWarning, stacklevel=2)
    return out


def _run_theory(task: Task, flow: str) -> list[dict]:
    from .. import theory
    if task.settings.get("closure"):
        return _run_closure(task, flow)
    approx = task.settings["approximation"]
    if task.settings["vectorised"]:
        base = mixture_of(task.points[0])
        arrays = {k: np.array([resolve_point(p)[k] for p in task.points]) for k in ("alpha_11", "alpha_22", "alpha_12")}
        return [s.values for s in theory.solve_curve(base, approximation=approx, **arrays)]
    from .. import methods
    name = "sonine" if approx == "two-temperature" else approx
    solve, sonine = methods.get(name).solve, methods.get("sonine").solve   # the values alone, as above
    out: list[dict] = []
    unrealizable = []
    for p in task.points:
        m = mixture_of(p)
        if flow != "cooling" and task.settings.get("at_two_temperature_a_star"):
            try:       # another theory's a* can be one this approximation has no distribution for
                state = solve(m, flow, a_star=sonine(m, flow).a_star)
            except InputError as exc:
                unrealizable.append((resolve_point(p)["alpha_12"], str(exc)))
                out.append({})
                continue
        else:
            state = solve(m, flow)
        out.append(state.values)
    if unrealizable:
        alphas = sorted(a for a, _ in unrealizable)
        warnings.warn(f"{task.key}: {unrealizable[0][1]}: {len(alphas)} point(s), alpha = {alphas[0]:.6g}"
                      f"{'' if len(alphas) == 1 else f' to {alphas[-1]:.6g}'}, left empty in the table",
                      GranfWarning, stacklevel=2)
    return out


def _run_series(task: Task) -> list[dict]:
    """The series at every alpha of the task's line (series.at_alpha); a
    point beyond its radius, past a Pade pole or unrealizable is left empty
    and said once per task."""
    from .. import series
    p0 = resolve_point(task.points[0])
    s = series.expand(p0["mass_ratio"], p0["concentration_ratio"], p0["size_ratio"], task.settings["order"])
    x1 = mixture_of(task.points[0]).x1
    points = [series.at_alpha(s, resolve_point(p)["alpha_12"], x1, pade=task.settings["pade"]) for p in task.points]
    left = [pt for pt in points if pt.problem is not None]
    if left:
        alphas = sorted(pt.alpha for pt in left)
        warnings.warn(f"{task.key}: {left[0].problem}: {len(left)} point(s), alpha = {alphas[0]:.6g}"
                      f"{'' if len(left) == 1 else f' to {alphas[-1]:.6g}'}, left empty in the table",
                      GranfWarning, stacklevel=2)
    return [pt.values for pt in points]


def _dsmc_bar(bar, measure_time: float):
    """The inner bar of a DSMC task run here: reduced time done, and left."""
    if bar is None:
        return None, None
    from tqdm import tqdm
    inner = tqdm(total=round(measure_time + 30.0, 1), desc="  DSMC reduced time", unit="", leave=False,
                 file=sys.stderr, bar_format="{desc}: {n:.0f}/{total:.0f} [{elapsed}<{remaining}]")

    def progress(t):
        inner.total = max(inner.total, round(t + 1, 1))
        inner.n = round(t, 1)
        inner.refresh()

    return inner, progress


def _dsmc_rows_values(payload: dict) -> tuple[dict, dict]:
    """A task's values and errors as table columns: a value that is the
    starting state held and an error bar that is only a lower bound are not
    in the payload's, so their cells stay empty."""
    return dict(payload["values"]), dict(payload["errors"])


def run_scene(scene: Scene, *, quick: bool = False, out: str | None = None, progress: bool = True,
              write: bool = True, client: Any = None, fresh: bool = False, allow_long: bool = True) -> SceneResult:
    """Plan and run `scene`; write its table, JSON, manifest and figure under
    the output folder (or `out`). progress: tqdm bars on stderr.

    client: a dask.distributed Client. DSMC tasks then run on its workers,
    each whole, streamed back as they finish; when there are fewer tasks
    than workers, each is spread over the cluster in replica blocks instead.
    Either way the results are bit for bit those of the serial run.

    With `write`, each DSMC result is kept as soon as it is known in a
    content-addressed cache under the output folder (.granf-cache): a run
    stopped midway keeps its finished tasks, and running it again computes
    only the missing ones. fresh: ignore (and overwrite) cached results.

    Before anything runs, the tasks still to compute are held to the budget
    of granf.limits: predicted beyond the machine's memory, or (with
    allow_long False, as the CLI asks) beyond its seconds, the scene is
    refused (InputError)."""
    from .cache import TaskCache, spec_hash
    from .tasks import dsmc_spec
    folder = writable_folder("out" if out else f"{scene.source}: output.folder", out or scene.output.folder)
    p = plan(scene, quick=quick)
    allow_coarse = scene.methods.dsmc is not None and scene.methods.dsmc.allow_coarse
    t_start = time.perf_counter()
    dsmc_tasks = [t for t in p.tasks if t.kind == "dsmc"]
    specs = {t.key: dsmc_spec(t, scene.flow, allow_coarse) for t in dsmc_tasks}
    hashes = {k: spec_hash(spec) for k, spec in specs.items()}
    cache = TaskCache(folder) if write else None
    _check_budget(scene, p, hashes, None if fresh else cache, allow_long)
    bar = None
    if progress:
        from tqdm import tqdm
        bar = tqdm(total=len(p.tasks), desc=f"granf run {scene.name}", unit="task", file=sys.stderr)
    try:
        rows_of = _run_curves(p, bar)
        payloads = _run_dsmc(dsmc_tasks, specs, hashes, cache, fresh, client, bar)
    finally:
        if bar is not None:
            bar.close()
    result = _gather(p, rows_of, dsmc_tasks, specs, payloads)
    result.manifest = _manifest(p, hashes, client, time.perf_counter() - t_start)
    if write:
        _write_outputs(result, folder)
    return result


def _check_budget(scene: Scene, p: Plan, hashes: dict, cache, allow_long: bool) -> None:
    from ..limits import check_budget, dsmc_bytes
    pending = [t for t in p.tasks if t.kind != "dsmc" or cache is None or cache.get(hashes[t.key]) is None]
    seconds = sum(t.predicted_seconds for t in pending)
    nbytes = max((dsmc_bytes(t.settings["particles"], t.settings["replicas"]) for t in pending if t.kind == "dsmc"),
                 default=0)
    cached = len(p.tasks) - len(pending)
    check_budget(f"scene {scene.name} ({len(pending)} task(s) to compute"
                 + (f", {cached} cached" if cached else "") + ")", seconds, nbytes, allow_long)


def _run_curves(p: Plan, bar) -> dict[str, list[dict]]:
    """The theory and series tasks, here (microseconds a point): their rows."""
    rows_of: dict[str, list[dict]] = {}
    for task in p.tasks:
        if task.kind == "dsmc":
            continue
        t0 = time.perf_counter()
        if task.kind == "theory":
            method = f"theory:{task.settings.get('closure') or task.settings['approximation']}"
            values = _run_theory(task, p.scene.flow)
        else:
            method = "series" + (":pade" if task.settings["pade"] else "")
            values = _run_series(task)
        rows_of[task.key] = [_row(method, pt, v, {}, None) for pt, v in zip(task.points, values)]
        task.counters = {"points": len(task.points), "kernel_started": False}
        task.seconds = time.perf_counter() - t0
        task.ran_on = "local"
        if bar is not None:
            bar.update(1)
    return rows_of


def _run_dsmc(dsmc_tasks: list[Task], specs: dict, hashes: dict, cache, fresh: bool, client, bar) -> dict[str, dict]:
    """Every DSMC task's payload: from the cache where it holds one (unless
    fresh), else computed here or on the cluster and cached at once."""
    from .tasks import compute_dsmc
    payloads: dict[str, dict] = {}
    for task in dsmc_tasks:
        entry = None if (cache is None or fresh) else cache.get(hashes[task.key])
        if entry is not None:
            payloads[task.key] = entry
            task.cached = True
            if bar is not None:
                bar.update(1)
    pending = [t for t in dsmc_tasks if t.key not in payloads]

    def finished(task, payload):
        if cache is not None:
            cache.put(hashes[task.key], payload)
        payloads[task.key] = payload
        task.cached = False
        if bar is not None:
            bar.update(1)

    if client is None:
        for task in pending:
            inner, prog = _dsmc_bar(bar, task.settings["measure_time"])
            try:
                finished(task, compute_dsmc(specs[task.key], progress=prog, threads=task.settings.get("threads")))
            finally:
                if inner is not None:
                    inner.close()
    else:
        from .distributed import submit_all, worker_count
        if len(pending) < worker_count(client):     # too few tasks to fill the cluster: split replicas
            for task in pending:
                finished(task, compute_dsmc(specs[task.key], client=client))
        else:
            by_hash = {hashes[t.key]: t for t in pending}
            for h, payload in submit_all(client, {h: specs[t.key] for h, t in by_hash.items()}):
                finished(by_hash[h], payload)
    return payloads


def _gather(p: Plan, rows_of: dict, dsmc_tasks: list[Task], specs: dict, payloads: dict) -> SceneResult:
    """The scene's result in plan order, whatever order the tasks finished
    in; a DSMC number that is not what it says is left out and said."""
    from .tasks import dsmc_result
    time_series, distributions, dsmc_results = [], [], {}
    for task in dsmc_tasks:
        payload = payloads[task.key]
        for line in dsmc_caveats(payload["counters"]):     # said again for a task served from the cache
            warnings.warn(f"{task.key}: {line}; left empty in the table", GranfWarning, stacklevel=3)
        row_values, row_errors = _dsmc_rows_values(payload)
        rows_of[task.key] = [_row("dsmc", pt, row_values, row_errors, task.settings["initial_temperature"])
                             for pt in task.points]
        task.counters, task.seconds, task.ran_on = payload["counters"], payload["seconds"], payload["ran_on"]
        dsmc_results[task.key] = dsmc_result(specs[task.key], payload)
        if payload["time_series"] is not None:
            time_series.append({"task": task.key, "initial_temperature": task.settings["initial_temperature"],
                                **payload["time_series"]})
        if payload["distribution"] is not None:
            distributions.append({"task": task.key, **payload["distribution"]})
    rows = [r for t in p.tasks for r in rows_of[t.key]]
    return SceneResult(p, rows, time_series, distributions, dsmc_results=dsmc_results)


def _manifest(p: Plan, hashes: dict, client, seconds: float) -> dict:
    """How the run went (not what it found): where and how long each task ran."""
    from .. import __version__
    cluster = None
    if client is not None:
        info = client.scheduler_info()
        cluster = {"scheduler": info.get("address"), "workers": len(info["workers"]),
                   "threads": sum(w["nthreads"] for w in info["workers"].values())}
    tasks = [{"key": t.key, "kind": t.kind, "hash": hashes.get(t.key), "seconds": t.seconds, "ran_on": t.ran_on,
              "cached": bool(t.cached)} for t in p.tasks]
    dsmc = [t for t in tasks if t["kind"] == "dsmc"]
    return {"scene": p.scene.name, "granf": __version__, "cluster": cluster, "wall_seconds": seconds,
            "dsmc_tasks": len(dsmc), "computed": sum(not t["cached"] for t in dsmc),
            "cached": sum(t["cached"] for t in dsmc), "tasks": tasks}


def _row(method, point, values, errors, t0) -> dict:
    row = {"method": method, **resolve_point(point), "initial_temperature": t0}
    for k, v in values.items():
        row[k] = v
        if k in errors:
            row[k + "_err"] = errors[k]
    return row


def _cell(v) -> str:
    """A number as the CSV holds it; a value not measured (NaN) is left empty."""
    v = float(v)
    return repr(v) if math.isfinite(v) else ""


def _write_outputs(result: SceneResult, folder: Path) -> None:
    scene = result.scene
    folder.mkdir(parents=True, exist_ok=True)
    def named(ext: str) -> Path:   # the scene's name plus the extension: v1.5 gives v1.5.csv, not v1.csv
        return folder / f"{scene.name}.{ext}"

    out = []
    if scene.output.table:
        write_atomic(named("csv"), result.table_csv())
        out.append(str(named("csv")))
    if result.time_series:
        keys = [k for k in result.time_series[0] if k not in ("task", "initial_temperature")]
        buf = io.StringIO()
        w = csv.writer(buf, lineterminator="\n")
        w.writerow(["run", "initial_temperature", *keys])
        for n, ts in enumerate(result.time_series):
            for i in range(len(ts[keys[0]])):
                w.writerow([n, ts["initial_temperature"], *(_cell(ts[k][i]) for k in keys)])
        path = folder / f"{scene.name}-time-series.csv"
        write_atomic(path, buf.getvalue())
        out.append(str(path))
    fig = scene.output.figure
    if fig:
        from .figures import draw
        path = named(fig.format)
        write_atomic(path, draw(result))
        out.append(str(path))
        from .caption import of_result
        text = of_result(result)
        if text:
            caption = folder / f"{scene.name}-caption.txt"
            write_atomic(caption, text + "\n")
            out.append(str(caption))
        if fig.kind == "validity":
            from .validity import points, summary_dict
            path = folder / f"{scene.name}-summary.json"
            write_atomic(path, dumps(summary_dict(points(result.rows, scene.flow)), indent=1) + "\n")
            out.append(str(path))
    manifest = folder / f"{scene.name}-manifest.json"
    write_atomic(manifest, dumps(result.manifest, indent=1))
    out.append(str(manifest))
    result.outputs = out
    json_path = named("json")
    result.outputs.append(str(json_path))
    write_atomic(json_path, dumps(result.as_dict(), indent=1))

