"""Sloshing runs against their experiments: the thesis tank's impact statistics, Faltinsen et al.
(2000) elevation, SPHERIC Test 10 sensor-1 impacts; and the linear potential-flow answer of a
rectangular tank swayed from rest (:func:`linear_sway_elevation`). Shared by the acceptance tests
and the report.
The simulation is interpolated to the experiment's sample times, never the reverse.

Constants: ``SPHERIC10_IMPACTS``, the nominal impact times of the stored SPHERIC Test 10 record
(2.37, 4.07, 5.67 and 7.30 s); ``IMPACT_WINDOW`` = 0.6 s, the window around each nominal time
in which a peak is sought; ``SPH_SMOOTH`` = 0.005 s, the moving mean applied to simulated
pressure (acoustic noise of weakly compressible SPH); ``IMPULSE_GAP`` = 0.012 s, the longest dip
below 10 % of a peak that an impulse bridges.
"""
from __future__ import annotations

import numpy as np

from ..reference import load_reference
from .impacts import impact_statistics, match_impacts, moving_mean

FALTINSEN = "sloshing_elevation_faltinsen_2000"
SPHERIC10 = "sloshing_pressure_spheric10_sensor1"
SPHERIC10_IMPACTS = (2.37, 4.07, 5.67, 7.30)   # nominal impact times of the stored record (s)
IMPACT_WINDOW = 0.6                            # s around each nominal time to find a peak
SPH_SMOOTH = 0.005                             # s: moving mean on simulated pressure (acoustic noise)
# s: a dip below 10 % of a peak shorter than this does not end its impulse: the stored record is an
# envelope of 5 ms windows whose ringing dips for one window (at 5.67 s and 7.30 s), which ended two
# of its four impulses at the peak (0 Pa s)
IMPULSE_GAP = 0.012


def thesis_impacts(ts, period: float, column: str = "P", skip_cycles: int = 1, smooth: float = SPH_SMOOTH):
    """Per-cycle impact statistics of a probe of a sloshing run, skipping the start-up.

    Parameters
    ----------
    ts : pandas.DataFrame
        The run's timeseries (``t`` and the probe's column).
    period : float
        Forcing period, s.
    column : str, optional
        The probe's column (pressure, Pa).
    skip_cycles : int, optional
        Cycles left out at the start.
    smooth : float, optional
        Width of the moving mean applied first, s.

    Returns
    -------
    pcbench.analysis.impacts.ImpactStatistics
        See :func:`pcbench.analysis.impacts.impact_statistics`.
    """
    return impact_statistics(ts.t.to_numpy(), ts[column].to_numpy(), period, t_start=skip_cycles * period,
                             smooth=smooth)


def density_error_after_start(ts, period: float, skip_cycles: int = 1) -> float:
    """Largest fluid density error after the first cycles.

    The thesis tank starts impulsively (``X = A sin(w t)`` has velocity ``A w`` at t = 0), a
    water-hammer transient of ``rho c0 A w`` that a weakly compressible fluid rings with for a
    fraction of a cycle; the cycles skipped leave it out.

    Parameters
    ----------
    ts : pandas.DataFrame
        The run's timeseries (``t``, ``max_density_error``).
    period : float
        Forcing period, s.
    skip_cycles : int, optional
        Cycles left out at the start.

    Returns
    -------
    float
        The largest ``max_density_error`` (``abs(rho / rho0 - 1)``) from ``skip_cycles *
        period`` on; NaN when no row is left.
    """
    late = ts[ts.t >= skip_cycles * period]
    return float(late.max_density_error.max()) if len(late) else float("nan")


