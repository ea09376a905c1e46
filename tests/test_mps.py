"""MPS (thesis 2.2.2, 2.5.2, 2.7.2): operators on a lattice, a still tank, the dam break against
Martin & Moyce 1952, the pressure solve, and parameter errors. Thresholds are explicit constants."""
from __future__ import annotations

import numpy as np
import pytest

import pcbench
from pcbench import _core
from pcbench.analysis.front import front_error_summary

from conftest import STILL_TANK, interior, lattice, require_ok

WEIGHTS = ("sextic", "koshizuka", "gaussian")
OPERATOR_TOL = 0.02        # relative error of eq 8 / eq 10 on exact fields, interior particles
HYDROSTATIC_TOL = 0.05     # |p - rho g h| / rho g h after settling; measured 3.75 % (fluid), 4.27 % (wall)
FRONT_TOL = 0.15           # |Z_sim - Z_exp| / Z_exp, Martin & Moyce points with T in [1.5, 3]; measured 12.1 %
THREADS = 2                # the suite's thread count (conftest.run_case)


@pytest.mark.parametrize("weight", WEIGHTS)
def test_laplacian_of_quadratic_field_matches_analytic_value(weight):
    n, dp, re = 24, 0.01, 4.1 * 0.01
    x, y = lattice(n, dp)
    phi = 3.0 * x ** 2 + 2.0 * y ** 2 - x * y + x   # analytic Laplacian: 6 + 4 = 10
    lap = np.asarray(_core.mps_laplacian(x, y, phi, re, dp, weight))
    inside = interior(x, y, n, dp, re)
    assert inside.sum() > 50
    err = np.max(np.abs(lap[inside] / 10.0 - 1.0))
    assert err < OPERATOR_TOL, f"eq 10 Laplacian off by {err:.2%} ({weight})"


@pytest.mark.parametrize("weight", WEIGHTS)
def test_gradient_of_linear_field_matches_analytic_value(weight):
    n, dp, re = 20, 0.01, 2.1 * 0.01
    x, y = lattice(n, dp)
    phi = 3.0 * x - 2.0 * y + 1.0
    gx, gy = (np.asarray(a) for a in _core.mps_gradient(x, y, phi, re, dp, weight))
    inside = interior(x, y, n, dp, re)
    assert inside.sum() > 50
    assert np.max(np.abs(gx[inside] / 3.0 - 1.0)) < OPERATOR_TOL
    assert np.max(np.abs(gy[inside] / -2.0 - 1.0)) < OPERATOR_TOL


@pytest.mark.parametrize("weight", WEIGHTS)
def test_corrected_gradient_is_exact_for_a_linear_field_at_the_cut_edge_of_the_lattice(weight):
    # the top row of a lattice block has neighbours on one side only, like a free-surface particle:
    # eq 8 reads half the vertical gradient there; the corrective matrix restores it
    n, dp, re = 12, 0.01, 2.1 * 0.01
    x, y = lattice(n, dp)
    phi = 3.0 * x - 2.0 * y + 1.0
    top = (np.abs(y - y.max()) < 1e-9) & (x > x.min() + re) & (x < x.max() - re)
    raw = np.asarray(_core.mps_gradient(x, y, phi, re, dp, weight)[1])
    gx, gy = (np.asarray(a) for a in _core.mps_gradient(x, y, phi, re, dp, weight, corrected=True))
    print(f"{weight}: top-row d(phi)/dy eq 8 {raw[top].mean():.3f}, corrected {gy[top].mean():.3f} (exact -2)")
    assert top.sum() >= 4
    assert np.max(np.abs(raw[top] / -2.0 - 1.0)) > 0.3
    assert np.max(np.abs(gy[top] / -2.0 - 1.0)) < 1e-9
    assert np.max(np.abs(gx[top] / 3.0 - 1.0)) < 1e-9


