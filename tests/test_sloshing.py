"""Sloshing study: impact statistics on synthetic traces with known answers, then the thesis tank
(thesis 3.2, 4.3) with SPH-DBC, SPH-Adami + collision and MPS, Faltinsen et al. (2000) and
SPHERIC Test 10 against their stored experiments. Runs are coarse versions (dp and duration in
each test); the full resolutions are the workflow's (workflows/config/config.yaml)."""
from __future__ import annotations

import numpy as np
import pytest

from conftest import require_ok, run_case
from pcbench.analysis.impacts import dominant_period, impact_statistics
from pcbench.analysis.sloshing import (FALTINSEN, density_error_after_start, faltinsen_error,
                                       forced_response_noise, linear_sway_elevation, spheric10_impacts,
                                       spheric10_summary, thesis_impacts)
from pcbench.reference import load_reference

PERIOD = 1.3
# The mission's targets (the strict xfails hold those it misses) and, per model, the gates at 1.5x
# the values measured at this commit (x86-64-v3 build) where that is the tighter.
# Impact period: measured -0.12 % (SPH-Adami), -0.05 % (SPH-DBC), +0.31 % (MPS); an error below
# one output interval (0.004 s) per period, 0.31 %, is below what the samples resolve.
PERIOD_TOL = {"sph-adami": 0.0031, "sph-dbc": 0.0031, "mps": 0.0046}
# SPH max density error after the first cycle: measured 0.0092 (Adami), 0.0037 (DBC); target 1 %
DENSITY_TOL = {"sph-adami": 0.01, "sph-dbc": 0.0055}
DBC_PEAK_RATIO = 3.2       # DBC's mean impact peak over the others' largest: measured 4.78
FALTINSEN_TOL = 0.15       # elevation RMS error / max |eta_exp|, 0-10 s (target)
FALTINSEN_GATE = 0.25      # measured 20.8 % at dp 0.02
# Faltinsen's first forcing period against linear sloshing theory (rms / max |eta_linear|): SPH
# 2.8 / 6.6 / 5.7 % at dp 0.04 / 0.02 / 0.01, MPS 3.1 / 2.6 % at dp 0.04 / 0.02; a doubled gravity
# reads 40 %. The converged SPH's 6.6 % is the second-order crest (+10 % at t = 1.06 s, the trough
# 6 % shallower), not an error of the scheme: the gate is 1.5x it.
LINEAR_FIRST_PERIOD_TOL = 0.10
SPHERIC_DT_TOL = 0.05      # s, each impact time (target)
SPHERIC_DT_GATE = 0.145    # s; measured largest |error| 0.096 s
SPHERIC_PEAK_TOL = 0.35    # mean peak over the impacts (target)
SPHERIC_PEAK_GATE = 3.40   # measured +226.8 % (+185.4 % on a later build: the peaks are chaotic)
# mean pressure impulse, dips under IMPULSE_GAP bridged in both records: measured +1.9 % (the
# experiment's mean 301 Pa s); the gate stays at 1.5x the +6.1 % an earlier build read, since the
# run's peaks part from build to build (the target is 25 %)
SPHERIC_IMPULSE_TOL = 0.092


def _synthetic_impacts(period=1.3, cycles=6, rise=0.02, peak=4000.0, t_hit=0.4, dt=1e-4):
    """Each cycle: a linear rise over `rise` to `peak`, exponential decay (tau 0.03 s), and a
    secondary half-sine bump of 0.4 peak half a period later."""
    t = np.arange(0, cycles * period, dt)
    p = np.zeros_like(t)
    for c in range(cycles):
        t0 = c * period + t_hit
        up = (t >= t0 - rise) & (t < t0)
        p[up] = peak * (t[up] - (t0 - rise)) / rise
        down = t >= t0
        p[down] += peak * np.exp(-(t[down] - t0) / 0.03) * (t[down] < t0 + 0.3)
        bump = (t >= t0 + 0.5 * period) & (t < t0 + 0.5 * period + 0.1)
        p[bump] += 0.4 * peak * np.sin(np.pi * (t[bump] - t0 - 0.5 * period) / 0.1)
    return t, p


