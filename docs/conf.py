"""Sphinx configuration of the pcbench documentation (build: `pcbench docs`)."""
from __future__ import annotations

import sys
from pathlib import Path

sys.path.insert(0, str(Path(__file__).parent / "_ext"))

import pcbench  # noqa: E402  (the installed package, with its compiled core)

project = "pcbench"
author = "the pcbench developers"
release = version = pcbench.__version__
copyright = "pcbench developers; the thesis and experiments belong to their authors"

extensions = [
    "myst_parser",
    "sphinx.ext.autodoc",
    "sphinx.ext.napoleon",       # numpydoc-style docstrings
    "sphinx.ext.mathjax",
    "pcbench_docs",              # generated parameter, CLI and validation pages
]
myst_enable_extensions = ["dollarmath", "amsmath", "colon_fence", "deflist"]
myst_heading_anchors = 3
source_suffix = {".md": "markdown", ".rst": "restructuredtext"}
exclude_patterns = ["_build", "_generated"]   # _generated: included by the pages
root_doc = "index"

napoleon_google_docstring = False
napoleon_numpy_docstring = True
napoleon_use_ivar = True     # Attributes sections as fields, not duplicate attribute entries
autodoc_member_order = "bysource"
autodoc_typehints = "description"
autodoc_default_options = {"members": True}

html_theme = "furo"
html_title = f"pcbench {release}"
html_static_path = ["_static"]
