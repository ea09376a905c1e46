"""Adami wall, collision model, wall pressure probes and wall diagnostics.

Acceptance runs are coarse versions of the thesis studies (chapter 4) with explicit thresholds;
they run on the suite's thread count (conftest.run_case).
"""
from __future__ import annotations

import numpy as np
import pytest

import pcbench
from pcbench.analysis.impacts import first_crossing
from pcbench.analysis.momentum import runup_summary
from pcbench.params import ParameterError, parse_probes
from pcbench.reference import load_reference
from pcbench.studies import COLLISION_CASES
from conftest import BUCHNER_H, G, RHO, require_ok, run_buchner_mps, run_buchner_sph, run_case


# ---------------------------------------------------------------- fast checks
def test_parse_probes_keeps_old_format_and_adds_wall_probes():
    old = parse_probes("A:0.1,0.2;B:0.3,0.4")
    assert [(p["name"], p["x"], p["y"], p["on"]) for p in old] == [("A", 0.1, 0.2, "fluid"),
                                                                   ("B", 0.3, 0.4, "fluid")]
    new = parse_probes("P:1.0,0.1@wall; Q:0.5,0.5")
    assert [p["on"] for p in new] == ["wall", "fluid"]
    assert parse_probes([("P", 1, 2, "wall")])[0]["on"] == "wall"
    with pytest.raises(ParameterError):
        parse_probes("P:1,2@ceiling")


def test_wall_choice_is_validated():
    with pytest.raises(ParameterError, match="wall"):
        pcbench.run("hydrostatic", wall="ghost", t_end=0.01)


def test_collision_off_runs_no_collision_pass_and_on_counts_collisions(run):
    # by t = 0.2 s the column's front has reached the far wall (739 collisions measured with a 0.92)
    kw = dict(dp=0.04, t_end=0.2, wall="adami")
    off = run("dambreak_pressure", **kw)
    on = run("dambreak_pressure", collision_a=0.92, **kw)
    assert "collision" not in off.manifest["phase_seconds"]       # the pass is not even entered
    assert off.manifest["collisions"] == 0 and off.timeseries["collisions"].max() == 0
    assert "collision" in on.manifest["phase_seconds"] and "adami" in on.manifest["phase_seconds"]
    print(f"collisions by t = 0.2 s: {on.manifest['collisions']}")
    assert on.manifest["collisions"] > 0
    assert on.timeseries["collisions"].iloc[-1] == on.manifest["collisions"]
    for col in ("crossed_walls", "gap_bottom", "P", "P_fluid"):
        assert col in on.timeseries.columns


def test_collision_study_of_the_workflow_runs_the_five_thesis_table3_cases():
    """studies.COLLISION_CASES transcribes thesis Table 3; the workflow's full configuration must
    run exactly those cases with SPH, and the quick one a subset of them with the same settings;
    beside them both run MPS under its standard and its weakly-compressible scheme."""
    import yaml
    from pathlib import Path

    config = Path(__file__).resolve().parents[1] / "workflows" / "config"
    table3 = {c["name"]: {k: v for k, v in c.items() if k not in ("name", "case")} for c in COLLISION_CASES}
    assert len(table3) == 5
    for name in ("config.yaml", "quick.yaml"):
        study = yaml.safe_load((config / name).read_text())["studies"]["collision_sensitivity"]
        runs = {k: dict(v["set"]) for k, v in study["variants"].items() if v["method"] == "sph"}
        mps = [dict(v["set"]) for v in study["variants"].values() if v["method"] == "mps"]
        assert {m.get("scheme", "standard") for m in mps} == {"standard", "weakly_compressible"}, name
        if name == "config.yaml":
            assert runs == table3, (name, runs)
        else:
            assert runs and all(table3[k] == v for k, v in runs.items()), (name, runs)


# ---------------------------------------------------------------- hydrostatic tank (thesis 4.1)
HYDRO = dict(dp=0.02, t_end=2.0, threads=2, snapshot_dt=1.0)  # SPH: bit-identical to 1 thread


@pytest.fixture(scope="module")
def hydro_adami(tmp_path_factory):
    return require_ok(run_case("hydrostatic", tmp_path_factory.mktemp("hs_adami"), wall="adami",
                               collision_a=0.8, collision_b=0.2, **HYDRO))


