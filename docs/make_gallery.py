"""Write docs/gallery.md and its figures: every built-in scene, run as
`granf run NAME --out docs/gallery/NAME`, its description, its figure and
its TOML (`make gallery`; a few minutes here; `--page`: the page alone).
tests/test_docs.py checks that every built-in scene is in the gallery with
its figure, and that the page is the one the scene files give."""

import subprocess
import sys
from pathlib import Path

DOCS = Path(__file__).resolve().parent
# Scenes whose full run is committed elsewhere under docs/ (and takes minutes):
# the gallery shows that run instead of repeating it.
PUBLISHED = {"validity": "validity"}


def page(quick: bool = False) -> str:
    """docs/gallery.md's text, from the built-in scene files (their
    descriptions and TOML) and the captions their runs wrote: generated,
    never copied."""
    from granf import scenes
    from granf.scenes import builtin_names
    parts = ["# Gallery of the built-in scenes", "",
             "Each figure below is `granf run NAME` (its table is beside it in `docs/gallery/NAME/`);",
             "`granf scenes --show NAME` prints its TOML, to copy and edit.",
             "Regenerate: `make gallery`" + (" (these: `--quick`, small short DSMC runs)." if quick else "."), ""]
    for name in builtin_names():
        scene = scenes.load(name)
        folder = PUBLISHED.get(name, f"gallery/{name}")
        parts += [f"## {name}", "", scene.description + (f" (the committed run of `docs/{folder}/`)"
                                                         if name in PUBLISHED else ""), ""]
        if scene.output.figure is not None:
            parts += [f"![{name}]({folder}/{name}.{scene.output.figure.format})", ""]
            written = DOCS / folder / f"{name}-caption.txt"     # the caption the run wrote from its data
            if scene.output.figure.caption and written.exists():
                parts += [f"*Caption.* {written.read_text(encoding='utf-8').strip()}", ""]
        notes = DOCS / folder / "notes.md"     # what the figure says against the paper, measured
        if notes.exists():
            parts += [notes.read_text(encoding="utf-8").strip(), ""]
        parts += ["```toml", scene.as_toml().strip(), "```", ""]
    return "\n".join(parts)


def main() -> None:
    """Run every scene not PUBLISHED into docs/gallery/NAME (unless --page:
    the page alone, from the scene files), then write the page."""
    from granf.scenes import builtin_names
    quick = "--quick" in sys.argv
    if "--page" not in sys.argv:
        for name in builtin_names():
            if name in PUBLISHED:
                continue
            out = DOCS / f"gallery/{name}"
            subprocess.run([sys.executable, "-m", "granf", "run", name, "--out", str(out), "--quiet",
                            *(["--quick"] if quick else [])], check=True, stdout=subprocess.DEVNULL)
            for extra in out.glob("*.json"):      # the figure, its CSV and caption are what the page shows
                extra.unlink()
    (DOCS / "gallery.md").write_text(page(quick), encoding="utf-8")


if __name__ == "__main__":
    main()
