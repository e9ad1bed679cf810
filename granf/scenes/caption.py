"""A figure's caption, written from the data it draws.

A scene's `output.figure.caption` is a template: its fields, in braces, are
computed from the run's rows (and time series) when the caption is written,
so a caption's numbers are the figure's. A sentence with a field that needs
what the run did not compute (no DSMC: `granf figure` without --dsmc; a
theory the scene no longer draws) is left out: a caption never states what
its figure does not show.

Fields (METHOD as in the table's method column, e.g. theory:two-temperature;
Q a quantity of the table; FILTER key=value on the table's mixture columns,
alpha meaning alpha_12, values as numbers or fractions such as 1/3):

    {gap METHOD Q FILTER...}      100 (theory/DSMC - 1) at the DSMC points
                                  that match: "+9.6%", or "+22% to +28%"
    {within METHOD Q FILTER...}   the largest |theory/DSMC - 1| there: "1.9%"
    {value METHOD Q FILTER...}    the one matching value: DSMC with its
                                  standard error, "0.4957(4)"; a theory "0.4984"
    {reach Q FILTER... band=B}    the time (the figure's units) from which the
                                  matching run's series, as a running mean over
                                  one time unit (the samples' noise averaged
                                  out), stays within B of its steady (table)
                                  value: "16.9"
    {setting NAME}                a DSMC setting: tolerance "0.2%",
                                  replicas "8", particles "10^4"
    {dsmc}                        nothing: marks a sentence about DSMC

Numbers: percentages with one decimal below 10 and none above; values with
four decimals, or to the first digit of their standard error.
"""

from __future__ import annotations

import math
import re
import warnings
from fractions import Fraction

from ..errors import GranfWarning

__all__ = ["render", "of_result", "check", "FIELD", "fields", "sentences", "percent", "with_error"]

FIELD = re.compile(r"\{([^{}]*)\}")
_ABBREVIATIONS = ("Eq.", "Sec.", "Fig.", "Eqs.", "Ref.", "e.g.", "i.e.", "cf.")
SMOOTHING = 1.0       # the running mean's span, in the time series' units
_COLUMN = {"alpha": "alpha_12", "mu": "mass_ratio", "delta": "concentration_ratio", "w": "size_ratio"}


class Unavailable(Exception):
    """A field the run's data cannot give (its sentence is left out)."""


class _NoDSMC(Unavailable):
    """The run drew no DSMC: its sentences are left out as a matter of course."""


def sentences(text: str) -> list[str]:
    """The template's sentences (". " before a capital, not after Eq. or Sec.)."""
    out, start = [], 0
    for m in re.finditer(r"\.\s+(?=[A-Z({])", text):
        head = text[start:m.start() + 1]
        if head.split()[-1] in _ABBREVIATIONS:
            continue
        out.append(head)
        start = m.end()
    out.append(text[start:])
    return [s for s in (s.strip() for s in out) if s]


def fields(text: str) -> list[list[str]]:
    """Every field of a template, split into words."""
    return [m.group(1).split() for m in FIELD.finditer(text)]


def percent(v: float, signed: bool = True) -> str:
    digits = 0 if abs(v) >= 9.95 else 1
    return f"{v:+.{digits}f}%" if signed else f"{abs(v):.{digits}f}%"


def with_error(value: float, err: float) -> str:
    """value(e): the standard error's first significant digit in brackets."""
    if not err or not math.isfinite(err):
        return f"{value:.4f}"
    d = max(0, -math.floor(math.log10(err)))
    if round(err * 10**d) >= 10:
        d = max(0, d - 1)
    return f"{value:.{d}f}({round(err * 10**d)})"


def _number(text: str) -> float:
    return float(Fraction(text))


_KEYS = {*_COLUMN, *_COLUMN.values(), "alpha_11", "alpha_22", "initial_temperature"}
SETTINGS = ("tolerance", "replicas", "particles")


def check(template: str) -> str | None:
    """What is wrong with a caption template's fields, in words, or None: an
    unknown kind, a missing METHOD or Q, a filter that is not key=number on
    a mixture column, a setting granf does not know."""
    for words in fields(template):
        if not words:
            return "an empty field {}"
        kind, args = words[0], words[1:]
        shown = "{" + " ".join(words) + "}"
        if kind == "dsmc":
            if args:
                return f"{shown}: {{dsmc}} takes nothing"
            continue
        if kind == "setting":
            if len(args) != 1 or args[0] not in SETTINGS:
                return f"{shown}: a setting is one of {', '.join(SETTINGS)}"
            continue
        if kind not in ("gap", "within", "value", "reach"):
            return f"{shown}: unknown kind {kind!r} (gap, within, value, reach, setting, dsmc)"
        heads = 1 if kind == "reach" else 2
        if len(args) < heads or any("=" in a for a in args[:heads]):
            return f"{shown}: {kind} takes {'Q' if kind == 'reach' else 'METHOD Q'} before its filters"
        for a in args[heads:]:
            key, sep, value = a.partition("=")
            if not sep or key not in _KEYS | ({"band"} if kind == "reach" else set()):
                return f"{shown}: {a!r} is not key=value on a mixture column ({', '.join(sorted(_KEYS))})"
            try:
                _number(value)
            except (ValueError, ZeroDivisionError):
                return f"{shown}: {a!r}: {value!r} is not a number"
        if kind == "reach" and not any(a.startswith("band=") for a in args):
            return f"{shown}: reach needs band=B"
    return None


def _filters(words: list[str]) -> dict[str, float]:
    out = {}
    for w in words:
        key, sep, val = w.partition("=")
        if not sep:
            raise ValueError(f"caption field: {w!r} is not key=value")
        out[_COLUMN.get(key, key)] = _number(val)
    return out


