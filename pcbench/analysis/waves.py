"""Wave analysis for a 2D numerical wave flume driven by a piston wave maker.

Linear dispersion, the piston transfer function, the breaking limit, zero up-crossing
statistics, wavelength from a profile or from two gauges, incident/reflected separation with
two or three gauges, and wave height decay along the flume. SI units throughout. Time series
are arrays (t, eta) with eta the free-surface elevation; the incident wave travels towards +x
(away from the wave maker). Functions that need uniform sampling (FFT) interpolate a
non-uniform t linearly onto a uniform grid with the same number of samples.
"""
from __future__ import annotations

from dataclasses import dataclass

import numpy as np

G = 9.81


# ------------------------------------------------------------------ helpers
def _out(x):
    x = np.asarray(x, dtype=float)
    return float(x) if x.ndim == 0 else x


def _window(t, series, t_start=None, t_end=None):
    """Samples with t_start <= t <= t_end, as float arrays; checks t is strictly increasing."""
    t = np.asarray(t, dtype=float)
    series = [np.asarray(s, dtype=float) for s in series]
    if t.ndim != 1 or any(s.shape != t.shape for s in series):
        raise ValueError("t and every series must be 1-D arrays of the same length")
    if np.any(np.diff(t) <= 0):
        raise ValueError("t must be strictly increasing")
    keep = np.ones(t.size, dtype=bool)
    if t_start is not None:
        keep &= t >= t_start
    if t_end is not None:
        keep &= t <= t_end
    if keep.sum() < 3:
        raise ValueError("fewer than 3 samples in the time window")
    return t[keep], [s[keep] for s in series]


def _uniform(t, series):
    """Resample onto a uniform grid (same count, same end points) when t is not uniform."""
    dt = np.diff(t)
    if np.ptp(dt) <= 1e-6 * dt.mean():
        return t, series
    tu = np.linspace(t[0], t[-1], t.size)
    return tu, [np.interp(tu, t, s) for s in series]


def _time_mean(t, y):
    """Time-weighted mean (trapezoid), correct for non-uniform sampling."""
    return float(np.sum(0.5 * (y[1:] + y[:-1]) * np.diff(t)) / (t[-1] - t[0]))


def _up_crossings(s, y, hysteresis=0.0):
    """Zero up-crossings of y(s): index i of the sample before each crossing and its position,
    interpolated linearly between samples i and i+1.

    With hysteresis > 0 a crossing counts only once y has gone below -hysteresis and then above
    +hysteresis (Schmitt trigger); the crossing kept is the last zero up-crossing before the
    rise above +hysteresis, so noise near zero gives no spurious waves.
    """
    state = np.where(y > hysteresis, 1, np.where(y < -hysteresis, -1, 0))
    decided = np.flatnonzero(state)
    st = state[decided]
    rises = decided[1:][(st[:-1] < 0) & (st[1:] > 0)]
    raw = np.flatnonzero((y[:-1] < 0) & (y[1:] >= 0))
    i = raw[np.searchsorted(raw, rises, side="left") - 1] if rises.size else raw[:0]
    s_cross = s[i] - y[i] * (s[i + 1] - s[i]) / (y[i + 1] - y[i])
    return i, s_cross


def _parabolic_extremum(s, y, m, sign):
    """Value at the vertex of the parabola through samples m-1, m, m+1 (three-point
    refinement of a sampled crest, sign=+1, or trough, sign=-1); the sample value where the
    parabola has the wrong curvature or its vertex lies outside [s[m-1], s[m+1]]."""
    n = y.size
    mm = np.clip(m, 1, n - 2)
    d1, d2 = s[mm] - s[mm - 1], s[mm + 1] - s[mm]
    s1, s2 = (y[mm] - y[mm - 1]) / d1, (y[mm + 1] - y[mm]) / d2
    curv = (s2 - s1) / (d1 + d2)                  # y = y_m + slope (s - s_m) + curv (s - s_m)^2
    slope = (s1 * d2 + s2 * d1) / (d1 + d2)
    with np.errstate(divide="ignore", invalid="ignore"):
        offset = -slope / (2.0 * curv)
        vertex = y[mm] - slope ** 2 / (4.0 * curv)
    ok = (m > 0) & (m < n - 1) & (sign * curv < 0) & (offset >= -d1) & (offset <= d2)
    return np.where(ok, vertex, y[m])