def test_impact_statistics_recover_synthetic_peak_rise_impulse_and_period_within_1pct():
    t, p = _synthetic_impacts()
    st = impact_statistics(t, p, PERIOD, t_start=0.0, t_end=6 * PERIOD)
    s = st.summary()
    assert s["impacts"] == 6
    assert s["peak_mean"] == pytest.approx(4000.0, rel=0.01)
    assert s["rise_time_mean"] == pytest.approx(0.9 * 0.02, rel=0.01)     # from 10 % of the peak
    # impulse over p > 10 % of the peak: rise part 0.5*0.9*0.02*(0.1+1)*... computed exactly below
    rise_part = 4000.0 * 0.02 * (1 - 0.1 ** 2) / 2
    decay_part = 4000.0 * 0.03 * (1 - 0.1)
    assert s["impulse_mean"] == pytest.approx(rise_part + decay_part, rel=0.01)
    assert s["secondary_to_peak"] == pytest.approx(0.4, rel=0.01)
    assert s["peak_spacing"] == pytest.approx(PERIOD, rel=1e-3)
    assert st.period == pytest.approx(PERIOD, rel=0.01)


def test_forced_response_noise_separates_three_harmonics_from_white_noise_within_5pct():
    """A mean, three harmonics of the forcing and white noise of rms 7 on a first harmonic of 50:
    the ratio is 7 / 50 within 5 %; without the noise it is 0 (to rounding); harmonics above the
    third count as noise."""
    rng = np.random.default_rng(3)
    T = 2.6
    t = np.arange(0.0, 13.0, 0.005)
    w = 2 * np.pi / T
    clean = 100 + 50 * np.sin(w * t + 0.3) + 10 * np.cos(2 * w * t) + 5 * np.sin(3 * w * t)
    noisy = forced_response_noise(t, clean + rng.normal(0.0, 7.0, t.size), T, 2 * T)
    assert noisy["amplitude"] == pytest.approx(50.0, rel=0.02)  # its standard error: 0.45 %
    assert noisy["ratio"] == pytest.approx(7.0 / 50.0, rel=0.05)
    assert forced_response_noise(t, clean, T, 2 * T)["ratio"] < 1e-10
    fourth = forced_response_noise(t, clean + 20 * np.cos(4 * w * t), T, 2 * T)
    assert fourth["residual_rms"] == pytest.approx(20 / np.sqrt(2), rel=0.02)


def test_impact_impulse_bridges_a_dip_shorter_than_max_gap_and_stops_at_a_longer_one():
    """A 1000 Pa plateau over [1.0, 1.1] s sampled every 5 ms, with one sample at -40 Pa in the
    middle (a ringing sensor): without max_gap the impulse ends at the dip (about half of the
    100 Pa s plateau); with max_gap 12 ms it spans the plateau, less the dip's sample; a dip of
    30 ms is not bridged."""
    from pcbench.analysis.impacts import match_impacts
    t = np.round(np.arange(0.0, 2.0, 0.005), 6)
    p = np.where((t >= 1.0) & (t <= 1.1), 1000.0, 0.0)
    p[t == 1.08] = -40.0
    p[t == 1.03] = 1500.0                      # the peak, before the dip
    whole = match_impacts(t, p, [1.03], 0.4, max_gap=0.012)[0]["impulse"]
    cut = match_impacts(t, p, [1.03], 0.4)[0]["impulse"]
    exact = np.trapezoid(p[(t >= 1.0) & (t <= 1.1)], t[(t >= 1.0) & (t <= 1.1)])
    assert whole == pytest.approx(exact, rel=1e-9)
    assert cut < 0.85 * exact
    p[(t >= 1.065) & (t <= 1.09)] = -40.0      # 30 ms below 10 % of the peak
    assert (match_impacts(t, p, [1.03], 0.4, max_gap=0.012)[0]["impulse"]
            == pytest.approx(match_impacts(t, p, [1.03], 0.4)[0]["impulse"], rel=1e-9))


def test_dominant_period_of_a_noisy_periodic_trace_within_0p5pct():
    rng = np.random.default_rng(1)
    t = np.arange(0, 12, 0.002)
    p = np.maximum(np.sin(2 * np.pi * t / 1.27), 0) ** 8 * 3000 + rng.normal(0, 300, t.size)
    assert dominant_period(t, p, 1.3, 1.3) == pytest.approx(1.27, rel=0.005)


