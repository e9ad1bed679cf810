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