# ------------------------------------------------------------------ linear wave theory
def dispersion_wavenumber(T, h, g=G, tol=1e-14, max_iter=50):
    """Wavenumber k [1/m] of linear waves of period T [s] in depth h [m]; arrays broadcast.

    Solves omega^2 = g k tanh(k h) (Airy 1845) by Newton on x = k h, from the explicit
    start x0 = y / tanh(y^(3/4))^(2/3), y = omega^2 h / g (Fenton & McKee 1990).
    """
    T, h = np.broadcast_arrays(np.asarray(T, dtype=float), np.asarray(h, dtype=float))
    if np.any(T <= 0) or np.any(h <= 0):
        raise ValueError("T and h must be positive")
    y = (2.0 * np.pi / T) ** 2 * h / g
    x = y / np.tanh(y ** 0.75) ** (2.0 / 3.0)
    for _ in range(max_iter):
        th = np.tanh(x)
        step = (x * th - y) / (th + x * (1.0 - th ** 2))
        x = x - step
        if np.all(np.abs(step) <= tol * x):
            break
    return _out(x / h)


def wavelength(T, h, g=G):
    """Wavelength L = 2 pi / k [m] (linear dispersion, Airy 1845)."""
    return _out(2.0 * np.pi / np.asarray(dispersion_wavenumber(T, h, g)))


def celerity(T, h, g=G):
    """Phase speed c = omega / k [m/s] (Airy 1845)."""
    return _out(2.0 * np.pi / np.asarray(T, dtype=float) / np.asarray(dispersion_wavenumber(T, h, g)))


def _group_to_phase_ratio(kh):
    """n = cg / c = (1 + 2kh / sinh(2kh)) / 2 (Stokes 1876; Rayleigh 1877), overflow-safe."""
    two_kh = 2.0 * np.asarray(kh, dtype=float)
    with np.errstate(divide="ignore", invalid="ignore", over="ignore"):
        ratio = np.where(two_kh > 0, two_kh / np.sinh(np.minimum(two_kh, 700.0)), 1.0)
    return 0.5 * (1.0 + ratio)


def group_velocity(T, h, g=G):
    """Group velocity cg = n c [m/s], n = (1 + 2kh / sinh 2kh) / 2 (Rayleigh 1877)."""
    k = np.asarray(dispersion_wavenumber(T, h, g))
    return _out(_group_to_phase_ratio(k * np.asarray(h, dtype=float)) * np.asarray(celerity(T, h, g)))


def biesel_height_to_stroke(kh):
    """First-order piston wave maker transfer function H/S (Biesel & Suquet 1951):

    H/S = 2 (cosh 2kh - 1) / (sinh 2kh + 2kh) (thesis eq. 61) = 4 sinh^2 kh / (sinh 2kh + 2kh)
        = tanh(kh) / n,
    the last form (n = cg / c) being overflow-free; H/S -> kh in shallow water, -> 2 in deep.
    """
    kh = np.asarray(kh, dtype=float)
    return _out(np.tanh(kh) / _group_to_phase_ratio(kh))


def stroke_for_height(H, T, h, g=G):
    """Piston stroke S [m] (full excursion, twice the amplitude) giving height H in depth h
    (Biesel & Suquet 1951)."""
    kh = np.asarray(dispersion_wavenumber(T, h, g)) * np.asarray(h, dtype=float)
    return _out(np.asarray(H, dtype=float) / np.asarray(biesel_height_to_stroke(kh)))


def breaking_height(T, h, g=G):
    """Limiting height H_b = 0.142 L tanh(kh) (Miche 1944); 0.142 L in deep water,
    0.142 * 2 pi h = 0.89 h in shallow water."""
    k = np.asarray(dispersion_wavenumber(T, h, g))
    return _out(0.142 * 2.0 * np.pi / k * np.tanh(k * np.asarray(h, dtype=float)))