@pytest.fixture(scope="module")
def hydro_dbc(tmp_path_factory):
    return require_ok(run_case("hydrostatic", tmp_path_factory.mktemp("hs_dbc"), wall="dbc", **HYDRO))


def _settled_error(res) -> float:
    ts = res.timeseries
    late = ts[ts.t >= 1.5]
    return float(late["P_bottom"].mean() / (RHO * G * 0.5) - 1.0)


@pytest.mark.acceptance
def test_hydrostatic_adami_collision_bottom_wall_pressure_within_2pct(hydro_adami):
    err = _settled_error(hydro_adami)
    print(f"hydrostatic Adami+collision dp=0.02: wall pressure error {err:+.4f}")
    assert abs(err) < 0.02


@pytest.mark.acceptance
def test_hydrostatic_adami_collision_no_particle_through_walls(hydro_adami):
    assert int(hydro_adami.timeseries["crossed_walls"].max()) == 0


@pytest.mark.acceptance
def test_hydrostatic_dbc_bottom_wall_pressure_within_2p4pct_and_no_particle_through_walls(hydro_dbc):
    # measured +1.62 % (the DBC wall particles read their own continuity density); gate 1.5x that
    err = _settled_error(hydro_dbc)
    print(f"hydrostatic DBC dp=0.02: wall pressure error {err:+.4f}")
    assert abs(err) < 0.024
    assert int(hydro_dbc.timeseries["crossed_walls"].max()) == 0


@pytest.mark.acceptance
@pytest.mark.xfail(strict=True, raises=AssertionError, reason="measured: in a tank at rest DBC opens no gap (bottom gap "
                   "-0.02 dp vs Adami -0.0002 dp at dp = 0.02): the wall needs a density rise of only "
                   "P/(gamma B) ~ 0.5% to hold 0.5 m of water, built by ~0.01 dp of approach. The thesis "
                   "(2.6, Fig. 11) attributes the DBC gap to the velocity discontinuity at the wall and "
                   "shows it in the dam break (Fig. 27-28), which the next test checks")
def test_hydrostatic_dbc_gap_larger_than_adami(hydro_adami, hydro_dbc):
    g = {k: r.timeseries[r.timeseries.t >= 1.5]["gap_bottom"].mean()
         for k, r in (("adami", hydro_adami), ("dbc", hydro_dbc))}
    print(f"hydrostatic bottom gap / dp: {g['dbc'] / 0.02:+.4f} (DBC), {g['adami'] / 0.02:+.4f} (Adami)")
    assert g["dbc"] > g["adami"]


@pytest.mark.acceptance
def test_hydrostatic_bottom_gaps_within_1p5x_of_their_measured_values(hydro_adami, hydro_dbc):
    """The xfail above's companion: measured bottom gaps -0.01649 dp (DBC) and -0.00023 dp (Adami);
    a wall that let the fluid sink further into it, or pushed it away, fails here."""
    g = {k: r.timeseries[r.timeseries.t >= 1.5]["gap_bottom"].mean() / 0.02
         for k, r in (("adami", hydro_adami), ("dbc", hydro_dbc))}
    print(f"hydrostatic bottom gap / dp: {g['dbc']:+.5f} (DBC), {g['adami']:+.5f} (Adami)")
    assert abs(g["dbc"]) <= 1.5 * 0.01649
    assert abs(g["adami"]) <= 1.5 * 0.00023


# ---------------------------------------------------------------- dam break gap (thesis 4.2)
@pytest.mark.acceptance
@pytest.mark.slow
def test_dambreak_dbc_gap_exceeds_adami_gap_by_half_dp(run):
    # measured: DBC +0.661 dp, Adami -0.113 dp, a difference of 0.77 dp (gate 0.5: 1 / 1.5 of it)
    dp = 0.00375
    kw = dict(dp=dp, t_end=0.3, output_dt=0.01)
    gaps = {}
    for wall, extra in (("dbc", {}), ("adami", {"collision_a": 0.8, "collision_b": 0.2})):
        r = require_ok(run("dambreak", wall=wall, **kw, **extra))
        ts = r.timeseries
        gaps[wall] = float(ts[ts.t >= 0.05]["gap_bottom"].mean()) / dp
    print(f"dam break bottom gap / dp: DBC {gaps['dbc']:+.3f}, Adami {gaps['adami']:+.3f}")
    assert gaps["dbc"] - gaps["adami"] >= 0.5


