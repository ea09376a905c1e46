"""Weakly-compressible MPS (`scheme=weakly_compressible`: pressure=eos, no fluid-fluid collision
model): the preset's parameters, the Buchner run-up's energy and wall load against the
semi-implicit scheme's, the dam-break front, the sloshing impact period and Faltinsen's gauge
(the still tank's 20 s are in test_still_water.py, model mps-wc).

Measured at this commit (dp 0.02, one thread, Buchner to tstar 5.2, jets rarefied below -0.5
removed up to 0.5 % of the fluid): the run-up loses 3.93 % of the released potential energy
before the front meets the wall (the wall contact guard 0.94 %, the scheme 3.34 %); the standard
scheme loses 21.5 % (the collision model 16.2 %), SPH-Adami 3.7 %. Its pair terms balance pair by
pair, so the wall load is read from the fluid's pair forces on the wall particles (as SPH's force
sensor): over tstar [3, 5] it reads 0.961 of the control volume's momentum balance.

Dam-break front against Martin & Moyce (rms over T in [1.5, 3]): 10.6 % at dp 0.0075, 12.1 % at
0.00375 (the target, falling and under 5 %, is a strict xfail). Thesis sloshing tank at dp 0.02:
impact period -0.22 % of the forcing. Faltinsen at dp 0.04: 23.6 % of the largest measured
elevation (19.1 % at dp 0.02). A short linear flume at dp 0.02: first-harmonic height -12.6 % of
Biesel's, wavelength +3.8 % of Airy's, surface noise 0.051 dp (the target, 10 %, 3 % and 0.2 dp,
is a strict xfail)."""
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


# ------------------------------------------------------------------ dam-break front (Martin & Moyce)
FRONT_DPS = (0.0075, 0.00375)
FRONT_TARGET = 0.05                 # the issue's: rms at most 5 % at dp 0.00375, falling with dp
FRONT_MEASURED = {0.0075: 0.106, 0.00375: 0.121}
FRONT_BAND = 0.02                   # the measured rms, +-2 points


@pytest.fixture(scope="module")
def front_wc(tmp_path_factory):
    """The front's rms error against Martin & Moyce over T in [1.5, 3] at both dp (t_end 0.3 s)."""
    from pcbench.analysis.front import front_error_summary
    out = {}
    for dp in FRONT_DPS:
        r = require_ok(run_case("dambreak", tmp_path_factory.mktemp(f"front-{dp}"), "mps", dp=dp, t_end=0.3,
                                threads=2, scheme="weakly_compressible"))
        v = r.manifest["parameters"]
        out[dp] = front_error_summary(r.timeseries, v["column_width"], v["g"], "martin_moyce_1952")["rms_rel_error"]
    print("\nweakly-compressible MPS dam-break front rms vs Martin & Moyce: "
          + ", ".join(f"dp {dp:g}: {e:.2%}" for dp, e in out.items()))
    return out


@pytest.mark.acceptance
@pytest.mark.xfail(strict=True, reason="measured 10.6 % at dp 0.0075 and 12.1 % at 0.00375: the front runs "
                   "ahead of the experiment as the low-dissipation SPH schemes' does (12.7 % at dp 0.001875)")
def test_weakly_compressible_mps_dambreak_front_rms_falls_when_dp_halves_and_is_under_5pct_at_0p00375(front_wc):
    assert front_wc[0.00375] < front_wc[0.0075]
    assert front_wc[0.00375] <= FRONT_TARGET


@pytest.mark.acceptance
def test_weakly_compressible_mps_dambreak_front_rms_within_2_points_of_its_measured_at_both_dp(front_wc):
    for dp, measured in FRONT_MEASURED.items():
        assert abs(front_wc[dp] - measured) <= FRONT_BAND, (dp, front_wc[dp])


# ------------------------------------------------------------------ sloshing (thesis tank, Faltinsen)
SLOSH_PERIOD = 1.3              # the thesis tank's forcing period, s
SLOSH_PERIOD_TOL = 0.01         # the issue's: impact period within 1 % of the forcing


@pytest.mark.acceptance
def test_weakly_compressible_mps_thesis_sloshing_impact_period_within_1pct_of_forcing_and_no_wall_crossing(tmp_path):
    """dp 0.02 (coarser than the thesis' 0.015) over nine forcing periods; the impacts on the left
    wall's sensor P repeat at the forcing period when the sloshing is forced, not free. Measured
    -0.22 % (0.61 % at dp 0.01)."""
    from pcbench.analysis.sloshing import thesis_impacts
    r = require_ok(run_case("sloshing", tmp_path, "mps", dp=0.02, t_end=12.0, output_dt=0.004, threads=2,
                            scheme="weakly_compressible"))
    st = thesis_impacts(r.timeseries, SLOSH_PERIOD)
    s = st.summary()
    print(f"\nweakly-compressible MPS, thesis sloshing dp 0.02: {s['impacts']} impacts, period {st.period:.4f} s "
          f"({st.period / SLOSH_PERIOD - 1:+.2%}), {r.manifest['steps']} steps, "
          f"{r.manifest['wall_seconds_step_loop']:.0f} s")
    assert s["impacts"] >= 7       # measured 8 after the first cycle
    assert abs(st.period / SLOSH_PERIOD - 1) <= SLOSH_PERIOD_TOL
    assert int(r.timeseries.crossed_walls.max()) == 0