def test_lattice_constants_of_a_fully_supported_particle():
    # 12 neighbours within 2.1 dp, 48 within 4.1 dp on the square lattice; lambda0 between the
    # nearest and the farthest squared distance
    n0, lam, N0 = _core.mps_lattice_constants(2.1, 1.0, "sextic")
    assert N0 == 12 and 1.0 < lam < 2.1 ** 2
    assert n0 == pytest.approx(4 * (1 - 1 / 2.1 ** 2) ** 3 + 4 * (1 - 2 / 2.1 ** 2) ** 3
                               + 4 * (1 - 4 / 2.1 ** 2) ** 3, rel=1e-12)
    assert _core.mps_lattice_constants(4.1, 1.0, "sextic")[2] == 48


def test_mps_run_writes_the_same_outputs_as_sph(tmp_path):
    common = dict(dp=0.0075, t_end=0.02, output_dt=0.01, snapshot_dt=0.01, vtk=False, threads=THREADS,
                  probes="P_low:0.0,0.02")
    sph = pcbench.run("dambreak", method="sph", out=tmp_path / "sph", **common)
    mps = pcbench.run("dambreak", method="mps", out=tmp_path / "mps", **common)
    assert sph.ok and mps.ok, mps.manifest["message"]
    # every SPH column but the force sensor's group totals, which MPS has no pairwise force for
    sph_only = set(sph.timeseries.columns) - set(mps.timeseries.columns)
    assert sph_only == {"wall_pair_force_x_tank", "wall_pair_force_y_tank"}, sph_only
    for col in ("ppe_iterations", "ppe_residual", "ppe_iterations_max", "ppe_residual_max"):
        assert col in mps.timeseries.columns and col not in sph.timeseries.columns
    assert set(sph.manifest) == set(mps.manifest)
    phases = set(mps.manifest["phase_seconds"])
    assert {"neighbours", "explicit", "ppe_assembly", "ppe_solve", "update", "collision"} <= phases
    assert len(list(mps.snapshots())) == len(list(sph.snapshots())) == 3
    assert mps.timeseries["ppe_iterations"].iloc[-1] > 0
    assert np.isfinite(mps.timeseries["P_low"]).all() and "P_low" in sph.timeseries


@pytest.mark.acceptance
def test_still_water_settles_to_hydrostatic_pressure(run):
    dp, depth = 0.02, 0.5
    probe_y = 2.5 * dp   # a fluid point just above the bottom at mid-width
    # the MPS pressure is noisy (std ~20% of rho g h per sample): average 100 samples over 0.5 s
    r = require_ok(run("hydrostatic", "mps", dp=dp, depth=depth, t_end=1.0, output_dt=0.005,
                       probes=f"mid:0.5,{probe_y}"))
    ts = r.timeseries
    settled = ts[ts["t"] >= 0.5]
    rho_g = 1000.0 * 9.81
    p_fluid = settled["mid"].mean()
    err_fluid = abs(p_fluid / (rho_g * (depth - probe_y)) - 1.0)
    p_wall = settled["p_wall_mid_bottom"].mean()
    err_wall = abs(p_wall / settled["p_hydrostatic_mid_bottom"].mean() - 1.0)
    print(f"MPS still water dp {dp}: fluid pressure off by {err_fluid:.2%}, wall pressure off by {err_wall:.2%}")
    assert err_fluid < HYDROSTATIC_TOL, f"fluid pressure {p_fluid:.0f} Pa off by {err_fluid:.1%}"
    assert err_wall < HYDROSTATIC_TOL, f"wall pressure {p_wall:.0f} Pa off by {err_wall:.1%}"
    assert ts["fluid_through_walls"].max() == 0


