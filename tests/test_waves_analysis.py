"""Wave flume analysis (pcbench.analysis.waves) on synthetic signals with analytic answers.

Deterministic signals are checked to 1 %; statistics of a random sea against the Rayleigh
relations (Longuet-Higgins 1952) with the tolerances stated at that test.
"""
from __future__ import annotations

import numpy as np
import pytest
from scipy.optimize import brentq

from pcbench.analysis import waves

G = 9.81


def _rel(a, b):
    return abs(a / b - 1.0)


# ---------------------------------------------------------------- linear theory
def test_dispersion_deep_water_wavelength_is_g_T2_over_2pi_within_1ppm():
    T = np.array([0.5, 1.0, 2.0])
    h = 100.0                                     # kh = 1610, 402, 101 > 10
    L = waves.wavelength(T, h)
    assert np.all(waves.dispersion_wavenumber(T, h) * h > 10)
    np.testing.assert_allclose(L, G * T ** 2 / (2 * np.pi), rtol=1e-6)


def test_dispersion_shallow_water_wavelength_is_sqrt_gh_T():
    T, h = 200.0, 0.5                             # kh = 0.014: L / (sqrt(gh) T) - 1 ~ -(kh)^2 / 6
    assert waves.dispersion_wavenumber(T, h) * h < 0.02
    assert _rel(waves.wavelength(T, h), np.sqrt(G * h) * T) < 1e-4


def test_dispersion_intermediate_depth_matches_independent_root_of_omega2_eq_gk_tanh_kh():
    T = np.array([0.6, 1.0, 1.2, 2.0, 5.0])
    h = np.array([0.3, 1.0, 0.6, 0.4, 2.0])
    k = waves.dispersion_wavenumber(T, h)
    for Ti, hi, ki in zip(T, h, k):
        omega2 = (2 * np.pi / Ti) ** 2
        k_ref = brentq(lambda kk: G * kk * np.tanh(kk * hi) - omega2, 1e-8, 1e3, xtol=1e-15)
        assert _rel(ki, k_ref) < 1e-10
    assert _rel(waves.wavelength(1.0, 1.0), 1.5603) < 1e-4  # tabulated h / L0 = 0.64


def test_celerity_and_group_velocity_deep_and_shallow_limits():
    assert _rel(waves.celerity(1.0, 100.0), G * 1.0 / (2 * np.pi)) < 1e-6
    assert _rel(waves.group_velocity(1.0, 100.0), 0.5 * G / (2 * np.pi)) < 1e-6
    c0 = np.sqrt(G * 0.5)
    assert _rel(waves.celerity(200.0, 0.5), c0) < 1e-4
    assert _rel(waves.group_velocity(200.0, 0.5), c0) < 1e-3
    assert np.isfinite(waves.group_velocity(0.05, 100.0))  # kh ~ 1.6e5: no overflow


# ---------------------------------------------------------------- piston wave maker
def test_biesel_height_to_stroke_thesis_case_T1s_h1m_is_1p9885():
    kh = waves.dispersion_wavenumber(1.0, 1.0) * 1.0
    assert abs(kh - 4.03) < 0.01
    assert abs(waves.biesel_height_to_stroke(kh) - 1.9885) < 1e-3


def test_biesel_equals_closed_form_2_cosh2kh_minus_1_over_sinh2kh_plus_2kh():
    kh = np.logspace(-2, 1, 30)
    closed = 2 * (np.cosh(2 * kh) - 1) / (np.sinh(2 * kh) + 2 * kh)
    np.testing.assert_allclose(waves.biesel_height_to_stroke(kh), closed, rtol=1e-12)


def test_biesel_shallow_limit_is_kh_and_deep_limit_is_2():
    assert _rel(waves.biesel_height_to_stroke(1e-3), 1e-3) < 1e-6
    assert _rel(waves.biesel_height_to_stroke(1e-2), 1e-2) < 1e-6
    np.testing.assert_allclose(waves.biesel_height_to_stroke([20.0, 400.0, 1e4]), 2.0, rtol=1e-12)


def test_stroke_for_height_thesis_case_and_shallow_water():
    assert _rel(waves.stroke_for_height(0.1, 1.0, 1.0), 0.1 / 1.9885) < 1e-3
    kh = 2 * np.pi * 200.0 / (np.sqrt(G * 0.5) * 200.0 ** 2) * 0.5  # omega h / sqrt(g h)
    assert _rel(waves.stroke_for_height(0.02, 200.0, 0.5), 0.02 / kh) < 1e-3


