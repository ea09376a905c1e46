"""Wave analysis for a 2D numerical wave flume driven by a piston wave maker.

Linear dispersion, the piston transfer function, the breaking limit, zero up-crossing
statistics, wavelength from a profile or from two gauges, incident/reflected separation with
two or three gauges, and wave height decay along the flume. SI units throughout. Time series
are arrays (t, eta) with eta the free-surface elevation; the incident wave travels towards +x
(away from the wave maker). Functions that need uniform sampling (FFT) interpolate a
non-uniform t linearly onto a uniform grid with the same number of samples.

``G`` = 9.81 m/s^2 is the default gravitational acceleration. The linear-theory functions
accept scalars or arrays (broadcast together) and return a float for scalar input, an array
otherwise.

Examples
--------
>>> from pcbench.analysis import waves
>>> round(waves.wavelength(1.0, 1.0), 3)          # T = 1 s, h = 1 m: deep water
1.56
>>> round(waves.stroke_for_height(0.1, 1.0, 1.0), 4)   # piston stroke for H = 0.1 m, m
0.0503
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
    r"""Wavenumber of linear waves of a period in a depth.

    Solves the dispersion relation :math:`\omega^2 = g k \tanh(k h)` (Airy 1845) by Newton
    iteration on ``x = k h``, from the explicit start
    ``x0 = y / tanh(y^(3/4))^(2/3)``, ``y = omega^2 h / g`` (Fenton & McKee 1990).

    Parameters
    ----------
    T : float or array_like
        Wave period, s.
    h : float or array_like
        Water depth, m (broadcast against `T`).
    g : float, optional
        Gravitational acceleration, m/s^2.
    tol : float, optional
        Relative tolerance on the Newton step.
    max_iter : int, optional
        Most Newton iterations.

    Returns
    -------
    float or numpy.ndarray
        Wavenumber k, 1/m.

    Raises
    ------
    ValueError
        When a period or depth is not positive.

    Examples
    --------
    >>> round(dispersion_wavenumber(1.0, 1.0), 4)
    4.0269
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
    """Wavelength ``L = 2 pi / k`` of linear waves (Airy 1845).

    Parameters
    ----------
    T : float or array_like
        Wave period, s.
    h : float or array_like
        Water depth, m.
    g : float, optional
        Gravitational acceleration, m/s^2.

    Returns
    -------
    float or numpy.ndarray
        Wavelength, m.

    Examples
    --------
    >>> wavelength([1.0, 2.0], 1.0).round(3)
    array([1.56 , 5.215])
    """
    return _out(2.0 * np.pi / np.asarray(dispersion_wavenumber(T, h, g)))


def celerity(T, h, g=G):
    """Phase speed ``c = omega / k`` of linear waves (Airy 1845).

    Parameters
    ----------
    T : float or array_like
        Wave period, s.
    h : float or array_like
        Water depth, m.
    g : float, optional
        Gravitational acceleration, m/s^2.

    Returns
    -------
    float or numpy.ndarray
        Phase speed, m/s.
    """
    return _out(2.0 * np.pi / np.asarray(T, dtype=float) / np.asarray(dispersion_wavenumber(T, h, g)))


def _group_to_phase_ratio(kh):
    """n = cg / c = (1 + 2kh / sinh(2kh)) / 2 (Stokes 1876; Rayleigh 1877), overflow-safe."""
    two_kh = 2.0 * np.asarray(kh, dtype=float)
    with np.errstate(divide="ignore", invalid="ignore", over="ignore"):
        ratio = np.where(two_kh > 0, two_kh / np.sinh(np.minimum(two_kh, 700.0)), 1.0)
    return 0.5 * (1.0 + ratio)


def group_velocity(T, h, g=G):
    """Group velocity ``cg = n c``, ``n = (1 + 2kh / sinh 2kh) / 2`` (Stokes 1876; Rayleigh 1877).

    Parameters
    ----------
    T : float or array_like
        Wave period, s.
    h : float or array_like
        Water depth, m.
    g : float, optional
        Gravitational acceleration, m/s^2.

    Returns
    -------
    float or numpy.ndarray
        Group velocity, m/s.

    Examples
    --------
    >>> round(group_velocity(1.0, 1.0), 4)     # deep water: half the phase speed 1.5603
    0.7842
    """
    k = np.asarray(dispersion_wavenumber(T, h, g))
    return _out(_group_to_phase_ratio(k * np.asarray(h, dtype=float)) * np.asarray(celerity(T, h, g)))