def test_steps_of_dt_max_fill_each_output_interval_without_round_off_half_steps(tmp_path):
    # a still tank steps at dt_max (1e-3 s, far below the CFL limit): 10 steps fill each 0.01 s
    # output interval. The accumulated time carries round-off, so the last step's remainder can
    # exceed dt_max by an ulp; it must still be one step (the PPE's number-density term scales
    # with 1/dt^2, and two half steps changed the still tank's wall pressure by 9 %).
    dt_max, out_dt = 1e-3, 0.01
    r = pcbench.run("hydrostatic", method="mps", out=tmp_path / "still", **STILL_TANK, dp=0.05, t_end=1.0,
                    output_dt=out_dt, dt_max=dt_max, vtk=False, threads=THREADS)
    assert r.ok, r.manifest["message"]
    ts = r.timeseries
    steps = np.diff(ts["step"].to_numpy())
    print(f"steps per output interval: {sorted(set(steps.tolist()))}; last-step dt "
          f"{ts['dt'].min():.6g}..{ts['dt'].max():.6g} s")
    assert np.all(steps == round(out_dt / dt_max))
    assert np.allclose(ts["dt"].to_numpy()[1:], dt_max, rtol=1e-6)


def test_a_run_ending_just_after_an_output_time_keeps_hydrostatic_wall_pressure_in_its_last_row(tmp_path):
    # t_end 1e-5 s after an output time: a last step of 1e-5 s after steps of 1e-3 s multiplies
    # the number-density term (1/dt^2) by 1e4 and read 145 rho g h on the floor. The runner lets
    # that output time give way to t_end, so the last interval is split into even steps.
    out_dt, t_end = 0.01, 0.50001
    r = pcbench.run("hydrostatic", method="mps", out=tmp_path / "still", **STILL_TANK, dp=0.025, t_end=t_end,
                    output_dt=out_dt, vtk=False, threads=THREADS, probes="P:0.25,0@wall")
    assert r.ok, r.manifest["message"]
    ts = r.timeseries
    rgh = 1000.0 * 9.81 * 0.25
    p_last, dt_last = float(ts["P"].iloc[-1]), float(ts["dt"].iloc[-1])
    print(f"last row t = {ts['t'].iloc[-1]:.6f} s: dt {dt_last:.3g} s, wall P {p_last / rgh:.3f} rho g h; "
          f"rows {ts['t'].iloc[-3:].round(6).tolist()}")
    assert abs(ts["t"].iloc[-1] - t_end) < 1e-9
    assert dt_last > 0.25 * float(ts["dt"].median())
    assert abs(p_last / rgh - 1.0) < 0.1


@pytest.mark.acceptance
def test_surface_extrapolation_gives_surface_particles_the_hydrostatic_pressure_of_half_a_spacing(run):
    # still tank, 20 columns x 10 rows at dp 0.025: the top particle of each column sits dp/2
    # below the free surface, where still water has P = rho g dp/2 (122.6 Pa; the thesis'
    # Dirichlet condition, surface_extrapolation=false, puts 0 there). The extrapolation takes the
    # previous field's gradient, which in the first seconds is noise. Checked as the mean of 10
    # snapshots over [5, 6] s: measured 109.4 Pa (-10.8 %), gate 1.5x that error.
    dp = 0.025
    r = require_ok(run("hydrostatic", "mps", **STILL_TANK, dp=dp, t_end=6.0, snapshot_dt=0.1,
                       surface_extrapolation=True))
    p_top = []
    for f in sorted((r.out / "snapshots").glob("*.npz")):
        s = np.load(f)
        if float(s["t"]) <= 5.0 + 1e-9:
            continue
        fluid = s["kind"] == 0
        x, y, p = s["x"][fluid], s["y"][fluid], s["p"][fluid]
        column = np.floor(x / dp).astype(int)
        top = [np.flatnonzero(column == c)[np.argmax(y[column == c])] for c in np.unique(column)]
        p_top.append(float(p[top].mean()))
    expected = 1000.0 * 9.81 * dp / 2
    print(f"top-row pressure over (5, 6] s: {np.mean(p_top):.1f} Pa in {len(p_top)} snapshots "
          f"(rho g dp/2 = {expected:.1f})")
    assert len(p_top) == 10
    assert abs(np.mean(p_top) / expected - 1.0) < 0.162


