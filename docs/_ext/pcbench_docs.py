"""Sphinx extension of the pcbench documentation: before the sources are read it writes the
generated pages into _generated/ (the parameter reference from the Param metadata, the command
reference from the argument parser, the validation pages from the report of the workflow results
folder given as `-D pcbench_results=DIR`, see `pcbench docs`); the pages include them."""
from __future__ import annotations

from pathlib import Path

from pcbench.docs import write_generated


def _generate(app) -> None:
    write_generated(Path(app.srcdir) / "_generated", app.config.pcbench_results or None)


def setup(app):
    app.add_config_value("pcbench_results", "", "env")
    app.connect("builder-inited", _generate)
    return {"parallel_read_safe": True, "version": "1"}