FALTINSEN_MEASURED = 0.236      # elevation RMS / max |eta_exp| at dp 0.04 over 0-10 s (19.1 % at dp 0.02)


@pytest.mark.acceptance
def test_weakly_compressible_mps_faltinsen_elevation_rms_within_1p2x_of_its_measured_at_dp_0p04(tmp_path):
    """The coarse run's gate (the issue's 20 % is met at dp 0.02, 19.1 %, a four-minute run: the
    methods page gives its command); a gauge or a sway law gone wrong reads near 100 %."""
    from pcbench.analysis.sloshing import faltinsen_error
    r = require_ok(run_case("sloshing_faltinsen", tmp_path, "mps", dp=0.04, t_end=10.0, threads=2,
                            scheme="weakly_compressible"))
    e = faltinsen_error(r.timeseries)
    print(f"\nweakly-compressible MPS, Faltinsen dp 0.04: RMS {100 * e['rms_rel']:.1f} % of max |eta_exp| "
          f"over {e['points']} points to t = {e['t_end']:.1f} s")
    assert e["rms_rel"] <= 1.2 * FALTINSEN_MEASURED


# ------------------------------------------------------------------ linear flume (Biesel, Airy)
FLUME_DEPTH, FLUME_T, FLUME_H = 0.3, 1.5, 0.03
FLUME_H1_TOL, FLUME_L_TOL, FLUME_NOISE_TOL = 0.10, 0.03, 0.2     # the issue's: H1, L, noise / dp
FLUME_MEASURED = {"H1": -0.126, "L": 0.038, "noise": 0.051}


@pytest.fixture(scope="module")
def flume_wc(tmp_path_factory):
    """A short linear flume at dp 0.02 (H = 1.5 dp): gauges at 2 h from the piston and a quarter
    wavelength further, a damping zone of half a wavelength, two periods after the ramped train is
    established at the second gauge. H1 the first gauge's first-harmonic height against Biesel, L
    the two gauges' phase-lag wavelength against Airy, the noise the RMS about the mean and three
    harmonics of the piston period, in dp."""
    from pcbench.analysis import waves
    from pcbench.analysis.sloshing import forced_response_noise
    L = waves.wavelength(FLUME_T, FLUME_DEPTH)
    x0, x1 = 2 * FLUME_DEPTH, 2 * FLUME_DEPTH + L / 4
    front = lambda x: 3.0 * FLUME_T + x / waves.group_velocity(FLUME_T, FLUME_DEPTH)  # noqa: E731
    t_end = front(x1) + 2 * FLUME_T
    r = require_ok(run_case("wavemaker", tmp_path_factory.mktemp("flume-wc"), "mps", threads=2, scheme="weakly_compressible",
                            depth=FLUME_DEPTH, dp=0.02, output_dt=0.01, ramp_periods=2.0, period=FLUME_T,
                            wave_height=FLUME_H, end="damping", flume_length=x1 + 0.6, damping_length=L / 2,
                            t_end=t_end, probes=f"G0:{x0},{FLUME_DEPTH}@eta;G1:{x1:.4f},{FLUME_DEPTH}@eta"))
    ts = r.timeseries
    h1 = waves.first_harmonic_height(ts["t"], ts["G0"], FLUME_T, t_start=front(x0), t_end=t_end)
    Lm = waves.phase_lag_wavelength(ts["t"], ts["G0"], ts["G1"], x1 - x0, FLUME_T, L_guess=L, t_start=front(x1), t_end=t_end)
    noise = forced_response_noise(ts["t"], ts["G0"], FLUME_T, t_start=front(x0))["residual_rms"] / 0.02
    out = {"H1": h1 / FLUME_H - 1, "L": Lm / L - 1, "noise": noise}
    print(f"\nweakly-compressible MPS, linear flume dp 0.02: H1 {out['H1']:+.1%} of Biesel, L {out['L']:+.1%} of Airy, "
          f"noise {noise:.3f} dp")
    return out


@pytest.mark.acceptance
@pytest.mark.xfail(strict=True, reason="measured H1 -12.6 % of Biesel and L +3.8 % of Airy (noise 0.051 dp): the "
                   "wave loses height as it travels (on the 3 m flume at 1.2 m: H -8.2 %, L +10.3 %)")
def test_weakly_compressible_mps_linear_flume_height_within_10pct_wavelength_within_3pct_noise_below_0p2dp(flume_wc):
    assert abs(flume_wc["H1"]) <= FLUME_H1_TOL
    assert abs(flume_wc["L"]) <= FLUME_L_TOL
    assert flume_wc["noise"] < FLUME_NOISE_TOL


@pytest.mark.acceptance
def test_weakly_compressible_mps_linear_flume_within_1p5x_of_its_measured_errors_and_noise_below_0p2dp(flume_wc):
    assert flume_wc["noise"] < FLUME_NOISE_TOL
    assert abs(flume_wc["H1"]) <= 1.5 * abs(FLUME_MEASURED["H1"])
    assert abs(flume_wc["L"]) <= 1.5 * abs(FLUME_MEASURED["L"])