# ---------------------------------------------------------------- the thesis tank
# the suite's thread count, conftest.run_case (SPH's results do not depend on the thread count:
# the final snapshot of a 0.3 s run is identical on 1 and 2 threads for this tank, Faltinsen's and
# SPHERIC 10's; MPS's pressure solve rounds differently on 1 and 2, and its numbers here read the
# same on both)
THESIS = dict(dp=0.015, t_end=12.0, output_dt=0.004, snapshot_dt=4.0)
MODELS = {"sph-adami": ("sph", {"wall": "adami", "threads": 2}),
          "sph-dbc": ("sph", {"wall": "dbc", "collision_a": 0.0, "threads": 2}),
          "mps": ("mps", {})}


@pytest.fixture(scope="module")
def thesis_runs(tmp_path_factory):
    out = {}
    for name, (method, extra) in MODELS.items():
        out[name] = require_ok(run_case("sloshing", tmp_path_factory.mktemp(name), method, **THESIS, **extra))
    return out


@pytest.mark.acceptance
@pytest.mark.slow
@pytest.mark.parametrize("model", list(MODELS))
def test_thesis_sloshing_impact_period_within_0p3pct_of_forcing_and_no_particle_through_walls(thesis_runs, model):
    r = thesis_runs[model]
    st = thesis_impacts(r.timeseries, PERIOD)
    s = st.summary()
    print(f"{model} dp=0.015: {s['impacts']} impacts, period {st.period:.4f} s "
          f"(peak spacing {st.peak_spacing:.3f} s), peak {s['peak_mean']:.0f} +- {s['peak_std']:.0f} Pa, "
          f"through walls {int(r.timeseries.crossed_walls.max())}, "
          f"{r.manifest['ns_per_particle_step']:.0f} ns/particle/step")
    assert s["impacts"] >= 8
    assert abs(st.period / PERIOD - 1) < PERIOD_TOL[model]
    assert int(r.timeseries.crossed_walls.max()) == 0


@pytest.mark.acceptance
@pytest.mark.slow
@pytest.mark.parametrize("model", ["sph-adami", "sph-dbc"])
def test_thesis_sloshing_sph_density_error_below_1pct_and_1p5x_measured_after_the_first_cycle(thesis_runs, model):
    err = density_error_after_start(thesis_runs[model].timeseries, PERIOD)
    print(f"{model}: max density error after cycle 1: {err:.4f}")
    assert err < DENSITY_TOL[model]


@pytest.mark.acceptance
@pytest.mark.slow
def test_thesis_sloshing_dbc_wall_pressure_over_3x_adami_and_mps(thesis_runs):
    """Thesis 3.2: DBC's wall-particle pressure overstates the load (its wall density rises to
    hold the fluid a gap away). Measured at P: DBC's mean impact peak against the others'."""
    peaks = {m: thesis_impacts(r.timeseries, PERIOD).summary()["peak_mean"] for m, r in thesis_runs.items()}
    print("mean impact peaks [Pa]:", {k: round(v) for k, v in peaks.items()})
    assert peaks["sph-dbc"] > DBC_PEAK_RATIO * max(peaks["sph-adami"], peaks["mps"])


# ---------------------------------------------------------------- Faltinsen et al. (2000)
@pytest.fixture(scope="module")
def faltinsen_run(tmp_path_factory):
    return require_ok(run_case("sloshing_faltinsen", tmp_path_factory.mktemp("faltinsen"), dp=0.02, t_end=10.0,
                               threads=2, snapshot_dt=5.0))


@pytest.mark.acceptance
@pytest.mark.slow
@pytest.mark.xfail(strict=True, raises=AssertionError, reason="measured at dp = 0.02 m (30 particles deep, SPH-Adami + collision, "
                   "alpha 0.05, c0 30): RMS error 29 mm = 20.7 % of the largest measured |eta| (0.142 m) over "
                   "0-10 s; the phase and the beating of the record are reproduced, the crests at 2.5 s and "
                   "4 s overshoot by 0.04-0.06 m; finer resolutions are the workflow's")
def test_faltinsen_elevation_rms_error_within_15pct_of_max_measured_elevation(faltinsen_run):
    e = faltinsen_error(faltinsen_run.timeseries)
    print(f"Faltinsen dp=0.02: RMS {1e3 * e['rms']:.1f} mm = {100 * e['rms_rel']:.1f} % of "
          f"max |eta_exp| {e['max_abs_eta_exp']:.3f} m over {e['points']} points to t = {e['t_end']:.1f} s")
    assert e["rms_rel"] <= FALTINSEN_TOL