def test_miche_breaking_height_deep_limit_0p142_L_and_shallow_limit_0p89_h():
    assert _rel(waves.breaking_height(1.0, 100.0), 0.142 * G / (2 * np.pi)) < 1e-6
    assert _rel(waves.breaking_height(200.0, 0.5) / 0.5, 0.142 * 2 * np.pi) < 1e-3


# ---------------------------------------------------------------- zero up-crossing
@pytest.mark.parametrize("samples_per_period", [10.3, 57.1])
def test_zero_up_crossing_regular_wave_height_and_period_within_1pct(samples_per_period):
    T, a = 1.3, 0.05
    dt = T / samples_per_period                   # incommensurate: crests fall between samples
    t = np.arange(0.0, 40.0 * T + 0.37, dt)
    eta = a * np.cos(2 * np.pi * t / T + 0.37) + 0.012      # mean level offset removed
    s = waves.zero_up_crossing(t, eta)
    assert s.n_waves == 39
    for H in (s.H_max, s.H_mean, s.H_1_3, s.H_1_10, s.H_1_20, s.heights.min()):
        assert _rel(H, 2 * a) < 0.01
    for Tw in (s.T_H_max, s.T_mean, s.T_1_3, s.T_1_10, s.T_1_20, s.periods.min(), s.periods.max()):
        assert _rel(Tw, T) < 0.01


def test_zero_up_crossing_demean_handles_surface_given_as_absolute_level():
    T, a, h = 1.1, 0.03, 0.6                      # free-surface height above the bed: h + eta
    t = np.arange(0.0, 20.0 * T, 0.013)
    y = h + a * np.cos(2 * np.pi * t / T)
    assert waves.zero_up_crossing(t, y, demean=False).n_waves == 0
    s = waves.zero_up_crossing(t, y)
    assert s.n_waves == 19 and _rel(s.H_mean, 2 * a) < 0.01 and _rel(s.T_mean, T) < 0.01


def _wave_train(heights, periods, dt):
    """One sine cycle (H/2) sin(2 pi tau / T) per wave, starting at an up-crossing."""
    starts = np.concatenate([[0.0], np.cumsum(periods)])
    t = np.arange(-0.25, starts[-1] + 0.2, dt)
    eta = 0.01 * np.sin(2 * np.pi * np.where(t < 0, t, t - starts[-1]))  # lead-in trough, closing crest
    for H, T, t0 in zip(heights, periods, starts[:-1]):
        inside = (t >= t0) & (t < t0 + T)
        eta[inside] = 0.5 * H * np.sin(2 * np.pi * (t[inside] - t0) / T)
    return t, eta


def test_zero_up_crossing_statistics_of_a_known_wave_train():
    rng = np.random.default_rng(3)
    perm = rng.permutation(30)
    H = (0.02 + 0.002 * np.arange(30))[perm]
    T = (0.8 + 0.015 * np.arange(30))[rng.permutation(30)]
    t, eta = _wave_train(H, T, 1e-3)
    s = waves.zero_up_crossing(t, eta, demean=False)
    assert s.n_waves == 30
    np.testing.assert_allclose(s.heights, H, rtol=0.01)
    np.testing.assert_allclose(s.periods, T, rtol=0.01)
    order = np.argsort(H)[::-1]
    expected = {"H_max": H[order[0]], "T_H_max": T[order[0]], "H_mean": H.mean(), "T_mean": T.mean(),
                "H_1_3": H[order[:10]].mean(), "T_1_3": T[order[:10]].mean(),
                "H_1_10": H[order[:3]].mean(), "T_1_10": T[order[:3]].mean(),
                "H_1_20": H[order[0]], "T_1_20": T[order[0]]}
    got = s.as_dict()
    for name, value in expected.items():
        assert _rel(got[name], value) < 0.01, name


def test_zero_up_crossing_skip_and_time_window_drop_waves():
    H = np.full(20, 0.1)
    T = np.full(20, 1.0)
    H[:3] = 0.02                                  # small start-up waves
    t, eta = _wave_train(H, T, 1e-3)
    assert waves.zero_up_crossing(t, eta, demean=False).n_waves == 20
    s = waves.zero_up_crossing(t, eta, demean=False, skip=3)
    assert s.n_waves == 17 and _rel(s.H_mean, 0.1) < 0.01
    w = waves.zero_up_crossing(t, eta, demean=False, t_start=2.5, t_end=12.5)
    assert w.n_waves == 9 and _rel(w.crossing_times[0], 3.0) < 0.01


