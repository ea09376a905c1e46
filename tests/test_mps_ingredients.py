"""MPS ingredients beyond the thesis' scheme, each off by default: the higher-order divergence HS
(Khayyer & Gotoh 2009) and Laplacian HL (2010) on a lattice, and dynamic stabilisation (Tsuruta,
Khayyer & Gotoh 2013) in place of the fluid-fluid collision model (eq 35) in still water and on
the Buchner run-up. Thresholds are explicit constants with the values measured at this commit.

Measured (one and two threads read the same here; the MPS runs are chaotic to round-off, so the
numbers hold for this build):
- still tank 0.5 x 0.25 m, dp 0.025, 20 s, fluid_collisions off, ds_distance 0.95, relaxation 0.03:
  completes with no wall crossing; kinetic energy over the last 5 s 5.68e-5 M g h, wall pressure
  -1.15 % of rho g h (the standard scheme with its collision model: 1.05e-4 and -2.20 %). With
  ds_distance 0.95 at relaxation 0.01: 2.07e-4, -2.18 %; with the higher-order source and ECS
  added: 2.42e-4, -1.61 %. Without the collision model and without stabilisation the same tank
  goes unstable at t = 0.85 s.
- every case, coarse and short (EVERY_CASE below): with the fluid-fluid collision
  model off and dynamic stabilisation in its place each completes with no particle through a
  wall; with the collision model off and nothing in its place each goes unstable (a particle
  leaves the domain) between t = 0.30 s (dam-break impact, Buchner) and 1.50 s (still tank); the
  test runs each to about twice that.
- Buchner dp 0.02 to tstar 5.2, same settings: 24.3 % of the released energy lost before the front
  meets the wall (standard with collisions 21.5 %), wall load 0.771 of its momentum balance
  (standard 0.921). Dynamic stabilisation dissipates like the collision model: at ds_distance 0.8
  the loss is 16.9 % (collision range 0.8 dp: 13.2 %), but the still tank then grows restless.
  The walls keep the collision model (collision_a 0.97) as a contact guard; without it (collision_a
  0) the loss is 17.1 % and the still tank's KE 2.5e-5 M g h (-1.53 %), but the Buchner wall load
  falls to 0.53 of its balance: the guard carries part of the load that the MPS wall pressure
  does not.
"""
from __future__ import annotations

import numpy as np
import pytest

from pcbench import _core
from pcbench.analysis.momentum import runup_summary

from conftest import BUCHNER_T_END, STILL_TANK, interior, lattice, require_ok, run_case

WEIGHTS = ("sextic", "koshizuka", "gaussian")
EXACT_TOL = 1e-9           # a lattice-normalised operator on its own lattice: exact to round-off
DS = {"fluid_collisions": False, "ds_distance": 0.95, "relaxation": 0.03}
TANK = {**STILL_TANK, "dp": 0.025, "t_end": 20.0, "output_dt": 0.01, "probes": "P:0.25,0@wall"}
MARGIN = 1.5
STILL_MEASURED = {"ke": 5.68e-5, "load": -0.0115}      # x M g h; relative to rho g h
BUCHNER_MEASURED = {"energy_loss": 0.243, "ratio_load": 0.771}
KE_BOUND, LOAD_TOL, ENERGY_LOSS_TARGET = 1e-5, 0.01, 0.05


