"""Render the report as Markdown (MyST/GitHub tables) with its PNG figures in one folder: the
validation pages of the documentation are built from it, so their numbers come from the runs."""
from __future__ import annotations

import os
from pathlib import Path

from ..docs import md_escape
from .html import report_meta, study_sections
from .model import Section


class Markup(str):
    """Text that is Markdown already (not escaped in a table cell)."""


def _table(columns, rows) -> list[str]:
    def cell(c):
        return c if isinstance(c, Markup) else md_escape(c)
    out = ["| " + " | ".join(cell(c) for c in columns) + " |",
           "|" + "---|" * len(columns)]
    out += ["| " + " | ".join(cell(c) for c in row) + " |" for row in rows]
    return out


def section_markdown(s: Section, heading: str = "##") -> str:
    """One study as Markdown: intro, figures, reference data, tables, thresholds with verdicts, runs."""
    lines = [f"{heading} {md_escape(s.title)}", "", md_escape(s.intro), ""]
    for f in s.figures:
        lines += [f"![{md_escape(f.caption)}]({f.file})", "", f"*{md_escape(f.caption)}*", ""]
    if s.provenance:
        lines += ["Reference data:", ""] + [f"- {md_escape(p)}" for p in s.provenance] + [""]
    for t in s.tables:
        lines += [f"**{md_escape(t.caption)}**", ""] + _table(t.columns, t.rows) + [""]
    if s.thresholds:
        npass = sum(t.passed for t in s.thresholds)
        lines += [f"**Acceptance thresholds** ({npass} of {len(s.thresholds)} pass)", ""]
        lines += _table(["check", "measured", "threshold", "verdict"],
                        [[t.name, f"{t.measured:.4g}", f"{t.comparison} {t.limit:.4g}",
                          "pass" if t.passed else Markup("**FAIL**")] for t in s.thresholds]) + [""]
    lines += [md_escape(n) + "\n" for n in s.notes]
    if s.runs:
        lines += [f"**Runs** ({len(s.runs)})", ""]
        lines += _table(["run", "method", "status", "particles", "steps", "threads", "step loop s",
                         "ns/particle/step"],
                        [[r.get("run"), r.get("method"), r.get("status"), r.get("particles"), r.get("steps"),
                          r.get("threads"), f"{r.get('wall_s') or 0:.2f}",
                          f"{r.get('ns_per_particle_step') or 0:.1f}"] for r in s.runs]) + [""]
    return "\n".join(lines)


def write_markdown_report(results: str | os.PathLike, out: str | os.PathLike | None = None,
                          name: str = "validation.md", title: str | None = "Validation results") -> Path:
    """Write every registered study of a workflow results folder as Markdown.

    Parameters
    ----------
    results : path
        The workflow's results folder (``results`` or ``results-quick``).
    out : path, optional
        Folder of the Markdown file and its figures (default ``RESULTS/report``).
    name : str
        File name of the Markdown page.
    title : str or None
        Page heading (level 1); None writes the studies only, as level-2 sections.

    Returns
    -------
    Path
        The Markdown file.
    """
    results = Path(results)
    folder = Path(out) if out else results / "report"
    folder.mkdir(parents=True, exist_ok=True)
    sections = study_sections(results, folder)
    meta = report_meta(results)
    made = (f"pcbench {meta['version']}" + (f", commit `{meta['commit'][:12]}`" if meta["commit"] != "unknown" else "")
            + f"; generated {meta['date']} on {md_escape(meta['machine'])} from the results folder `{results.name}`.")
    lines = ([f"# {title}", ""] if title else []) + [made, ""]
    lines += [f"- {md_escape(s.title)}: " + (f"{sum(t.passed for t in s.thresholds)} of {len(s.thresholds)} thresholds pass"
                                             if s.thresholds else "figures and tables, no thresholds")
              for s in sections] + [""]
    lines += [section_markdown(s) for s in sections]
    page = folder / name
    page.write_text("\n".join(lines))
    return page
