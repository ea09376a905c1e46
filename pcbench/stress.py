"""Stress map: run a case over a grid of parameters and classify every point.

`stress_map(case, method, grid, fixed, out)` runs the cartesian product of `grid` (name -> list of
values) with the `fixed` parameters, after validating every point (nothing runs when one point is
invalid), and classifies each run:

- ``stable``: completed and every health check held;
- ``degraded``: completed, but at least one health check failed (the deciding check is the failed
  one furthest beyond its limit, value / limit);
- ``unstable``: stopped by a detector of the solver (nan, density, domain, ppe): `check` is the
  detector, `value` the time it fired, `x_unstable`/`y_unstable` where, `message` the manifest's.

Health checks (each applies only where it means something; NaN = not applicable):

- ``density``: SPH, max over the run of max |rho / rho0 - 1| > 1 %;
- ``ke_growth``: still tank (hydrostatic case), max kinetic energy over the last third of the run
  above 2x its max over the middle third, and above a floor of 1e-5 M g H (M the fluid mass; v_rms ~ 0.0045 sqrt(g H));
  the value is the ratio last / middle (0 when the last third is below the floor);
- ``crossed_walls``: fluid particles found outside the tank (> 0);
- ``pressure_noise``: hydrostatic case, std of the mid-bottom wall pressure over the last half
  relative to rho g h, above 5 %;
- ``gap``: the widest fluid-wall gap (gap_* columns, each averaged over the rows where its wall is
  wet, walls wet in at least a quarter of the rows) in dp, above 1 dp;
- ``ppe_cap``: MPS, max pressure-solve iterations of a step divided by ppe_max_iter, >= 1.

For the stable points the deciding check is the one closest to its limit (the figure that decided
"stable"). `c0_factor` (grid or fixed) sets c0 = factor U, U the case's characteristic velocity
(Case.characteristic_velocity: sqrt(g H), H the column height of a dam break or the depth of a tank).

Outputs in `out`: `stress.csv` (one row per point: the grid values, class, check, value, limit,
every check's value, wall seconds, message), `stress.json` (case, method, grid, fixed, defaults,
limits), one run folder per point under `points/`, and `map_A_B.png` per pair of grid parameters.
"""
from __future__ import annotations

import itertools
import json
import math
import os
import re
import time
from pathlib import Path
import numpy as np
import pandas as pd

from .params import ParameterError

CLASSES = ("stable", "degraded", "unstable")
CLASS_COLOURS = {"stable": "#2ca02c", "degraded": "#ff7f0e", "unstable": "#d62728"}
CLASS_MARKERS = {"stable": "o", "degraded": "s", "unstable": "X"}

# check -> (limit, what it measures); degraded when value > limit (ppe_cap: >=)
LIMITS = {
    "density": (0.01, "SPH max |rho/rho0 - 1| over the run"),
    "ke_growth": (2.0, "still tank: max KE over the last third / max KE over the middle third"),
    "crossed_walls": (0.0, "fluid particles found outside the tank"),
    "pressure_noise": (0.05, "std of the mid-bottom wall pressure over the last half / rho g h"),
    "gap": (1.0, "widest fluid-wall gap (mean over the rows its wall is wet), in dp"),
    "ppe_cap": (1.0, "MPS max CG iterations of a step / ppe_max_iter"),
}
GAP_WET = 0.25            # fraction of the rows a wall must be wet in for its gap to count
KE_FLOOR = 1e-5            # x M g H: kinetic energy below this is rest, whatever its growth
DETECTORS = {"non-finite": "nan", "above parts_out_max": "parts_out", "left the domain": "domain", "density error": "density",
             "pressure Poisson": "ppe"}
RUN_DEFAULTS = {"vtk": False, "threads": 1}   # a map is many tiny runs: no VTU, one thread each


# ---------------------------------------------------------------- grid and parameters

def parse_grid(items) -> dict[str, list[str]]:
    """`name=v1,v2,...` strings (or a dict name -> list) into an ordered dict name -> values."""
    if isinstance(items, dict):
        grid = {str(k): [v for v in (vals if isinstance(vals, (list, tuple)) else [vals])]
                for k, vals in items.items()}
    else:
        grid = {}
        for item in items or []:
            key, sep, vals = str(item).partition("=")
            key = key.strip()
            if not sep or not key:
                raise ParameterError(str(item), "expected --grid name=v1,v2,...")
            if key in grid:
                raise ParameterError(key, "given twice in the grid")
            grid[key] = [v.strip() for v in vals.split(",") if v.strip()]
    for k, vals in grid.items():
        if not vals:
            raise ParameterError(k, "the grid needs at least one value")
    if not grid:
        raise ParameterError("grid", "no grid parameters; expected name=v1,v2,...")
    return grid


