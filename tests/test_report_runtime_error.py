"""The wave-flume report's runtime-against-error table, on synthetic runs with known gauge heights:
the reference is the most resolved run (smallest dp, then largest c0), each error is the H_m0
ratio to it, the cheapest run within 5 % is named, and a run that did not complete is listed
with its message instead of plotted."""
from types import SimpleNamespace

import numpy as np
import pandas as pd

from pcbench.report.model import Section
from pcbench.report.wavemaker import _runtime_against_error

T, DEPTH = 1.0, 1.0


def _run(name, c0, dp, steps, H, status="completed"):
    t = np.arange(0.0, 12.0, 0.01)
    eta = 0.5 * H * np.sin(2 * np.pi * t / T)
    v = {"c0": c0, "dp": dp, "period": T, "depth": DEPTH, "ramp_periods": 2.0, "piston_x": 0.0, "t_end": 12.0}
    manifest = {"parameters": v, "status": status, "message": "density error -0.202" if status != "completed" else None,
                "wall_seconds_step_loop": steps * 1e-3, "threads": 1, "steps": steps, "particles": {"total": 1000},
                "ns_per_particle_step": 1000.0, "probes": [{"name": "G1", "x": 4.0, "on": "eta"}]}
    return SimpleNamespace(manifest=manifest, timeseries=pd.DataFrame({"t": t, "G1": eta}),
                           out=SimpleNamespace(name=name))


def test_runtime_against_error_measures_each_run_against_the_most_resolved_one(tmp_path):
    runs = [_run("rte-c0150-dp0.02", 150, 0.02, 300000, 0.20),   # the reference
            _run("rte-c060-dp0.02", 60, 0.02, 120000, 0.196),    # 2 % low: within 5 %
            _run("rte-c0150-dp0.04", 150, 0.04, 40000, 0.16),    # coarser: 20 % low
            _run("rte-c030-dp0.04", 30, 0.04, 10000, 0.1, status="unstable")]
    sec = Section("wavemaker", "w", "")
    _runtime_against_error(sec, tmp_path, runs)
    (table,) = sec.tables
    err = {(row[0], row[1]): float(row[7]) for row in table.rows}
    assert err == {("150", "0.02"): 0.0, ("60", "0.02"): 2.0, ("150", "0.04"): 20.0}
    assert any("c0 = 60 m/s, dp = 0.02 m" in n for n in sec.notes)
    assert any("c0 30, dp 0.04: unstable" in n and "density error" in n for n in sec.notes)
    assert (tmp_path / "wavemaker_runtime_error.png").exists()


def test_runtime_error_report_draws_one_line_per_method_and_scheme(tmp_path):
    """A grid over scheme=thesis,low_dissipation (still tank, dp 0.05, 0.3 s): the report's table
    has a row for SPH (thesis terms) and one for SPH low_dissipation, each from its own runs, and
    the speed-up of both against the case's own setting (the thesis scheme's baseline point), and
    the cheapest point at or below that setting's error."""
    from pcbench.bench import run_accuracy
    from pcbench.report.runtime_error import runtime_error

    folder = tmp_path / "results" / "runtime_error" / "still"
    run_accuracy("hydrostatic", dps=[0.05], methods=["sph"], grid={"scheme": ["thesis", "low_dissipation"]},
                 threads=1, json_path=folder / "accuracy.json", extra={"t_end": 0.3, "vtk": False},
                 out_dir=folder / "runs", echo=lambda *a: None)
    (tmp_path / "report").mkdir()
    sec = runtime_error(tmp_path / "results", tmp_path / "report")
    rows = {row[1]: row for row in sec.tables[0].rows}
    assert set(rows) == {"SPH", "SPH low_dissipation"}, rows
    assert all(row[7] != "" for row in rows.values())
    # the case setting reaches its own error, so its line names a point there, no slower than it
    assert rows["SPH"][8] != "none" and float(rows["SPH"][9]) >= 1.0