def biesel_height_to_stroke(kh):
    r"""First-order piston wave maker transfer function H/S (Biesel & Suquet 1951).

    .. math::

        \frac{H}{S} = \frac{2 (\cosh 2kh - 1)}{\sinh 2kh + 2kh}
                    = \frac{4 \sinh^2 kh}{\sinh 2kh + 2kh}
                    = \frac{\tanh kh}{n}

    (thesis eq. 61), the last form (``n = cg / c``) being overflow-free; H/S tends to kh in
    shallow water and to 2 in deep water.

    Parameters
    ----------
    kh : float or array_like
        Relative depth k h (wavenumber times depth), dimensionless.

    Returns
    -------
    float or numpy.ndarray
        H/S, the wave height over the piston stroke (full excursion), dimensionless.

    Examples
    --------
    >>> round(biesel_height_to_stroke(0.01), 4), round(biesel_height_to_stroke(10.0), 4)
    (0.01, 2.0)
    """
    kh = np.asarray(kh, dtype=float)
    return _out(np.tanh(kh) / _group_to_phase_ratio(kh))


def stroke_for_height(H, T, h, g=G):
    """Piston stroke that makes waves of a height (Biesel & Suquet 1951).

    Parameters
    ----------
    H : float or array_like
        Target wave height, m.
    T : float or array_like
        Wave period, s.
    h : float or array_like
        Water depth, m.
    g : float, optional
        Gravitational acceleration, m/s^2.

    Returns
    -------
    float or numpy.ndarray
        Stroke S (full excursion, twice the amplitude), m: ``H / (H/S)`` of
        :func:`biesel_height_to_stroke`.

    Examples
    --------
    >>> round(stroke_for_height(0.1, 1.0, 1.0), 4)
    0.0503
    """
    kh = np.asarray(dispersion_wavenumber(T, h, g)) * np.asarray(h, dtype=float)
    return _out(np.asarray(H, dtype=float) / np.asarray(biesel_height_to_stroke(kh)))


def breaking_height(T, h, g=G):
    """Limiting wave height ``H_b = 0.142 L tanh(kh)`` (Miche 1944).

    That is 0.142 L in deep water and ``0.142 2 pi h = 0.89 h`` in shallow water.

    Parameters
    ----------
    T : float or array_like
        Wave period, s.
    h : float or array_like
        Water depth, m.
    g : float, optional
        Gravitational acceleration, m/s^2.

    Returns
    -------
    float or numpy.ndarray
        Breaking height, m.

    Examples
    --------
    >>> round(breaking_height(1.0, 1.0), 4)
    0.2214
    """
    k = np.asarray(dispersion_wavenumber(T, h, g))
    return _out(0.142 * 2.0 * np.pi / k * np.tanh(k * np.asarray(h, dtype=float)))


# ------------------------------------------------------------------ zero up-crossing analysis
@dataclass(frozen=True)
class WaveStatistics:
    """Zero up-crossing statistics of a gauge record (:func:`zero_up_crossing`).

    Heights in m, periods and times in s; NaN for a record without a whole wave. ``H_1_3`` is
    the mean of the highest third of the waves and ``T_1_3`` the mean period of those same
    waves (likewise 1/10, 1/20); the highest fraction holds at least one wave.
    """

    #: Number of waves.
    n_waves: int
    #: Largest wave height, m.
    H_max: float
    #: Mean wave height, m.
    H_mean: float
    #: Mean height of the highest third of the waves, m.
    H_1_3: float
    #: Mean height of the highest tenth of the waves, m.
    H_1_10: float
    #: Mean height of the highest twentieth of the waves, m.
    H_1_20: float
    #: Period of the highest wave, s.
    T_H_max: float
    #: Mean period, s.
    T_mean: float
    #: Mean period of the highest third of the waves, s.
    T_1_3: float
    #: Mean period of the highest tenth of the waves, s.
    T_1_10: float
    #: Mean period of the highest twentieth of the waves, s.
    T_1_20: float
    #: Height of each wave, in order, m.
    heights: np.ndarray
    #: Period of each wave, in order, s.
    periods: np.ndarray
    #: Times of the zero up-crossings that bound the waves (``n_waves + 1`` of them when there
    #: is a wave).
    crossing_times: np.ndarray

    def as_dict(self) -> dict:
        """The scalar statistics only (no arrays).

        Returns
        -------
        dict
            ``n_waves``, ``H_max``, ``H_mean``, ``H_1_3``, ``H_1_10``, ``H_1_20``, ``T_H_max``,
            ``T_mean``, ``T_1_3``, ``T_1_10``, ``T_1_20``.
        """
        return {k: getattr(self, k) for k in ("n_waves", "H_max", "H_mean", "H_1_3", "H_1_10",
                                              "H_1_20", "T_H_max", "T_mean", "T_1_3", "T_1_10",
                                              "T_1_20")}


