"""Render the report: index.html plus PNG figures in one folder."""
from __future__ import annotations

import datetime as _dt
import os
import platform
from pathlib import Path

from jinja2 import Environment, PackageLoader, select_autoescape

from .. import __version__
from ..runner import git_commit
from .registry import all_studies


def study_sections(results: Path, report: Path) -> list:
    """The section of every registered study that has runs in `results` (figures into `report`)."""
    return [s for s in (study(results, report) for study in all_studies()) if s is not None]


def report_meta(results: Path) -> dict:
    """What made the report: version, commit, date, machine, results folder."""
    return {"version": __version__, "commit": git_commit(), "date": _dt.datetime.now().isoformat(timespec="seconds"),
            "machine": f"{platform.node()} ({platform.machine()}, {os.cpu_count()} cpus)",
            "results": str(results.resolve())}


def write_report(results: str | os.PathLike, out: str | os.PathLike | None = None) -> Path:
    results = Path(results)
    report = Path(out) if out else results / "report"
    report.mkdir(parents=True, exist_ok=True)
    sections = study_sections(results, report)
    env = Environment(loader=PackageLoader("pcbench", "report/templates"),
                      autoescape=select_autoescape(["html", "html.j2"]))  # the template is report.html.j2
    html = env.get_template("report.html.j2").render(sections=sections, meta=report_meta(results))
    index = report / "index.html"
    index.write_text(html)
    return index
