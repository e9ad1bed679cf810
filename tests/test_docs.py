"""The documentation site builds clean (warnings as errors, as `make docs`),
its API reference comes from the docstrings, and the gallery holds every
built-in scene with its figure."""

import re
import subprocess
import sys
from pathlib import Path

from granf import scenes

DOCS = Path(__file__).resolve().parents[1] / "docs"
sys.path.insert(0, str(DOCS))
import make_gallery  # noqa: E402  (docs/make_gallery.py: which scenes the gallery takes from elsewhere)


def test_the_site_builds_with_warnings_as_errors(tmp_path):
    out = subprocess.run([sys.executable, "-m", "sphinx", "-W", "--keep-going", "-q", "-b", "html", str(DOCS),
                          str(tmp_path / "html")], capture_output=True, text=True, timeout=300)
    assert out.returncode == 0, out.stderr
    api = (tmp_path / "html" / "api.html").read_text(encoding="utf-8")
    # the docstrings themselves, as written (a* stays a*, not emphasis)
    assert "Run DSMC until the relative standard error" in api and "granf.series.expansion.at_alpha" in api
    assert "granf.theory.closures.steady_shear_given_a2" in api and "quadratic-a2-strict" in api
    for page in ("guide/scenes", "guide/how-it-is-built", "gallery", "formulas/formulas", "architecture"):
        assert (tmp_path / "html" / f"{page}.html").exists(), page


def test_the_gallery_shows_every_built_in_scene_with_its_figure():
    text = (DOCS / "gallery.md").read_text(encoding="utf-8")
    for name in scenes.builtin_names():
        assert f"## {name}" in text, name
        scene = scenes.load(name)
        if scene.output.figure is not None:
            folder = make_gallery.PUBLISHED.get(name, f"gallery/{name}")
            image = f"{folder}/{name}.{scene.output.figure.format}"
            assert f"]({image})" in text and (DOCS / image).stat().st_size > 10_000, name
    # the figures' tables are committed beside them, and say what the figure shows
    for folder, name in re.findall(r"\]\(((?:gallery/)?\w+)/(\w+)\.\w+\)", text):
        assert (DOCS / folder / f"{name}.csv").exists(), folder


def test_the_scenes_guide_csv_excerpt_is_what_the_scene_writes(tmp_path):
    """docs/guide/scenes.md quotes the first lines of the cooling-gamma
    scene's table: the header, the first theory row and the first DSMC row,
    as `granf run docs/scenes/cooling-gamma.toml` writes them."""
    text = (DOCS / "guide" / "scenes.md").read_text(encoding="utf-8")
    excerpt = re.search(r"```\n(method,.*?)\n```", text, re.S).group(1).splitlines()
    scenes.run_scene(scenes.load(DOCS / "scenes" / "cooling-gamma.toml"), out=str(tmp_path), progress=False)
    lines = (tmp_path / "cooling-gamma.csv").read_text().splitlines()
    first = {kind: next(line for line in lines if line.startswith(kind)) for kind in ("theory", "dsmc")}
    assert excerpt == [lines[0], first["theory"], first["dsmc"]]


def test_the_gallery_page_is_the_one_the_scene_files_give():
    """docs/gallery.md's descriptions and TOML are generated from the
    built-in scene files, its captions are the ones their runs wrote
    (`python docs/make_gallery.py --page`), never copied: an edited scene
    with a stale page fails here."""
    assert make_gallery.page() == (DOCS / "gallery.md").read_text(encoding="utf-8")
