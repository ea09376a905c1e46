"""Impact pressure statistics of a wall probe under periodic forcing (sloshing): one impact per
forcing cycle, described by its peak, rise time and pressure impulse. Single impact peaks are
not reproducible shot to shot (Souto-Iglesias et al. 2015, SPHERIC Test 10): statistics over the
cycles are. Also the secondary peak of each cycle (the thesis' "one high then one lower peak")
and the impact period from the peak times.

Definitions (all on the raw trace; a moving mean of ``smooth`` seconds first removes acoustic
noise of weakly compressible SPH when asked):

- the impact of cycle k is the largest pressure in [t0 + k T, t0 + (k+1) T);
- rise time: from the last time before the peak that p was below ``rise_fraction`` (10 %) of
  the peak, to the peak;
- pressure impulse: integral of p dt over the contiguous interval around the peak where
  p > ``impulse_fraction`` (10 %) of the peak;
- secondary peak: the largest local maximum of the cycle at least ``min_separation`` T away
  from the impact;
- impact period: the period of the strongest component of the trace near the forcing period
  (:func:`dominant_period`, the whole waveform after ``t_start``); single peak times jitter by a
  few percent of a period, so their mean spacing is reported beside it, not used for it.
"""
from __future__ import annotations

from dataclasses import dataclass, field

import numpy as np


@dataclass
class Impact:
    """One impact: the largest pressure of one forcing cycle (:func:`impact_statistics`)."""

    #: Index of the cycle, from ``t_start``.
    cycle: int
    #: Time of the peak, s.
    t_peak: float
    #: Peak pressure (the trace's unit, Pa for a probe column).
    peak: float
    #: From the last time before the peak that p was below ``rise_fraction`` of it, to the
    #: peak, s.
    rise_time: float
    #: Pressure impulse, the integral of p dt around the peak (Pa s).
    impulse: float
    #: The cycle's largest local maximum at least ``min_separation`` periods from the impact
    #: (0 when there is none).
    secondary_peak: float


@dataclass
class ImpactStatistics:
    """The impacts of a probe trace over whole forcing cycles (:func:`impact_statistics`)."""

    #: One per cycle with a positive peak.
    impacts: list[Impact] = field(default_factory=list)
    #: Dominant period of the trace near the forcing period (:func:`dominant_period`), s; NaN
    #: with fewer than two impacts.
    period: float = float("nan")
    #: Mean interval between successive impact peaks, s; NaN with fewer than two impacts.
    peak_spacing: float = float("nan")

    def summary(self) -> dict:
        """Means and spreads over the impacts.

        Returns
        -------
        dict
            ``impacts`` (count); with at least one impact also ``impact_period`` and
            ``peak_spacing`` (s), ``peak_mean`` and ``peak_std`` (the trace's unit),
            ``rise_time_mean`` and ``rise_time_std`` (s), ``impulse_mean`` and ``impulse_std``
            (the trace's unit times s) and ``secondary_to_peak``, the mean ratio of secondary
            to impact peak. Standard deviations are population ones (ddof 0).
        """
        if not self.impacts:
            return {"impacts": 0}
        peak = np.array([i.peak for i in self.impacts])
        rise = np.array([i.rise_time for i in self.impacts])
        imp = np.array([i.impulse for i in self.impacts])
        sec = np.array([i.secondary_peak for i in self.impacts])
        return {"impacts": len(self.impacts), "impact_period": self.period,
                "peak_spacing": self.peak_spacing,
                "peak_mean": float(peak.mean()), "peak_std": float(peak.std()),
                "rise_time_mean": float(rise.mean()), "rise_time_std": float(rise.std()),
                "impulse_mean": float(imp.mean()), "impulse_std": float(imp.std()),
                "secondary_to_peak": float(np.mean(sec / peak))}


def first_crossing(t: np.ndarray, p: np.ndarray, level: float) -> float:
    """First time a trace exceeds a level.

    Parameters
    ----------
    t : numpy.ndarray
        Sample times, s.
    p : numpy.ndarray
        Trace (e.g. pressure, Pa, or a normalised pressure).
    level : float
        The level, in the unit of `p`.

    Returns
    -------
    float
        The time, s, interpolated linearly between the samples either side of the first one
        above `level`; ``t[0]`` when the first sample is above it; NaN when it never is.

    Examples
    --------
    >>> import numpy as np
    >>> first_crossing(np.array([0.0, 1.0, 2.0]), np.array([0.0, 1.0, 3.0]), 2.0)
    1.5
    """
    i = int(np.argmax(p > level))
    if p[i] <= level:
        return float("nan")
    if i == 0:
        return float(t[0])
    return float(t[i - 1] + (level - p[i - 1]) / (p[i] - p[i - 1]) * (t[i] - t[i - 1]))