def faltinsen_error(ts, column: str = "eta") -> dict:
    """The elevation of a ``sloshing_faltinsen`` run against Faltinsen et al. (2000).

    The simulated elevation is interpolated linearly at the experiment's sample times within
    the run.

    Parameters
    ----------
    ts : pandas.DataFrame
        The run's timeseries (``t`` and the gauge's column).
    column : str, optional
        The elevation gauge's column, m above the still level.

    Returns
    -------
    dict
        ``points``: experimental samples within the run; ``t_end``: the run's last time, s;
        ``rms``: RMS of simulated minus measured elevation, m; ``max_abs_eta_exp``: the
        experiment's largest ``abs(eta)`` over the same times, m; ``rms_rel``: ``rms`` over
        ``max_abs_eta_exp``. NaN where no sample falls within the run.
    """
    ref = load_reference(FALTINSEN).data
    t_end = float(ts.t.max())
    sel = ref[ref.t <= t_end]
    sim = np.interp(sel.t.to_numpy(), ts.t.to_numpy(), ts[column].to_numpy())
    err = sim - sel.eta.to_numpy()
    scale = float(np.max(np.abs(sel.eta))) if len(sel) else float("nan")
    return {"points": int(len(sel)), "t_end": t_end, "rms": float(np.sqrt(np.mean(err ** 2))) if len(sel) else float("nan"),
            "max_abs_eta_exp": scale,
            "rms_rel": float(np.sqrt(np.mean(err ** 2)) / scale) if len(sel) else float("nan")}


def linear_sway_elevation(t, x: float, tank_length: float, depth: float, amplitude: float, period: float,
                          phase_deg: float = 0.0, g: float = 9.81, modes: int = 400) -> np.ndarray:
    """Free-surface elevation of linear potential-flow sloshing in a rectangular tank swayed from rest.

    The tank (length ``l``, depth ``h``) moves by ``X(t) = A (sin(w t + phase) - sin(phase))``, the
    case's harmonic sway without a ramp, its water at rest at t = 0. In the tank frame (Faltinsen &
    Timokha 2009, Sloshing, ch. 5, linear modal theory) the absolute potential is ``dX/dt x + phi``
    with ``phi = sum_n a_n(t) cos(k_n x) cosh(k_n (z + h)) / cosh(k_n h)``, ``k_n = n pi / l`` (odd
    n; even modes are not forced), and the free-surface conditions give

    - ``a_n'' + w_n^2 a_n = -c_n d3X/dt3``, with ``w_n^2 = g k_n tanh(k_n h)`` and
      ``c_n = -4 l / (n pi)^2``, the cosine coefficients of ``x - l / 2`` on ``[0, l]``;
    - ``eta(x, t) = -(d2X/dt2 (x - l / 2) + sum_n a_n'(t) cos(k_n x)) / g``.

    Starting from rest, ``a_n(0) = 0`` and ``a_n'(0) = -c_n d2X/dt2(0)`` (so that ``eta(x, 0) = 0``);
    each mode is solved in closed form. No damping: valid while the elevation is small against the
    depth and the wavelength (the first forcing periods of a moderate sway).

    Parameters
    ----------
    t : array_like
        Times, s.
    x : float
        Distance of the gauge from the left wall, m (tank frame).
    tank_length, depth : float
        Tank length and still-water depth, m.
    amplitude : float
        Sway amplitude A, m.
    period : float
        Sway period, s; not a natural period of a forced mode.
    phase_deg : float, optional
        Phase of the sway, degrees (90: ``X = A (cos w t - 1)``, a start from rest).
    g : float, optional
        Gravity, m/s^2.
    modes : int, optional
        Number of odd modes kept.

    Returns
    -------
    numpy.ndarray
        The elevation at ``x``, m above the still level, at each time.

    Raises
    ------
    ValueError
        If ``period`` is a natural period of a forced mode (the undamped response is unbounded).

    Examples
    --------
    A slow sway tilts the surface by the tank's acceleration, ``eta = -X'' (x - l/2) / g``, plus the
    free sloshing its start leaves (undamped, 3 % of the tilt here):

    >>> import numpy as np
    >>> w = 2 * np.pi / 50.0
    >>> eta = linear_sway_elevation(np.array([12.0]), 0.0, 1.0, 0.5, 0.01, 50.0)
    >>> quasi_static = -(-0.01 * w * w * np.sin(w * 12.0)) * (0.0 - 0.5) / 9.81
    >>> round(float(eta[0] / quasi_static), 2)
    0.98
    """
    t = np.asarray(t, float)
    l, h, A = float(tank_length), float(depth), float(amplitude)
    w, ph = 2.0 * np.pi / period, np.radians(phase_deg)
    n = 2.0 * np.arange(modes) + 1.0
    k = n * np.pi / l
    wn = np.sqrt(g * k * np.tanh(k * h))
    if np.any(np.isclose(wn, w, rtol=1e-9)):
        raise ValueError(f"period {period} s is a natural period of the tank: the linear response is unbounded")
    c = -4.0 * l / (n * np.pi) ** 2
    x2 = -A * w * w * np.sin(w * t + ph)                 # the tank's acceleration d2X/dt2
    P = c * A * w ** 3 / (wn ** 2 - w ** 2)              # forced part a_n = P cos(w t + phase)
    C1 = -P * np.cos(ph)                                 # free part C1 cos(w_n t) + C2 sin(w_n t)
    C2 = (c * A * w * w * np.sin(ph) + P * w * np.sin(ph)) / wn
    tt = t[:, None]
    da = -P * w * np.sin(w * tt + ph) - C1 * wn * np.sin(wn * tt) + C2 * wn * np.cos(wn * tt)
    return -(x2 * (x - 0.5 * l) + da @ np.cos(k * x)) / g