def characteristic_velocity(case: str, values: dict) -> float:
    """U of c0 = c0_factor U: the case's own scale (Case.characteristic_velocity; sqrt(g H) for a dam
    break's column height or a tank's water depth)."""
    from .cases import get_case
    try:
        return get_case(case).characteristic_velocity(values)
    except NotImplementedError as exc:
        raise ParameterError("c0_factor", str(exc)) from None


def point_params(case: str, method: str, params: dict) -> dict:
    """Translate `c0_factor` into c0 (validated by `resolve`, which applies the SPH parameter
    c0_factor: c0 = factor U); other keys pass through."""
    params = dict(params)
    if "c0_factor" not in params:
        return params
    from .runner import resolve

    values = resolve(case, method, **params)[2]   # names c0_factor on a bad value, on c0 beside it, for MPS
    if not values["c0_factor"] > 0:
        raise ParameterError("c0_factor", f"value {params['c0_factor']!r} out of range; allowed: 0 < c0_factor")
    params.pop("c0_factor")
    params["c0"] = values["c0"]
    return params


def _defaults(case: str, method: str) -> dict:
    from .runner import resolve

    _, _, values = resolve(case, method)
    out = {k: v for k, v in values.items() if isinstance(v, (int, float, str, bool))}
    if "c0" in values:
        out["c0_factor"] = values["c0"] / characteristic_velocity(case, values)
    return out


def _tag(combo: dict) -> str:
    s = "_".join(f"{k}={v}" for k, v in combo.items()) or "base"
    return re.sub(r"[^A-Za-z0-9_.=+-]", "-", s)


def _run_params(case: str, method: str, point: dict) -> dict:
    """The run's keywords: RUN_DEFAULTS under the point; snapshots at the start and end only."""
    from .runner import resolve

    params = {**RUN_DEFAULTS, **point}
    if "snapshot_dt" not in point:
        _, _, v = resolve(case, method, **params)
        params["snapshot_dt"] = max(v["t_end"], v["output_dt"])
    return params


# ---------------------------------------------------------------- health checks

def _finite(x) -> float:
    try:
        x = float(x)
    except (TypeError, ValueError):
        return float("nan")
    return x if math.isfinite(x) else float("nan")


def _col(ts: pd.DataFrame, name: str) -> np.ndarray | None:
    if name not in ts.columns:
        return None
    return pd.to_numeric(ts[name], errors="coerce").to_numpy(float)


def health_checks(manifest: dict, ts: pd.DataFrame) -> dict[str, float]:
    """Each check's value (NaN where it does not apply); compare with LIMITS."""
    v = manifest["parameters"]
    case, method = manifest["case"], manifest["method"]
    out = {k: float("nan") for k in LIMITS}
    if ts is None or len(ts) == 0:
        return out
    t = _col(ts, "t")
    if method == "sph" and (d := _col(ts, "max_density_error")) is not None:
        out["density"] = _finite(np.nanmax(d)) if np.isfinite(d).any() else float("nan")
    still = case.startswith("hydrostatic")
    if still and (ke := _col(ts, "kinetic_energy")) is not None and t is not None and len(t) >= 6:
        t_end = t[-1]
        mid = (t >= t_end / 3) & (t < 2 * t_end / 3)
        last = t >= 2 * t_end / 3
        mass = v["rho0"] * manifest["particles"]["fluid"] * v["dp"] ** 2
        floor = KE_FLOOR * mass * v["g"] * v["depth"]   # hydrostatic cases only
        if mid.any() and last.any():
            k_mid, k_last = np.nanmax(ke[mid]), np.nanmax(ke[last])
            out["ke_growth"] = 0.0 if k_last <= floor else _finite(k_last / max(k_mid, floor))
    if (cw := _col(ts, "crossed_walls")) is not None and np.isfinite(cw).any():
        out["crossed_walls"] = _finite(np.nanmax(cw))
    if still and (p := _col(ts, "p_wall_mid_bottom")) is not None and t is not None and len(t) >= 4:
        ref = _col(ts, "p_hydrostatic_mid_bottom")
        half = t >= t[-1] / 2
        if half.sum() >= 2 and ref is not None and np.nanmean(ref) > 0:
            out["pressure_noise"] = _finite(np.nanstd(p[half]) / np.nanmean(ref[half]))
    # a wall's gap: its mean over the rows where it is wet, for walls wet in >= GAP_WET of the rows
    # (fluid arriving at a dry wall, e.g. a dam-break front, is not a gap)
    gaps = [_col(ts, c) for c in ts.columns if c.startswith("gap_")]
    means = [np.nanmean(g) for g in gaps if np.isfinite(g).sum() >= max(1.0, GAP_WET * len(g))]
    if means:
        out["gap"] = _finite(max(means) / v["dp"])
    if method == "mps" and (it := _col(ts, "ppe_iterations_max")) is not None and np.isfinite(it).any():
        out["ppe_cap"] = _finite(np.nanmax(it) / v["ppe_max_iter"])
    return out