# ---------------------------------------------------------------- Buchner 2002 P1
# The experiment's pre-impact rows are noise up to pstar 0.163: first impact = pstar > 0.25
IMPACT_LEVEL = 0.25
# Buchner gates: 1.5x the errors measured at this commit (x86-64-v3 build), where that is tighter
# than the acceptance's target; for MPS the measured error plus its run-to-run spread where that
# is larger (over three PPE tolerances the run-up read 0.886 / 0.912 / 0.918 of its balance at
# dp 0.02 and 0.980 / 0.976 / 0.991 at dp 0.01, with the dry walls in the gradient)
IMPACT_TIME_TOL = 0.035        # SPH-Adami dp 0.02: first impact tstar 2.569 vs 2.511, +2.3 %
P1_02H_TOL = 0.148             # SPH-Adami dp 0.02: mean pstar at 0.2 H 0.492 vs 0.546, -9.9 %
P1_016_GATE = 0.65             # SPH-Adami dp 0.02: at 0.16 m 0.308 vs 0.546, -43.6 % (target 20 %: xfail)
LOAD_TOL = {"sph-adami": 0.044, "sph-dbc": 0.05,      # measured 1.029, 1.033 of the balance at dp 0.02
            "mps": 0.032, "mps-coarse": 0.12}          # measured 0.984 (dp 0.01) + 0.015, 0.921 (dp 0.02) + 0.032
RITTER_TOL = {"velocity": 0.15, "depth": 0.13}  # SPH-Adami dp 0.02: u -12.6 %, depth +8.8 % of Ritter's
MPS_ENERGY_LOSS_GATE = 0.21    # MPS dp 0.01: 14.2 % lost before impact (target 5 %: xfail)
MPS_SPH_LOAD_GATE = 0.235      # MPS / SPH-Adami wall load at dp 0.01: 0.843 (target 10 %: xfail)


@pytest.fixture(scope="module")
def buchner_p1(tmp_path_factory):
    """Buchner P1 at dp = 0.02 (Adami + collision 0.8/0.2, delta-SPH 0.1, alpha 0.05) in
    (tstar, pstar) and the experiment's first impact time and mean pstar over [3, 5]."""
    H = BUCHNER_H
    ref = load_reference("dambreak_pressure_buchner_2002_p1").data
    t_exp = first_crossing(ref["tstar"].to_numpy(), ref["pstar"].to_numpy(), IMPACT_LEVEL)
    r = run_buchner_sph(tmp_path_factory.mktemp("bu"), 0.02, "adami")
    ts = r.timeseries
    tstar = ts["t"].to_numpy() * np.sqrt(G / H)
    pstar = ts["P1"].to_numpy() / (RHO * G * H)
    t_sim = first_crossing(tstar, pstar, IMPACT_LEVEL)
    window = (ref["tstar"] >= 3.0) & (ref["tstar"] <= 5.0)
    mean_exp = float(ref["pstar"][window].mean())  # 11 samples of a smooth plateau
    # The simulated signal carries acoustic noise (standard deviation 0.13-0.46 pstar over [3, 5]
    # at dp = 0.02), so its mean is taken over every output row in the window (~250 rows at
    # output_dt = 0.002 s), not at the experiment's 11 sample times: measured, those 11 samples
    # gave 0.167 where the time mean is 0.293 (same run).
    sim_window = (tstar >= 3.0) & (tstar <= 5.0)
    mean_sim = float(pstar[sim_window].mean())
    mean_sim_at_exp = float(np.interp(ref["tstar"][window], tstar, pstar).mean())
    pstar_02h = ts["P1_02H"].to_numpy() / (RHO * G * H)
    mean_sim_02h = float(pstar_02h[sim_window].mean())
    print(f"Buchner P1 dp=0.02: impact tstar {t_sim:.3f} vs {t_exp:.3f}; mean pstar [3,5] "
          f"{mean_sim:.3f} at 0.16 m (time mean; {mean_sim_at_exp:.3f} at the experiment's samples), "
          f"{mean_sim_02h:.3f} at 0.2 H = 0.12 m, vs {mean_exp:.3f}")
    return {"t_sim": t_sim, "t_exp": t_exp, "mean_sim": mean_sim, "mean_exp": mean_exp,
            "mean_sim_02h": mean_sim_02h, "run": r}