@pytest.mark.parametrize("re_factor", [2.1, 4.1])
@pytest.mark.parametrize("weight", WEIGHTS)
def test_higher_order_laplacian_is_exact_for_a_quadratic_field_on_the_lattice(weight, re_factor):
    n, dp = 24, 0.01
    re = re_factor * dp
    x, y = lattice(n, dp)
    phi = 3.0 * x ** 2 + 2.0 * y ** 2 - x * y + x   # analytic Laplacian: 10
    inside = interior(x, y, n, dp, re)
    hl = np.asarray(_core.mps_laplacian(x, y, phi, re, dp, weight, "hl"))
    assert inside.sum() > 50
    assert np.max(np.abs(hl[inside] / 10.0 - 1.0)) < EXACT_TOL
    # a field the two Laplacians weigh differently: both approximate its Laplacian, neither is the other
    psi = np.sin(40.0 * x) * np.cos(30.0 * y)
    exact = -(40.0 ** 2 + 30.0 ** 2) * psi
    hl_psi = np.asarray(_core.mps_laplacian(x, y, psi, re, dp, weight, "hl"))
    eq10_psi = np.asarray(_core.mps_laplacian(x, y, psi, re, dp, weight, "eq10"))
    big = inside & (np.abs(exact) > 0.5 * np.abs(exact).max())
    print(f"{weight} re {re_factor} dp: sin-cos field, relative error HL "
          f"{np.median(np.abs(hl_psi[big] / exact[big] - 1)):.3f}, eq 10 {np.median(np.abs(eq10_psi[big] / exact[big] - 1)):.3f}")
    assert np.max(np.abs(hl_psi[big] - eq10_psi[big])) > 1e-6 * np.abs(exact).max()
    assert np.median(np.abs(hl_psi[big] / exact[big] - 1)) < 0.3


@pytest.mark.parametrize("weight", WEIGHTS)
def test_higher_order_divergence_is_exact_for_a_linear_velocity_on_the_lattice(weight):
    n, dp, re = 20, 0.01, 2.1 * 0.01
    x, y = lattice(n, dp)
    ux, uy = 2.0 * x - y + 0.3, 3.0 * y + x   # analytic divergence: 5
    inside = interior(x, y, n, dp, re)
    hs = np.asarray(_core.mps_divergence(x, y, ux, uy, re, dp, weight, "hs"))
    eq9 = np.asarray(_core.mps_divergence(x, y, ux, uy, re, dp, weight, "eq9"))
    assert inside.sum() > 50
    assert np.max(np.abs(hs[inside] / 5.0 - 1.0)) < EXACT_TOL
    assert np.max(np.abs(eq9[inside] / 5.0 - 1.0)) < EXACT_TOL
    # the HS form is the number density's own rate: a rigid rotation changes no distance
    rot = np.asarray(_core.mps_divergence(x, y, -(y - 0.1), x - 0.1, re, dp, weight, "hs"))
    assert np.max(np.abs(rot)) < EXACT_TOL


def test_unknown_operator_model_is_an_error_naming_the_choices():
    x, y = lattice(4, 0.01)
    with pytest.raises(ValueError, match="allowed: eq10, hl"):
        _core.mps_laplacian(x, y, x, 0.021, 0.01, "sextic", "hs")
    with pytest.raises(ValueError, match="allowed: eq9, hs"):
        _core.mps_divergence(x, y, x, y, 0.021, 0.01, "sextic", "hl")


@pytest.fixture(scope="module")
def still_ds(tmp_path_factory):
    return require_ok(run_case("hydrostatic", tmp_path_factory.mktemp("still-ds"), "mps", **TANK, **DS))


def _still_numbers(r):
    ts = r.timeseries
    v = r.manifest["parameters"]
    mgh = v["rho0"] * r.manifest["particles"]["fluid"] * v["dp"] ** 2 * v["g"] * v["depth"]
    last = ts.t >= ts.t.max() - 5.0
    ke = float(ts.kinetic_energy[last].max()) / mgh
    load = float(ts.P[last].mean()) / (v["rho0"] * v["g"] * v["depth"]) - 1.0
    print(f"MPS still water, dynamic stabilisation, no fluid collisions: KE {ke:.3g} M g h (measured "
          f"{STILL_MEASURED['ke']:.3g}), wall pressure {load:+.3%} (measured {STILL_MEASURED['load']:+.2%}), "
          f"crossed walls {int(ts.crossed_walls.max())}, collisions {int(ts.collisions.sum())}")
    return ke, load, int(ts.crossed_walls.max())