def spheric10_experiment():
    """The stored SPHERIC Test 10 sensor-1 record as its upper envelope.

    Each row pair of the record is a window minimum and maximum of a 20 kHz record (about one
    pair per 5 ms).

    Returns
    -------
    t : numpy.ndarray
        Mean time of each pair, s.
    p : numpy.ndarray
        The pair's maximum, Pa.
    """
    d = load_reference(SPHERIC10).data
    n = len(d) // 2 * 2
    t = d.t.to_numpy()[:n].reshape(-1, 2).mean(axis=1)
    p = d.p.to_numpy()[:n].reshape(-1, 2).max(axis=1)
    return t, p


def spheric10_impacts(ts, column: str = "P1", smooth: float = SPH_SMOOTH) -> list[dict]:
    """The impacts of a SPHERIC Test 10 run beside the experiment's.

    For each nominal impact (``SPHERIC10_IMPACTS``) that the run covers with its window, the
    experiment's peak within ``IMPACT_WINDOW / 2`` of the nominal time is found first; the
    simulated peak is then sought within ``IMPACT_WINDOW / 2`` of the experimental peak's time.

    Parameters
    ----------
    ts : pandas.DataFrame
        The run's timeseries (``t`` and the sensor's column).
    column : str, optional
        The sensor's column, Pa.
    smooth : float, optional
        Width of the moving mean applied to the simulated pressure, s.

    Returns
    -------
    list of dict
        One per impact: ``t_exp``, ``peak_exp``, ``impulse_exp`` (s, Pa, Pa s) of the
        experiment; ``t_sim``, ``peak_sim``, ``impulse_sim`` of the run; ``dt`` =
        ``t_sim - t_exp``, s.
    """
    te, pe = spheric10_experiment()
    t_end = float(ts.t.max())
    exp_rows = match_impacts(te, pe, [t for t in SPHERIC10_IMPACTS if t + 0.3 <= t_end], IMPACT_WINDOW,
                             max_gap=IMPULSE_GAP)
    sim_rows = match_impacts(ts.t.to_numpy(), ts[column].to_numpy(), [r["t_sim"] for r in exp_rows],
                             IMPACT_WINDOW, smooth=smooth, max_gap=IMPULSE_GAP)
    out = []
    for e, s in zip(exp_rows, sim_rows):
        out.append({"t_exp": e["t_sim"], "peak_exp": e["peak"], "impulse_exp": e["impulse"],
                    "t_sim": s["t_sim"], "peak_sim": s["peak"], "impulse_sim": s["impulse"],
                    "dt": s["t_sim"] - e["t_sim"]})
    return out