@pytest.mark.acceptance
@pytest.mark.slow
def test_buchner_p1_first_impact_time_within_3p5pct(buchner_p1):
    assert abs(buchner_p1["t_sim"] / buchner_p1["t_exp"] - 1.0) < IMPACT_TIME_TOL


@pytest.mark.acceptance
@pytest.mark.slow
@pytest.mark.xfail(strict=True, raises=AssertionError, reason="measured, no code error: time-mean P1 at y = 0.16 m over tstar "
                   "[3, 5] is 0.308 (dp 0.02) and 0.314 (dp 0.01) vs 0.546, and for every variant tried "
                   "(alpha 0.01-0.2, delta 0/0.1, c0 50/100, Wendland/cubic, h = 1.41/2 dp, Verlet/PC, "
                   "collision on/off). The load is right: the force sensor on the wall plus the collision "
                   "model's share (816 + 90 N/m at dp 0.02, 785 + 39 at dp 0.01, 875 + 8 at dp 0.005) is "
                   "1.03, 0.93 and 0.995 of the control-volume balance (flux - dM/dt = 881, 890, 886 N/m), "
                   "the inflow at x = 3 m is within "
                   "13 % of Ritter's velocity and 9 % of his depth, and the scheme loses 4 % (dp 0.02) and "
                   "1 % (dp 0.01) of the released energy before the front meets the wall; a 2D flow with "
                   "that load has it low on the wall (profile in the report: 0.49 at 0.12 m, 0.31 at "
                   "0.16 m). Codes carrying this curve compare it at 0.2 H (test below)")
def test_buchner_p1_mean_pressure_tstar_3_to_5_within_20pct(buchner_p1):
    assert abs(buchner_p1["mean_sim"] / buchner_p1["mean_exp"] - 1.0) < 0.20


@pytest.mark.acceptance
@pytest.mark.slow
def test_buchner_p1_mean_pressure_tstar_3_to_5_within_65pct_at_0p16m(buchner_p1):
    """The xfail above's companion at 1.5x the measured error."""
    assert abs(buchner_p1["mean_sim"] / buchner_p1["mean_exp"] - 1.0) < P1_016_GATE


@pytest.mark.acceptance
@pytest.mark.slow
def test_buchner_p1_at_0p2H_mean_pressure_tstar_3_to_5_within_14p8pct(buchner_p1):
    # P1 read at 0.2 H = 0.12 m, the height at which PySPH (whose digitised curve this is) and
    # Proteus compare the experiment; Adami et al. 2012 likewise shift the probe (after Greco)
    assert abs(buchner_p1["mean_sim_02h"] / buchner_p1["mean_exp"] - 1.0) < P1_02H_TOL


# ---------------------------------------------------------------- the run-up's wall load
# Over tstar in [3, 5] the wall load per unit width must equal the horizontal momentum balance of
# the control volume between x = 3 m and the wall (flux - dM/dt; pcbench.analysis.momentum). The
# load is the force sensor's for SPH (the fluid's pair forces on every layer of the downstream
# wall) and the pressure integral's for MPS, each plus the collision model's impulse rate into
# that wall.

def _runup(run):
    v = run.manifest["parameters"]
    T = np.sqrt(v["column_height"] / v["g"])
    return runup_summary(run.timeseries, v, 3.0 * T, 5.0 * T)


@pytest.fixture(scope="module")
def buchner_mps(tmp_path_factory):
    """MPS (defaults) on Buchner at dp = 0.01 to tstar 5.2 (2 threads, about a minute): the MPS
    wall-load checks run at the finest resolution the suite affords; dp 0.005 is the workflow's."""
    return run_buchner_mps(tmp_path_factory.mktemp("bu-mps"), 0.01, threads=2)


