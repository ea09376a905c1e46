"""Runtime against error: c0 from the scene (c0_factor), the grid of `pcbench bench --accuracy`, and
every case's error metrics (Case.error_metrics), each of which must see a deliberately wrong run.

The wrong runs: the run's physics differs from what the case states (gravity doubled in the run
while the metrics read the nominal 9.81; for the forced sloshing tank, whose impacts follow the
forcing whatever g is, the tank driven at 1.6 s while the metrics read 1.3 s). Each case's primary
metric (and for the Buchner run-up its impact time) must then read an error at least
WRONG_FACTOR times that of the same run done right and above WRONG_FLOOR."""
from __future__ import annotations

import math

import numpy as np
import pytest

from pcbench.bench import accuracy_grid, run_accuracy
from pcbench.cases import get_case
from pcbench.params import ParameterError
from pcbench.runner import resolve

from conftest import STILL_TANK, require_ok, run_case

G = 9.81
WRONG_FACTOR = 2.0
WRONG_FLOOR = 0.05

# case: (method, coarse short settings, metric checked, what the wrong run changes in the run)
WRONG_RUNS = {
    "dambreak": ("sph", {"dp": 0.01, "t_end": 0.3}, "front_rms_error", {"g": 2 * G}),
    "hydrostatic": ("mps", {**STILL_TANK, "dp": 0.05, "t_end": 0.5}, "wall_pressure_error", {"g": 2 * G}),
    "buchner": ("sph", {"dp": 0.04, "t_end": 1.0, "wall": "adami", "delta": 0.1, "alpha": 0.05, "collision_a": 0.8,
                        "max_density_deviation": 0.5, "parts_out_max": 0.005}, "impact_time_error", {"g": 2 * G}),
    "sloshing": ("mps", {"dp": 0.02, "t_end": 5.5}, "impact_period_error", {"period": 1.6}),
    "sloshing_faltinsen": ("mps", {"dp": 0.04, "t_end": 3.0}, "elevation_rms_error", {"g": 2 * G}),
    "sloshing_spheric10": ("sph", {"dp": 0.018, "t_end": 2.8}, "impact_time_shift_s", {"g": 2 * G}),
    "standing_wave": ("sph", {"dp": 0.02, "t_end": 5.0}, "period_error", {"g": 2 * G}),
    "wavemaker": ("sph", {"dp": 0.04, "depth": 0.4, "flume_length": 3.0, "period": 1.2, "wave_height": 0.04,
                          "ramp_periods": 1.0, "end": "damping", "damping_length": 1.2, "t_end": 7.5,
                          "probes": "G:1.0,0.4@eta",
                          "c0_factor": 10.0, "alpha": 0.01},
                  "wave_height_error", {"g": 2 * G}),
    "wavemaker_ciemito": ("sph", {"dp": 0.045, "t_end": 6.5}, "gauge_rms_error", {"g": 2 * G}),
    "dambreak_pressure": ("sph", {"dp": 0.02, "t_end": 0.3}, "front_rms_error", {"g": 2 * G}),
}


def test_every_case_has_a_wrong_run():
    """No case's error metrics are left unchecked: a new case needs its wrong run here."""
    from pcbench.cases import CASES
    assert set(WRONG_RUNS) == set(CASES)


def test_c0_factor_sets_c0_to_the_factor_times_the_case_velocity_scale():
    v = resolve("dambreak", "sph", c0_factor=10)[2]
    assert v["c0"] == pytest.approx(10 * math.sqrt(G * v["column_height"]), rel=1e-12)
    v = resolve("wavemaker", "sph", c0_factor=15)[2]
    assert v["c0"] == pytest.approx(15 * math.sqrt(G * v["depth"]), rel=1e-12)
    v = resolve("sloshing", "sph", c0_factor=10, amplitude=0.3)[2]   # the tank outruns sqrt(g h) here
    assert v["c0"] == pytest.approx(10 * 0.3 * 2 * math.pi / v["period"], rel=1e-12)
    assert resolve("dambreak", "sph", c0=40.0)[2]["c0"] == 40.0        # c0_factor 0: c0 as set


