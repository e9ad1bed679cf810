"""The scene file: a small TOML document with a fixed contract.

A scene says what to compute, never how: the mixture (any parameter may be
a sweep), the flow, the quantities to observe and the methods to compute
them with, and what to write. Configuration is layered: the built-in
defaults, then the file, then ``--set key=value`` from the command line.
Everything is validated before anything runs; an error is one line naming
the file (or the --set), the key and, where it can be found, the line.

    [mixture]                      # numbers or sweeps
    mass_ratio = [10, 2, 1]        # a list
    alpha = { from = 0.3, to = 0.995, points = 200 }   # or spacing = "log"
    zip = false                    # several sweeps: a grid, or paired (zip = true)
    [flow]
    kind = "shear"                 # or "cooling"
    [observe]
    quantities = ["gamma", "P_xy", "species.P_xy"]
    time_series = ["T_star"]       # per-sample series of a DSMC run
    distribution = false           # velocity histograms and a2_i
    [methods.theory]               # any of theory, series, dsmc
    approximations = ["two-temperature"]
    same_a_star = false            # every approximation at the two-temperature a*
    closures = ["sonine", "best"]  # registered theories (granf.methods.names()), or "all" for every one
    [methods.series]
    order = 4
    [methods.dsmc]
    particles = 5000
    alpha = [0.5, 0.6, 0.7, 0.8, 0.9]   # DSMC points: overrides the swept values
    [output]
    folder = "granf-out"
    table = true                   # CSV (header row) and the same as JSON
    [output.figure]
    format = "png"
    x = "alpha"
    panels = [{ y = "gamma" }]
"""

from __future__ import annotations

import copy
import math
import os
import re
import tomllib
from collections.abc import Iterable
from dataclasses import dataclass, field
from dataclasses import fields as dataclass_fields
from pathlib import Path

from ..errors import InputError
from ..jsonio import dumps
from ..vocabulary import APPROXIMATIONS, DISCUSSION_MIXTURE, DSMC_STARTS, FLOWS, MAX_REPLICAS, MAX_THREADS, TIME_SERIES
from .spec import (DSMCMethod, Figure, Mark, Methods, MixtureSweep, Observe, Output, Panel, SceneSpec, SeriesMethod,
                   TheoryMethod)

__all__ = ["SceneError", "Scene", "FLOWS", "SWEEPABLE", "quantities_of", "parse_set"]

SWEEPABLE = ("mass_ratio", "concentration_ratio", "size_ratio", "alpha", "alpha_11", "alpha_22", "alpha_12")
_MIXTURE_KEYS = set(SWEEPABLE) | {"zip"}
_SPECIES_FIELDS = ("T_over_T", "zeta", "P_xx", "P_yy", "P_zz", "P_xy", "P_xz", "P_yz", "a2")



def _load_defaults() -> dict:
    with open(Path(__file__).with_name("defaults.toml"), "rb") as fh:
        return tomllib.load(fh)


_TOML_DEFAULTS = _load_defaults()
_DEFAULTS = copy.deepcopy(_TOML_DEFAULTS["scene"])
_DEFAULTS["mixture"] = {**DISCUSSION_MIXTURE, **_DEFAULTS["mixture"]}
# The keys a table takes are the typed values' fields (spec.py); the defaults
# file gives those that have one, and the others start as None.
_METHOD_DEFAULTS = {
    name: {**{f.name: None for f in dataclass_fields(cls) if f.name != "sweeps"}, **_TOML_DEFAULTS["method"][name]}
    for name, cls in (("theory", TheoryMethod), ("series", SeriesMethod), ("dsmc", DSMCMethod))}
_FIGURE_DEFAULTS: dict[str, object] = {**{f.name: None for f in dataclass_fields(Figure)}, **_TOML_DEFAULTS["figure"]}
_PANEL_DEFAULTS = {**{f.name: None for f in dataclass_fields(Panel)}, **_TOML_DEFAULTS["panel"]}
FIGURE_X = ("alpha", "alpha_11", "alpha_22", "alpha_12", "mass_ratio", "concentration_ratio", "size_ratio",
            "dissipation_inverse", "time")
