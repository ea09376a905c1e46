"""Report section of the runtime-against-error study: per grid (results/runtime_error/NAME, written by
`pcbench bench --accuracy --out NAME/runs --json NAME/accuracy.json`) one figure of the case's primary
error against wall seconds, one line per method through its Pareto front, every point labelled by
its dp and c0, the case's own setting starred; and a table per method of the cheapest point within
5 % (relative) of the method's best error, its wall time and its speed-up against the case's own
setting, and the cheapest point at or below the case setting's error with its speed-up. Every number
is recomputed from the run folders (Case.error_metrics on each run)."""
from __future__ import annotations

import json
import math
import re
from pathlib import Path

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
from matplotlib.ticker import LogLocator, NullFormatter  # noqa: E402

from ..analysis.pareto import cheapest_reaching, cheapest_within, pareto_front  # noqa: E402
from ..cases import get_case  # noqa: E402
from ..runner import load, resolve  # noqa: E402
from .model import Figure, Section, Table  # noqa: E402
from .registry import register_study  # noqa: E402
from .studies import run_summary  # noqa: E402

CHEAPEST_REL = 0.05
MARKERS = {"sph": "o", "mps": "s"}


def grid_points(folder: Path) -> list[dict]:
    """One dict per run of a grid folder: label, method, baseline, dp, c0, wall seconds, status and
    the case's error metrics recomputed from the run folder (NaN for a run that did not complete)."""
    rows = json.loads((folder / "accuracy.json").read_text())
    out = []
    for row in rows:
        run = folder / "runs" / row["label"]
        if not (run / "manifest.json").is_file():
            continue
        r = load(run)
        m, v = r.manifest, r.manifest["parameters"]
        c = get_case(m["case"])
        metrics = c.error_metrics(v, r.timeseries, m) if r.ok else {}
        out.append({"label": row["label"], "method": m["method"], "scheme": v.get("scheme") or "",
                    "baseline": bool(row.get("baseline")),
                    "dp": v["dp"], "c0": v.get("c0"), "wall": v.get("wall", ""), "case": m["case"],
                    "wall_seconds": m["wall_seconds_step_loop"], "status": m["status"],
                    "message": m.get("message") or "", "metrics": metrics, "run": r})
    return out


def _thesis_point(points: list[dict], case: str, method: str) -> dict | None:
    """The case's own setting at its own dp if the grid has it, else at the grid's finest dp."""
    own = [p for p in points if p["method"] == method and p["baseline"] and p["status"] == "completed"]
    if not own:
        return None
    dp0 = resolve(case, method)[2]["dp"]
    at = [p for p in own if math.isclose(p["dp"], dp0, rel_tol=1e-9)]
    return at[0] if at else min(own, key=lambda p: p["dp"])


def _point_label(p: dict) -> str:
    """dp (and c0 and wall for SPH), then the grid's other axes as the run label names them
    ('mps-dp0.01-cfl0.4' gives 'dp 0.01, cfl0.4'); the scheme has its own line."""
    s = f"dp {p['dp']:g}"
    if p["method"] == "sph":
        s += f", c0 {p['c0']:.3g}"
        if p["wall"]:
            s += f", {p['wall']}"
    shown = re.compile(r"(dp[0-9.e+]+|c0_factor[0-9.]+|wall(dbc|adami)|scheme\w+|default)")
    rest = [part for part in p["label"].split("-")[1:] if not shown.fullmatch(part)]
    return ", ".join([s] + rest)