def spheric10_summary(rows: list[dict]) -> dict:
    """Summary of matched SPHERIC Test 10 impacts.

    Parameters
    ----------
    rows : list of dict
        From :func:`spheric10_impacts`.

    Returns
    -------
    dict
        ``impacts`` (count); with at least one impact also ``max_abs_dt``, the largest
        ``abs(t_sim - t_exp)`` (s), and ``peak_rel_error`` and ``impulse_rel_error``, the mean
        simulated over the mean measured peak and impulse, minus 1.
    """
    if not rows:
        return {"impacts": 0}
    pe = np.mean([r["peak_exp"] for r in rows])
    ps = np.mean([r["peak_sim"] for r in rows])
    ie = np.mean([r["impulse_exp"] for r in rows])
    is_ = np.mean([r["impulse_sim"] for r in rows])
    return {"impacts": len(rows), "max_abs_dt": float(np.max(np.abs([r["dt"] for r in rows]))),
            "peak_rel_error": float(ps / pe - 1), "impulse_rel_error": float(is_ / ie - 1)}


__all__ = ["density_error_after_start", "faltinsen_error", "forced_response_noise", "linear_sway_elevation", "moving_mean",
           "spheric10_experiment", "spheric10_impacts", "spheric10_summary", "thesis_impacts"]


def forced_response_noise(t, p, period: float, t_start: float, harmonics: int = 3) -> dict:
    """How much of a forced signal (a wall probe under harmonic forcing) is noise.

    A mean and the first `harmonics` harmonics of the forcing frequency ``1 / period`` are fitted
    by least squares over ``t >= t_start`` (non-finite samples left out); what the fit leaves is
    the noise.

    Parameters
    ----------
    t : array_like
        Sample times, s.
    p : array_like
        The signal (e.g. pressure, Pa).
    period : float
        Forcing period, s.
    t_start : float
        Start of the fit, s.
    harmonics : int, optional
        Harmonics fitted.

    Returns
    -------
    dict
        ``amplitude``: the first harmonic's amplitude; ``residual_rms``: the RMS of p minus the
        fit (both in the unit of `p`); ``ratio = residual_rms / amplitude`` (0 for a clean
        periodic response, inf for a zero amplitude).

    Raises
    ------
    ValueError
        With fewer than ``2 harmonics + 2`` samples after `t_start`.

    Examples
    --------
    >>> import numpy as np
    >>> t = np.arange(0.0, 10.0, 0.01)
    >>> r = forced_response_noise(t, 3.0 * np.sin(2 * np.pi * t / 1.3), 1.3, t_start=1.0)
    >>> round(r["amplitude"], 6), r["ratio"] < 1e-9
    (3.0, True)
    """
    t, p = np.asarray(t, float), np.asarray(p, float)
    keep = (t >= t_start) & np.isfinite(p)
    t, p = t[keep], p[keep]
    if t.size < 2 * harmonics + 2:
        raise ValueError(f"forced_response_noise: {t.size} samples after t = {t_start:g} s; allowed: at least "
                         f"{2 * harmonics + 2} for {harmonics} harmonics")
    w = 2.0 * np.pi / period
    cols = [np.ones_like(t)]
    for k in range(1, harmonics + 1):
        cols += [np.cos(k * w * t), np.sin(k * w * t)]
    a = np.stack(cols, axis=1)
    coef, *_ = np.linalg.lstsq(a, p, rcond=None)
    residual = p - a @ coef
    amplitude = float(np.hypot(coef[1], coef[2]))
    rms = float(np.sqrt(np.mean(residual ** 2)))
    return {"amplitude": amplitude, "residual_rms": rms,
            "ratio": rms / amplitude if amplitude > 0 else float("inf")}
