"""Scenes: a declarative description of what to compute, and the planner
that runs only the physics and measurements it needs.

    from granf import scenes
    scene = scenes.load("fig3")                        # a built-in scene, or a path
    scene = scenes.load("my.toml", overrides=["methods.dsmc.particles=2000"])
    print(scenes.plan(scene).as_dict())                # what would run, and its cost
    result = scenes.run_scene(scene, quick=True)       # tables, JSON and figure written
    result = scenes.run_scene(scene, client=client)    # DSMC tasks on a dask.distributed Client

The rooms: :mod:`.schema` (the TOML contract, layered and validated),
:mod:`.planner` (scene to tasks, with effects and predicted cost),
:mod:`.run` (executing a plan, the table and the outputs), :mod:`.tasks`
(a DSMC task as data: its specification, computed anywhere), :mod:`.cache`
(task seeds and the content-addressed results), :mod:`.distributed` (Dask:
a LocalCluster or a scheduler; imported only when asked for) and
:mod:`.figures` (the paper's style).
"""

from __future__ import annotations

import os
from pathlib import Path

from .planner import Plan, Task, dsmc_effects, plan
from .run import SceneResult, run_scene
from ..vocabulary import FLOWS
from .schema import Overrides, Scene, SceneError

__all__ = ["Scene", "SceneError", "Plan", "Task", "SceneResult", "FLOWS", "load", "plan", "run_scene",
           "builtin_names", "builtin_text", "dsmc_effects"]

_BUILTIN = Path(__file__).resolve().parent / "builtin"


def builtin_names() -> list[str]:
    return sorted(p.stem for p in _BUILTIN.glob("*.toml"))


def builtin_text(name: str) -> str:
    path = _BUILTIN / f"{name}.toml"
    if not path.is_file():
        raise SceneError(f"no built-in scene {name!r} (built-in: {', '.join(builtin_names())})")
    return path.read_text(encoding="utf-8")


def describe(name: str) -> str:
    for line in builtin_text(name).splitlines():
        if line.startswith("description"):
            return line.split("=", 1)[1].strip().strip('"')
    return ""


def load(name_or_path: str | os.PathLike, overrides: Overrides = ()) -> Scene:
    """A built-in scene by name, or a scene file by path; `overrides` are
    --set style "key=value" strings (or (key, value) pairs), applied last."""
    s = str(name_or_path)
    if s in builtin_names() and not Path(s).exists():
        return Scene.from_text(builtin_text(s), s, f"built-in scene {s}", overrides)
    return Scene.from_file(s, overrides)