@pytest.mark.acceptance
@pytest.mark.slow
def test_faltinsen_elevation_rms_error_within_25pct_at_coarse_resolution(faltinsen_run):
    """The coarse run's own gate (the 15 % target needs finer dp), 1.2x the measured 20.8 %: it
    fails if the moving gauge, the sway law or its sign were wrong (a gauge reading the lab point,
    or the tank moving the other way, gives errors near 100 %)."""
    e = faltinsen_error(faltinsen_run.timeseries)
    assert e["rms_rel"] <= FALTINSEN_GATE


def test_linear_sway_elevation_closed_form_matches_the_modal_equations_integrated_numerically():
    """The closed form of linear_sway_elevation against its own modal equations integrated by
    scipy (40 modes, the Faltinsen tank started from rest): the same elevation to 1e-6 m over
    three periods; and at t = 0 none anywhere in the tank (to 0.1 mm: at the walls the cosine series
    of x - l/2 converges as 1/n, 0.03 mm with the 400 modes kept)."""
    from scipy.integrate import solve_ivp
    l, h, A, T, g, x = 1.73, 0.6, 0.032, 1.3, 9.81, 0.05
    w, n = 2 * np.pi / T, 2.0 * np.arange(40) + 1.0
    k = n * np.pi / l
    wn2, c = g * k * np.tanh(k * h), -4.0 * l / (n * np.pi) ** 2
    t = np.linspace(0.0, 3 * T, 400)
    sol = solve_ivp(lambda s, y: np.concatenate([y[40:], -wn2 * y[:40] - c * A * w ** 3 * np.sin(w * s)]),
                    (0.0, t[-1]), np.concatenate([np.zeros(40), c * A * w * w]), t_eval=t, rtol=1e-11, atol=1e-13)
    x2 = -A * w * w * np.cos(w * t)             # X = A (cos w t - 1): phase 90 deg
    eta_ode = -(x2 * (x - 0.5 * l) + np.cos(k * x) @ sol.y[40:]) / g
    eta = linear_sway_elevation(t, x, l, h, A, T, 90.0, g, modes=40)
    assert np.max(np.abs(eta - eta_ode)) < 1e-6
    assert np.max(np.abs(eta)) > 0.05
    for xi in (0.0, 0.05, 0.5, 1.2, l):
        assert abs(linear_sway_elevation(np.array([0.0]), xi, l, h, A, T, 90.0, g)[0]) < 1e-4


def _first_period_against_linear_theory(r):
    ts, v = r.timeseries, r.manifest["parameters"]
    first = ts[ts.t <= v["period"] + 1e-9]
    lin = linear_sway_elevation(first.t, 0.05, v["tank_length"], v["depth"], v["amplitude"], v["period"],
                                v["phase"], v["g"])
    return float(np.sqrt(np.mean((first.eta - lin) ** 2)) / np.max(np.abs(lin)))


@pytest.fixture(scope="module")
def faltinsen_first_period_mps(tmp_path_factory):
    return require_ok(run_case("sloshing_faltinsen", tmp_path_factory.mktemp("faltinsen-mps"), "mps", dp=0.04,
                               t_end=1.3))


@pytest.mark.acceptance
@pytest.mark.parametrize("method", ["sph", "mps"])
def test_faltinsen_first_period_follows_linear_sloshing_theory_within_10pct(method, request):
    """The gauge over the first forcing period against linear potential flow (rms over the largest
    linear |eta|): SPH at dp 0.02 (the 10 s run above), MPS at dp 0.04. Also printed: the stored
    record against the same theory, which lags it (its first crest 0.10 s later and 16 % below the
    converged SPH's): the floor under the 0-10 s RMS error against the record."""
    r = request.getfixturevalue("faltinsen_run" if method == "sph" else "faltinsen_first_period_mps")
    e = _first_period_against_linear_theory(r)
    ref = load_reference(FALTINSEN).data
    first = ref[ref.t <= 1.3]
    lin = linear_sway_elevation(first.t, 0.05, 1.73, 0.6, 0.032, 1.3, 90.0)
    rec = float(np.sqrt(np.mean((first.eta - lin) ** 2)) / np.max(np.abs(lin)))
    print(f"{method} dp {r.manifest['parameters']['dp']}: first period rms {e:.2%} of the linear amplitude; "
          f"the record against linear theory {rec:.2%}")
    assert e <= LINEAR_FIRST_PERIOD_TOL