@register_study
def runtime_error(results: Path, report: Path) -> Section | None:
    folders = sorted(p.parent for p in (results / "runtime_error").glob("*/accuracy.json"))
    if not folders:
        return None
    sec = Section("runtime_error", "Runtime against error: the Pareto front of each method",
                  "Per grid: the case's primary error against its reference (the experiment or the "
                  "analytic answer the case declares) against the wall seconds of the step loop, for "
                  "every dp and parameter of the grid (c0 = c0_factor U for SPH, U the case's velocity "
                  "scale). Lines join each method's Pareto front (no other point of the method is both "
                  "cheaper and more accurate); a star marks the case's own setting (the reproduction's "
                  f"parameters, e.g. the thesis' c0). The table names per method the cheapest point within "
                  f"{100 * CHEAPEST_REL:.0f} % (relative) of the method's best error and its speed-up "
                  "against the case's own setting at the case's dp (or the grid's finest), and the "
                  "cheapest point whose error is at or below that setting's, with its speed-up: what "
                  "it costs to be as right as the reproduction's parameters.")
    summary = []
    for folder in folders:
        pts = grid_points(folder)
        if not pts:
            continue
        case = pts[0]["case"]
        c = get_case(case)
        metric = c.primary_metric
        fig, ax = plt.subplots(figsize=(7.0, 4.6))
        for method, scheme in sorted({(p["method"], p["scheme"]) for p in pts}):
            # one line per method and scheme of pair terms (SPH: thesis, low_dissipation)
            name = method.upper() + (f" {scheme}" if scheme not in ("", "thesis", "standard") else "")
            mine = [p for p in pts if p["method"] == method and p["scheme"] == scheme and p["status"] == "completed"]
            cost = [p["wall_seconds"] for p in mine]
            err = [float(p["metrics"].get(metric, math.nan)) for p in mine]
            ok = [i for i in range(len(mine)) if math.isfinite(err[i]) and err[i] > 0 and cost[i] > 0]
            if not ok:
                continue
            mk = MARKERS.get(method, "^")
            shown = [c.primary_metric_scale * e for e in err]   # in the case's unit (% for a fraction)
            sc = ax.scatter([cost[i] for i in ok], [shown[i] for i in ok], marker=mk, alpha=0.6,
                            label=f"{name} points")
            colour = sc.get_facecolor()[0]
            front = pareto_front(cost, err)
            ax.plot([cost[i] for i in front], [shown[i] for i in front], "-", color=colour,
                    label=f"{name} front")
            for i in ok:
                ax.annotate(_point_label(mine[i]), (cost[i], shown[i]), fontsize=6, alpha=0.8,
                            xytext=(3, 3), textcoords="offset points")
            thesis = _thesis_point(pts, case, method)   # the case's own setting: the speed-up's reference
            if (thesis is not None and thesis["scheme"] == scheme
                    and math.isfinite(thesis["metrics"].get(metric, math.nan))):
                ax.scatter([thesis["wall_seconds"]], [c.primary_metric_scale * thesis["metrics"][metric]], marker="*",
                           s=160, color=colour, edgecolor="k", zorder=5, label=f"{method.upper()} case setting")
            k = cheapest_within(cost, err, rel=CHEAPEST_REL)
            speed = (thesis["wall_seconds"] / cost[k]) if thesis is not None and cost[k] > 0 else math.nan
            # what it costs this line to be as right as the case's own setting
            target = thesis["metrics"].get(metric, math.nan) if thesis is not None else math.nan
            j = cheapest_reaching(cost, err, target) if math.isfinite(target) else None
            reach = "" if thesis is None else ("none" if j is None else
                                               f"{mine[j]['label']} ({cost[j]:.2f} s, {c.format_error(err[j])})")
            speed_reach = (thesis["wall_seconds"] / cost[j]) if j is not None and cost[j] > 0 else math.nan
            summary.append([folder.name, name, len(front), mine[k]["label"], f"{cost[k]:.2f}",
                            c.format_error(err[k]),
                            "" if thesis is None else f"{thesis['label']} ({thesis['wall_seconds']:.2f} s, "
                                                      f"{c.format_error(target)})",
                            "" if not math.isfinite(speed) else f"{speed:.2f}",
                            reach, "" if not math.isfinite(speed_reach) else f"{speed_reach:.2f}"])
            sec.runs.extend(run_summary(p["run"]) for p in mine)
        for p in pts:
            if p["status"] != "completed":
                sec.notes.append(f"{folder.name}: {p['label']} did not complete ({p['status']}): {p['message'][:160]}")
        ax.set_xscale("log")
        ax.set_yscale("log")
        for axis in (ax.xaxis, ax.yaxis):   # decades only: minor tick labels of a short range overlap
            axis.set_major_locator(LogLocator(base=10, numticks=8))
            axis.set_minor_formatter(NullFormatter())
        ax.set_xlabel("wall seconds of the step loop")
        ax.set_ylabel(f"{metric} ({c.primary_metric_unit})")
        ax.set_title(folder.name if folder.name == case else f"{folder.name} ({case})", fontsize=9)
        ax.grid(alpha=0.3, which="both")
        ax.legend(fontsize=7)
        fig.tight_layout()
        name = f"runtime_error_{folder.name}.png"
        fig.savefig(report / name, dpi=110)
        plt.close(fig)
        sec.figures.append(Figure(name, f"{folder.name} ({case}): {metric} against wall seconds; "
                                        f"lines the Pareto front of each method, stars the case's own setting."))
    if not summary:
        return None
    sec.tables.append(Table(f"Cheapest point within {100 * CHEAPEST_REL:.0f} % of each method's best error",
                            ["grid", "method", "front points", "cheapest within 5 %", "wall s", "error",
                             "case setting", "speed-up", "cheapest at or below the case setting's error",
                             "its speed-up"], summary))
    return sec