@pytest.fixture(scope="module")
def buchner_mps_coarse(tmp_path_factory):
    """MPS (defaults) on Buchner at dp = 0.02 to tstar 5.2 (about 10 s on 2 threads). Its wall
    pressure is the noisiest of the resolutions (the wall-load integral's standard deviation over
    the window is 0.71 of its mean), so it shows any bias of the time mean: with the pressure stored
    clipped at 0, as the velocity correction uses it, the same run read 1.14 of its balance. It
    steps at dt_max: with the time step's round-off half steps it read 0.944; with them fixed, 0.847
    with the thesis' dummies and surface, 0.918 with the hydrostatic ghosts and surface
    extrapolation, and 0.921 with the dry wall particles also left out of the gradient (the
    defaults)."""
    return run_buchner_mps(tmp_path_factory.mktemp("bu-mps-coarse"), 0.02, threads=2)


@pytest.fixture(scope="module")
def buchner_adami_fine(tmp_path_factory):
    """SPH-Adami as buchner_p1, at the MPS fixture's dp = 0.01 (2 threads). Without the removal
    of rarefied particles this run stopped, on some machines (the rounding of their -march=native
    build), in the thin run-up jet along the wall: density -0.505 at (3.20, 0.20) at t = 0.82 s;
    widening the check to 0.7 / 0.95 only moved the stop to 1.01 / 1.05 s. Removed instead:
    7 particles (0.1 % of the fluid), load / balance 1.011."""
    return run_buchner_sph(tmp_path_factory.mktemp("bu-fine"), 0.01, "adami")


def _print_runup(name, m):
    print(f"\n{name}: wall load {m['wall_load']:.0f} N/m (first-layer pressure {m['wall_force_pressure']:.0f}, "
          f"force sensor {m['wall_force_sensor']:.0f}, collision "
          f"{m['wall_force_collision']:.0f}) vs balance {m['balance']:.0f} (ratio {m['ratio_load']:.3f}); inflow "
          f"u {m['velocity']:.2f} vs Ritter {m['velocity_ritter']:.2f} m/s, depth {m['depth']:.3f} vs "
          f"{m['depth_ritter']:.3f} m; run-up {m['runup']:.2f} m; energy lost before impact "
          f"{100 * m['energy_loss']:.1f} %")


@pytest.mark.acceptance
@pytest.mark.slow
def test_buchner_sph_adami_wall_load_matches_control_volume_balance_within_4p4pct(buchner_p1):
    m = _runup(buchner_p1["run"])
    _print_runup("SPH-Adami dp 0.02", m)
    assert abs(m["ratio_load"] - 1.0) < LOAD_TOL["sph-adami"]


@pytest.fixture(scope="module")
def buchner_dbc(tmp_path_factory):
    """SPH-DBC on Buchner at dp = 0.02 to tstar 5.2, otherwise as buchner_p1."""
    return run_buchner_sph(tmp_path_factory.mktemp("bu-dbc"), 0.02, "dbc")


@pytest.mark.acceptance
@pytest.mark.slow
def test_buchner_sph_dbc_force_sensor_matches_control_volume_balance_within_5pct(buchner_dbc):
    # the DBC wall particles' own pressure is no load (13.5 x the balance at dp 0.02); the pair
    # forces on them are
    m = _runup(buchner_dbc)
    _print_runup("SPH-DBC dp 0.02", m)
    assert abs(m["ratio_load"] - 1.0) < LOAD_TOL["sph-dbc"]


@pytest.mark.acceptance
@pytest.mark.slow
def test_buchner_mps_wall_load_matches_control_volume_balance_within_3p2pct(buchner_mps):
    m = _runup(buchner_mps)
    _print_runup("MPS dp 0.01", m)
    assert abs(m["ratio_load"] - 1.0) < LOAD_TOL["mps"]


# The dp 0.02 run-up is five particles deep and chaotic to round-off: the same run (dry walls still in
# the gradient) with the pressure solve's tolerance at 2e-8 / 5e-9 / 1e-8 read 0.886 / 0.912 / 0.918 of its
# balance. Its gate is the measured 0.921's error plus that spread, 12 %: the thesis' dummies outside
# the PPE and P = 0 at surface centres read 0.847 here.
@pytest.mark.acceptance
@pytest.mark.slow
def test_buchner_mps_wall_load_matches_control_volume_balance_within_12pct_at_coarse_dp_0p02(buchner_mps_coarse):
    m = _runup(buchner_mps_coarse)
    _print_runup("MPS dp 0.02", m)
    assert abs(m["ratio_load"] - 1.0) < LOAD_TOL["mps-coarse"]