def test_first_harmonic_height_ignores_noise_and_a_bound_harmonic_that_raise_the_crest_to_trough_height():
    # H 0.015 m at T 1.5 s plus a second harmonic (Stokes-like, 20 % of the amplitude) and white
    # noise of 1.5 mm std (the MPS gauge at dp 0.02): crest-to-trough heights read high, the
    # first harmonic is the 0.015 m put in
    rng = np.random.default_rng(3)
    T, H = 1.5, 0.015
    t = np.arange(0.0, 6 * T, 0.01)
    w = 2 * np.pi / T
    eta = 0.5 * H * np.cos(w * t - 0.4) + 0.1 * H * np.cos(2 * w * t) + 0.0015 * rng.standard_normal(t.size)
    zc = waves.zero_up_crossing(t, eta, hysteresis=0.004).H_mean
    fh = waves.first_harmonic_height(t, eta, T)
    print(f"zero-crossing H {zc:.4f}, first harmonic {fh:.4f} (put in {H})")
    assert zc > 1.1 * H
    assert abs(fh / H - 1) < 0.01
    assert waves.first_harmonic_height(t, 0.02 + 0.5 * H * np.sin(w * t), T, t_start=3.0) == pytest.approx(H, rel=1e-9)
    with pytest.raises(ValueError, match="less than one period"):
        waves.first_harmonic_height(t, eta, T, t_start=8.0)


def test_zero_up_crossing_hysteresis_ignores_noise_crossings():
    T, a, noise = 1.3, 0.05, 0.03 * 0.05
    t = np.arange(0.0, 30.0 * T + 0.5, 0.002)
    rng = np.random.default_rng(0)
    eta = a * np.sin(2 * np.pi * t / T - 0.3) + rng.uniform(-noise, noise, t.size)
    assert waves.zero_up_crossing(t, eta).n_waves > 30          # noise alone adds waves
    s = waves.zero_up_crossing(t, eta, hysteresis=0.2 * a)
    assert s.n_waves == 30
    assert _rel(s.T_mean, T) < 0.01
    assert abs(s.H_mean - 2 * a) <= 2 * noise


def _narrow_band_sea(seed, n=2 ** 18, dt=0.1, f_peak=1.0, rel_width=0.05):
    """Random-phase sea with a Gaussian spectrum of width rel_width f_peak (narrow band);
    returns t, eta, m0, m2 of the discrete spectrum (exact moments of the periodic record)."""
    f = np.fft.rfftfreq(n, dt)
    S = np.exp(-0.5 * ((f - f_peak) / (rel_width * f_peak)) ** 2)
    amp = np.sqrt(2 * S * f[1])
    amp[0] = amp[-1] = 0.0
    phase = np.random.default_rng(seed).uniform(0, 2 * np.pi, f.size)
    eta = np.fft.irfft(amp * np.exp(1j * phase) * n / 2, n)
    return np.arange(n) * dt, eta, 0.5 * np.sum(amp ** 2), 0.5 * np.sum(amp ** 2 * f ** 2)


def test_zero_up_crossing_narrow_band_sea_follows_rayleigh_heights():
    # ~26 000 waves. Rayleigh (Longuet-Higgins 1952): Hmean = sqrt(2 pi m0), H1/3 = 4.004
    # sqrt(m0), H1/10 = 5.090 sqrt(m0); mean period = Tz = sqrt(m0/m2) (Rice 1944). Observed
    # scatter over seeds is < 1.5 %; tolerances: 3 % (Hmean, H1/3), 5 % (H1/10), 2 % (Tz).
    t, eta, m0, m2 = _narrow_band_sea(seed=1)
    s = waves.zero_up_crossing(t, eta)
    r = np.sqrt(m0)
    assert s.n_waves > 20000
    assert _rel(s.H_mean, np.sqrt(2 * np.pi * m0)) < 0.03
    assert _rel(s.H_1_3, 4.004 * r) < 0.03
    assert _rel(s.H_1_10, 5.090 * r) < 0.05
    assert _rel(s.T_mean, np.sqrt(m0 / m2)) < 0.02


