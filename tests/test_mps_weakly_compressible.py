"""Weakly-compressible MPS (`scheme=weakly_compressible`: pressure=eos, no fluid-fluid collision
model): the preset's parameters, and the Buchner run-up's energy and wall load against the
semi-implicit scheme's (the still tank's 20 s are in test_still_water.py, model mps-wc).

Measured at this commit (dp 0.02, one thread, Buchner to tstar 5.2, jets rarefied below -0.5
removed up to 0.5 % of the fluid): the run-up loses 3.93 % of the released potential energy
before the front meets the wall (the wall contact guard 0.94 %, the scheme 3.34 %); the standard
scheme loses 21.5 % (the collision model 16.2 %), SPH-Adami 3.7 %. Its pair terms balance pair by
pair, so the wall load is read from the fluid's pair forces on the wall particles (as SPH's force
sensor): over tstar [3, 5] it reads 0.961 of the control volume's momentum balance."""
import numpy as np
import pytest

from conftest import BUCHNER_PARTS_OUT_MAX, BUCHNER_T_END, require_ok, run_case
from test_mps_ingredients import EVERY_CASE
from pcbench.analysis.momentum import runup_summary
from pcbench.runner import resolve

LOSS_BOUND = 0.05            # the bound on the run-up's loss before impact
LOSS_MEASURED = 0.0393
LOAD_RATIO_MEASURED = 0.961
LOAD_TOL = 0.10              # the issue's: within 10 % of the run's own momentum balance
SCHEME_LOSS_MEASURED = 0.0334
GUARD_MEASURED = 0.0094
MARGIN = 1.5


def test_weakly_compressible_preset_sets_eos_pressure_c0_from_the_scene_and_wall_layers_covering_re_n():
    _, _, v = resolve("hydrostatic", "mps", scheme="weakly_compressible", depth=0.25)
    assert v["pressure"] == "eos" and v["fluid_collisions"] is False
    assert v["eos_c0"] == pytest.approx(20.0 * np.sqrt(v["g"] * 0.25))  # Mach 1/20 of sqrt(g h)
    assert v["wall_layers"] >= int(np.ceil(v["re_n_factor"] + 0.5))
    _, _, given = resolve("hydrostatic", "mps", scheme="weakly_compressible", eos_c0=40.0, re_n_factor=2.1)
    assert given["eos_c0"] == 40.0 and given["re_n_factor"] == 2.1    # what the run sets is kept
    _, _, std = resolve("hydrostatic", "mps")
    assert std["pressure"] == "ppe" and std["fluid_collisions"] is True  # the standard scheme unchanged


@pytest.fixture(scope="module")
def buchner_wc(tmp_path_factory):
    # two threads: the scheme's rates are per particle, so a run reads the same on any thread count
    # (all but the energy budget's sums, which differ by round-off)
    return require_ok(run_case("buchner", tmp_path_factory.mktemp("bu-wc"), "mps", dp=0.02, t_end=BUCHNER_T_END, threads=2,
                               scheme="weakly_compressible", max_density_deviation=0.5,
                               parts_out_max=BUCHNER_PARTS_OUT_MAX, snapshot_dt=1.0))


def _runup_shares(r):
    ts, v = r.timeseries, r.manifest["parameters"]
    T = np.sqrt(v["column_height"] / v["g"])
    s = runup_summary(ts, v, 3.0 * T, 5.0 * T)
    row = ts.iloc[int(np.argmax(ts["front_x"].to_numpy() >= v["tank_length"] - 1e-9))]
    released = ts["potential_energy"].iloc[0] - row["potential_energy"]
    out = {"loss": s["energy_loss"], "guard": -row["energy_collision"] / released,
           "scheme": row["energy_scheme_loss"] / released, "load_ratio": s["ratio_load"]}
    print(f"\nweakly-compressible MPS, Buchner dp 0.02: lost {out['loss']:.2%} before impact (wall guard "
          f"{out['guard']:.2%}, scheme {out['scheme']:.2%}); wall load / momentum balance {out['load_ratio']:.3f}")
    return out


@pytest.mark.acceptance
def test_weakly_compressible_mps_buchner_loses_under_5pct_of_the_released_energy_before_impact(buchner_wc):
    assert _runup_shares(buchner_wc)["loss"] < LOSS_BOUND


@pytest.mark.acceptance
def test_weakly_compressible_mps_buchner_loss_within_1p5x_of_its_measured_and_no_fluid_collisions(buchner_wc):
    """The gate at the measured loss and its parts; the fluid-fluid collision model is off, so the
    wall guard is the only collision sink."""
    s = _runup_shares(buchner_wc)
    assert s["loss"] <= MARGIN * LOSS_MEASURED
    assert s["scheme"] <= MARGIN * SCHEME_LOSS_MEASURED
    assert s["guard"] <= MARGIN * GUARD_MEASURED


@pytest.mark.acceptance
def test_weakly_compressible_mps_buchner_wall_load_within_10pct_of_its_momentum_balance(buchner_wc):
    assert abs(_runup_shares(buchner_wc)["load_ratio"] - 1.0) <= LOAD_TOL


@pytest.mark.acceptance
def test_weakly_compressible_mps_buchner_wall_load_within_1p5x_of_its_measured_distance_from_the_balance(buchner_wc):
    assert abs(_runup_shares(buchner_wc)["load_ratio"] - 1.0) <= MARGIN * abs(LOAD_RATIO_MEASURED - 1.0)


@pytest.mark.acceptance
@pytest.mark.parametrize("case", sorted(EVERY_CASE))
def test_every_case_runs_under_the_weakly_compressible_scheme_without_a_wall_crossing(case, tmp_path):
    """The coarse runs of the dynamic-stabilisation test (whose bare twins, without the collision
    model, go unstable before t_end) complete under weakly-compressible MPS, which has no
    fluid-fluid collision model."""
    settings, t_end = EVERY_CASE[case]
    r = require_ok(run_case(case, tmp_path, "mps", **settings, t_end=t_end, scheme="weakly_compressible", threads=2))
    ts = r.timeseries
    print(f"{case}: completed to t = {ts.t.max():.3f} s, {r.manifest['steps']} steps, largest density error "
          f"{ts.max_density_error.max():.3g}, crossed walls {int(ts.crossed_walls.max())}")
    assert ts.crossed_walls.max() == 0