# ------------------------------------------------------------------ zero up-crossing analysis
@dataclass(frozen=True)
class WaveStatistics:
    """Zero up-crossing statistics; H_1_3 is the mean of the highest third of the waves and
    T_1_3 the mean period of those same waves (likewise 1/10, 1/20; T_H_max of the highest)."""
    n_waves: int
    H_max: float
    H_mean: float
    H_1_3: float
    H_1_10: float
    H_1_20: float
    T_H_max: float
    T_mean: float
    T_1_3: float
    T_1_10: float
    T_1_20: float
    heights: np.ndarray
    periods: np.ndarray
    crossing_times: np.ndarray

    def as_dict(self) -> dict:
        """Scalar statistics only."""
        return {k: getattr(self, k) for k in ("n_waves", "H_max", "H_mean", "H_1_3", "H_1_10",
                                              "H_1_20", "T_H_max", "T_mean", "T_1_3", "T_1_10",
                                              "T_1_20")}


def zero_up_crossing(t, eta, skip=0, demean=True, t_start=None, t_end=None, hysteresis=0.0,
                     refine_extrema=True) -> WaveStatistics:
    """Individual waves between successive zero up-crossings (IAHR/PIANC 1986 definition).

    Crossing times are interpolated linearly; a wave's height is crest (max) minus trough (min)
    between its two crossings, its period the crossing interval. With refine_extrema the
    sampled crest and trough are refined by a three-point parabola. demean removes the
    time-mean of eta over the window first; skip drops the first waves (start-up transient);
    hysteresis [m] ignores crossings due to noise smaller than it. t may be non-uniform.
    """
    t, (eta,) = _window(t, [eta], t_start, t_end)
    if demean:
        eta = eta - _time_mean(t, eta)
    i, tc = _up_crossings(t, eta, hysteresis)
    if i.size >= 2:
        starts = i + 1                            # wave j: samples i_j + 1 ... i_{j+1}
        lengths = np.diff(np.append(starts, eta.size))
        crest_val = np.maximum.reduceat(eta, starts)
        trough_val = np.minimum.reduceat(eta, starts)
        if refine_extrema:
            seg = eta[starts[0]:]                 # first sample of each extreme value
            idx = np.arange(starts[0], eta.size)
            big = eta.size
            crest_at = np.minimum.reduceat(
                np.where(seg == np.repeat(crest_val, lengths), idx, big), starts - starts[0])
            trough_at = np.minimum.reduceat(
                np.where(seg == np.repeat(trough_val, lengths), idx, big), starts - starts[0])
            crest_val = _parabolic_extremum(t, eta, crest_at, +1)
            trough_val = _parabolic_extremum(t, eta, trough_at, -1)
        H = (crest_val - trough_val)[:-1]
        T = np.diff(tc)
    else:
        H = T = np.empty(0)
    H, T, tc = H[skip:], T[skip:], tc[skip:]
    n = H.size
    if n == 0:
        nan = float("nan")
        return WaveStatistics(0, nan, nan, nan, nan, nan, nan, nan, nan, nan, nan, H, T, tc)
    order = np.argsort(-H, kind="stable")
    top = {d: order[:max(1, n // d)] for d in (3, 10, 20)}
    return WaveStatistics(
        n_waves=n, H_max=float(H[order[0]]), H_mean=float(H.mean()),
        H_1_3=float(H[top[3]].mean()), H_1_10=float(H[top[10]].mean()),
        H_1_20=float(H[top[20]].mean()),
        T_H_max=float(T[order[0]]), T_mean=float(T.mean()),
        T_1_3=float(T[top[3]].mean()), T_1_10=float(T[top[10]].mean()),
        T_1_20=float(T[top[20]].mean()),
        heights=H, periods=T, crossing_times=tc)


# ------------------------------------------------------------------ wavelength
def wavelength_from_profile(x, eta, demean=True, hysteresis=0.0, x_start=None, x_end=None):
    """Wavelength [m] from a free-surface profile eta(x) (e.g. a snapshot's top surface).

    L = mean distance between successive zero crossings of the same kind, up- and
    down-crossings pooled: L = (sum of first-to-last spans) / (number of intervals). Same-kind
    spacing does not depend on an offset of the mean level (the offset shifts up- and
    down-crossings in opposite directions), and pooling both kinds halves the weight of each
    end point. Points are sorted by x; hysteresis [m] rejects noise crossings.
    """
    x = np.asarray(x, dtype=float)
    eta = np.asarray(eta, dtype=float)
    order = np.argsort(x, kind="stable")
    x, (eta,) = _window(x[order], [eta[order]], x_start, x_end)
    if demean:
        eta = eta - _time_mean(x, eta)
    span, intervals = 0.0, 0
    for sign in (+1.0, -1.0):
        _, xc = _up_crossings(x, sign * eta, hysteresis)
        if xc.size >= 2:
            span += xc[-1] - xc[0]
            intervals += xc.size - 1
    if intervals == 0:
        raise ValueError("the profile holds less than one wavelength")
    return span / intervals


def _harmonic_phase(t, eta, omega):
    """Phase theta of the least-squares fit eta ~ A cos(omega t - theta) + c."""
    basis = np.column_stack([np.cos(omega * t), np.sin(omega * t), np.ones_like(t)])
    (a, b, _), *_ = np.linalg.lstsq(basis, eta, rcond=None)
    return np.arctan2(b, a)


def first_harmonic_height(t, eta, T, t_start=None, t_end=None):
    """Height 2 A of the first harmonic at the piston period T: the least-squares fit
    eta ~ A cos(2 pi t / T - theta) + c over the window (whole periods are best). This is the
    quantity of first-order theory (Biesel's H / S, thesis eq 61): unlike the zero up-crossing
    crest-to-trough height it is not raised by free-surface noise or bound higher harmonics."""
    t, (eta,) = _window(t, [eta], t_start, t_end)
    if t.size < 4 or t[-1] - t[0] < T:
        raise ValueError(f"the window holds less than one period T = {T:g} s")
    omega = 2.0 * np.pi / T
    basis = np.column_stack([np.cos(omega * t), np.sin(omega * t), np.ones_like(t)])
    (a, b, _), *_ = np.linalg.lstsq(basis, eta, rcond=None)
    return float(2.0 * np.hypot(a, b))


def spectral_height(t, eta, t_start=None, t_end=None):
    """Spectral significant wave height H_m0 = 4 sqrt(m0) [m], m0 the (time-weighted) variance of
    the demeaned elevation over the window (Goda 2000, Random Seas and Design of Maritime
    Structures, 2.4): close to H1/3 for a narrow-banded sea and sqrt(2) H for a regular wave.
    It counts no crossings, so surface noise and the broken, irregular train behind a breaking
    wave raise it only by their variance."""
    t, (eta,) = _window(t, [eta], t_start, t_end)
    dev = eta - _time_mean(t, eta)
    return float(4.0 * np.sqrt(_time_mean(t, dev * dev)))


def phase_lag_wavelength(t, eta1, eta2, dx, T, L_guess=None, t_start=None, t_end=None):
    """Wavelength [m] from the phase lag of the fundamental between two gauges, gauge 2 at
    dx [m] downstream of gauge 1 (wave travelling from 1 to 2).

    Fits a cos(omega t) + b sin(omega t) + c at omega = 2 pi / T by least squares (any
    sampling); for eta = A cos(omega t - k x) the lag is k dx, so L = 2 pi dx / lag. The lag is
    taken in (0, 2 pi] (valid for dx < L) unless L_guess picks the 2 pi branch nearest to
    2 pi dx / L_guess. A reflected wave biases the lag: use gauges in a progressive wave.
    """
    t, (eta1, eta2) = _window(t, [eta1, eta2], t_start, t_end)
    omega = 2.0 * np.pi / T
    lag = np.mod(_harmonic_phase(t, eta2, omega) - _harmonic_phase(t, eta1, omega), 2.0 * np.pi)
    if L_guess is not None:
        lag += 2.0 * np.pi * np.round((2.0 * np.pi * dx / L_guess - lag) / (2.0 * np.pi))
    elif lag == 0.0:
        lag = 2.0 * np.pi
    if lag <= 0.0:
        raise ValueError("phase lag is not positive: check dx and L_guess")
    return float(2.0 * np.pi * dx / lag)


# ------------------------------------------------------------------ incident / reflected waves
@dataclass(frozen=True)
class ReflectionAnalysis:
    """Incident and reflected waves from gauge records.

    H_incident = sqrt(8 m0_incident): the height of the regular wave carrying the band's
    energy (equals 2 a for a regular wave of amplitude a; for an irregular sea the spectral
    height is Hm0 = 4 sqrt(m0)). Kr = sqrt(m0_reflected / m0_incident) = H_reflected / H_incident.
    Z_* are complex amplitudes per frequency: eta_I(x, t) = Re[Z_incident exp(i(omega t - k x))],
    eta_R(x, t) = Re[Z_reflected exp(i(omega t + k x))], x from the first gauge; with a decay
    rate delta [1/m] the incident amplitude carries exp(-delta x), the reflected exp(+delta x),
    both referred to the first gauge.
    """
    H_incident: float
    H_reflected: float
    Kr: float
    m0_incident: float
    m0_reflected: float
    f_band: tuple
    frequencies: np.ndarray
    Z_incident: np.ndarray
    Z_reflected: np.ndarray
    skipped_frequencies: np.ndarray
    decay: float = 0.0

    @property
    def Hm0_incident(self) -> float:
        return float(4.0 * np.sqrt(self.m0_incident))

    @property
    def Hm0_reflected(self) -> float:
        return float(4.0 * np.sqrt(self.m0_reflected))


def _spectra(t, etas, T, t_start, t_end, f_band, h, g):
    """Window, uniform resampling, integer number of periods (T) and FFT of the gauge records;
    the complex amplitudes Zhat (gauges, frequencies) and wavenumbers of the analysis band."""
    t, etas = _window(t, etas, t_start, t_end)
    t, etas = _uniform(t, etas)
    dt = t[1] - t[0]
    n = t.size
    if T is not None:                             # keep an integer number of periods: no leakage
        n_periods = int(np.floor(n * dt / T + 1e-9))
        if n_periods < 1:
            raise ValueError("the time window is shorter than one period T")
        n = min(n, int(round(n_periods * T / dt)))
    eta = np.array([e[:n] - e[:n].mean() for e in etas])
    X = np.fft.rfft(eta, axis=1)
    f = np.fft.rfftfreq(n, dt)
    Zhat = 2.0 * X / n                            # eta = Re[Zhat exp(i omega t)] per bin
    if f_band is None:
        if T is not None:
            f_peak = 1.0 / T
        else:
            power = np.mean(np.abs(X[:, 1:]) ** 2, axis=0)
            f_peak = f[1 + int(np.argmax(power))]
        f_band = (0.5 * f_peak, 1.5 * f_peak)
    band = (f > 0) & (f >= f_band[0]) & (f <= f_band[1]) & (f < 0.5 / dt)
    k = np.asarray(dispersion_wavenumber(1.0 / f[band], h, g)).reshape(-1)
    return f, band, k, Zhat[:, band].T, f_band   # Zb: (frequencies, gauges)


def _split(k, xs, Zb, decay, singular_margin):
    """Per-frequency least squares Zhat_p = Z_I a_p + Z_R b_p with a_p = exp(-i kappa x_p),
    b_p = exp(+i kappa x_p), kappa = k - i decay: both waves lose amplitude at `decay` [1/m]
    along their direction of travel (decay 0: Goda & Suzuki 1976, Mansard & Funke 1980).
    Normal equations [[a^H a, a^H b], [b^H a, b^H b]] [Z_I, Z_R] = [a^H Z, b^H Z]; frequencies
    whose two basis vectors are within cos(singular_margin pi) of parallel are skipped.
    Returns Z_I, Z_R, the mask of kept frequencies and the residual sum |Z - fit|^2."""
    kappa = k - 1j * decay
    a = np.exp(-1j * np.outer(kappa, xs))         # (frequencies, gauges)
    b = np.exp(+1j * np.outer(kappa, xs))
    aa = np.sum(np.abs(a) ** 2, axis=1)
    bb = np.sum(np.abs(b) ** 2, axis=1)
    ab = np.sum(np.conj(a) * b, axis=1)
    ok = np.abs(ab) / np.sqrt(aa * bb) <= np.cos(singular_margin * np.pi)
    if not np.any(ok):
        raise ValueError("no frequency in the band is resolvable with these gauge spacings")
    ra = np.sum(np.conj(a) * Zb, axis=1)
    rb = np.sum(np.conj(b) * Zb, axis=1)
    det = aa * bb - np.abs(ab) ** 2
    Z_I = (bb * ra - ab * rb) / det
    Z_R = (aa * rb - np.conj(ab) * ra) / det
    resid = float(np.sum(np.abs(Zb - Z_I[:, None] * a - Z_R[:, None] * b)[ok] ** 2))
    return Z_I, Z_R, ok, resid


def _fit_decay(k, xs, Zb, singular_margin):
    """The decay rate [1/m] that minimises the least-squares residual (needs >= 3 gauges): a
    scan over [0, 5 / span] (span: the gauges' extent), refined by golden section."""
    span = float(np.ptp(xs))
    grid = np.linspace(0.0, 5.0 / span, 101)
    res = [_split(k, xs, Zb, d, singular_margin)[3] for d in grid]
    i = int(np.argmin(res))
    lo, hi = grid[max(i - 1, 0)], grid[min(i + 1, grid.size - 1)]
    r = 0.5 * (np.sqrt(5.0) - 1.0)
    for _ in range(60):
        c, d = hi - r * (hi - lo), lo + r * (hi - lo)
        if _split(k, xs, Zb, c, singular_margin)[3] <= _split(k, xs, Zb, d, singular_margin)[3]:
            hi = d
        else:
            lo = c
    return 0.5 * (lo + hi)


def _separate(t, etas, xs, h, f_band, T, t_start, t_end, g, singular_margin, decay=0.0):
    """Least-squares split of P >= 2 gauge spectra into incident and reflected components
    (_split per frequency); decay 'fit' estimates the decay rate first (P >= 3)."""
    xs = np.asarray(xs, dtype=float)
    f, band, k, Zb, f_band = _spectra(t, etas, T, t_start, t_end, f_band, h, g)
    if isinstance(decay, str):
        if decay != "fit":
            raise ValueError(f"decay must be a rate in 1/m or 'fit', not {decay!r}")
        if xs.size < 3:
            raise ValueError("fitting the decay needs at least three gauges")
        decay = _fit_decay(k, xs, Zb, singular_margin)
    Z_I, Z_R, ok, _ = _split(k, xs, Zb, float(decay), singular_margin)
    Z_I, Z_R = Z_I[ok], Z_R[ok]
    m0_I = float(0.5 * np.sum(np.abs(Z_I) ** 2))  # variance of each component: |Z|^2 / 2
    m0_R = float(0.5 * np.sum(np.abs(Z_R) ** 2))
    return ReflectionAnalysis(
        H_incident=float(np.sqrt(8.0 * m0_I)), H_reflected=float(np.sqrt(8.0 * m0_R)),
        Kr=float(np.sqrt(m0_R / m0_I)) if m0_I > 0 else float("nan"),
        m0_incident=m0_I, m0_reflected=m0_R, f_band=(float(f_band[0]), float(f_band[1])),
        frequencies=f[band][ok], Z_incident=Z_I, Z_reflected=Z_R,
        skipped_frequencies=f[band][~ok], decay=float(decay))


def goda_suzuki(t, eta1, eta2, dx, h, f_band=None, T=None, t_start=None, t_end=None, g=G,
                singular_margin=0.1) -> ReflectionAnalysis:
    """Incident and reflected waves from two gauges dx [m] apart (gauge 2 downstream), depth h
    (Goda & Suzuki 1976; recommended 0.05 < dx / L < 0.45).

    FFT over the window [t_start, t_end]; T (regular wave) trims the window to an integer
    number of periods and centres the band on 1/T; f_band (Hz) defaults to 0.5-1.5 times the
    peak frequency. Heights and Kr are energy-based over the band (see ReflectionAnalysis).
    For a regular wave give T (or a window of whole periods): otherwise its energy leaks into
    neighbouring bins, which are separated with their own k, and Kr is biased (by ~0.1 for a
    25-period record).
    """
    return _separate(t, [eta1, eta2], [0.0, dx], h, f_band, T, t_start, t_end, g, singular_margin)


def mansard_funke(t, eta1, eta2, eta3, x1, x2, x3, h, f_band=None, T=None, t_start=None,
                  t_end=None, g=G, singular_margin=0.1) -> ReflectionAnalysis:
    """Incident and reflected waves from three gauges at x1, x2, x3 [m], by least squares per
    frequency (Mansard & Funke 1980; recommended x12 = L/10, L/6 < x13 < L/3, x13 != L/5,
    3L/10). Window, band and heights as in goda_suzuki."""
    x0 = float(x1)
    return _separate(t, [eta1, eta2, eta3], [0.0, x2 - x0, x3 - x0], h, f_band, T, t_start,
                     t_end, g, singular_margin)


def separate_waves(t, etas, xs, h, decay=0.0, f_band=None, T=None, t_start=None, t_end=None,
                      g=G, singular_margin=0.1) -> ReflectionAnalysis:
    """Incident and reflected waves from P >= 2 gauges at xs [m] by least squares per frequency
    (Mansard & Funke 1980 for any number of gauges; more gauges average out the noise of a
    numerical flume: at dp 0.02 two gauges read Kr 0.055 where five read 0.016). decay [1/m]:
    both waves lose amplitude at that rate along their direction of travel (complex wavenumber
    k - i decay); 'fit' takes the rate that minimises the residual (P >= 3). Ignoring a decay,
    a height loss eps between two gauges k dx apart reads as a reflection of about
    eps / (2 sin k dx), with no reflector at all. Window, band and heights as in goda_suzuki,
    referred to xs[0]; the rate used is in the result (decay)."""
    xs = np.asarray(xs, dtype=float)
    if len(etas) != xs.size:
        raise ValueError("one gauge record per position")
    return _separate(t, list(etas), xs - xs[0], h, f_band, T, t_start, t_end, g, singular_margin, decay)


# ------------------------------------------------------------------ decay along the flume
@dataclass(frozen=True)
class HeightDecay:
    """Fit of wave height along the flume, referred to x_ref.

    exponential: H(x) = H0 exp(-rate (x - x_ref)), rate [1/m];
    linear:      H(x) = H0 (1 - rate (x - x_ref)), rate [1/m] relative to H0.
    """
    model: str
    H0: float
    rate: float
    x_ref: float

    def height_at(self, x):
        d = np.asarray(x, dtype=float) - self.x_ref
        if self.model == "exponential":
            return _out(self.H0 * np.exp(-self.rate * d))
        return _out(self.H0 * (1.0 - self.rate * d))

    def fraction_lost(self, distance):
        """Relative height loss 1 - H(x_ref + distance) / H0 over a distance [m]."""
        return _out(1.0 - np.asarray(self.height_at(self.x_ref + np.asarray(distance, dtype=float))) / self.H0)

    @property
    def fraction_per_metre(self) -> float:
        return float(self.fraction_lost(1.0))


def height_decay(x_positions, heights, model="exponential", x_ref=None) -> HeightDecay:
    """Least-squares fit of wave heights measured at gauges x_positions [m].

    exponential: straight line through ln H (viscous boundary-layer damping gives an
    exponential decay, Hunt 1952); linear: straight line through H. x_ref defaults to the
    first gauge.
    """
    x = np.asarray(x_positions, dtype=float)
    H = np.asarray(heights, dtype=float)
    if x.size < 2 or x.shape != H.shape:
        raise ValueError("need at least two (x, H) pairs of equal length")
    x_ref = float(x[0] if x_ref is None else x_ref)
    if model == "exponential":
        if np.any(H <= 0):
            raise ValueError("heights must be positive for the exponential fit")
        slope, intercept = np.polyfit(x - x_ref, np.log(H), 1)
        return HeightDecay("exponential", float(np.exp(intercept)), float(-slope), x_ref)
    if model == "linear":
        slope, intercept = np.polyfit(x - x_ref, H, 1)
        return HeightDecay("linear", float(intercept), float(-slope / intercept), x_ref)
    raise ValueError(f"unknown model {model!r}: 'exponential' or 'linear'")