def test_spectral_height_is_4_sqrt_m0_of_a_random_sea_and_sqrt2_H_of_a_regular_wave_within_1pct():
    # the narrow-band sea's m0 is exact for its periodic record; a regular wave of height H on a
    # still level of 0.3 m, sampled unevenly over whole periods, has m0 = H^2 / 8
    t, eta, m0, _ = _narrow_band_sea(seed=2)
    assert _rel(waves.spectral_height(t, eta), 4.0 * np.sqrt(m0)) < 0.01
    T, H = 1.5, 0.04
    tr = np.sort(np.random.default_rng(0).uniform(0.0, 20 * T, 40000))
    tr[0], tr[-1] = 0.0, 20 * T
    Hm0 = waves.spectral_height(tr, 0.3 + 0.5 * H * np.sin(2 * np.pi * tr / T))
    print(f"regular wave H {H}: H_m0 {Hm0:.5f} (sqrt 2 H = {np.sqrt(2) * H:.5f})")
    assert _rel(Hm0, np.sqrt(2.0) * H) < 0.01
    with pytest.raises(ValueError, match="fewer than 3 samples"):
        waves.spectral_height(tr, tr, t_start=31.0)


# ---------------------------------------------------------------- wavelength
def test_wavelength_from_profile_within_1pct_with_offset_decay_and_unsorted_points():
    L, a = 2.3, 0.03
    x = np.arange(0.0, 10.0, 0.01)
    eta = a * np.exp(-0.05 * x) * np.cos(2 * np.pi * x / L + 0.4) + 0.004
    order = np.random.default_rng(2).permutation(x.size)
    assert _rel(waves.wavelength_from_profile(x[order], eta[order]), L) < 0.01


def test_wavelength_from_noisy_profile_within_1pct_with_hysteresis():
    L, a = 1.56, 0.02
    x = np.arange(0.0, 8.0, 0.005)
    eta = a * np.cos(2 * np.pi * x / L - 1.0) + np.random.default_rng(4).uniform(-0.05, 0.05, x.size) * a
    assert _rel(waves.wavelength_from_profile(x, eta, hysteresis=0.3 * a), L) < 0.01


@pytest.mark.parametrize("dx_over_L, L_guess_over_L", [(0.3, None), (0.9, None), (1.7, 1.15)])
def test_phase_lag_wavelength_within_1pct(dx_over_L, L_guess_over_L):
    L, T, a = 1.9, 1.1, 0.04
    dx = dx_over_L * L
    rng = np.random.default_rng(5)
    t = np.sort(rng.uniform(0.0, 17.3, 3000))     # non-uniform, non-integer number of periods
    eta1 = a * np.cos(2 * np.pi * (1.0 / L - t / T)) + 0.01
    eta2 = a * np.cos(2 * np.pi * ((1.0 + dx) / L - t / T)) - 0.02
    L_guess = None if L_guess_over_L is None else L_guess_over_L * L
    assert _rel(waves.phase_lag_wavelength(t, eta1, eta2, dx, T, L_guess=L_guess), L) < 0.01


# ---------------------------------------------------------------- incident / reflected
H_DEPTH, T_REG, A_INC = 0.6, 1.2, 0.04


def _standing(t, x, Kr, components=((T_REG, A_INC, 0.7),)):
    """Sum over (T, a_i, phi) of a_i cos(kx - wt) + Kr a_i cos(kx + wt + phi)."""
    eta = np.zeros_like(t)
    for (T, a, phi), kr in zip(components, np.broadcast_to(Kr, len(components))):
        k, w = waves.dispersion_wavenumber(T, H_DEPTH), 2 * np.pi / T
        eta += a * np.cos(k * x - w * t) + kr * a * np.cos(k * x + w * t + phi)
    return eta


def _assert_separation(r, Kr, H_inc):
    assert abs(r.Kr - Kr) < 0.01 * max(Kr, 1.0)                 # 1 % of Kr (absolute near 0)
    if Kr > 0:
        assert _rel(r.Kr, Kr) < 0.01
    assert _rel(r.H_incident, H_inc) < 0.01


@pytest.mark.parametrize("Kr", [0.0, 0.3, 0.9])
def test_goda_suzuki_recovers_reflection_coefficient_within_1pct(Kr):
    L = waves.wavelength(T_REG, H_DEPTH)
    x1, dx = 2.0, 0.25 * L
    t = np.arange(0.0, 30 * T_REG, 0.01)          # whole periods
    r = waves.goda_suzuki(t, _standing(t, x1, Kr), _standing(t, x1 + dx, Kr), dx, H_DEPTH)
    _assert_separation(r, Kr, 2 * A_INC)
    assert abs(r.H_reflected - Kr * 2 * A_INC) < 0.01 * 2 * A_INC


