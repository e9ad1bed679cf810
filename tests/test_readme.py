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
PAGES = [README, *sorted((ROOT / "docs" / "guide").glob("*.md"))]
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
