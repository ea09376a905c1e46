"""Report section of the stability study: each stress map (`pcbench stress`, results/stability/MAP)
as a figure per pair of grid parameters with the defaults marked, the class counts, the margin of
the defaults to the nearest degraded or unstable point, and the table of every point."""
from __future__ import annotations

import math
from pathlib import Path

from ..stress import LIMITS, counts, default_margin, describe_margin, load_map, plot_maps
from .model import Figure, Section, Table
from .registry import register_study


def _fmt(x) -> str:
    if isinstance(x, float):
        return "" if not math.isfinite(x) else f"{x:.4g}"
    return str(x)


@register_study
def stability(results: Path, report: Path) -> Section | None:
    folders = sorted(p.parent for p in (results / "stability").glob("*/stress.json")
                     if (p.parent / "stress.csv").is_file())
    if not folders:
        return None
    limits = "; ".join(f"{k}: {what} {'>=' if k == 'ppe_cap' else '>'} {lim:g}" for k, (lim, what) in LIMITS.items())
    sec = Section("stability", "Stability maps: where the defaults stop holding",
                  "Each map runs every point of a parameter grid and classifies it: stable (completed, "
                  "every health check held), degraded (completed, a check failed: " + limits + "), "
                  "unstable (stopped by a detector: nan, density, domain, ppe; the value is the time it "
                  "fired). c0_factor is c0 / U, U the case's velocity scale (sqrt(g H), H the column height or "
                  "water depth; in sloshing the larger of sqrt(g h) and the tank's peak speed). The star marks "
                  "the study's defaults; where several points share a cell the numbers are "
                  "stable/degraded/unstable counts and the marker is the worst.")
    summary = []
    for folder in folders:
        df, meta = load_map(folder)
        name = folder.name
        n = counts(df)
        margin = default_margin(df, meta)
        for path in plot_maps(df, meta, report, prefix=f"stability_{name}"):
            sec.figures.append(Figure(path.name, f"Stability map {name}: {meta['case']} / "
                                                 f"{meta['method'].upper()}, fixed {meta['fixed'] or 'none'}."))
        summary.append([name, meta["case"], meta["method"], " x ".join(f"{k} ({len(v)})" for k, v in meta["grid"].items()),
                        n["stable"], n["degraded"], n["unstable"], describe_margin(margin, meta),
                        f"{df['wall_seconds'].sum():.1f}"])
        cols = [*meta["grid"], "class", "check", "value", "limit", "failed", "wall_seconds"]
        sec.tables.append(Table(f"Map {name}: every point (unstable: value = time of the detector, "
                                "message in stress.csv)", cols,
                                [[_fmt(r[c]) for c in cols] for _, r in df.iterrows()]))
    sec.tables.insert(0, Table("Stability maps: class counts and the margin of the defaults",
                               ["map", "case", "method", "grid", "stable", "degraded", "unstable",
                                "defaults' margin", "wall s"], summary))
    sec.notes.append("A map is run at a coarse resolution and a short end time (see each map's fixed "
                     "parameters): it locates the edges of the usable ranges, it does not validate a "
                     "production setting.")
    return sec


__all__ = ["stability"]