def test_clip_acts_in_the_velocity_correction_while_outputs_keep_the_negative_pressures_solved(tmp_path):
    # clip_negative_pressure sets P < 0 to 0 where the velocity correction reads it; the stored
    # pressure (snapshots, probes, wall loads) stays the PPE's solution, whose time mean a clip would
    # bias upwards (Buchner dp 0.02: 1.14 of the momentum balance clipped, 0.94 unclipped)
    kw = dict(dp=0.02, t_end=0.3, vtk=False, threads=THREADS, snapshot_dt=0.05)
    on = pcbench.run("dambreak", method="mps", out=tmp_path / "on", **kw)
    off = pcbench.run("dambreak", method="mps", out=tmp_path / "off", clip_negative_pressure=False, **kw)
    assert on.ok and off.ok
    p_min = min(float(s["p"][s["kind"] == 0].min()) for s in on.snapshots())
    ke_on, ke_off = on.timeseries.kinetic_energy.to_numpy(), off.timeseries.kinetic_energy.to_numpy()
    print(f"clip on: lowest stored fluid pressure {p_min:.0f} Pa; KE at 0.3 s {ke_on[-1]:.4g} J "
          f"(clip off {ke_off[-1]:.4g} J)")
    assert p_min < 0.0
    assert not np.array_equal(ke_on, ke_off)


@pytest.mark.acceptance
def test_dambreak_front_follows_martin_moyce_and_no_particle_leaves_the_tank(run):
    r = require_ok(run("dambreak", "mps", dp=0.00375, t_end=0.3))
    assert r.manifest["particles"]["fluid"] == 3200
    s = front_error_summary(r.timeseries, 0.15, 9.81, "martin_moyce_1952")
    print(f"MPS front vs Martin & Moyce: max |err| {s['max_abs_rel_error']:.4f}, rms {s['rms_rel_error']:.4f} "
          f"over {s['points']} points in T [1.5, 3]")
    assert s["points"] >= 5
    assert s["max_abs_rel_error"] < FRONT_TOL, s
    last = list(r.snapshots())[-1]
    fl = last["kind"] == 0
    assert np.all((last["x"][fl] > 0.0) & (last["x"][fl] < 0.6) & (last["y"][fl] > 0.0)), \
        "fluid particles got through the tank walls"


def initial_dambreak_wall_pressure(y, H=0.30, L=0.15, rho_g=9810.0, modes=400):
    """Incompressible pressure at t = 0+ on the left wall (x = 0) of a column L x H released at
    x = L: P = rho g (H - y) minus the harmonic field that makes P = 0 on x = L (cosine series in
    y, P = 0 at the top, dP/dy = 0 at the bottom, dP/dx = 0 on the wall)."""
    k = (np.arange(modes) + 0.5) * np.pi / H
    a = 2.0 / (H * k ** 2)   # (H - y) = sum a_n cos(k_n y)
    return rho_g * float(np.sum(a * np.cos(k * y) * (1.0 - 1.0 / np.cosh(np.minimum(k * L, 700.0)))))


def test_initial_dambreak_wall_pressure_matches_the_incompressible_solution():
    # MPS is incompressible: right after release the left-wall pressure near the bottom is the
    # potential-flow value (0.31 rho g H at y = 0.02 m), not the hydrostatic rho g (H - y)
    y = 0.02
    r = pcbench.run("dambreak", method="mps", dp=0.0075, t_end=0.01, output_dt=0.01, vtk=False,
                    threads=THREADS, probes=f"wall:0.0,{y}")
    assert r.ok, r.manifest["message"]
    expected = initial_dambreak_wall_pressure(y)
    got = r.timeseries["wall"].iloc[-1]
    assert abs(got / expected - 1.0) < 0.10, f"{got:.0f} Pa vs {expected:.0f} Pa"


def test_a_pressure_solve_that_does_not_converge_stops_the_run():
    r = pcbench.run("dambreak", method="mps", dp=0.0075, t_end=0.01, vtk=False, threads=THREADS,
                    ppe_max_iter=2)
    assert r.manifest["status"] == "unstable"
    assert "pressure Poisson solve did not converge" in r.manifest["message"]