def test_c0_factor_and_c0_together_are_an_error_naming_both():
    with pytest.raises(ParameterError, match="c0_factor.*both set"):
        resolve("dambreak", "sph", c0=40, c0_factor=10)


def test_accuracy_grid_axis_named_with_a_method_applies_to_that_method_alone():
    """cfl belongs to both methods: `cfl=...` spans both, `mps.cfl=...` MPS only; an axis naming a
    method the grid does not run is an error naming the axis."""
    both = accuracy_grid("hydrostatic", ["sph", "mps"], dps=[0.05], grid={"cfl": ["0.1", "0.4"]})
    assert sorted((p["method"], p["axes"].get("cfl", "-")) for p in both) == [
        ("mps", "-"), ("mps", "0.1"), ("mps", "0.4"), ("sph", "-"), ("sph", "0.1"), ("sph", "0.4")]
    mps_only = accuracy_grid("hydrostatic", ["sph", "mps"], dps=[0.05], grid={"mps.cfl": ["0.1", "0.4"]})
    assert sorted((p["method"], p["axes"].get("cfl", "-")) for p in mps_only) == [
        ("mps", "-"), ("mps", "0.1"), ("mps", "0.4"), ("sph", "-")]
    assert all(p["params"].get("cfl") in (None, "0.1", "0.4") and "mps.cfl" not in p["params"] for p in mps_only)
    with pytest.raises(ParameterError, match=r"parameter 'mps\.cfl'.*does not run"):
        accuracy_grid("hydrostatic", ["sph"], dps=[0.05], grid={"mps.cfl": ["0.1"]})


def test_accuracy_grid_spans_methods_dp_and_axes_only_where_a_method_has_the_parameter():
    pts = accuracy_grid("dambreak", ["sph", "mps"], dps=[0.02, 0.01], grid={"c0_factor": ["10", "20", "40"]})
    sph = [p for p in pts if p["method"] == "sph"]
    mps = [p for p in pts if p["method"] == "mps"]
    assert len(sph) == 2 * (1 + 3) and len(mps) == 2   # per dp the case's own setting and every c0_factor
    assert sum(p["baseline"] for p in sph) == 2 and all(p["baseline"] for p in mps)
    sph = [p for p in sph if not p["baseline"]]
    assert {(p["params"]["dp"], p["params"]["c0_factor"]) for p in sph} == {(d, c) for d in (0.02, 0.01)
                                                                        for c in ("10", "20", "40")}
    assert all(resolve("dambreak", "sph", **p["params"])[2]["c0"] > 0 for p in sph)
    assert all("c0_factor" not in p["params"] for p in mps)
    assert all(p["params"]["t_end"] == get_case("dambreak").accuracy_defaults["t_end"] for p in pts)
    with pytest.raises(ParameterError, match="c0_factor"):
        accuracy_grid("dambreak", ["sph"], dps=[0.02], grid={"c0_factor": ["-1"]})
    # an axis whose values one method does not take (MPS has one wall treatment) is that method's no axis
    # (wall=dbc is the still tank's own setting, so it is not run a second time)
    pts = accuracy_grid("hydrostatic", ["sph", "mps"], dps=[0.05], grid={"wall": ["dbc", "adami"]})
    assert sorted(p["params"].get("wall", "-") for p in pts if p["method"] == "sph") == ["-", "adami"]
    assert [p["params"].get("wall", "-") for p in pts if p["method"] == "mps"] == ["-"]
    # a combination equal to the case's own setting once resolved is that setting, run once
    pts = accuracy_grid("dambreak", ["sph"], dps=[0.02], grid={"scheme": ["thesis", "low_dissipation"],
                                                                "c0_factor": ["10"]})
    assert [(p["params"].get("scheme", "-"), p["baseline"]) for p in pts] == [
        ("-", True), ("thesis", False), ("low_dissipation", False)]   # thesis at c0_factor 10 is new
    pts = accuracy_grid("dambreak", ["sph"], dps=[0.02], grid={"scheme": ["thesis", "low_dissipation"]})
    assert [(p["params"].get("scheme", "-"), p["baseline"]) for p in pts] == [("-", True), ("low_dissipation", False)]
    with pytest.raises(ParameterError, match="no method"):
        accuracy_grid("dambreak", ["sph"], dps=[0.02], grid={"no_such": ["1"]})