def _failed(name: str, value: float) -> bool:
    if not math.isfinite(value):
        return False
    limit = LIMITS[name][0]
    return value >= limit if name == "ppe_cap" else value > limit


def _closeness(name: str, value: float) -> float:
    """value relative to its limit (crossed_walls: the count itself, its limit is 0)."""
    limit = LIMITS[name][0]
    return value if limit == 0 else value / limit


def parse_instability(message: str) -> dict:
    """Detector, time and position from a run's 'unstable at t = ...' message."""
    out = {"detector": "unknown", "t": float("nan"), "x": float("nan"), "y": float("nan")}
    for key, det in DETECTORS.items():
        if key in message:
            out["detector"] = det
            break
    if m := re.search(r"at t = ([-+0-9.eE]+) s", message):
        out["t"] = _finite(m.group(1))
    if m := re.search(r"\(x, y\) = \(([-+0-9.eE]+), ([-+0-9.eE]+)\)", message):
        out["x"], out["y"] = _finite(m.group(1)), _finite(m.group(2))
    return out


def classify(manifest: dict, ts: pd.DataFrame) -> dict:
    """class, deciding check, its value and limit, every check's value, failed checks."""
    checks = health_checks(manifest, ts)
    row = {"class": "", "check": "", "value": float("nan"), "limit": float("nan"), "failed": "",
           "t_unstable": float("nan"), "x_unstable": float("nan"), "y_unstable": float("nan")}
    row.update({f"check_{k}": v for k, v in checks.items()})
    failed = [k for k, x in checks.items() if _failed(k, x)]
    row["failed"] = ";".join(failed)
    status = manifest["status"]
    if status == "unstable":
        ins = parse_instability(manifest.get("message", ""))
        row.update({"class": "unstable", "check": ins["detector"], "value": ins["t"],
                    "t_unstable": ins["t"], "x_unstable": ins["x"], "y_unstable": ins["y"]})
        return row
    if status != "completed":
        raise KeyboardInterrupt if status == "interrupted" else RuntimeError(f"run status {status!r}")
    applicable = [k for k, x in checks.items() if math.isfinite(x)]
    pool = failed or applicable
    if pool:
        decide = max(pool, key=lambda k: _closeness(k, checks[k]))
        row.update({"check": decide, "value": checks[decide], "limit": LIMITS[decide][0]})
    row["class"] = "degraded" if failed else "stable"
    return row


# ---------------------------------------------------------------- the map

def grid_points(grid: dict) -> list[dict]:
    return [dict(zip(grid, vals)) for vals in itertools.product(*grid.values())]


def validate_points(case: str, method: str, grid: dict, fixed: dict) -> list[dict]:
    """Every point's run parameters (c0_factor translated), validated; raises on the first bad one."""
    from .runner import resolve

    for k in grid:
        if k in fixed:
            raise ParameterError(k, "both in the grid and in --set")
    out = []
    for combo in grid_points(grid):
        params = point_params(case, method, {**fixed, **combo})
        resolve(case, method, **{**RUN_DEFAULTS, **params})
        out.append(params)
    return out