@pytest.mark.parametrize("Kr", [0.0, 0.3, 0.9])
def test_goda_suzuki_with_period_handles_partial_period_and_non_uniform_record(Kr):
    L = waves.wavelength(T_REG, H_DEPTH)
    x1, dx = 3.1, 0.2 * L
    t = np.arange(0.0, 31.7, 0.01)
    t = t + np.random.default_rng(6).uniform(-0.3, 0.3, t.size) * 0.01
    r = waves.goda_suzuki(t, _standing(t, x1, Kr), _standing(t, x1 + dx, Kr), dx, H_DEPTH,
                          T=T_REG, t_start=2.3)
    _assert_separation(r, Kr, 2 * A_INC)


@pytest.mark.parametrize("Kr", [0.0, 0.3, 0.9])
def test_mansard_funke_recovers_reflection_coefficient_within_1pct(Kr):
    L = waves.wavelength(T_REG, H_DEPTH)
    xs = (4.0, 4.0 + 0.1 * L, 4.0 + 0.27 * L)
    t = np.arange(0.0, 29.9, 0.01)
    r = waves.mansard_funke(t, *[_standing(t, x, Kr) for x in xs], *xs, H_DEPTH, T=T_REG)
    _assert_separation(r, Kr, 2 * A_INC)


def test_mansard_funke_bichromatic_energy_reflection_and_per_frequency_amplitudes():
    comps = ((1.0, 0.03, 0.2), (1.25, 0.02, -1.1))               # 1.0 and 0.8 Hz
    Krs = (0.5, 0.2)
    xs = (1.0, 1.17, 1.45)
    t = np.arange(0.0, 20.0, 0.01)                # whole periods of both
    r = waves.mansard_funke(t, *[_standing(t, x, Krs, comps) for x in xs], *xs, H_DEPTH)
    assert r.f_band == pytest.approx((0.5, 1.5))  # band around the 1.0 Hz peak
    a_i = np.array([c[1] for c in comps])
    a_r = a_i * np.array(Krs)
    assert _rel(r.Kr, np.sqrt(np.sum(a_r ** 2) / np.sum(a_i ** 2))) < 0.01
    assert _rel(r.H_incident, np.sqrt(8 * 0.5 * np.sum(a_i ** 2))) < 0.01
    for T, a, _ in comps:
        j = np.argmin(np.abs(r.frequencies - 1.0 / T))
        assert abs(r.frequencies[j] - 1.0 / T) < 1e-9
        assert _rel(abs(r.Z_incident[j]), a) < 0.01


def _decaying(t, x, Kr, delta, x0, phi=0.7):
    """Incident a exp(-delta (x - x0)) cos(kx - wt) plus reflected Kr a exp(+delta (x - x0))
    cos(kx + wt + phi): both lose amplitude at delta [1/m] along their way."""
    k, w = waves.dispersion_wavenumber(T_REG, H_DEPTH), 2 * np.pi / T_REG
    d = x - x0
    return A_INC * np.exp(-delta * d) * np.cos(k * x - w * t) + \
        Kr * A_INC * np.exp(delta * d) * np.cos(k * x + w * t + phi)


@pytest.mark.parametrize("Kr", [0.0, 0.05, 0.5])
def test_decaying_separation_recovers_reflection_and_decay_rate_within_1pct(Kr):
    # a flume losing 4.3 % of height over a quarter wavelength (the coarse SPH flume's rate)
    L = waves.wavelength(T_REG, H_DEPTH)
    delta = 0.07
    xs = 1.6 + np.array([0.0, 0.1, 0.25, 0.4, 0.5]) * L
    t = np.arange(0.0, 30 * T_REG, 0.01)
    r = waves.separate_waves(t, [_decaying(t, x, Kr, delta, xs[0]) for x in xs], xs, H_DEPTH, decay="fit",
                             T=T_REG)
    print(f"Kr {Kr}: fitted Kr {r.Kr:.4f}, decay {r.decay:.4f} 1/m (true {delta})")
    assert abs(r.Kr - Kr) < 0.01 * max(Kr, 1.0)
    if Kr > 0:
        assert _rel(r.Kr, Kr) < 0.01
    assert _rel(r.decay, delta) < 0.01
    assert _rel(r.H_incident, 2 * A_INC) < 0.01
    # two-gauge separation that ignores the decay reads a reflection where there is none
    dx = 0.25 * L
    gs = waves.goda_suzuki(t, _decaying(t, xs[0], 0.0, delta, xs[0]), _decaying(t, xs[0] + dx, 0.0, delta, xs[0]),
                           dx, H_DEPTH, T=T_REG)
    eps = 1 - np.exp(-delta * dx)
    print(f"Goda-Suzuki on a decaying wave without reflection: Kr {gs.Kr:.4f} (estimate eps/2 = {eps / 2:.4f})")
    assert abs(gs.Kr - eps / 2) < 0.2 * eps / 2