FIGURE_KINDS = ("curves", "validity")
_STYLE_MARKERS = "osD^v<>ph"
_STYLE = re.compile(r"(-|--|:|-\.)[" + _STYLE_MARKERS + "]")


# --set style "key=value" strings, or (key, value) pairs
Overrides = Iterable["str | tuple[str, object]"]


class SceneError(InputError):
    """A scene that cannot run; the message names where and what."""


def quantities_of(flow: str) -> tuple[str, ...]:
    f = FLOWS[flow]
    return f.quantities + tuple(f"species.{k}" for k in _SPECIES_FIELDS)


def _line_of(text: str | None, key: str) -> str:
    """' (line N)' for the first line that sets `key`, when it can be found."""
    if not text:
        return ""
    leaf = key.split(".")[-1]
    for n, line in enumerate(text.splitlines(), 1):
        if re.match(rf"\s*\[?\s*{re.escape(leaf)}\s*[=\]]", line) or re.match(rf"\s*\[\s*{re.escape(key)}\s*\]", line):
            return f" (line {n})"
    return ""


def parse_set(assignment: str) -> tuple[str, object]:
    """--set key=value: the value is read as TOML (numbers, strings, lists,
    inline tables, booleans); a bare word is a string."""
    if "=" not in assignment:
        raise SceneError(f"--set {assignment}: expected key=value")
    key, raw = (s.strip() for s in assignment.split("=", 1))
    if not re.fullmatch(r"[A-Za-z_][\w-]*(\.[A-Za-z_][\w-]*)*", key):
        raise SceneError(f"--set {assignment}: not a key: {key!r}")
    try:
        value = tomllib.loads(f"v = {raw}")["v"]
    except tomllib.TOMLDecodeError:
        if re.fullmatch(r"[\w.+-]+", raw):
            value = raw
        else:
            raise SceneError(f"--set {assignment}: cannot read the value {raw!r}") from None
    return key, value