def test_run_accuracy_reports_metrics_cost_and_the_pareto_front(tmp_path):
    rows = run_accuracy("dambreak", dps=[0.03, 0.015], methods=["sph"], grid={"c0_factor": ["10", "20"]},
                        threads=1, out_dir=str(tmp_path), echo=print)
    assert len(rows) == 6 and all(r["status"] == "completed" for r in rows)
    assert {r["c0"] for r in rows if r["baseline"]} == {resolve("dambreak", "sph")[2]["c0"]}
    for r in (r for r in rows if not r["baseline"]):
        assert r["wall_seconds"] > 0 and r["steps"] > 0 and 0 <= r["front_rms_error"] < 1
        assert r["c0"] == pytest.approx(float(r["c0_factor"]) * math.sqrt(G * 0.3), rel=1e-12)
    # a finer dp costs more steps at the same c0; a larger c0 more steps at the same dp
    by = {(r["dp"], r["c0_factor"]): r for r in rows if not r["baseline"]}
    assert by[(0.015, 10.0)]["steps"] > by[(0.03, 10.0)]["steps"]
    assert by[(0.03, 20.0)]["steps"] > by[(0.03, 10.0)]["steps"]
    front = [r for r in rows if r.get("pareto")]
    assert front and sum(bool(r.get("cheapest_within_5pct")) for r in rows) == 1
    # no point off the front is both cheaper and more accurate than one on it
    for f in front:
        assert not any(o["wall_seconds"] < f["wall_seconds"] and o["front_rms_error"] < f["front_rms_error"]
                       for o in rows)
    assert (tmp_path / rows[0]["label"] / "manifest.json").is_file()


@pytest.mark.acceptance
@pytest.mark.parametrize("case", list(WRONG_RUNS))
def test_every_case_error_metric_sees_a_run_whose_physics_is_wrong(tmp_path, case):
    method, sets, metric, wrong = WRONG_RUNS[case]
    c = get_case(case)
    right = require_ok(run_case(case, tmp_path / "right", method, **sets))
    bad = require_ok(run_case(case, tmp_path / "wrong", method, **{**sets, **wrong}))
    v_right = right.manifest["parameters"]
    # the wrong run judged by what the case states: its own parameters with the changed ones nominal
    v_claimed = {**bad.manifest["parameters"], **{k: v_right[k] for k in wrong}}
    e_right = c.error_metrics(v_right, right.timeseries, right.manifest)[metric]
    e_wrong = c.error_metrics(v_claimed, bad.timeseries, bad.manifest)[metric]
    print(f"{case}/{method}: {metric} right {e_right:.4f}, wrong ({wrong}) {e_wrong:.4f}")
    assert np.isfinite(e_right) and np.isfinite(e_wrong)
    assert e_wrong > max(WRONG_FACTOR * e_right, WRONG_FLOOR)


@pytest.mark.parametrize("config", ["config.yaml", "quick.yaml"])
def test_every_configured_runtime_error_grid_resolves_before_anything_runs(config):
    import yaml
    from pathlib import Path

    cfg = yaml.safe_load((Path(__file__).resolve().parents[1] / "workflows" / "config" / config).read_text())
    grids = cfg["studies"]["runtime_error"]["grids"]
    assert grids
    for name, g in grids.items():
        extra = {**cfg["studies"]["runtime_error"].get("set", {}), **g.get("set", {})}
        pts = accuracy_grid(g["case"], g.get("methods", ["sph"]), g["dp"],
                            {k: [str(x) for x in v] for k, v in g.get("grid", {}).items()}, extra)
        assert len(pts) >= len(g["dp"]) * len(g.get("methods", ["sph"])), name
