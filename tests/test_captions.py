"""Every caption states what its figure draws: each number in each committed
caption is recomputed here from the figure's own CSV (not by the code that
wrote it), and every other number in a caption is an input the scene file
states (a swept value, a setting, a value the paper prints)."""

from __future__ import annotations

import csv
import math
import re
import tomllib
from fractions import Fraction
from pathlib import Path

import pytest

from granf import scenes
from granf.scenes import builtin_names, caption

ROOT = Path(__file__).resolve().parent.parent
FOLDERS = {"validity": ROOT / "docs/validity"}
MIXTURE = ("mass_ratio", "concentration_ratio", "size_ratio", "alpha_11", "alpha_22", "alpha_12")
ALIAS = {"alpha": "alpha_12", "mu": "mass_ratio", "delta": "concentration_ratio", "w": "size_ratio"}
NUMBER = re.compile(r"(?<![\w.^/])[-+]?\d+(?:\.\d+)?(?:/\d+)?(?![\w/])")


def _captioned():
    return [n for n in builtin_names() if scenes.load(n).output.figure and scenes.load(n).output.figure.caption]


def _folder(name: str) -> Path:
    return FOLDERS.get(name, ROOT / "docs/gallery" / name)


def _table(name: str) -> list[dict]:
    return list(csv.DictReader(open(_folder(name) / f"{name}.csv", encoding="utf-8")))


def _series(name: str) -> dict[float, list[tuple[float, dict]]]:
    path = _folder(name) / f"{name}-time-series.csv"
    runs: dict[float, list] = {}
    if path.exists():
        for r in csv.DictReader(open(path, encoding="utf-8")):
            runs.setdefault(float(r["initial_temperature"]), []).append(r)
    return runs


def _where(words):
    return {ALIAS.get(k, k): float(Fraction(v)) for k, v in (w.split("=") for w in words)}


def _match(row, where):
    return all(row.get(k) not in (None, "") and math.isclose(float(row[k]), v, rel_tol=1e-9) for k, v in where.items())


def _gaps(rows, method, q, where):
    dsmc = [r for r in rows if r["method"] == "dsmc" and r[q] and _match(r, where)]
    out = []
    for d in dsmc:
        same = [t for t in rows if t["method"] == method and t[q] and all(float(t[k]) == float(d[k]) for k in MIXTURE)]
        assert same, f"{method} has no {q} at the DSMC point {d}"
        out.append(100 * (float(same[0][q]) / float(d[q]) - 1))
    assert out, f"no DSMC {q} where {where}"
    return out


def _expected(field: list[str], rows, series, settings) -> str:
    """One field's text, from the committed CSVs and the scene file."""
    kind, args = field[0], field[1:]
    if kind == "dsmc":
        return ""
    if kind == "setting":
        v = settings[args[0]]
        return {"tolerance": f"{100 * v:g}%", "replicas": str(v),
                "particles": f"10^{round(math.log10(v))}" if 10 ** round(math.log10(v)) == v else str(v)}[args[0]]
    if kind in ("gap", "within"):
        g = _gaps(rows, args[0], args[1], _where(args[2:]))
        if kind == "within":
            return caption.percent(max(map(abs, g)), signed=False)
        lo, hi = caption.percent(min(g)), caption.percent(max(g))
        return lo if lo == hi else f"{lo} to {hi}"
    if kind == "value":
        hits = [r for r in rows if r["method"] == args[0] and r[args[1]] and _match(r, _where(args[2:]))]
        assert len(hits) == 1
        v = float(hits[0][args[1]])
        return caption.with_error(v, float(hits[0][args[1] + "_err"])) if args[0] == "dsmc" else f"{v:.4f}"
    if kind == "reach":
        where = _where(args[1:])
        band = where.pop("band")
        (run,) = [v for t0, v in series.items() if math.isclose(t0, where["initial_temperature"])]
        (steady,) = [float(r[args[0]]) for r in rows if r["method"] == "dsmc" and _match(r, where)]
        t = [float(r["time_paper_units"]) for r in run]
        y = [float(r[args[0]]) for r in run]
        mean = [sum(y[j] for j in range(len(y)) if t[i] - 1.0 < t[j] <= t[i]) /
                sum(1 for j in range(len(y)) if t[i] - 1.0 < t[j] <= t[i]) for i in range(len(y))]
        last_out = max(i for i in range(len(y)) if abs(mean[i] / steady - 1) > band)
        assert last_out < len(y) - 1
        return f"{t[last_out + 1]:.1f}"
    raise AssertionError(f"a field this test does not know: {field}")


@pytest.mark.parametrize("name", _captioned())
def test_every_number_a_caption_computes_is_recomputed_from_the_figure_s_csv(name):
    scene = scenes.load(name)
    template = " ".join(scene.output.figure.caption.split())
    rows, series = _table(name), _series(name)
    ds = scene.methods.dsmc
    settings = {"tolerance": ds.tolerance, "replicas": ds.replicas, "particles": ds.particles} if ds else {}
    expected = caption.FIELD.sub(lambda m: _expected(m.group(1).split(), rows, series, settings), template)
    committed = (_folder(name) / f"{name}-caption.txt").read_text(encoding="utf-8").strip()
    assert committed == " ".join(expected.split()), f"{name}: the caption is not what its CSV gives"


