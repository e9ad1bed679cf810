"""The Python code of the README and the user guide runs as written, and its demo output is what
`make demo` prints."""

import re
import subprocess
import sys
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parents[1]
README = ROOT / "README.md"
# The README and the user guide: every Python block, as written
TUTORIAL = ROOT / "docs" / "tutorial.md"
PAGES = [README, TUTORIAL, *sorted((ROOT / "docs" / "guide").glob("*.md"))]
BLOCKS = [(page.relative_to(ROOT), block) for page in PAGES
          for block in re.findall(r"```python\n(.*?)```", page.read_text(encoding="utf-8"), flags=re.S)]


def test_the_readme_has_python_blocks():
    assert BLOCKS


@pytest.mark.parametrize("index", range(len(BLOCKS)))
def test_readme_python_block_runs(index, tmp_path, monkeypatch):
    monkeypatch.chdir(tmp_path)   # whatever a block writes lands here
    page, block = BLOCKS[index]
    exec(compile(block, f"{page} python block {index + 1}", "exec"), {"__name__": "__readme__"})


def test_readme_demo_output_is_what_granf_compare_prints():
    """Every line of the README's block but the kernel-time one is fixed by
    the seed, whatever the thread count."""
    text = README.read_text(encoding="utf-8")
    block = re.search(r"```\n(Steady simple shear flow.*?)```", text, flags=re.S).group(1).splitlines()
    out = subprocess.run([sys.executable, "-m", "granf", "compare"], capture_output=True, text=True, check=True)
    printed = out.stdout.splitlines()
    timing = re.compile(r"^[\d,]+ collisions in ")
    assert [line for line in printed if not timing.match(line)] == [line for line in block if not timing.match(line)]


# --- every number the README quotes is a command's output ------------------------------------

CONSOLE = re.findall(r"```console\n\$ (granf[^\n]*)\n(.*?)```", README.read_text(encoding="utf-8"), flags=re.S)


def test_the_readme_is_short():
    assert len(README.read_text(encoding="utf-8").splitlines()) <= 150


@pytest.mark.parametrize("index", range(len(CONSOLE)))
def test_each_console_example_is_what_the_command_prints(index):
    command, shown = CONSOLE[index]
    out = subprocess.run([sys.executable, "-m", *command.split()], capture_output=True, text=True, check=True)
    assert out.stdout == shown, command


def test_the_accuracy_table_is_the_committed_validity_summary():
    import json
    summary = json.loads((ROOT / "docs" / "validity" / "validity-summary.json").read_text())["summary"]
    rows = re.findall(r"^\| `([a-z0-9-]+)`[^|]*\|(.*)\|$", README.read_text(encoding="utf-8"), flags=re.M)
    assert {name for name, _ in rows} == set(summary)
    for name, cells in rows:
        shown = [c.strip() for c in cells.split("|")]
        want = [f"{100 * summary[name][k]:.1f}%" for k in ("gamma", "T_star", "P_xy", "P_yy", "P_zz", "N2")]
        assert shown == want, name


def test_the_prose_numbers_follow_from_the_demo_table():
    text = README.read_text(encoding="utf-8")
    row = next(line for line in text.splitlines() if line.startswith("T* "))
    dsmc, two, *_, best = row.split()[1:]
    dsmc = float(dsmc.split("(")[0])
    assert f"T* is {100 * (float(two) / dsmc - 1):.0f}% above the simulated one" in text
    assert f"within {100 * abs(float(best) / dsmc - 1):.2f}% of it in T*" in text
    from granf.limits import LONG_SECONDS
    assert f"predicted to take more than {LONG_SECONDS / 60:.0f} minutes" in text


# --- the tutorial: every command's output as printed, its prose from it ---------------------

TUTORIAL_CONSOLE = re.findall(r"```console\n\$ (granf[^\n]*)\n(.*?)```", TUTORIAL.read_text(encoding="utf-8"),
                              flags=re.S)


def _without_seconds(text: str) -> list[str]:
    """The output with what the clock decides blanked: granf solve's seconds
    column (and the table's spacing, which its widest entry sets), the lines
    that report wall or kernel time."""
    lines = text.splitlines()
    timed = re.compile(r"(^[\d,]+ collisions in |^tolerance .* requested|^answered in )")
    out, span = [], None
    for i, line in enumerate(lines):
        if span is None and line.split()[:1] == ["method"] and "seconds" in line:
            rule = lines[i + 1]
            cols = [m.span() for m in re.finditer(r"-+", rule)]
            span = next(c for c in cols if c[0] <= line.index("seconds") < c[1])
        if span is not None and line.strip():
            line = line[:span[0]] + " " * (span[1] - span[0]) + line[span[1]:]
        elif not line.strip():
            span = None
        out.append("<time>" if timed.match(line) else (" ".join(line.split()) if span is not None else line))
    return out


def test_the_tutorial_walks_every_method():
    commands = [c.split()[1] for c, _ in TUTORIAL_CONSOLE]
    assert commands == ["theory", "theory", "dsmc", "solve", "solve"]


@pytest.mark.parametrize("index", range(len(TUTORIAL_CONSOLE)))
def test_each_tutorial_command_prints_what_the_page_shows(index):
    command, shown = TUTORIAL_CONSOLE[index]
    out = subprocess.run([sys.executable, "-m", *command.split()], capture_output=True, text=True, check=True)
    assert _without_seconds(out.stdout) == _without_seconds(shown), command


def test_the_tutorial_s_prose_numbers_are_its_outputs():
    text = TUTORIAL.read_text(encoding="utf-8")
    (_, sonine), (_, best), (_, dsmc) = TUTORIAL_CONSOLE[:3]
    t_sonine = float(re.search(r"T\* = ([\d.]+)", sonine).group(1))
    t_best = float(re.search(r"T\* = ([\d.]+)", best).group(1))
    value, err = re.search(r"^T_star +([\d.]+)\((\d+)\)", dsmc, flags=re.M).groups()
    t_dsmc = float(value)
    assert f"T* = {value}({err}) against the closure's {t_best:.4f}" in text
    assert abs(t_best - t_dsmc) < int(err) * 1e-4                                   # "within its error bar"
    assert f"first Sonine's\n{t_sonine:.4f} is {100 * (t_sonine / t_dsmc - 1):.1f}% high" in text
    assert f"T* is {100 * (1 - t_best / t_sonine):.0f}% below first Sonine's" in text
    bound = re.search(r"T_star ([\d.]+)%", sonine.splitlines()[-1]).group(1)
    assert f"inside its {bound}% bound" in text and t_sonine / t_dsmc - 1 < float(bound) / 100