@dataclass
class Scene:
    """A validated scene. Its contract is `spec` (granf.scenes.spec: frozen,
    typed), also as the properties description, mixture, flow, observe,
    methods and output; `data` is the same as the validated TOML tables,
    with every default filled (what the file would say)."""

    name: str
    data: dict
    source: str = "<scene>"
    text: str | None = field(default=None, repr=False)
    overridden: dict = field(default_factory=dict, repr=False)   # key -> the --set that gave it
    spec: SceneSpec = field(init=False, repr=False)

    # -- construction ---------------------------------------------------------------------
    @classmethod
    def from_text(cls, text: str, name: str, source: str, overrides: Overrides = ()) -> "Scene":
        try:
            raw = tomllib.loads(text)
        except tomllib.TOMLDecodeError as exc:
            raise SceneError(f"{source}: malformed TOML: {exc}") from None
        return cls.from_dict(raw, name, source, overrides, text)

    @classmethod
    def from_file(cls, path: str | os.PathLike, overrides: Overrides = ()) -> "Scene":
        p = Path(path)
        try:
            text = p.read_text(encoding="utf-8")
        except FileNotFoundError:
            raise SceneError(f"{path}: no such scene file (built-in scenes: granf scenes)") from None
        except (IsADirectoryError, PermissionError, UnicodeDecodeError) as exc:
            raise SceneError(f"{path}: cannot read the scene file ({exc.__class__.__name__})") from None
        return cls.from_text(text, p.stem, str(path), overrides)

    @classmethod
    def from_dict(cls, raw: dict, name: str = "scene", source: str = "<scene>", overrides: Overrides = (),
                  text: str | None = None) -> "Scene":
        data = copy.deepcopy(_DEFAULTS)
        _merge(data, raw, source, text, "")
        overridden = {}
        for assignment in overrides:
            key, value = parse_set(assignment) if isinstance(assignment, str) else assignment
            overridden[key] = f"--set {assignment}" if isinstance(assignment, str) else f"--set {key}"
            node: dict = {}
            cur = node
            parts = key.split(".")
            for p in parts[:-1]:
                cur = cur.setdefault(p, {})
            cur[parts[-1]] = value
            _merge(data, node, f"--set {key}", None, "")
        scene = cls(name, data, source, text, overridden)
        scene._validate()
        scene.spec = _spec_of(scene.data)
        return scene

    def without_method(self, method: str) -> "Scene":
        """The same scene without [methods.<method>] (a new, validated Scene;
        this one is left as it is)."""
        data = copy.deepcopy(self.data)
        data["methods"].pop(method, None)
        scene = Scene(self.name, data, self.source, self.text, dict(self.overridden))
        scene._validate()
        scene.spec = _spec_of(scene.data)
        return scene

    # -- validation -----------------------------------------------------------------------
    def _fail(self, key: str, message: str):
        """One line naming where the value came from: the --set that gave it,
        or the file (and the line that sets the key, where it can be found)."""
        for k, assignment in self.overridden.items():
            if key == k:
                raise SceneError(f"{assignment}: {message}")
            if key.startswith(k + ".") or k.startswith(key + "."):
                raise SceneError(f"{assignment}: {key}: {message}")
        raise SceneError(f"{self.source}: {key}: {message}{_line_of(self.text, key)}")

    def _validate(self):
        d = self.data
        if not isinstance(d["description"], str):
            self._fail("description", "must be a string")
        mix = d["mixture"]
        if not isinstance(mix.get("zip"), bool):
            self._fail("mixture.zip", "must be true or false")
        for key in SWEEPABLE:
            if key in mix:
                mix[key] = self._values(f"mixture.{key}", mix[key])
        flow = d["flow"]
        for k in flow:
            if k != "kind":
                self._fail(f"flow.{k}", "unknown key (flow takes: kind)")
        if flow["kind"] not in FLOWS:
            self._fail("flow.kind", f"must be one of {', '.join(FLOWS)}, got {flow['kind']!r}")
        obs = d["observe"]
        for k in obs:
            if k not in ("quantities", "time_series", "distribution"):
                self._fail(f"observe.{k}", "unknown key (observe takes: quantities, time_series, distribution)")
        allowed = quantities_of(flow["kind"])
        q = obs["quantities"]
        if not isinstance(q, list) or not all(isinstance(x, str) for x in q):
            self._fail("observe.quantities", "must be a list of quantity names")
        for x in q:
            if x not in allowed:
                self._fail("observe.quantities", f"unknown quantity {x!r} for {flow['kind']} flow "
                                                 f"(known: {', '.join(allowed)})")
        repeated = sorted({x for x in q if q.count(x) > 1})
        if repeated:
            self._fail("observe.quantities", f"{', '.join(repeated)} given more than once")
        ts = obs["time_series"]
        if not isinstance(ts, list) or not all(isinstance(x, str) and x in TIME_SERIES for x in ts):
            self._fail("observe.time_series", f"must be a list drawn from {', '.join(TIME_SERIES)}")
        if flow["kind"] == "cooling" and "T_star" in ts:
            self._fail("observe.time_series", "T_star is a shear-flow quantity")
        if not isinstance(obs["distribution"], bool):
            self._fail("observe.distribution", "must be true or false")
        if not q and not ts and not obs["distribution"]:
            self._fail("observe", "nothing to observe")
        methods = d["methods"]
        if not isinstance(methods, dict) or not methods:
            self._fail("methods", "give at least one of [methods.theory], [methods.series], [methods.dsmc]")
        for name, table in list(methods.items()):
            if name not in _METHOD_DEFAULTS:
                self._fail(f"methods.{name}", f"unknown method (known: {', '.join(_METHOD_DEFAULTS)})")
            if not isinstance(table, dict):
                self._fail(f"methods.{name}", "must be a table")
            full = copy.deepcopy(_METHOD_DEFAULTS[name])
            allowed_keys = set(full) | (set(SWEEPABLE) if name == "dsmc" else set())
            for k, v in table.items():
                if k not in allowed_keys:
                    self._fail(f"methods.{name}.{k}", f"unknown key (takes: {', '.join(sorted(allowed_keys))})")
                full[k] = v
            methods[name] = full
            getattr(self, f"_validate_{name}")(full)
        if (ts or obs["distribution"]) and "dsmc" not in methods:
            self._fail("observe", "time series and distributions need [methods.dsmc]")
        self._validate_output(d["output"])

    def _number(self, key, v, lo=-math.inf, hi=math.inf, *, integer=False, open_lo=False, open_hi=False):
        if isinstance(v, bool) or not isinstance(v, (int, float)) or (integer and not isinstance(v, int)):
            self._fail(key, f"must be {'an integer' if integer else 'a number'}, got {v!r}")
        ok = (v > lo if open_lo else v >= lo) and (v < hi if open_hi else v <= hi) and math.isfinite(v)
        if not ok:
            lb, rb = "(" if open_lo else "[", ")" if open_hi else "]"
            self._fail(key, f"must lie in {lb}{lo:g}, {hi:g}{rb}, got {v!r}")
        return v

    def _values(self, key: str, v) -> list[float]:
        """A number, a list, or {from, to, points[, spacing]}: the list of values."""
        from ..mixture import RATIO_RANGE
        leaf = key.split(".")[-1]
        alpha = leaf.startswith("alpha")
        lo, hi = ((0.0, 1.0) if alpha else RATIO_RANGE)
        if isinstance(v, dict):
            for k in v:
                if k not in ("from", "to", "points", "spacing"):
                    self._fail(f"{key}.{k}", "unknown key (a sweep takes: from, to, points, spacing)")
            for k in ("from", "to", "points"):
                if k not in v:
                    self._fail(key, f"a sweep needs {k!r}")
            a = self._number(f"{key}.from", v["from"], lo, hi, open_lo=alpha)
            b = self._number(f"{key}.to", v["to"], lo, hi, open_lo=alpha)
            n = self._number(f"{key}.points", v["points"], 1, 100_000, integer=True)
            spacing = v.get("spacing", "linear")
            if spacing not in ("linear", "log"):
                self._fail(f"{key}.spacing", f"must be 'linear' or 'log', got {spacing!r}")
            if n == 1:
                return [float(a)]
            if spacing == "log":
                return [a * (b / a) ** (k / (n - 1)) for k in range(n)]
            return [a + (b - a) * k / (n - 1) for k in range(n)]
        values = v if isinstance(v, list) else [v]
        if not values:
            self._fail(key, "empty sweep")
        return [float(self._number(key, x, lo, hi, open_lo=alpha)) for x in values]

    def _validate_theory(self, t):
        ap = t["approximations"]
        if not isinstance(ap, list) or not ap or not all(a in APPROXIMATIONS for a in ap):
            self._fail("methods.theory.approximations", f"must be a non-empty list drawn from {', '.join(APPROXIMATIONS)}")
        # same_a_star: every approximation at the two-temperature steady a* (the paper's Discussion)
        if not isinstance(t["same_a_star"], bool):
            self._fail("methods.theory.same_a_star", "must be true or false")
        cl = t["closures"]
        choices = scene_theories(self.data["flow"]["kind"])
        aliases = [a for m in _methods().theories() for a in m.aliases if m.name in choices]
        if cl == "all":
            return
        if not isinstance(cl, list) or not cl or not all(isinstance(c, str) and c in (*choices, *aliases) for c in cl):
            self._fail("methods.theory.closures", f"must be \"all\" or a non-empty list drawn from the registered "
                       f"theories {', '.join([*choices, *aliases])}")

    def _validate_series(self, t):
        self._number("methods.series.order", t["order"], 0, 12, integer=True)
        if not isinstance(t["pade"], bool):
            self._fail("methods.series.pade", "must be true or false")
        if self.data["flow"]["kind"] != "shear":
            self._fail("methods.series", "the low-dissipation series is for shear flow")
        mix = self.data["mixture"]
        if any(k in mix for k in ("alpha_11", "alpha_22", "alpha_12")):
            self._fail("methods.series", "the series needs a common alpha (mixture.alpha only)")

    def _validate_dsmc(self, t):
        self._number("methods.dsmc.particles", t["particles"], 8, 10_000_000, integer=True)
        self._number("methods.dsmc.replicas", t["replicas"], 1, MAX_REPLICAS, integer=True)
        self._number("methods.dsmc.seed", t["seed"], 0, 2**64 - 1, integer=True)
        self._number("methods.dsmc.measure_time", t["measure_time"], 0, 1e5, open_lo=True)
        if t["collision_step"] is not None:    # None: the flow's default (granf.dsmc.run)
            self._number("methods.dsmc.collision_step", t["collision_step"], 0, 0.5, open_lo=True)
        self._number("methods.dsmc.threads", t["threads"], 0, MAX_THREADS, integer=True)   # 0: all cores
        if t["tolerance"] != 0:     # 0: off; else a run sized to it (granf.accuracy.run_to_tolerance)
            self._number("methods.dsmc.tolerance", t["tolerance"], 1e-5, 0.5)
            flow = self.data["flow"]["kind"]
            sizable = [q for q in self.data["observe"]["quantities"] if q in FLOWS[flow].sizable]
            if not sizable:
                self._fail("methods.dsmc.tolerance", f"needs one of {', '.join(FLOWS[flow].sizable)} "
                                                     "among observe.quantities to size the runs for")
        if t["start"] not in DSMC_STARTS:
            self._fail("methods.dsmc.start", f"must be one of {', '.join(DSMC_STARTS)}, got {t['start']!r}")
        for key in ("allow_coarse", "seed_per_task"):
            if not isinstance(t[key], bool):
                self._fail(f"methods.dsmc.{key}", "must be true or false")
        t["initial_temperature"] = [self._number("methods.dsmc.initial_temperature", x, 1e-3, 1e3)
                                    for x in (t["initial_temperature"] if isinstance(t["initial_temperature"], list)
                                              else [t["initial_temperature"]])]
        if not t["initial_temperature"]:
            self._fail("methods.dsmc.initial_temperature", "empty sweep")
        for key in SWEEPABLE:
            if key in t:
                t[key] = self._values(f"methods.dsmc.{key}", t[key])

    def _validate_output(self, out):
        for k in out:
            if k not in ("folder", "table", "figure"):
                self._fail(f"output.{k}", "unknown key (output takes: folder, table, figure)")
        if not isinstance(out["folder"], str) or not out["folder"]:
            self._fail("output.folder", "must be a folder name")
        if not isinstance(out["table"], bool):
            self._fail("output.table", "must be true or false")
        fig = out.get("figure")
        if fig is None:
            return
        if not isinstance(fig, dict):
            self._fail("output.figure", "must be a table")
        full = dict(_FIGURE_DEFAULTS, **fig)
        for k in fig:
            if k not in _FIGURE_DEFAULTS:
                self._fail(f"output.figure.{k}", f"unknown key (takes: {', '.join(_FIGURE_DEFAULTS)})")
        if full["format"] not in ("png", "pdf", "svg"):
            self._fail("output.figure.format", f"must be png, pdf or svg, got {full['format']!r}")
        if not isinstance(full["log_x"], bool):
            self._fail("output.figure.log_x", f"must be true or false, got {full['log_x']!r}")
        for key in ("title", "caption"):
            if not isinstance(full[key], str):
                self._fail(f"output.figure.{key}", f"must be a string, got {full[key]!r}")
        from .caption import check as check_caption
        problem = check_caption(full["caption"])
        if problem:
            self._fail("output.figure.caption", problem)
        for key, text in (("output.figure.title", full["title"]), ("description", self.data["description"])):
            problem = _mathtext_problem(text)
            if problem:
                self._fail(key, problem)
        styles = full["styles"]
        if not isinstance(styles, list) or not all(isinstance(v, str) and _STYLE.fullmatch(v) for v in styles):
            self._fail("output.figure.styles", "must be a list of a line style and a marker per curve, "
                                               f"like [\"-o\", \"--^\"] (lines -, --, :, -.; markers {_STYLE_MARKERS})")
        if full["kind"] not in FIGURE_KINDS:
            self._fail("output.figure.kind", f"must be one of {', '.join(FIGURE_KINDS)}, got {full['kind']!r}")
        if full["kind"] == "validity":
            self._validity_figure(fig, full)
            out["figure"] = full
            return
        if full["x"] not in FIGURE_X:
            self._fail("output.figure.x", f"must be one of {', '.join(FIGURE_X)}, got {full['x']!r}")
        if not isinstance(full["panels"], list) or not 1 <= len(full["panels"]) <= 4:
            self._fail("output.figure.panels", "must be a list of one to four panels")
        observed = set(self.data["observe"]["quantities"]) | set(self.data["observe"]["time_series"])
        panels = []
        for k, p in enumerate(full["panels"]):
            if not isinstance(p, dict):
                self._fail(f"output.figure.panels[{k}]", "must be a table like { y = \"gamma\" }")
            for key in p:
                if key not in _PANEL_DEFAULTS:
                    self._fail(f"output.figure.panels[{k}].{key}", "unknown key (a panel takes: y, log_y, marks)")
            p = dict(_PANEL_DEFAULTS, **p)
            if not isinstance(p["log_y"], bool):
                self._fail(f"output.figure.panels[{k}].log_y", f"must be true or false, got {p['log_y']!r}")
            self._marks(f"output.figure.panels[{k}].marks", p["marks"])
            if p["y"] not in observed:
                self._fail(f"output.figure.panels[{k}].y", f"{p['y']!r} is not observed (observe.quantities)")
            panels.append(p)
        full["panels"] = panels
        if full["x"] == "time" and not self.data["observe"]["time_series"]:
            self._fail("output.figure.x", "x = 'time' needs observe.time_series")
        out["figure"] = full

    def _marks(self, where: str, marks) -> None:
        if not isinstance(marks, list):
            self._fail(where, "must be a list like [{ x = 0.75, value = 0.498, label = \"paper\" }]")
        for j, mark in enumerate(marks):
            if not isinstance(mark, dict) or set(mark) != {"x", "value", "label"}:
                self._fail(f"{where}[{j}]", "must be a table of x, value and label")
            for key in ("x", "value"):
                v = mark[key]
                if isinstance(v, bool) or not isinstance(v, (int, float)) or not math.isfinite(v):
                    self._fail(f"{where}[{j}].{key}", f"must be a number, got {v!r}")
            if not isinstance(mark["label"], str) or _mathtext_problem(mark["label"]):
                self._fail(f"{where}[{j}].label", "must be a string that draws (even $ count)")

    def _validity_figure(self, fig: dict, full: dict) -> None:
        """kind = "validity" compares theory rows with DSMC rows: it needs both
        methods, and draws every observed quantity (no x, no panels)."""
        for k in ("x", "panels", "log_x"):
            if k in fig:
                self._fail(f"output.figure.{k}", "not with kind = \"validity\" (it draws every quantity against alpha)")
        methods = self.data["methods"]
        if "dsmc" not in methods or "theory" not in methods:
            self._fail("output.figure.kind", "\"validity\" compares the theory with DSMC: it needs "
                                             "[methods.theory] and [methods.dsmc]")
        full["x"], full["panels"] = "alpha", []

    # -- views ----------------------------------------------------------------------------------
    @property
    def flow(self) -> str:
        return self.spec.flow

    @property
    def description(self) -> str:
        return self.spec.description

    @property
    def mixture(self) -> MixtureSweep:
        return self.spec.mixture

    @property
    def observe(self) -> Observe:
        return self.spec.observe

    @property
    def methods(self) -> Methods:
        return self.spec.methods

    @property
    def output(self) -> Output:
        return self.spec.output

    def as_toml(self) -> str:
        return self.text if self.text is not None else _to_toml(self.data)