def stress_map(case: str, method: str, grid, fixed: dict | None = None,
               out: str | os.PathLike | None = None, progress: bool = False, plots: bool = True) -> pd.DataFrame:
    """Run every point of `grid` (validated first), classify it, write stress.csv/json and maps."""
    from .runner import run

    grid = parse_grid(grid)
    fixed = dict(fixed or {})
    runs = validate_points(case, method, grid, fixed)
    out = Path(out) if out is not None else Path("runs") / f"stress-{case}-{method}"
    out.mkdir(parents=True, exist_ok=True)
    meta = {"case": case, "method": method, "grid": {k: [str(x) for x in v] for k, v in grid.items()},
            "fixed": {k: str(x) for k, x in fixed.items()}, "defaults": _defaults(case, method),
            "limits": {k: lim for k, (lim, _) in LIMITS.items()}, "ke_floor": KE_FLOOR}
    (out / "stress.json").write_text(json.dumps(meta, indent=1, default=str))
    rows = []
    combos = grid_points(grid)
    for i, (combo, params) in enumerate(zip(combos, runs)):
        tag = _tag(combo)
        t0 = time.perf_counter()
        res = run(case, method=method, out=out / "points" / tag,
                  **_run_params(case, method, params))
        wall = time.perf_counter() - t0
        row = {**combo, **classify(res.manifest, res.timeseries), "wall_seconds": wall,
               "steps": res.manifest["steps"], "c0": res.manifest["parameters"].get("c0", float("nan")),
               "message": res.manifest.get("message", ""), "run": f"points/{tag}"}
        rows.append(row)
        write_csv(pd.DataFrame(rows), out / "stress.csv")   # after each point: a partial map survives
        if progress:
            what = (f"{row['check']} detector at t = {row['value']:.4g} s" if row["class"] == "unstable"
                    else f"{row['check']} = {row['value']:.4g}")  # an unstable point's value is its time
            print(f"[{i + 1}/{len(combos)}] {tag}: {row['class']} ({what}) {wall:.1f} s", flush=True)
    df = pd.DataFrame(rows)
    write_csv(df, out / "stress.csv")
    if plots:
        plot_maps(df, meta, out)
    return df


def write_csv(df: pd.DataFrame, path: Path) -> None:
    """NaN/inf are written as empty fields (no non-finite number in the file)."""
    df = df.copy()
    for c in df.columns:
        if pd.api.types.is_float_dtype(df[c]):
            df[c] = df[c].where(np.isfinite(df[c]))
    df.to_csv(path, index=False, na_rep="")


def load_map(folder: str | os.PathLike) -> tuple[pd.DataFrame, dict]:
    folder = Path(folder)
    meta = json.loads((folder / "stress.json").read_text())
    df = pd.read_csv(folder / "stress.csv", dtype={k: str for k in meta["grid"]}, keep_default_na=False,
                     na_values=[""])
    return df, meta


def counts(df: pd.DataFrame) -> dict[str, int]:
    return {c: int((df["class"] == c).sum()) for c in CLASSES}


# ---------------------------------------------------------------- defaults and margins

def _num(x) -> float | None:
    try:
        v = float(x)
    except (TypeError, ValueError):
        return None
    return v if math.isfinite(v) else None


def _axis_distance(a, b) -> float:
    """Distance of two values of one parameter: decades for positive numbers, |a - b| for others
    that are numbers, 0/1 for choices."""
    na, nb = _num(a), _num(b)
    if na is not None and nb is not None:
        if na > 0 and nb > 0:
            return abs(math.log10(na / nb))
        return abs(na - nb)
    return 0.0 if str(a).lower() == str(b).lower() else 1.0


def default_margin(df: pd.DataFrame, meta: dict) -> dict:
    """The non-stable point nearest to the defaults (largest per-parameter distance, decades for
    positive numbers), with its factors value / default; empty when every point is stable."""
    grid, defaults = meta["grid"], meta["defaults"]
    bad = df[df["class"] != "stable"]
    if bad.empty:
        return {}
    best, best_d = None, (math.inf, math.inf)
    for _, r in bad.iterrows():
        ds = [_axis_distance(r[k], defaults.get(k, r[k])) for k in grid]
        d = (max(ds, default=0.0), sum(ds))   # nearest by the largest axis distance, then the sum
        if d < best_d:
            best, best_d = r, d
    factors = {}
    for k in grid:
        nv, nd = _num(best[k]), _num(defaults.get(k))
        if nv is not None and nd not in (None, 0.0):
            factors[k] = nv / nd
    return {"point": {k: best[k] for k in grid}, "class": best["class"], "check": best["check"],
            "value": _finite(best["value"]), "distance": best_d[0], "factors": factors}


def describe_margin(margin: dict, meta: dict) -> str:
    if not margin:
        return "every point of the map is stable"
    parts = []
    for k, v in margin["point"].items():
        f = margin["factors"].get(k)
        parts.append(f"{k} = {v}" + (f" ({f:.3g} x default {meta['defaults'][k]:.4g})" if f is not None
                                     and isinstance(meta["defaults"].get(k), (int, float)) else ""))
    val = margin["value"]
    if not math.isfinite(val):
        fig = margin["check"]
    elif margin["class"] == "unstable":
        fig = f"{margin['check']} detector at t = {val:.3g} s"
    else:
        fig = f"{margin['check']} = {val:.3g}"
    return f"nearest non-stable point: {', '.join(parts)}: {margin['class']} ({fig})"