# ---------------------------------------------------------------- SPHERIC Test 10
@pytest.fixture(scope="module")
def spheric10_run(tmp_path_factory):
    """A splash particle rarefied at the left wall (density error -0.204 at t = 4.02 s) stopped
    this run on some machines; up to 0.5 % of the fluid may now be removed (1 was, there)."""
    r = run_case("sloshing_spheric10", tmp_path_factory.mktemp("spheric10"), dp=0.006, t_end=7.6,
                 threads=2, snapshot_dt=4.0, parts_out_max=0.005)
    m = r.manifest
    print(f"\nSPHERIC 10: {m['status']}, {m['particles_out']} of {m['particles']['fluid']} fluid particles "
          f"removed ({m['particles_out_by_density']} by density)")
    return require_ok(r)


def _spheric10_rows(run):
    rows = spheric10_impacts(run.timeseries)
    for r in rows:
        print(f"impact: experiment {r['t_exp']:.3f} s, {r['peak_exp']:.0f} Pa, {r['impulse_exp']:.1f} Pa s; "
              f"simulation {r['t_sim']:.3f} s ({r['dt']:+.3f}), {r['peak_sim']:.0f} Pa, {r['impulse_sim']:.1f} Pa s")
    return rows


@pytest.mark.acceptance
@pytest.mark.slow
@pytest.mark.xfail(strict=True, raises=AssertionError, reason="measured at dp = 0.006 m (15 particles deep, "
                   "SPH-Adami + collision, c0 20): impact times off by +0.000, -0.051, -0.051, -0.096 s (the "
                   "fourth early by more than 0.05 s)")
def test_spheric10_each_of_four_impact_times_within_0p05s(spheric10_run):
    rows = _spheric10_rows(spheric10_run)
    assert len(rows) == 4
    assert max(abs(r["dt"]) for r in rows) <= SPHERIC_DT_TOL


@pytest.mark.acceptance
@pytest.mark.slow
def test_spheric10_impacts_within_0p145s_with_the_right_roll_sign(spheric10_run):
    """The timing xfail's companion, 1.5x the measured largest error (0.096 s): with the roll sign
    reversed the impacts come half a period (0.8 s) late, so this catches a wrong sign or a wrong
    pivot too."""
    rows = spheric10_impacts(spheric10_run.timeseries)
    print("impact time errors [s]:", [round(r["dt"], 3) for r in rows])
    assert len(rows) == 4 and max(abs(r["dt"]) for r in rows) <= SPHERIC_DT_GATE


def _spheric10_errors(run):
    s = spheric10_summary(spheric10_impacts(run.timeseries))
    print(f"SPHERIC 10 dp=0.006: mean peak error {s['peak_rel_error']:+.1%}, mean impulse error "
          f"{s['impulse_rel_error']:+.1%}")
    return s


@pytest.mark.acceptance
@pytest.mark.slow
@pytest.mark.xfail(strict=True, raises=AssertionError, reason="measured at dp = 0.006 m, 5 ms moving mean: "
                   "mean peak +226.8 %: single SPH impact peaks at 15 particles deep are acoustic spikes "
                   "(part of it is the air cushion a single-phase model lacks)")
def test_spheric10_mean_peak_within_35pct(spheric10_run):
    assert abs(_spheric10_errors(spheric10_run)["peak_rel_error"]) <= SPHERIC_PEAK_TOL


@pytest.mark.acceptance
@pytest.mark.slow
def test_spheric10_mean_peak_error_within_1p5x_of_its_measured_value(spheric10_run):
    """The peak xfail's companion: a run whose peaks grow by half again fails."""
    assert abs(_spheric10_errors(spheric10_run)["peak_rel_error"]) <= SPHERIC_PEAK_GATE


@pytest.mark.acceptance
@pytest.mark.slow
def test_spheric10_mean_impulse_within_9p2pct(spheric10_run):
    assert abs(_spheric10_errors(spheric10_run)["impulse_rel_error"]) <= SPHERIC_IMPULSE_TOL