@pytest.mark.parametrize("Kr", [0.0, 0.3, 0.9])
def test_five_gauge_least_squares_recovers_reflection_coefficient_within_1pct(Kr):
    L = waves.wavelength(T_REG, H_DEPTH)
    xs = 1.4 + np.array([0.0, 0.1, 0.25, 0.4, 0.5]) * L
    t = np.arange(0.0, 29.9, 0.01)
    r = waves.separate_waves(t, [_standing(t, x, Kr) for x in xs], xs, H_DEPTH, T=T_REG)
    _assert_separation(r, Kr, 2 * A_INC)
    assert r.decay == 0.0


def test_decay_fit_needs_three_gauges():
    t = np.arange(0.0, 30 * T_REG, 0.01)
    with pytest.raises(ValueError, match="three gauges"):
        waves.separate_waves(t, [_standing(t, 0.0, 0.3), _standing(t, 0.3, 0.3)], [0.0, 0.3], H_DEPTH, decay="fit")


def test_goda_suzuki_rejects_half_wavelength_spacing():
    L = waves.wavelength(T_REG, H_DEPTH)
    t = np.arange(0.0, 30 * T_REG, 0.01)
    dx = 0.5 * L                                  # k dx = pi: gauges cannot separate the waves
    with pytest.raises(ValueError):
        waves.goda_suzuki(t, _standing(t, 0.0, 0.3), _standing(t, dx, 0.3), dx, H_DEPTH,
                          f_band=(0.95 / T_REG, 1.05 / T_REG))


# ---------------------------------------------------------------- decay along the flume
def test_height_decay_exponential_fit_recovers_rate_and_loss_over_distance():
    x = np.array([2.0, 4.0, 7.0, 11.0, 15.0])
    fit = waves.height_decay(x, 0.12 * np.exp(-0.015 * x))
    assert _rel(fit.rate, 0.015) < 1e-6
    assert _rel(fit.H0, 0.12 * np.exp(-0.03)) < 1e-6
    assert _rel(fit.fraction_lost(10.0), 1 - np.exp(-0.15)) < 0.01
    assert _rel(fit.fraction_per_metre, 1 - np.exp(-0.015)) < 0.01


def test_height_decay_linear_fit_recovers_slope():
    x = np.array([1.0, 3.0, 6.0, 10.0])
    fit = waves.height_decay(x, 0.1 - 0.001 * x, model="linear")
    assert _rel(fit.H0, 0.099) < 1e-9
    assert _rel(fit.fraction_lost(5.0), 0.005 / 0.099) < 0.01
    assert _rel(fit.height_at(10.0), 0.09) < 1e-9


def test_gauge_rms_error_of_a_phase_shifted_sine_is_its_analytic_value():
    """eta = a sin(w t) against a sin(w t + phi): RMS difference sqrt(2) a |sin(phi / 2)|, mean
    height 2 a; a window past the simulated record gives NaN."""
    from pcbench.analysis.waves import gauge_rms_error
    a, T, phi = 0.02, 1.0, 0.3
    t = np.linspace(0.0, 10.0, 10001)
    sim = a * np.sin(2 * np.pi * t / T + phi)
    exp = a * np.sin(2 * np.pi * t / T)
    e = gauge_rms_error(t, sim, t, exp, 2.0, 8.0)
    assert e["H_exp"] == pytest.approx(2 * a, rel=1e-3)
    assert e["rms"] == pytest.approx(np.sqrt(2) * a * abs(np.sin(phi / 2)), rel=1e-3)
    assert e["rms_over_H"] == pytest.approx(e["rms"] / e["H_exp"])
    assert np.isnan(gauge_rms_error(t[:1000], sim[:1000], t, exp, 2.0, 8.0)["rms"])