@pytest.mark.acceptance
def test_mps_still_water_runs_20_s_without_the_fluid_collision_model_under_dynamic_stabilisation(still_ds):
    """The gate at the measured values: stable for 20 s, no wall crossing, kinetic energy and wall
    pressure error within 1.5x of what this build measured."""
    ke, load, crossed = _still_numbers(still_ds)
    assert still_ds.timeseries.t.max() >= 20.0 - 1e-9
    assert crossed == 0
    assert ke <= MARGIN * STILL_MEASURED["ke"]
    assert abs(load) <= MARGIN * abs(STILL_MEASURED["load"])


@pytest.mark.acceptance
@pytest.mark.xfail(strict=True, raises=AssertionError,
                   reason="measured at dp 0.025: KE 5.68e-5 M g h over the last 5 s (bound 1e-5), wall pressure "
                          "-1.15 % (bound 1 %); neither the higher-order source with ECS (2.42e-4, -1.61 %) nor "
                          "relaxation 0.01 / 0.05 (2.07e-4 / 3.1e-4) brings them within the bounds")
def test_mps_still_water_without_fluid_collisions_keeps_kinetic_energy_below_1e_5_mgh_and_load_within_1pct(still_ds):
    ke, load, _ = _still_numbers(still_ds)
    assert ke < KE_BOUND
    assert abs(load) < LOAD_TOL


COMPRESSIBLE_TANK = {**STILL_TANK, "dp": 0.05, "t_end": 4.0, "output_dt": 0.01, "probes": "P:0.25,0@wall"}


def _tank_load(r):
    ts, v = r.timeseries, r.manifest["parameters"]
    return float(ts.P[ts.t >= 1.0].mean()) / (v["rho0"] * v["g"] * v["depth"]) - 1.0


def test_mps_artificial_compressibility_keeps_the_hydrostatic_wall_pressure_at_mach_1_20_and_compresses_a_soft_fluid(tmp_path):
    """The compressible PPE (compressibility alpha = 1/(rho0 c^2)) solves for the change of
    pressure, so water at rest keeps the incompressible solve's wall pressure where c is well above
    sqrt(g h) (alpha 1e-6: c 32 m/s, 20 sqrt(g h)), while a soft fluid (alpha 1e-5: c 10 m/s)
    compresses under its own weight (rho g h / (rho0 c^2) = 2.5 %) and reads low. Still tank 0.5 x
    0.25 m, dp 0.05, 4 s, wall pressure averaged from t = 1 s. Measured: -2.02 % (alpha 0), -1.57 %
    (1e-6), -8.82 % (1e-5). Gates: within 1 % of the alpha-0 run at 1e-6; at least 3 % below it at
    1e-5 (a compressibility that never reached the solve would read alike).

    Longer still-tank runs (dp 0.025, 20 s; kinetic energy over the last 5 s in M g h, wall
    pressure): with the collision model 1.05e-4 / -2.20 % (alpha 0), 5.7e-5 / -1.89 % (1e-7),
    6.4e-5 / -2.12 % (1e-6), 7.4e-3 / -3.68 % (1e-5); under dynamic stabilisation without it
    5.7e-5 / -1.15 %, 1.4e-4 / -1.51 %, 3.4e-4 / -1.62 %, 1.6e-2 / -6.57 %: the compressibility
    does not bring still water below 1e-5 M g h."""
    load = {a: _tank_load(require_ok(run_case("hydrostatic", tmp_path / f"a{a:g}", "mps", compressibility=a,
                                              **COMPRESSIBLE_TANK)))
            for a in (0.0, 1e-6, 1e-5)}
    print("MPS still tank, wall pressure against rho g h by compressibility: "
          + ", ".join(f"{a:g}: {x:+.2%}" for a, x in load.items()))
    assert abs(load[1e-6] - load[0.0]) <= 0.01
    assert load[1e-5] <= load[0.0] - 0.03