def _matches(row: dict, filters: dict) -> bool:
    for k, v in filters.items():
        got = row.get(k)
        if got is None or not math.isclose(float(got), v, rel_tol=1e-9):
            return False
    return True


_MIXTURE = ("mass_ratio", "concentration_ratio", "size_ratio", "alpha_11", "alpha_22", "alpha_12")


def _gaps(rows, method: str, q: str, filters: dict) -> list[float]:
    if not any(r["method"] == "dsmc" for r in rows):
        raise _NoDSMC("no DSMC")
    dsmc = [r for r in rows if r["method"] == "dsmc" and r.get(q) is not None and _matches(r, filters)]
    theory = [r for r in rows if r["method"] == method and r.get(q) is not None]
    out = []
    for d in dsmc:
        for t in theory:
            if all(math.isclose(float(t[k]), float(d[k]), rel_tol=1e-12) for k in _MIXTURE):
                out.append(100 * (t[q] / d[q] - 1))
                break
    if not out:
        raise Unavailable(f"no {method} and DSMC {q} where {filters}")
    return out


def _field(words: list[str], rows, time_series, settings: dict | None) -> str:
    kind, args = words[0], words[1:]
    if kind == "dsmc":
        if not any(r["method"] == "dsmc" for r in rows):
            raise _NoDSMC("no DSMC")
        return ""
    if kind == "setting":
        if settings is None:
            raise _NoDSMC("no DSMC")
        (name,) = args
        v = settings[name]
        if name == "tolerance":
            return f"{100 * v:g}%"
        if name == "particles" and v > 0 and math.log10(v) == int(math.log10(v)):
            return f"10^{int(math.log10(v))}"
        return f"{v:,}" if isinstance(v, int) else f"{v:g}"
    if kind in ("gap", "within"):
        method, q, *rest = args
        gaps = _gaps(rows, method, q, _filters(rest))
        if kind == "within":
            return percent(max(abs(g) for g in gaps), signed=False)
        lo, hi = percent(min(gaps)), percent(max(gaps))
        return lo if lo == hi else f"{lo} to {hi}"
    if kind == "value":
        method, q, *rest = args
        f = _filters(rest)
        hits = [r for r in rows if r["method"] == method and r.get(q) is not None and _matches(r, f)]
        if len(hits) != 1:
            raise Unavailable(f"{len(hits)} {method} rows where {f}")
        (r,) = hits
        return with_error(r[q], r.get(q + "_err")) if method == "dsmc" else f"{r[q]:.4f}"
    if kind == "reach":
        q, *rest = args
        f = _filters(rest)
        band = f.pop("band")
        runs = [ts for ts in time_series if _matches(ts, f)]
        steady = [r for r in rows if r["method"] == "dsmc" and r.get(q) is not None and _matches(r, f)]
        if len(runs) != 1 or len(steady) != 1:
            raise Unavailable(f"no one DSMC run where {f}")
        t, y, target = runs[0]["time_paper_units"], runs[0][q], steady[0][q]
        start, total, outside = 0, 0.0, -1
        for i in range(len(y)):          # the running mean over the last time unit
            total += y[i]
            while t[start] <= t[i] - SMOOTHING:
                total -= y[start]
                start += 1
            if abs(total / (i - start + 1) / target - 1) > band:
                outside = i
        if outside == len(y) - 1:
            raise Unavailable(f"the run where {f} ends outside {band:g} of its steady value")
        return f"{t[outside + 1]:.1f}"
    raise ValueError(f"caption field {{{' '.join(words)}}}: unknown kind {kind!r}")


def render(template: str, rows, time_series=(), settings: dict | None = None, left_out: list | None = None) -> str:
    """The caption: each sentence of the template with its fields computed,
    the sentences whose fields the data cannot give left out (and, but for
    those about a DSMC the run did not draw, said in `left_out`)."""
    out = []
    for sentence in sentences(" ".join(template.split())):
        try:
            out.append(FIELD.sub(lambda m: _field(m.group(1).split(), rows, time_series, settings), sentence))
        except _NoDSMC:
            continue
        except Unavailable as why:
            if left_out is not None:
                left_out.append(f"{sentence[:60]}...: {why}")
    return " ".join(out)


def of_result(result) -> str:
    """The caption of a scene's run (granf.scenes.SceneResult), "" if none."""
    fig = result.scene.output.figure
    if fig is None or not fig.caption:
        return ""
    ds = result.scene.methods.dsmc
    ran = ds is not None and any(r["method"] == "dsmc" for r in result.rows)
    settings = {"tolerance": ds.tolerance, "replicas": ds.replicas, "particles": ds.particles} if ran else None
    left_out: list[str] = []
    text = render(fig.caption, result.rows, result.time_series, settings, left_out)
    for why in left_out:        # a caption says nothing it cannot show, and says that it left it out
        warnings.warn(f"{result.scene.name}: caption sentence left out, its data not in the run: {why}", GranfWarning,
                      stacklevel=2)
    if ran:
        return text
    from .figures import theory_styles      # the theories in the order the figure draws them
    drawn = theory_styles({r["method"] for r in result.rows if r["method"].startswith("theory:")})
    names = ["first Sonine" if m == "theory:two-temperature" else m.split(":", 1)[1] for m in drawn]
    listed = names[0] if len(names) == 1 else ", ".join(names[:-1]) + " and " + names[-1]
    return " ".join(filter(None, [f"Theory alone (--dsmc adds the simulation): {listed}.", text]))