def moving_mean(t: np.ndarray, p: np.ndarray, window: float) -> np.ndarray:
    """Centred moving mean over `window` seconds (uniform sampling assumed).

    Parameters
    ----------
    t : numpy.ndarray
        Sample times, s; their median spacing sets the number of samples in the window.
    p : numpy.ndarray
        The trace.
    window : float
        Width of the window, s; 0 (or one sample or less) returns `p` as it is.

    Returns
    -------
    numpy.ndarray
        The smoothed trace, of the length of `p` (the ends padded with the end values).
    """
    if window <= 0 or t.size < 3:
        return p
    n = max(int(round(window / np.median(np.diff(t)))), 1)
    if n <= 1:
        return p
    kernel = np.ones(n) / n
    return np.convolve(np.pad(p, (n // 2, n - 1 - n // 2), mode="edge"), kernel, mode="valid")


def _impulse(t, p, k, level, max_gap: float = 0.0):
    """Integral of p dt over the interval around sample k where p exceeds `level`. Two samples
    above it are joined across a dip (a ringing sensor, an envelope sampled in windows) when the
    dip's last sample is less than `max_gap` seconds after the sample before it; the dip is
    integrated with its values."""
    above = np.flatnonzero(p > level)
    joined = (np.diff(above) == 1) | (t[above[1:] - 1] - t[above[:-1]] < max_gap)
    pos = int(np.searchsorted(above, k))            # p[k] > level: above[pos] == k
    cuts = np.flatnonzero(~joined)                  # no join between above[c] and above[c + 1]
    lo = above[cuts[cuts < pos][-1] + 1] if np.any(cuts < pos) else above[0]
    hi = above[cuts[cuts >= pos][0]] if np.any(cuts >= pos) else above[-1]
    return float(np.trapezoid(p[lo:hi + 1], t[lo:hi + 1])) if hi > lo else 0.0


def impact_statistics(t, p, period: float, t_start: float = 0.0, t_end: float | None = None,
                      smooth: float = 0.0, rise_fraction: float = 0.1, impulse_fraction: float = 0.1,
                      min_separation: float = 0.25) -> ImpactStatistics:
    """Per-cycle impacts of a probe trace under periodic forcing.

    Cycle k spans ``[t_start + k period, t_start + (k + 1) period)``; its impact is its largest
    value (see the module docstring for the definitions). Cycles with fewer than five samples or
    a non-positive peak are skipped.

    Parameters
    ----------
    t : array_like
        Sample times, s.
    p : array_like
        Probe trace, e.g. wall pressure in Pa.
    period : float
        Forcing period, s.
    t_start : float, optional
        Start of the first cycle, s (skip the start-up transient).
    t_end : float, optional
        End of the analysis, s; default the last sample. Only whole cycles count.
    smooth : float, optional
        Width of a moving mean applied first (:func:`moving_mean`), s; 0 = none.
    rise_fraction : float, optional
        The rise time starts where p was last below this share of the peak.
    impulse_fraction : float, optional
        The impulse is integrated where p exceeds this share of the peak.
    min_separation : float, optional
        Least distance of a secondary peak from the impact, in periods.

    Returns
    -------
    ImpactStatistics
        The impacts, and with at least two of them the dominant period and peak spacing.

    Examples
    --------
    >>> import numpy as np
    >>> t = np.arange(0.0, 10.0, 0.001)
    >>> p = np.maximum(np.sin(2 * np.pi * t / 1.3), 0.0) ** 8 * 5000.0   # Pa
    >>> st = impact_statistics(t, p, 1.3, t_start=1.3)
    >>> len(st.impacts), round(st.period, 3), round(st.summary()["peak_mean"])
    (6, 1.3, 5000)
    """
    t = np.asarray(t, float)
    p = moving_mean(t, np.asarray(p, float), smooth)
    t_end = t[-1] if t_end is None else t_end
    out = ImpactStatistics()
    ncyc = int(np.floor((t_end - t_start) / period + 1e-9))
    for c in range(ncyc):
        sel = np.flatnonzero((t >= t_start + c * period) & (t < t_start + (c + 1) * period))
        if sel.size < 5:
            continue
        k = int(sel[np.argmax(p[sel])])
        peak = float(p[k])
        if peak <= 0:
            continue
        below = np.flatnonzero(p[sel[0]:k + 1] < rise_fraction * peak)
        rise = float(t[k] - t[sel[0] + below[-1]]) if below.size else float(t[k] - t[sel[0]])
        # secondary peak: largest local maximum of the cycle away from the impact
        loc = sel[1:-1][(p[sel[1:-1]] >= p[sel[:-2]]) & (p[sel[1:-1]] >= p[sel[2:]])]
        loc = loc[np.abs(t[loc] - t[k]) >= min_separation * period]
        secondary = float(p[loc].max()) if loc.size else 0.0
        out.impacts.append(Impact(c, float(t[k]), peak, rise, _impulse(t, p, k, impulse_fraction * peak),
                                  secondary))
    if len(out.impacts) >= 2:
        tp = np.array([i.t_peak for i in out.impacts])
        out.peak_spacing = float((tp[-1] - tp[0]) / (len(tp) - 1))
        window = (t >= t_start) & (t <= t_end)
        out.period = dominant_period(t[window], p[window], period)
    return out


def match_impacts(t_sim, p_sim, t_exp_peaks, window: float, smooth: float = 0.0,
                  max_gap: float = 0.0) -> list[dict]:
    """The simulated peak near each experimental impact time (SPHERIC Test 10 style comparison).

    Parameters
    ----------
    t_sim : array_like
        Simulated sample times, s.
    p_sim : array_like
        Simulated pressure, Pa.
    t_exp_peaks : iterable of float
        Experimental impact times, s.
    window : float
        Width of the search window centred on each experimental time, s.
    smooth : float, optional
        Width of a moving mean applied to `p_sim` first, s; 0 = none.
    max_gap : float, optional
        Dips below 10 % of the peak shorter than this (s) do not end the impulse's interval; 0 =
        the first dip ends it.

    Returns
    -------
    list of dict
        One per experimental time: ``t_exp``; ``t_sim`` and ``peak``, the time (s) and value of
        the largest simulated pressure within ``window / 2`` of it; ``impulse``, the pressure
        impulse around that peak where p exceeds 10 % of it, dips shorter than `max_gap` bridged
        (Pa s; 0 for a non-positive peak).
        NaN entries where the window holds no sample.
    """
    t = np.asarray(t_sim, float)
    p = moving_mean(t, np.asarray(p_sim, float), smooth)
    rows = []
    for te in t_exp_peaks:
        sel = np.flatnonzero(np.abs(t - te) <= 0.5 * window)
        if sel.size == 0:
            rows.append({"t_exp": te, "t_sim": float("nan"), "peak": float("nan"), "impulse": float("nan")})
            continue
        k = int(sel[np.argmax(p[sel])])
        rows.append({"t_exp": float(te), "t_sim": float(t[k]), "peak": float(p[k]),
                     "impulse": _impulse(t, p, k, 0.1 * p[k], max_gap) if p[k] > 0 else 0.0})
    return rows


def dominant_period(t, p, guess: float, t_start: float = 0.0, span: float = 0.3) -> float:
    """Period of the strongest component of a trace near a guess.

    The angular frequency maximises the Hann-windowed periodogram
    ``abs(sum((p - mean) w(t) exp(-i omega t) dt))**2`` (on the samples as they are, ``w`` the
    Hann window) within ``(1 - span, 1 + span)`` times ``2 pi / guess``, searched on a coarse
    then a fine grid and refined by a parabola. It uses the whole waveform, so it is steadier
    than the spacing of single impact peaks.

    Parameters
    ----------
    t : array_like
        Sample times, s.
    p : array_like
        The trace.
    guess : float
        Expected period (e.g. the forcing period), s.
    t_start : float, optional
        Samples before this time are left out, s.
    span : float, optional
        Relative half-width of the frequency search.

    Returns
    -------
    float
        The period, s.

    Examples
    --------
    >>> import numpy as np
    >>> t = np.arange(0.0, 20.0, 0.01)
    >>> round(dominant_period(t, np.sin(2 * np.pi * t / 1.25), guess=1.3), 3)
    1.25
    """
    t = np.asarray(t, float)
    p = np.asarray(p, float)
    keep = t >= t_start
    t, p = t[keep], p[keep] - np.mean(p[keep])
    w0 = 2 * np.pi / guess
    taper = np.sin(np.pi * (t - t[0]) / (t[-1] - t[0])) ** 2     # Hann window: little leakage from harmonics
    weights = p * taper * np.gradient(t)

    def power(w):
        return np.abs(np.exp(-1j * np.outer(w, t)) @ weights) ** 2

    w = np.linspace(w0 * (1 - span), w0 * (1 + span), 121)       # coarse, then fine around the best
    k = int(np.argmax(power(w)))
    step = w[1] - w[0]
    w = np.linspace(w[k] - 2 * step, w[k] + 2 * step, 81)
    pw = power(w)
    k = int(np.argmax(pw))
    wk = w[k]
    if 0 < k < w.size - 1:
        a, b, c = pw[k - 1], pw[k], pw[k + 1]
        den = a - 2 * b + c
        if den != 0:
            wk = w[k] + 0.5 * (a - c) / den * (w[1] - w[0])
    return float(2 * np.pi / wk)