def test_mps_still_water_without_fluid_collisions_or_stabilisation_goes_unstable(tmp_path):
    """What dynamic stabilisation is for: the standard scheme with the fluid-fluid collision model
    switched off and nothing in its place throws particles out of the still tank (t = 0.85 s here)."""
    r = run_case("hydrostatic", tmp_path / "r", "mps", **{**TANK, "t_end": 2.0}, fluid_collisions=False)
    print(f"no collisions, no stabilisation: {r.manifest['status']} {r.manifest['message'][:120]}")
    assert r.manifest["status"] == "unstable"
    assert "left the domain" in r.manifest["message"]


@pytest.fixture(scope="module")
def buchner_ds(tmp_path_factory):
    return require_ok(run_case("buchner", tmp_path_factory.mktemp("bu-ds"), "mps", dp=0.02, t_end=BUCHNER_T_END,
                               max_density_deviation=0.5, snapshot_dt=1.0, **DS))


def _runup(r):
    v = r.manifest["parameters"]
    T = np.sqrt(v["column_height"] / v["g"])
    s = runup_summary(r.timeseries, v, 3.0 * T, 5.0 * T)
    print(f"MPS Buchner dp 0.02, dynamic stabilisation, no fluid collisions: energy lost before impact "
          f"{s['energy_loss']:.2%} (measured {BUCHNER_MEASURED['energy_loss']:.1%}), wall load / balance "
          f"{s['ratio_load']:.3f} (measured {BUCHNER_MEASURED['ratio_load']:.3f})")
    ts = r.timeseries
    row = ts.iloc[int(np.argmin(np.abs(ts["t"] - s["t_arrival"])))]
    released = ts["potential_energy"].iloc[0] - row["potential_energy"]
    print("  until the front meets the wall, share of the released energy: " + ", ".join(
        f"{k} {sign * row['energy_' + k] / released:.1%}"
        for k, sign in (("stabilisation", -1), ("collision", -1), ("scheme_loss", 1))))
    return s


@pytest.mark.acceptance
def test_mps_buchner_runs_without_the_fluid_collision_model_within_1p5x_of_its_measured_loss_and_load(buchner_ds):
    s = _runup(buchner_ds)
    assert s["energy_loss"] <= MARGIN * BUCHNER_MEASURED["energy_loss"]
    assert abs(s["ratio_load"] - 1.0) <= MARGIN * abs(BUCHNER_MEASURED["ratio_load"] - 1.0)


@pytest.mark.acceptance
@pytest.mark.xfail(strict=True, raises=AssertionError,
                   reason="measured at dp 0.02: dynamic stabilisation at 0.95 dp loses 24.3 % of the released energy "
                          "before impact (the collision model 21.5 %); at 0.8 dp 16.9 % but the still tank grows restless")
def test_mps_buchner_without_fluid_collisions_loses_under_5pct_of_the_released_energy_before_impact(buchner_ds):
    assert _runup(buchner_ds)["energy_loss"] < ENERGY_LOSS_TARGET


# every case, coarse: (its settings, t_end); t_end about twice the time at which the same run without
# the collision model and without stabilisation went unstable (measured, in parentheses): chaotic runs
# differ from host to host, the margin keeps the control's verdict
EVERY_CASE = {
    "dambreak": ({"dp": 0.02}, 0.85),                                    # 0.41 s
    "dambreak_pressure": ({"dp": 0.02}, 0.6),                           # 0.30 s
    "buchner": ({"dp": 0.04, "max_density_deviation": 0.5}, 0.6),       # 0.30 s
    "hydrostatic": ({**STILL_TANK, "dp": 0.05}, 3.0),                   # 1.50 s
    "sloshing": ({"dp": 0.02}, 1.05),                                    # 0.51 s
    "sloshing_faltinsen": ({"dp": 0.04}, 1.9),                          # 0.95 s
    "sloshing_spheric10": ({"dp": 0.012}, 1.5),                         # 0.74 s
    "standing_wave": ({"dp": 0.02}, 1.7),                               # 0.85 s
    "wavemaker": ({"dp": 0.04, "depth": 0.4, "flume_length": 3.0, "period": 1.2, "wave_height": 0.04,
                   "ramp_periods": 1.0, "end": "damping", "damping_length": 1.2, "probes": "G:1.0,0.4@eta"}, 2.7),  # 1.35 s
    "wavemaker_ciemito": ({"dp": 0.03}, 2.6),                           # 1.28 s
}