@pytest.mark.acceptance
@pytest.mark.slow
def test_buchner_sph_adami_inflow_velocity_within_15pct_and_depth_within_13pct_of_ritter(buchner_p1):
    # Ritter's ideal dam break has no floor friction: the measured inflow may fall a little short
    m = _runup(buchner_p1["run"])
    assert abs(m["velocity"] / m["velocity_ritter"] - 1.0) < RITTER_TOL["velocity"]
    assert abs(m["depth"] / m["depth_ritter"] - 1.0) < RITTER_TOL["depth"]


@pytest.mark.acceptance
@pytest.mark.slow
def test_buchner_sph_adami_loses_under_5pct_of_the_released_energy_before_impact(buchner_p1):
    assert _runup(buchner_p1["run"])["energy_loss"] < 0.05


@pytest.mark.acceptance
@pytest.mark.slow
@pytest.mark.xfail(strict=True, raises=AssertionError, reason="measured at dp 0.01: MPS loses 14.2 % of the released potential "
                   "energy before the front meets the wall (SPH-Adami 1.6 %; at dp 0.02 MPS 21.5 %, SPH 3.7 %; "
                   "13.2 and 19.1 % with the dry wall particles in the gradient). "
                   "Before the corrected gradient and the pressure clip it lost 19 % (dp 0.01) and 27 % (dp 0.02). "
                   "The fluid-fluid collision model (a 0.97, b 0.2) is the remaining sink: by t = 0.2 s most "
                   "nearest-neighbour distances are below 0.97 dp in both methods, so it fires on most particles. "
                   "A collision range of 0.8 dp cuts the loss at dp 0.02 to 4 % by t = 0.2 s (default 13 %; 2 % "
                   "with particle shifting added) but makes the flume's free surface noisy (zero-crossing "
                   "period 1.12 s for the piston's 1.5 s), and without fluid-fluid collisions particles are "
                   "shot out of the tank (t = 0.42 s)")
def test_buchner_mps_loses_under_5pct_of_the_released_energy_before_impact(buchner_mps):
    assert _runup(buchner_mps)["energy_loss"] < 0.05


def _loss_split(run):
    """Shares of the potential energy released until the front meets the wall: lost in all (as
    runup_summary reads it from kinetic and potential energy), taken by the collision model, lost by
    the scheme (the core's energy budget)."""
    s = _runup(run)
    ts = run.timeseries
    row = ts.iloc[int(np.argmin(np.abs(ts["t"] - s["t_arrival"])))]
    released = ts["potential_energy"].iloc[0] - row["potential_energy"]
    return {"loss": s["energy_loss"], "collision": -row["energy_collision"] / released,
            "scheme": row["energy_scheme_loss"] / released, "removed": -row["energy_parts_out"] / released}


@pytest.mark.acceptance
def test_buchner_energy_budget_finds_the_collision_model_mps_first_sink_and_a_minor_one_in_sph(buchner_p1,
                                                                                               buchner_mps_coarse):
    """dp 0.02, until the front meets the wall. Measured: MPS loses 21.5 % of the released energy,
    16.2 % to the collision model between fluid particles (eq 35) and 5.3 % in the scheme;
    SPH-Adami (collision 0.8 / 0.2 at the walls) 3.7 %: 0.3 % collision, 3.4 % scheme. Gates: the
    budget's parts add up to the loss read from the fluid's energy (1e-6); the collision model takes
    over half of MPS's loss and under 1 % of the released energy in SPH."""
    split = {"MPS": _loss_split(buchner_mps_coarse), "SPH-Adami": _loss_split(buchner_p1["run"])}
    for name, sp in split.items():
        print(f"\n{name} dp 0.02: lost {sp['loss']:.2%} before impact: collision model {sp['collision']:.2%}, "
              f"scheme {sp['scheme']:.2%}, removed particles {sp['removed']:.2%}")
        assert sp["collision"] + sp["scheme"] + sp["removed"] == pytest.approx(sp["loss"], abs=1e-6)
    assert split["MPS"]["collision"] > 0.5 * split["MPS"]["loss"]
    assert 0.0 <= split["SPH-Adami"]["collision"] < 0.01