def _default_position(values: list, default) -> float | None:
    """Index-space position of the default on a categorical axis of `values` (interpolated
    between numeric neighbours, log-spaced when both are positive); None when outside."""
    for i, v in enumerate(values):
        if _axis_distance(v, default) == 0.0:
            return float(i)
    nd = _num(default)
    nums = [_num(v) for v in values]
    if nd is None or any(n is None for n in nums):
        return None
    for i in range(len(nums) - 1):
        a, b = nums[i], nums[i + 1]
        if min(a, b) <= nd <= max(a, b) and a != b:
            if a > 0 and b > 0 and nd > 0:
                return i + math.log(nd / a) / math.log(b / a)
            return i + (nd - a) / (b - a)
    return None


# ---------------------------------------------------------------- figures

def plot_maps(df: pd.DataFrame, meta: dict, folder: str | os.PathLike, prefix: str = "map") -> list[Path]:
    """One figure per pair of grid parameters (one strip for a one-parameter grid): each cell the
    worst class over the other parameters (marker and colour), the number of points of each
    class where several fall in a cell; the defaults marked with a star."""
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    from matplotlib.lines import Line2D

    folder = Path(folder)
    grid = meta["grid"]
    names = list(grid)
    pairs = list(itertools.combinations(names, 2)) or [(names[0], None)]
    order = {c: i for i, c in enumerate(CLASSES)}
    files = []
    for a, b in pairs:
        xa = [str(v) for v in grid[a]]
        yb = [str(v) for v in grid[b]] if b else [""]
        fig, ax = plt.subplots(figsize=(1.2 + 0.9 * len(xa), 1.4 + 0.7 * len(yb)))
        for i, va in enumerate(xa):
            for j, vb in enumerate(yb):
                sel = df[df[a].astype(str) == va]
                if b:
                    sel = sel[sel[b].astype(str) == vb]
                if sel.empty:
                    continue
                worst = max(sel["class"], key=lambda c: order.get(c, 3))
                ax.scatter([i], [j], s=260, marker=CLASS_MARKERS.get(worst, "?"),
                           c=CLASS_COLOURS.get(worst, "k"), edgecolors="k", linewidths=0.5, zorder=2)
                if len(sel) > 1:
                    n = counts(sel)
                    ax.annotate(f"{n['stable']}/{n['degraded']}/{n['unstable']}", (i, j), xytext=(0, -16),
                                textcoords="offset points", ha="center", fontsize=6)
                elif worst != "stable":
                    ax.annotate(str(sel["check"].iloc[0]), (i, j), xytext=(0, -16),
                                textcoords="offset points", ha="center", fontsize=6)
        da = _default_position(xa, meta["defaults"].get(a))
        db = _default_position(yb, meta["defaults"].get(b)) if b else 0.0
        if da is not None and db is not None:
            ax.scatter([da], [db], s=160, marker="*", c="none", edgecolors="k", linewidths=1.2, zorder=3)
        ax.set_xticks(range(len(xa)), xa, fontsize=7)
        ax.set_yticks(range(len(yb)), yb, fontsize=7)
        ax.set_xlim(-0.6, len(xa) - 0.4)
        ax.set_ylim(-0.6, len(yb) - 0.4)
        ax.set_xlabel(a)
        if b:
            ax.set_ylabel(b)
        ax.set_title(f"{meta['case']} / {meta['method'].upper()}", fontsize=8)
        handles = [Line2D([], [], ls="", marker=CLASS_MARKERS[c], color=CLASS_COLOURS[c], label=c)
                   for c in CLASSES] + [Line2D([], [], ls="", marker="*", mfc="none", color="k", label="default")]
        ax.legend(handles=handles, fontsize=6, loc="upper left", bbox_to_anchor=(1.01, 1.0))
        fig.tight_layout()
        path = folder / (f"{prefix}_{a}_{b}.png" if b else f"{prefix}_{a}.png")
        fig.savefig(path, dpi=100)
        plt.close(fig)
        files.append(path)
    return files


def print_summary(df: pd.DataFrame, meta: dict) -> None:
    cols = [*meta["grid"], "class", "check", "value", "wall_seconds"]
    with pd.option_context("display.width", 200, "display.max_columns", 30):
        print(df[cols].to_string(index=False))
    n = counts(df)
    print(f"{n['stable']} stable, {n['degraded']} degraded, {n['unstable']} unstable; "
          f"{describe_margin(default_margin(df, meta), meta)}")


__all__ = ["stress_map", "classify", "health_checks", "parse_grid", "point_params", "load_map",
           "default_margin", "describe_margin", "plot_maps", "counts", "LIMITS", "CLASSES"]