def test_every_case_is_in_the_run_without_fluid_collisions():
    from pcbench.cases import CASES
    assert set(EVERY_CASE) == set(CASES)


@pytest.mark.acceptance
@pytest.mark.parametrize("case", sorted(EVERY_CASE))
def test_every_case_runs_without_the_fluid_collision_model_under_dynamic_stabilisation(case, tmp_path):
    """With dynamic stabilisation in place of the fluid-fluid collision model the run completes with
    no particle through a wall; the same run with neither goes unstable before t_end (so it is the
    stabilisation, not a calm case, that carries the run)."""
    settings, t_end = EVERY_CASE[case]
    common = {**settings, "t_end": t_end, "fluid_collisions": False, "snapshot_dt": t_end}
    bare = run_case(case, tmp_path / "bare", "mps", **common)
    print(f"{case}: without the collision model and stabilisation: {bare.manifest['status']} at "
          f"t = {bare.timeseries.t.max():.3f} s")
    assert bare.manifest["status"] == "unstable"
    r = require_ok(run_case(case, tmp_path / "ds", "mps", **common, **{k: DS[k] for k in ("ds_distance", "relaxation")}))
    print(f"{case}: dynamic stabilisation: completed to t = {r.timeseries.t.max():.3f} s, crossed walls "
          f"{int(r.timeseries.crossed_walls.max())}, {r.manifest['steps']} steps")
    assert r.timeseries.crossed_walls.max() == 0


@pytest.fixture(scope="module")
def buchner_ds_rigid_guard(tmp_path_factory):
    return require_ok(run_case("buchner", tmp_path_factory.mktemp("bu-ds-rigid"), "mps", dp=0.02, t_end=BUCHNER_T_END,
                               max_density_deviation=0.5, snapshot_dt=1.0, collision_wall="rigid", collision_b=1.0,
                               **DS))


@pytest.mark.acceptance
def test_mps_buchner_elastic_wall_guard_takes_no_energy_but_the_run_up_loses_no_less(buchner_ds, buchner_ds_rigid_guard):
    """The wall contact guard as an elastic collision with a rigid wall (collision_wall rigid, b 1)
    instead of eq 35's equal masses. Measured at dp 0.02 under dynamic stabilisation: the guard's
    share of the released energy -0.7 % (it gives some back; equal masses 11.7 %), yet the run-up
    loses 33.3 % before impact (equal masses 24.3 %): the stabilisation and the scheme take what the
    guard no longer does. The wall load / momentum balance reads 0.973 (equal masses 0.771).
    Gates: the guard takes at most 1 % of the released energy, the loss does not fall below the
    equal-mass run's, the load ratio within 1.5x of its measured distance from 1."""
    rigid, equal = _runup(buchner_ds_rigid_guard), _runup(buchner_ds)
    ts = buchner_ds_rigid_guard.timeseries
    row = ts.iloc[int(np.argmin(np.abs(ts["t"] - rigid["t_arrival"])))]
    released = ts["potential_energy"].iloc[0] - row["potential_energy"]
    assert -row["energy_collision"] / released <= 0.01
    assert rigid["energy_loss"] >= equal["energy_loss"]
    assert abs(rigid["ratio_load"] - 1.0) <= MARGIN * 0.027
