"""Sphinx configuration of granf's documentation (`make docs`)."""

import os

os.environ.setdefault("GRANF_THREADS", "1")

project = "granf"
author = "the granf developers"
# the footer: "(c) granf, the granf developers, BSD 3-Clause licence" (an empty copyright printed "(c).")
copyright = "granf, the granf developers, BSD 3-Clause licence"
extensions = ["myst_parser", "sphinx.ext.autodoc"]
myst_enable_extensions = ["dollarmath", "amsmath"]
myst_heading_anchors = 3
source_suffix = {".md": "markdown", ".rst": "restructuredtext"}
exclude_patterns = ["_build", "formulas/formulas.tex", "scenes/*.toml", "calibration", "validity", "validity-extended",
                    "validity-cooling",
                    "gallery/*/notes.md"]   # the notes are part of gallery.md (make_gallery.py)
html_theme = "alabaster"
html_static_path: list[str] = []
autodoc_member_order = "bysource"
autodoc_typehints = "signature"


def _literal_docstrings(app, what, name, obj, options, lines):
    """granf's docstrings are plain text in the paper's notation (a*, P_i*,
    1 - alpha^2), not reStructuredText: show each as written, in a literal
    block, so an asterisk is a reduced quantity and not emphasis."""
    if lines:
        lines[:] = ["::", ""] + ["    " + line for line in lines] + [""]


def setup(app):
    app.connect("autodoc-process-docstring", _literal_docstrings)