@pytest.mark.acceptance
@pytest.mark.slow
def test_buchner_mps_loses_under_21pct_of_the_released_energy_before_impact(buchner_mps):
    """The xfail above's companion at 1.5x the measured 14.2 %."""
    loss = _runup(buchner_mps)["energy_loss"]
    print(f"MPS dp 0.01: energy lost before impact {loss:.2%}")
    assert loss < MPS_ENERGY_LOSS_GATE


@pytest.mark.acceptance
@pytest.mark.slow
# not strict: the splash that loads the wall is chaotic, and the same commit reads 0.843 on one build
# machine and 0.915 (MPS 754 / SPH-Adami 824 N/m) on another (an AMD EPYC host), bit-identical run
# to run and across thread counts on each
@pytest.mark.xfail(strict=False, raises=AssertionError, reason="measured at dp 0.01 (2 threads): MPS 754 N/m against "
                   "SPH-Adami 894 N/m, 0.843 (767 with the dry wall particles in the gradient, 724 with the "
                   "thesis' dummies outside the PPE and P = 0 at surface centres). Each balances its own "
                   "momentum (MPS 0.984, SPH 1.011); the balances differ because MPS arrives slower (2.17 "
                   "against 2.58 m/s) after losing 14.2 % of the released energy (SPH 1.6 %). At dp 0.005 "
                   "(the workflow's) MPS reads 1008 N/m, 1.14 of SPH-Adami's 882 and 1.20 of its own balance "
                   "(relaxation 0.005 1.22, no clip 1.22, a gradient without P_min 1.30; beta1 0.95: 694 N/m, "
                   "0.90 of its balance and 0.79 of SPH, and 0.87 / 0.90 of its balance at dp 0.02 / 0.01)")
def test_buchner_mps_wall_load_within_10pct_of_sph_adami(buchner_adami_fine, buchner_mps):
    sph, mps = _runup(buchner_adami_fine), _runup(buchner_mps)
    _print_runup("SPH-Adami dp 0.01", sph)
    print(f"\nMPS / SPH-Adami wall load dp 0.01: {mps['wall_load'] / sph['wall_load']:.3f}")
    assert abs(mps["wall_load"] / sph["wall_load"] - 1.0) < 0.10


@pytest.mark.acceptance
@pytest.mark.slow
def test_buchner_mps_wall_load_within_23p5pct_of_sph_adami(buchner_adami_fine, buchner_mps):
    """The xfail above's companion at 1.5x the measured 0.843."""
    ratio = _runup(buchner_mps)["wall_load"] / _runup(buchner_adami_fine)["wall_load"]
    print(f"MPS / SPH-Adami wall load dp 0.01: {ratio:.3f}")
    assert abs(ratio - 1.0) < MPS_SPH_LOAD_GATE


# ---------------------------------------------------------------- MPS reads its wall pressure
@pytest.mark.acceptance
@pytest.mark.slow
def test_hydrostatic_mps_bottom_wall_pressure_within_1p9pct(run):
    # MPS pressure is noisy per sample (~20 % of rho g h): averaged over the second of 2 s, after
    # the start-up oscillation. Measured: -1.25 % with the defaults (hydrostatic dummy ghosts,
    # surface extrapolation, dry walls out of the gradient), gate 1.5x that; -1.67 % with the dry
    # walls in the gradient; -2.00 % with that and dummies outside the PPE and P = 0 at surface
    # centres (the thesis' wall and surface); +2.7 % before the time-step round-off fix, whose half
    # steps stiffened the number-density term.
    r = require_ok(run("hydrostatic", "mps", dp=0.01, t_end=2.0, output_dt=0.005, threads=2))
    ts = r.timeseries
    late = ts[ts.t >= 1.0]
    err = float(late["P_bottom"].mean() / (RHO * G * 0.5) - 1.0)
    print(f"hydrostatic MPS dp=0.01: wall probe error {err:+.4f}")
    assert abs(err) < 0.019
    assert int(ts["crossed_walls"].max()) == 0