def _methods():
    from .. import methods
    return methods


def scene_theories(flow: str) -> tuple[str, ...]:
    """The registered theories a scene's methods.theory.closures may name
    ("all" names every one): all of the flow's but single-temperature, which
    a scene asks for as one of its approximations."""
    return tuple(m.name for m in _methods().theories(flow) if m.name != "single-temperature")


def _spec_of(d: dict) -> SceneSpec:
    """The typed, frozen form of validated scene data."""
    m = d["methods"]
    theory = series = dsmc = None
    if "theory" in m:
        given = m["theory"]["closures"]
        names = scene_theories(d["flow"]["kind"]) if given == "all" else given
        closures = tuple(dict.fromkeys(_methods().resolve(c) for c in names))
        theory = TheoryMethod(tuple(m["theory"]["approximations"]), m["theory"]["same_a_star"], closures)
    if "series" in m:
        series = SeriesMethod(m["series"]["order"], m["series"]["pade"])
    if "dsmc" in m:
        t = m["dsmc"]
        dsmc = DSMCMethod(t["particles"], t["replicas"], t["seed"], float(t["measure_time"]),
                          tuple(t["initial_temperature"]), t["collision_step"], t["threads"], t["allow_coarse"],
                          float(t["tolerance"]), {k: tuple(t[k]) for k in SWEEPABLE if k in t},
                          t["seed_per_task"], t["start"])
    fig = d["output"].get("figure")
    figure = None if fig is None else Figure(fig["x"], tuple(Panel(p["y"], p["log_y"], tuple(
        Mark(float(m["x"]), float(m["value"]), m["label"]) for m in p["marks"])) for p in fig["panels"]),
                                             fig["format"], fig["log_x"], fig["title"], fig["caption"], fig["kind"],
                                             tuple(fig["styles"]))
    obs = d["observe"]
    mix = d["mixture"]
    return SceneSpec(d["description"], MixtureSweep({k: tuple(mix[k]) for k in SWEEPABLE if k in mix}, mix["zip"]),
                     d["flow"]["kind"], Observe(tuple(obs["quantities"]), tuple(obs["time_series"]),
                                                obs["distribution"]),
                     Methods(theory, series, dsmc), Output(d["output"]["folder"], d["output"]["table"], figure))