def _inputs(name: str) -> set[str]:
    """Numbers the scene file states outside its caption, as written and as
    the caption may write them (a fraction, a percentage)."""
    text = (ROOT / "granf/scenes/builtin" / f"{name}.toml").read_text(encoding="utf-8")
    data = tomllib.loads(text)
    data["output"]["figure"].pop("caption")
    values: list[float] = []

    def walk(v):
        if isinstance(v, bool):
            return
        if isinstance(v, (int, float)):
            values.append(float(v))
        elif isinstance(v, dict):
            for x in v.values():
                walk(x)
        elif isinstance(v, list):
            for x in v:
                walk(x)
    walk(data)
    out = set()
    for v in map(abs, values):
        f = Fraction(v).limit_denominator(12)
        out |= {f"{v:g}", f"{100 * v:g}", f"{f.numerator}/{f.denominator}" if f.denominator > 1 and
                math.isclose(float(f), v) else f"{v:g}"}
    return out


@pytest.mark.parametrize("name", _captioned())
def test_a_caption_s_other_numbers_are_inputs_of_its_scene(name):
    """Outside its fields, a caption may hold only numbers its scene states
    (a swept value, a setting, the paper's printed values marked on the
    figure), the numbers of its fields' own arguments, equation numbers and
    the integers 0-2 of formulas such as theory/DSMC - 1."""
    template = " ".join(scenes.load(name).output.figure.caption.split())
    allowed = _inputs(name)
    for f in caption.fields(template):
        for w in f[1:]:
            if "=" in w:
                v = float(Fraction(w.split("=")[1]))
                allowed |= {f"{v:g}", f"{100 * v:g}", w.split("=")[1]}
    text = caption.FIELD.sub(" ", template)
    text = re.sub(r"(Eq|Eqs|Sec|Fig)\. [\d.]+", " ", text)
    stray = [n for n in NUMBER.findall(text) if n.lstrip("+-") not in allowed and n.lstrip("+-") not in ("0", "1", "2")]
    assert not stray, f"{name}: numbers typed into the caption, not computed from its data: {stray}"


def test_a_caption_without_dsmc_leaves_out_every_sentence_about_it():
    """granf figure without --dsmc draws no DSMC: its caption says nothing of
    DSMC, and a field with no data leaves its sentence out, not a blank."""
    template = scenes.load("fig5").output.figure.caption
    rows = [{"method": "theory:two-temperature", "mass_ratio": 4.0, "concentration_ratio": 3.0, "size_ratio": 1.0,
             "alpha_11": 0.5, "alpha_22": 0.5, "alpha_12": 0.5, "gamma": 1.5}]
    text = caption.render(template, rows)
    assert text.startswith("Styles as the paper's caption") and "DSMC" not in text and "{" not in text


@pytest.mark.parametrize("field, needle", [
    ("{cubic a b}", "unknown kind 'cubic'"), ("{gap gamma}", "METHOD Q"),
    ("{within theory:quadratic gamma alpha=x}", "'x' is not a number"), ("{setting speed}", "tolerance"),
    ("{gap theory:quadratic gamma colour=1}", "mixture column"), ("{reach T_star initial_temperature=1}", "band"),
])
def test_a_bad_caption_field_is_refused_at_load_naming_the_key(capsys, field, needle):
    from granf_cli import granf_in_process
    r = granf_in_process(capsys, "plan", "fig5", "--set", f'output.figure.caption="At alpha = 0.5: {field}."')
    assert r.returncode == 2 and len(r.stderr.strip().splitlines()) == 1, r.stderr
    assert "output.figure.caption" in r.stderr and needle in r.stderr


def test_a_sentence_the_run_cannot_back_is_left_out_and_said():
    """DSMC ran but not at the alpha a field asks for: its sentence goes,
    with a warning that names it; the others stay."""
    rows = [{"method": m, "mass_ratio": 4.0, "concentration_ratio": 3.0, "size_ratio": 1.0, "alpha_11": 0.5,
             "alpha_22": 0.5, "alpha_12": 0.5, "gamma": g, "gamma_err": 0.001}
            for m, g in (("theory:two-temperature", 1.55), ("dsmc", 1.5))]
    left_out: list[str] = []
    text = caption.render("At alpha = 0.5 first Sonine is {gap theory:two-temperature gamma alpha=0.5}. "
                          "At alpha = 0.8 it is {gap theory:two-temperature gamma alpha=0.8}.", rows, left_out=left_out)
    assert text == "At alpha = 0.5 first Sonine is +3.3%."
    assert len(left_out) == 1 and "alpha = 0.8" in left_out[0] and "alpha_12': 0.8" in left_out[0]