def test_fixed_flume_walls_and_sponge_rods_never_pull_while_the_piston_keeps_its_tension(tmp_path):
    """A tensionless wall group (the flume's bed and end wall, the sponge's rods) clips the Adami
    pressure (eq 59) at 0; the piston keeps it as written. A flume at rest (a 1 mm stroke ramped
    over 2 s), the rods and the walls reaching 1.5 depth: the dry wall particles just above the
    water line extrapolate -rho g times their height above it."""
    from pcbench.runner import resolve

    flume = dict(depth=0.3, dp=0.03, flume_length=1.2, end="sponge", sponge_length=0.9, stroke=0.001,
                 probes="G:0.6,0.3@eta")
    case, _, v = resolve("wavemaker", "sph", **flume)
    extra = case.build(v).extra
    x_abs, x_end = extra["x_absorber"], extra["x_end"]
    r = pcbench.run("wavemaker", out=tmp_path / "sponge", t_end=0.02, output_dt=0.01, snapshot_dt=0.02,
                    vtk=False, threads=1, **flume)
    assert r.ok, r.manifest["message"]
    s = np.load(sorted((r.out / "snapshots").glob("*.npz"))[-1])
    wall = s["kind"] == 1
    dry = wall & (s["y"] > 0.3) & (s["y"] < 0.3 + 4 * 0.03)      # within the support 2h = 4 dp of the surface
    parts = {"sponge rods": dry & (s["x"] > x_abs) & (s["x"] < x_end), "end wall": dry & (s["x"] > x_end),
             "piston": dry & (s["x"] < 0.0)}
    low = {k: float(s["p"][m].min()) for k, m in parts.items() if m.any()}
    print("dry wall particles, min P [Pa]:", low)
    assert set(low) == set(parts)
    assert low["sponge rods"] >= 0.0 and low["end wall"] >= 0.0
    assert low["piston"] < -0.5 * 1000 * 9.81 * 0.03   # tension kept: below -rho g dp / 2


@pytest.mark.parametrize("model, b, normal_after", [("equal_mass", 1.0, 0.0), ("equal_mass", 0.2, 0.4),
                                                     ("rigid", 1.0, -1.0), ("rigid", 0.5, -0.5)])
def test_wall_collision_keeps_the_normal_velocity_the_impulse_law_gives(model, b, normal_after):
    """One fluid particle moving at 1 m/s straight onto a fixed wall particle 0.5 dp away (g = 0,
    density rho0 and no artificial viscosity: no pair force in the first step): after one step the
    collision model leaves the normal velocity at (1 - (1 + b)/2) v_n for eq 35 between equal
    masses (b = 1 stops it) and at -b v_n against a rigid wall (b = 1 reflects it)."""
    from pcbench import _core
    from pcbench.cases.base import Geometry
    from pcbench.methods import sph
    from pcbench.runner import resolve

    _, _, v = resolve("dambreak", "sph", g=0.0, dp=0.01, c0=20.0, alpha=0.0, collision_a=0.97,
                      collision_b=b, collision_wall=model)
    x = np.array([0.0, 0.0]); y = np.array([0.005, 0.0])        # fluid above the wall particle
    wall = _core.WallGroup(); wall.name = "floor"
    geom = Geometry(x=x, y=y, kind=np.array([0, 1], np.uint8), group=np.array([-1, 0], np.int32),
                    wall_groups=[wall], domain=(-0.1, 0.1, -0.1, 0.1), surface_y=y.copy())
    solver = sph.build_solver(v, geom)
    vx0, vy0 = 0.0, -1.0                                         # towards the wall
    solver.set_particles(x, y, np.array([vx0, 0.0]), np.array([vy0, 0.0]), np.full(2, 1000.0),
                         np.full(2, 0.1), geom.kind, geom.group)
    assert solver.advance(1e9, 1).status.ok
    s = solver.state()
    i = int(np.flatnonzero(s["kind"] == 0)[0])
    print(f"{model} b {b}: normal velocity after / before {s['vy'][i] / vy0:.9f}")
    assert s["vy"][i] / vy0 == pytest.approx(normal_after, abs=1e-9)
    assert s["vx"][i] == 0.0