def test_sph_reports_no_method_diagnostics():
    r = pcbench.run("dambreak", method="sph", dp=0.0075, t_end=0.002, output_dt=0.001, vtk=False,
                    threads=THREADS)
    assert not any(c.startswith("ppe_") for c in r.timeseries.columns)


@pytest.mark.parametrize("field, value, allowed", [
    ("re_n_factor", 0.9, "1 < re_n_factor"),
    ("re_lap_factor", 1.0, "1 < re_lap_factor"),
    ("relaxation", 1.5, "0 <= relaxation <= 1"),
    ("relaxation", -0.1, "0 <= relaxation <= 1"),
    ("beta1", 1.0, "0 < beta1 < 1"),
    ("beta2", 0.0, "0 < beta2 < 1"),
    ("weight", "cubic", "sextic, koshizuka, gaussian"),
    ("ppe_tol", 0.0, "0 < ppe_tol"),
])
def test_bad_mps_parameters_name_the_field_and_the_allowed_range(field, value, allowed):
    with pytest.raises(pcbench.ParameterError) as exc:
        pcbench.run("dambreak", method="mps", **{field: value})
    msg = str(exc.value)
    assert f"'{field}'" in msg and allowed in msg, msg


def test_too_few_wall_layers_for_the_mps_radius_is_a_parameter_error():
    with pytest.raises(pcbench.ParameterError, match="wall_layers >= 3"):
        pcbench.run("dambreak", method="mps", wall_layers=2, t_end=0.001)


def test_both_preconditioners_solve_the_same_pressure_equation(tmp_path):
    runs = {pc: pcbench.run("dambreak", method="mps", out=tmp_path / pc, dp=0.0075, t_end=0.03, output_dt=0.01,
                            snapshot_dt=0.01, vtk=False, threads=THREADS, ppe_preconditioner=pc)
            for pc in ("jacobi", "ic")}
    for pc, r in runs.items():
        assert r.ok, (pc, r.manifest["message"])
    # the first solved field (t = 0.01 s, before the two runs' round-off has grown): both solve the
    # same equation to the relative residual ppe_tol 1e-8: measured 8.5e-10 apart (relative to max |P|)
    first = {pc: list(r.snapshots())[1] for pc, r in runs.items()}
    fl = first["jacobi"]["kind"] == 0
    p_j, p_ic = first["jacobi"]["p"][fl], first["ic"]["p"][fl]
    diff = float(np.max(np.abs(p_j - p_ic)) / np.max(np.abs(p_j)))
    print(f"max |P_jacobi - P_ic| / max |P| at t = 0.01 s: {diff:.2e}")
    assert diff < 1e-6
    it = {pc: r.timeseries["ppe_iterations_total"].iloc[-1] for pc, r in runs.items()}
    assert it["ic"] < it["jacobi"]          # incomplete Cholesky: fewer (costlier) iterations
    fx = [r.timeseries["front_x"].iloc[-1] for r in runs.values()]
    assert abs(fx[0] - fx[1]) < 0.25 * 0.0075  # same physics to a fraction of a particle spacing


def test_mps_collisions_column_counts_since_the_start_like_sph_and_the_interval_count_sums_to_it(tmp_path):
    """`collisions` means the same for both methods (events since t = 0, the manifest's count at
    the end); MPS's events since the previous row are `collisions_interval`, which add up to it."""
    from conftest import require_ok, run_case

    r = require_ok(run_case("dambreak", tmp_path, "mps", dp=0.02, t_end=0.3, output_dt=0.01))
    ts = r.timeseries
    assert ts["collisions"].iloc[-1] == r.manifest["collisions"] > 0
    assert (ts["collisions"].diff().dropna() >= 0).all()
    assert ts["collisions_interval"].sum() == ts["collisions"].iloc[-1]