def zero_up_crossing(t, eta, skip=0, demean=True, t_start=None, t_end=None, hysteresis=0.0,
                     refine_extrema=True) -> WaveStatistics:
    """Individual waves between successive zero up-crossings (IAHR/PIANC 1986 definition).

    Crossing times are interpolated linearly; a wave's height is crest (max) minus trough (min)
    between its two crossings, its period the crossing interval. `t` may be non-uniform.

    Parameters
    ----------
    t : array_like
        Sample times, s, strictly increasing.
    eta : array_like
        Free-surface elevation, m.
    skip : int, optional
        Waves dropped at the start (start-up transient).
    demean : bool, optional
        Remove the time-mean of eta over the window first.
    t_start, t_end : float, optional
        The analysis window, s; default the whole record.
    hysteresis : float, optional
        m: a crossing counts only once eta has gone below ``-hysteresis`` and then above
        ``+hysteresis``, so noise smaller than it makes no spurious waves.
    refine_extrema : bool, optional
        Refine the sampled crest and trough by a three-point parabola.

    Returns
    -------
    WaveStatistics
        Heights and periods of the waves and their statistics.

    Raises
    ------
    ValueError
        When `t` and `eta` differ in shape, `t` is not strictly increasing, or the window holds
        fewer than 3 samples.

    Examples
    --------
    >>> import numpy as np
    >>> t = np.arange(0.0, 20.0, 0.01)
    >>> st = zero_up_crossing(t, 0.05 * np.cos(2 * np.pi * t))
    >>> st.n_waves, round(st.H_mean, 4), round(st.T_mean, 4)
    (19, 0.1, 1.0)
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
def gauge_rms_error(t_sim, eta_sim, t_exp, eta_exp, t_start, t_end, min_samples=10):
    """RMS difference of a simulated elevation record from a measured one over a window, relative
    to the measured mean zero up-crossing height.

    Parameters
    ----------
    t_sim, eta_sim : array_like
        The simulated gauge (s, m), interpolated linearly to the measured times.
    t_exp, eta_exp : array_like
        The measured gauge (s, m).
    t_start, t_end : float
        The window, s (for a flume, after the train is established and before reflections from
        what the model does not carry come back).
    min_samples : int
        Fewest measured samples inside the window (and inside the simulated record) for a result.

    Returns
    -------
    dict
        ``rms`` (m), ``H_exp`` (m, the measured mean zero up-crossing height in the window) and
        ``rms_over_H`` (``rms / H_exp``); all NaN where the window holds fewer than
        `min_samples` measured samples within the simulated record.
    """
    t_sim, eta_sim = np.asarray(t_sim, float), np.asarray(eta_sim, float)
    t_exp, eta_exp = np.asarray(t_exp, float), np.asarray(eta_exp, float)
    w = (t_exp >= t_start) & (t_exp <= t_end) & (t_exp <= t_sim.max())
    nan = {"rms": float("nan"), "H_exp": float("nan"), "rms_over_H": float("nan")}
    if w.sum() < min_samples:
        return nan
    H_exp = zero_up_crossing(t_exp[w], eta_exp[w]).H_mean
    rms = float(np.sqrt(np.mean((np.interp(t_exp[w], t_sim, eta_sim) - eta_exp[w]) ** 2)))
    return {"rms": rms, "H_exp": float(H_exp), "rms_over_H": rms / H_exp if H_exp > 0 else float("nan")}


def wavelength_from_profile(x, eta, demean=True, hysteresis=0.0, x_start=None, x_end=None):
    """Wavelength from a free-surface profile eta(x) (e.g. a snapshot's top surface).

    L is the mean distance between successive zero crossings of the same kind, up- and
    down-crossings pooled: L = (sum of first-to-last spans) / (number of intervals). Same-kind
    spacing does not depend on an offset of the mean level (the offset shifts up- and
    down-crossings in opposite directions), and pooling both kinds halves the weight of each
    end point. Points are sorted by x first.

    Parameters
    ----------
    x : array_like
        Positions along the flume, m (any order).
    eta : array_like
        Elevation at those positions, m.
    demean : bool, optional
        Remove the mean level (weighted by x spacing) first.
    hysteresis : float, optional
        Noise band that a crossing must cross, m.
    x_start, x_end : float, optional
        The part of the profile used, m.

    Returns
    -------
    float
        Wavelength, m.

    Raises
    ------
    ValueError
        When the profile holds less than one wavelength, or fewer than 3 points (or repeated
        x).

    Examples
    --------
    >>> import numpy as np
    >>> x = np.linspace(0.0, 10.0, 1001)
    >>> print(round(wavelength_from_profile(x, np.sin(2 * np.pi * x / 1.56)), 4))
    1.56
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
    """Height ``2 A`` of the first harmonic at the piston period.

    ``A`` is from the least-squares fit ``eta ~ A cos(2 pi t / T - theta) + c`` over the
    window (whole periods are best). This is the quantity of first-order theory (Biesel's H / S,
    thesis eq 61): unlike the zero up-crossing crest-to-trough height it is not raised by
    free-surface noise or bound higher harmonics.

    Parameters
    ----------
    t : array_like
        Sample times, s, strictly increasing.
    eta : array_like
        Elevation, m.
    T : float
        Piston (wave) period, s.
    t_start, t_end : float, optional
        The window, s.

    Returns
    -------
    float
        ``2 A``, m.

    Raises
    ------
    ValueError
        When the window holds less than one period (or fewer than 4 samples).

    Examples
    --------
    >>> import numpy as np
    >>> t = np.arange(0.0, 20.0, 0.01)
    >>> round(first_harmonic_height(t, 0.05 * np.cos(2 * np.pi * t), 1.0), 4)
    0.1
    """
    t, (eta,) = _window(t, [eta], t_start, t_end)
    if t.size < 4 or t[-1] - t[0] < T:
        raise ValueError(f"the window holds less than one period T = {T:g} s")
    omega = 2.0 * np.pi / T
    basis = np.column_stack([np.cos(omega * t), np.sin(omega * t), np.ones_like(t)])
    (a, b, _), *_ = np.linalg.lstsq(basis, eta, rcond=None)
    return float(2.0 * np.hypot(a, b))


def spectral_height(t, eta, t_start=None, t_end=None):
    """Spectral significant wave height ``H_m0 = 4 sqrt(m0)``.

    ``m0`` is the (time-weighted) variance of the demeaned elevation over the window (Goda
    2000, Random Seas and Design of Maritime Structures, 2.4): ``H_m0`` is close to H1/3 for a
    narrow-banded sea and ``sqrt(2) H`` for a regular wave. It counts no crossings, so surface
    noise and the broken, irregular train behind a breaking wave raise it only by their
    variance.

    Parameters
    ----------
    t : array_like
        Sample times, s, strictly increasing.
    eta : array_like
        Elevation, m.
    t_start, t_end : float, optional
        The window, s.

    Returns
    -------
    float
        ``H_m0``, m.

    Examples
    --------
    >>> import numpy as np
    >>> t = np.arange(0.0, 20.0, 0.01)
    >>> round(spectral_height(t, 0.05 * np.cos(2 * np.pi * t)), 4)   # sqrt(2) H, H = 0.1 m
    0.1414
    """
    t, (eta,) = _window(t, [eta], t_start, t_end)
    dev = eta - _time_mean(t, eta)
    return float(4.0 * np.sqrt(_time_mean(t, dev * dev)))


def phase_lag_wavelength(t, eta1, eta2, dx, T, L_guess=None, t_start=None, t_end=None):
    """Wavelength from the phase lag of the fundamental between two gauges.

    Fits ``a cos(omega t) + b sin(omega t) + c`` at ``omega = 2 pi / T`` by least squares (any
    sampling); for ``eta = A cos(omega t - k x)`` the lag is ``k dx``, so
    ``L = 2 pi dx / lag``. A reflected wave biases the lag: use gauges in a progressive wave.

    Parameters
    ----------
    t : array_like
        Sample times, s, strictly increasing.
    eta1, eta2 : array_like
        Elevation at gauge 1 and at gauge 2, m (the wave travels from 1 to 2).
    dx : float
        Distance of gauge 2 downstream of gauge 1, m.
    T : float
        Wave period, s.
    L_guess : float, optional
        Expected wavelength, m: picks the ``2 pi`` branch of the lag nearest to
        ``2 pi dx / L_guess``. Without it the lag is taken in ``(0, 2 pi]`` (valid for dx < L).
    t_start, t_end : float, optional
        The window, s.

    Returns
    -------
    float
        Wavelength, m.

    Raises
    ------
    ValueError
        When the lag is not positive (check `dx` and `L_guess`), or for a bad window.

    Examples
    --------
    >>> import numpy as np
    >>> t = np.arange(0.0, 20.0, 0.01)
    >>> k = 2 * np.pi / 1.5603
    >>> eta1, eta2 = np.cos(2 * np.pi * t), np.cos(2 * np.pi * t - k * 0.4)
    >>> round(phase_lag_wavelength(t, eta1, eta2, 0.4, 1.0), 4)
    1.5603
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

    Returned by :func:`goda_suzuki`, :func:`mansard_funke` and :func:`separate_waves`.
    ``H_incident = sqrt(8 m0_incident)`` is the height of the regular wave carrying the band's
    energy (equal to 2 a for a regular wave of amplitude a; for an irregular sea the spectral
    height is ``Hm0 = 4 sqrt(m0)``, see :attr:`Hm0_incident`).
    ``Kr = sqrt(m0_reflected / m0_incident) = H_reflected / H_incident``. The complex amplitudes
    per frequency give ``eta_I(x, t) = Re[Z_incident exp(i (omega t - k x))]`` and
    ``eta_R(x, t) = Re[Z_reflected exp(i (omega t + k x))]``, x from the first gauge; with a
    decay rate delta (1/m) the incident amplitude carries ``exp(-delta x)``, the reflected
    ``exp(+delta x)``, both referred to the first gauge.
    """

    #: Energy-based height of the incident wave over the band, ``sqrt(8 m0_incident)``, m.
    H_incident: float
    #: Energy-based height of the reflected wave over the band, ``sqrt(8 m0_reflected)``, m.
    H_reflected: float
    #: Reflection coefficient ``H_reflected / H_incident`` (NaN without incident energy).
    Kr: float
    #: Variance of the incident elevation over the band, m^2.
    m0_incident: float
    #: Variance of the reflected elevation over the band, m^2.
    m0_reflected: float
    #: The analysis band ``(f_low, f_high)``, Hz.
    f_band: tuple
    #: The FFT frequencies used, Hz.
    frequencies: np.ndarray
    #: Complex amplitude of the incident wave per frequency, m.
    Z_incident: np.ndarray
    #: Complex amplitude of the reflected wave per frequency, m.
    Z_reflected: np.ndarray
    #: Frequencies of the band left out because the gauge spacing cannot resolve them, Hz.
    skipped_frequencies: np.ndarray
    #: Decay rate used, 1/m.
    decay: float = 0.0

    @property
    def Hm0_incident(self) -> float:
        """float: Spectral height ``4 sqrt(m0_incident)`` of the incident wave, m."""
        return float(4.0 * np.sqrt(self.m0_incident))

    @property
    def Hm0_reflected(self) -> float:
        """float: Spectral height ``4 sqrt(m0_reflected)`` of the reflected wave, m."""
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
    """Incident and reflected waves from two gauges (Goda & Suzuki 1976).

    FFT over the window ``[t_start, t_end]``; the two gauge spectra are split per frequency
    into incident and reflected components. Heights and Kr are energy-based over the band (see
    :class:`ReflectionAnalysis`). For a regular wave give `T` (or a window of whole periods):
    otherwise its energy leaks into neighbouring bins, which are separated with their own k,
    and Kr is biased (by about 0.1 for a 25-period record).

    Parameters
    ----------
    t : array_like
        Sample times, s, strictly increasing (resampled onto a uniform grid if not uniform).
    eta1, eta2 : array_like
        Elevation at gauge 1 and gauge 2, m.
    dx : float
        Gauge spacing, m, gauge 2 downstream (recommended ``0.05 < dx / L < 0.45``).
    h : float
        Water depth, m.
    f_band : tuple of float, optional
        Analysis band ``(f_low, f_high)``, Hz; default 0.5 to 1.5 times the peak frequency
        (``1 / T`` with `T`).
    T : float, optional
        Period of a regular wave, s: trims the window to a whole number of periods and centres
        the band on ``1 / T``.
    t_start, t_end : float, optional
        The window, s.
    g : float, optional
        Gravitational acceleration, m/s^2.
    singular_margin : float, optional
        Frequencies whose incident and reflected basis vectors are within
        ``cos(singular_margin pi)`` of parallel (gauge spacing near a multiple of L/2) are
        skipped.

    Returns
    -------
    ReflectionAnalysis
        Incident and reflected heights, Kr and the amplitudes per frequency.

    Raises
    ------
    ValueError
        For a bad window, one shorter than `T`, or no resolvable frequency in the band.

    Examples
    --------
    >>> import numpy as np
    >>> t = np.arange(0.0, 20.0, 0.01)
    >>> k = 2 * np.pi / 1.5603                     # T = 1 s, h = 1 m
    >>> def eta(x):                                # H = 0.1 m, Kr = 0.2
    ...     return 0.05 * np.cos(2 * np.pi * t - k * x) + 0.01 * np.cos(2 * np.pi * t + k * x)
    >>> r = goda_suzuki(t, eta(0.0), eta(0.4), 0.4, 1.0, T=1.0)
    >>> round(r.H_incident, 4), round(r.Kr, 4)
    (0.1, 0.2)
    """
    return _separate(t, [eta1, eta2], [0.0, dx], h, f_band, T, t_start, t_end, g, singular_margin)


def mansard_funke(t, eta1, eta2, eta3, x1, x2, x3, h, f_band=None, T=None, t_start=None,
                  t_end=None, g=G, singular_margin=0.1) -> ReflectionAnalysis:
    """Incident and reflected waves from three gauges, by least squares per frequency.

    Mansard & Funke (1980); recommended spacings ``x12 = L/10`` and ``L/6 < x13 < L/3`` with
    ``x13`` neither ``L/5`` nor ``3L/10``. Window, band and heights as in :func:`goda_suzuki`.

    Parameters
    ----------
    t : array_like
        Sample times, s.
    eta1, eta2, eta3 : array_like
        Elevation at the three gauges, m.
    x1, x2, x3 : float
        Gauge positions, m (increasing downstream); results refer to `x1`.
    h : float
        Water depth, m.
    f_band, T, t_start, t_end, g, singular_margin
        As in :func:`goda_suzuki`.

    Returns
    -------
    ReflectionAnalysis
        Incident and reflected heights, Kr and the amplitudes per frequency.

    Raises
    ------
    ValueError
        As :func:`goda_suzuki`.
    """
    x0 = float(x1)
    return _separate(t, [eta1, eta2, eta3], [0.0, x2 - x0, x3 - x0], h, f_band, T, t_start,
                     t_end, g, singular_margin)


def separate_waves(t, etas, xs, h, decay=0.0, f_band=None, T=None, t_start=None, t_end=None,
                      g=G, singular_margin=0.1) -> ReflectionAnalysis:
    """Incident and reflected waves from two or more gauges, by least squares per frequency.

    Mansard & Funke (1980) for any number of gauges; more gauges average out the noise of a
    numerical flume (at dp 0.02 two gauges read Kr 0.055 where five read 0.016). Ignoring a
    decay, a height loss ``eps`` between two gauges ``k dx`` apart reads as a reflection of
    about ``eps / (2 sin k dx)``, with no reflector at all. Window, band and heights as in
    :func:`goda_suzuki`, referred to ``xs[0]``.

    Parameters
    ----------
    t : array_like
        Sample times, s.
    etas : sequence of array_like
        Elevation at each gauge, m.
    xs : array_like
        Gauge positions, m, one per record.
    h : float
        Water depth, m.
    decay : float or {'fit'}, optional
        Decay rate, 1/m: both waves lose amplitude at that rate along their direction of travel
        (complex wavenumber ``k - i decay``). ``'fit'`` takes the rate that minimises the
        residual (three or more gauges).
    f_band, T, t_start, t_end, g, singular_margin
        As in :func:`goda_suzuki`.

    Returns
    -------
    ReflectionAnalysis
        With the rate used in ``decay``.

    Raises
    ------
    ValueError
        When the records and positions differ in number, `decay` is a string other than
        ``'fit'``, ``'fit'`` is asked with fewer than three gauges, or as :func:`goda_suzuki`.

    Examples
    --------
    >>> import numpy as np
    >>> t = np.arange(0.0, 20.0, 0.01)
    >>> k = 2 * np.pi / 1.5603
    >>> xs = [0.0, 0.3, 0.7, 1.1]
    >>> etas = [0.05 * np.cos(2 * np.pi * t - k * x) + 0.01 * np.cos(2 * np.pi * t + k * x)
    ...         for x in xs]
    >>> r = separate_waves(t, etas, xs, 1.0, T=1.0)
    >>> round(r.H_incident, 4), round(r.Kr, 4), r.decay
    (0.1, 0.2, 0.0)
    """
    xs = np.asarray(xs, dtype=float)
    if len(etas) != xs.size:
        raise ValueError("one gauge record per position")
    return _separate(t, list(etas), xs - xs[0], h, f_band, T, t_start, t_end, g, singular_margin, decay)


# ------------------------------------------------------------------ decay along the flume
@dataclass(frozen=True)
class HeightDecay:
    """Fit of wave height along the flume, referred to `x_ref` (:func:`height_decay`).

    - exponential: ``H(x) = H0 exp(-rate (x - x_ref))``, rate in 1/m;
    - linear: ``H(x) = H0 (1 - rate (x - x_ref))``, rate in 1/m relative to H0.
    """

    #: ``"exponential"`` or ``"linear"``.
    model: str
    #: Height at `x_ref`, m.
    H0: float
    #: Decay rate, 1/m.
    rate: float
    #: Reference position, m.
    x_ref: float

    def height_at(self, x):
        """The fitted height at positions.

        Parameters
        ----------
        x : float or array_like
            Positions, m.

        Returns
        -------
        float or numpy.ndarray
            H(x), m.
        """
        d = np.asarray(x, dtype=float) - self.x_ref
        if self.model == "exponential":
            return _out(self.H0 * np.exp(-self.rate * d))
        return _out(self.H0 * (1.0 - self.rate * d))

    def fraction_lost(self, distance):
        """Relative height loss ``1 - H(x_ref + distance) / H0`` over a distance.

        Parameters
        ----------
        distance : float or array_like
            Distance from `x_ref`, m.

        Returns
        -------
        float or numpy.ndarray
            The loss, dimensionless.
        """
        return _out(1.0 - np.asarray(self.height_at(self.x_ref + np.asarray(distance, dtype=float))) / self.H0)

    @property
    def fraction_per_metre(self) -> float:
        """float: Relative height loss over the first metre from `x_ref`."""
        return float(self.fraction_lost(1.0))


def height_decay(x_positions, heights, model="exponential", x_ref=None) -> HeightDecay:
    """Least-squares fit of wave heights measured at gauges along the flume.

    Parameters
    ----------
    x_positions : array_like
        Gauge positions, m.
    heights : array_like
        Wave height at each gauge, m.
    model : {'exponential', 'linear'}, optional
        ``'exponential'``: a straight line through ln H (viscous boundary-layer damping gives
        an exponential decay, Hunt 1952); ``'linear'``: a straight line through H.
    x_ref : float, optional
        Reference position, m; default the first gauge.

    Returns
    -------
    HeightDecay
        The fit.

    Raises
    ------
    ValueError
        With fewer than two (x, H) pairs or unequal lengths, a non-positive height for the
        exponential fit, or an unknown model.

    Examples
    --------
    >>> d = height_decay([4.0, 6.0, 8.0], [0.1, 0.09, 0.081])
    >>> round(d.rate, 5), round(d.fraction_lost(2.0), 4)
    (0.05268, 0.1)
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