def _mathtext_problem(text: str) -> str | None:
    """Why `text` would not draw as a figure's title (an odd number of $, or
    math matplotlib cannot typeset), else None: checked before anything runs
    or is written. matplotlib's parser loads only for text with math in it."""
    if "$" not in text.replace(r"\$", ""):
        return None
    parts = text.replace(r"\$", "").split("$")
    if len(parts) % 2 == 0:
        return f"unbalanced $ in {text!r} (math goes between two $)"
    from matplotlib.mathtext import MathTextParser
    parser = MathTextParser("path")
    for math in parts[1::2]:
        try:
            parser.parse(f"${math}$")
        except ValueError as exc:
            return f"cannot typeset ${math}$ ({str(exc).splitlines()[-1].strip() or 'a mathtext error'})"
    return None


def _merge(into: dict, new: dict, source: str, text, prefix: str):
    """Layer `new` over `into`; unknown top-level and section keys are errors."""
    for k, v in new.items():
        key = f"{prefix}{k}"
        if prefix == "" and k not in _DEFAULTS:
            raise SceneError(f"{source}: {key}: unknown key (a scene has: {', '.join(_DEFAULTS)}){_line_of(text, key)}")
        if prefix == "mixture." and k not in _MIXTURE_KEYS:
            raise SceneError(f"{source}: {key}: unknown key (mixture takes: {', '.join(sorted(_MIXTURE_KEYS))})"
                             f"{_line_of(text, key)}")
        if isinstance(v, dict) and isinstance(into.get(k), dict) and key not in ("mixture.alpha",) \
                and not (prefix == "mixture." and k in SWEEPABLE):
            _merge(into[k], v, source, text, key + ".")
        elif prefix == "" and isinstance(into.get(k), dict) and not isinstance(v, dict):
            raise SceneError(f"{source}: {key}: must be a table{_line_of(text, key)}")
        else:
            into[k] = copy.deepcopy(v)


def _to_toml(d: dict, prefix: str = "") -> str:
    """A plain TOML rendering of a scene's data (for scenes built in Python)."""
    lines, tables = [], []
    for k, v in d.items():
        if isinstance(v, dict) and not (prefix.startswith("mixture") or prefix.startswith("methods.dsmc")):
            tables.append((k, v))
        else:
            lines.append(f"{k} = {dumps(v) if not isinstance(v, bool) else str(v).lower()}")
    out = "\n".join(lines)
    for k, v in tables:
        out += f"\n\n[{prefix}{k}]\n" + _to_toml(v, f"{prefix}{k}.")
    return out.strip() + "\n"
