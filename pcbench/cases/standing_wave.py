r"""Standing-wave decay: the first sloshing mode of a closed tank, small amplitude, no forcing.
What it measures is a scheme's numerical dissipation, as an effective kinematic viscosity.

Set-up: water of depth h in a tank of length L = pi / k (one half wavelength: the first mode),
k h = ``kh`` (1 by default). The fluid starts flat, in hydrostatic balance, with the velocity of
the linear standing wave :math:`\eta = a \cos(k x) \sin(\omega t)` at its zero crossing
(t = 0):

.. math::

    u = -a \omega \frac{\cosh(k y)}{\sinh(k h)} \sin(k x), \qquad
    v = a \omega \frac{\sinh(k y)}{\sinh(k h)} \cos(k x)

(y above the bottom), :math:`\omega^2 = g k \tanh(k h)` (Lamb 1932 art. 227 and 257). Walls
are free-slip (Adami walls without wall viscosity, the default here), so viscous theory damps
the amplitude as :math:`\exp(-\gamma t)` with :math:`\gamma = 2 \nu k^2` (Lamb 1932 art. 348,
free surface and free-slip walls). The kinetic energy peaks twice a period at :math:`a^2`
scale, so a fit of ln(KE peaks) against t has slope :math:`-2 \gamma` and gives
:math:`\nu_{eff} = \gamma / (2 k^2)`. The thesis' artificial viscosity alone,
:math:`\nu = \alpha h c_0 / 8` (2D, Monaghan 2005), predicts what the thesis scheme reads.

Defaults: h = 0.2 m, kh = 1 (L = 0.628 m, T = 1.03 s), amplitude 1 % of h, dp = h / 20, 8
periods, c0 = 15 m/s (10 sqrt(g h)).

Measured with SPH (thesis scheme, Adami walls): the period runs short of the linear theory's, by
6.6 / 6.2 / 3.6 % at kh 0.5 / 1 / 2, alike at dp 0.02, 0.01 and 0.005 and without wall tension.
The surface at the walls lags the wave: a cos(k x) fit of the surface away from the walls gives
+0.64 mm at the wall where the column next to it reads +0.30 mm as the water rises, and -0.70
where it reads -0.88 as it falls (t = 3 and 3.5 s), the mark of a contact line held at the wall,
which stiffens the mode. MPS reads the period 3 % off.
"""
from __future__ import annotations

import math

import numpy as np

from ..params import Param, ParameterError
from .base import Case, Geometry, water_block_in_tank

WATER_NU = 1.0e-6  # m^2/s, water at 20 C: the yardstick of the effective viscosity


class StandingWave(Case):
    """Free decay of a small standing wave in a closed tank: a scheme's numerical viscosity.

    The first sloshing mode (tank length half a wavelength) starts from its linear velocity field
    and decays without forcing; the decay of the kinetic-energy peaks gives an effective
    kinematic viscosity (see the module docstring). Source: linear wave theory and its viscous
    damping (Lamb 1932, art. 227, 257 and 348); the thesis' artificial viscosity is read against
    ``nu = alpha h c0 / 8`` (Monaghan 2005).

    Key parameters (defaults):

    - ``depth`` h = 0.2 m; ``kh`` = 1 (the tank length is ``pi h / kh`` = 0.628 m, the period
      1.03 s);
    - ``amplitude`` a = 0.002 m (1 % of h; linear theory needs a << h);
    - ``dp`` = 0.01 m (20 per depth), ``t_end`` = 8.25 s (8 periods);
    - ``c0`` = 15 m/s (about 10 sqrt(g h)), Adami walls (free-slip: no wall viscosity).

    Timeseries column of its own: ``eta_left`` (m). Accuracy metric: ``viscosity_magnitude_over_water``.
    """

    name = "standing_wave"
    description = "free decay of a small standing wave in a closed tank: numerical viscosity per scheme"
    case_params = [
        Param("depth", 0.2, "m", "still-water depth h", low=0.0, low_open=True),
        Param("kh", 1.0, "-", "k h of the first mode; the tank length is pi h / kh", low=0.1, high=4.0),
        Param("amplitude", 0.002, "m", "initial wave amplitude a (linear theory: keep a << h)",
              low=0.0, low_open=True),
        Param("dp", 0.01, "m", "initial particle spacing (20 per depth)", low=0.0, low_open=True),
        Param("t_end", 8.25, "s", "simulated time (8 periods at the defaults)", low=0.0, low_open=True,
              high=1e4),
    ]
    defaults = {"output_dt": 0.005, "snapshot_dt": 0.5}
    method_defaults = {"sph": {"c0": 15.0, "wall": "adami"}}
    accuracy_defaults = {"t_end": 8.25}
    primary_metric = "viscosity_magnitude_over_water"
    primary_metric_scale = 1.0        # a ratio to water's viscosity, not a fraction
    primary_metric_unit = "x water"

    def validate(self, v: dict) -> None:
        """Check the resolution of the depth and the smallness of the amplitude.

        Parameters
        ----------
        v : dict
            Resolved parameter values.

        Raises
        ------
        pcbench.ParameterError
            On ``dp`` when the depth holds fewer than 4 particles, on ``amplitude`` when it
            exceeds a tenth of the depth (the linear theory the decay is read against fails).
        """
        if v["depth"] < 4 * v["dp"]:
            raise ParameterError("dp", f"dp = {v['dp']} m leaves fewer than 4 particles over the depth "
                                 f"{v['depth']} m; allowed: dp <= depth / 4")
        if v["amplitude"] > 0.1 * v["depth"]:
            raise ParameterError("amplitude", f"{v['amplitude']} m is over a tenth of the depth: the "
                                 "linear theory the decay is read against fails; allowed: amplitude <= 0.1 depth")

    def geometry_numbers(self, v: dict) -> dict:
        """The lattice's own length, depth, wavenumber and linear frequency.

        Parameters
        ----------
        v : dict
            Resolved parameter values (``dp``, ``depth``, ``kh``, ``g``).

        Returns
        -------
        dict
            ``depth`` h and ``length`` L (m), each rounded to a whole number of dp;
            ``k = pi / L`` (1/m); ``omega = sqrt(g k tanh(k h))`` (rad/s); ``period``
            ``2 pi / omega`` (s).
        """
        dp = v["dp"]
        h = round(v["depth"] / dp) * dp
        L = round(math.pi * v["depth"] / v["kh"] / dp) * dp
        k = math.pi / L
        omega = math.sqrt(v["g"] * k * math.tanh(k * h))
        return {"depth": h, "length": L, "k": k, "omega": omega, "period": 2 * math.pi / omega}

    def build(self, v: dict) -> Geometry:
        """Water of depth h in a tank of length L, with the standing wave's velocity field.

        Parameters
        ----------
        v : dict
            Resolved parameter values.

        Returns
        -------
        Geometry
            The tank is ``1.5 h + 2 dp`` high; ``extra`` holds :meth:`geometry_numbers` and
            ``initial_velocity``, the arrays ``(vx, vy)`` in m/s (zero on wall particles).
        """
        n = self.geometry_numbers(v)
        h, L, k, w = n["depth"], n["length"], n["k"], n["omega"]
        geom = water_block_in_tank(v, L, h, L, 1.5 * h + 2 * v["dp"])
        fl = geom.kind == 0
        x, y = geom.x[fl], geom.y[fl]
        a = v["amplitude"]
        vx = np.zeros(geom.x.size)
        vy = np.zeros(geom.x.size)
        vx[fl] = -a * w * np.cosh(k * y) / math.sinh(k * h) * np.sin(k * x)
        vy[fl] = a * w * np.sinh(k * y) / math.sinh(k * h) * np.cos(k * x)
        geom.extra.update(n)
        geom.extra["initial_velocity"] = (vx, vy)
        return geom

    def characteristic_velocity(self, v: dict) -> float:
        """``sqrt(g h)``, the long-wave speed (the orbital speed ``a w`` is 100 times smaller).

        Parameters
        ----------
        v : dict
            Resolved parameter values.

        Returns
        -------
        float
            ``sqrt(g * depth)``, m/s.
        """
        return float(np.sqrt(v["g"] * v["depth"]))

    def diagnostics(self, v: dict, geom: Geometry, state: dict) -> dict:
        """The surface elevation at the left wall.

        Parameters
        ----------
        v : dict
            Resolved parameter values.
        geom : Geometry
            The geometry of :meth:`build`.
        state : dict
            Solver state (per-particle arrays).

        Returns
        -------
        dict
            ``eta_left``: the top of the fluid within 2 dp of the left wall (its highest
            particle plus dp/2) minus the depth h, m; NaN when no fluid is there.
        """
        fl = state["kind"] == 0
        near = fl & (state["x"] < 2.0 * v["dp"])
        top = float(state["y"][near].max() + 0.5 * v["dp"]) if np.any(near) else float("nan")
        return {"eta_left": top - geom.extra["depth"]}

    def error_metrics(self, v: dict, ts, manifest: dict) -> dict:
        """The effective viscosity and the period of the decaying wave.

        Parameters
        ----------
        v : dict
            Resolved parameter values of the run.
        ts : pandas.DataFrame
            The run's timeseries (``t``, ``kinetic_energy``).
        manifest : dict
            The run's manifest (unused).

        Returns
        -------
        dict
            ``viscosity_over_water``: ``nu_eff / 1e-6 m^2/s``, ``nu_eff`` from the decay of the
            kinetic-energy peaks (:func:`kinetic_energy_decay`), skipping the first period (the
            start's acoustic transient); ``excess_viscosity``: ``(nu_eff - nu) / 1e-6``, what
            the scheme adds to the physical nu it was given (SPH's laminar nu, 0 unless set: the
            thesis scheme's is all numerical; MPS's nu of eq 27); ``period_error``: the period
            between kinetic-energy peaks (two a period) over the linear theory's, minus 1, in
            magnitude. NaN with fewer than four peaks after the first period.
        """
        n = self.geometry_numbers(v)
        t, ke = np.asarray(ts["t"], float), np.asarray(ts["kinetic_energy"], float)
        nu_eff, period = kinetic_energy_decay(t, ke, n["k"], n["period"])
        nu_set = float(v.get("nu", 0.0))   # the physical viscosity the run was given (SPH laminar, MPS eq 27)
        return {"viscosity_over_water": nu_eff / WATER_NU,
                "viscosity_magnitude_over_water": abs(nu_eff) / WATER_NU,
                "excess_viscosity": (nu_eff - nu_set) / WATER_NU,
                "period_error": abs(period / n["period"] - 1.0)}


def kinetic_energy_decay(t: np.ndarray, ke: np.ndarray, k: float, period: float) -> tuple[float, float]:
    """Effective viscosity and period from the kinetic energy of a decaying standing wave.

    The peaks of the kinetic energy (one per half period, each the largest sample in a window of
    half a period, refined by a parabola through the three samples around it) are found after
    the first period. The slope of ln(peak) against time is ``-4 nu_eff k^2``, and twice their
    mean spacing is the period.

    Parameters
    ----------
    t : numpy.ndarray
        Sample times, s (increasing).
    ke : numpy.ndarray
        Kinetic energy at those times (any unit: only its logarithm's slope counts).
    k : float
        Wavenumber of the mode, 1/m.
    period : float
        Expected period (linear theory), s: sets the windows.

    Returns
    -------
    nu_eff : float
        Effective kinematic viscosity, m^2/s; NaN with fewer than four peaks.
    period : float
        Measured period, s; NaN with fewer than four peaks.

    Examples
    --------
    >>> import numpy as np
    >>> k, T, nu = np.pi, 1.0, 1e-4
    >>> t = np.arange(0.0, 6.0, 0.005)
    >>> ke = np.exp(-4 * nu * k**2 * t) * np.sin(2 * np.pi * t / T) ** 2
    >>> nu_eff, period = kinetic_energy_decay(t, ke, k, T)
    >>> round(nu_eff / nu, 3), round(period, 3)
    (1.0, 1.0)
    """
    half = 0.5 * period
    peaks_t, peaks_v = [], []
    start = period
    while start + half <= t[-1] + 1e-12:
        sel = np.flatnonzero((t >= start) & (t < start + half))
        if sel.size < 3:
            break
        m = sel[np.argmax(ke[sel])]
        if m in (sel[0], sel[-1]):   # the peak lies outside: move the window on by a quarter
            start += 0.25 * period
            continue
        y0, y1, y2 = np.log(ke[m - 1:m + 2])
        den = y0 - 2 * y1 + y2
        s = 0.5 * (y0 - y2) / den if den < 0 else 0.0
        peaks_t.append(t[m] + s * (t[m + 1] - t[m]))
        peaks_v.append(y1 - 0.25 * (y0 - y2) * s)
        start = peaks_t[-1] + 0.25 * period   # the next peak lies half a period on: mid-window
    if len(peaks_t) < 4:
        return float("nan"), float("nan")
    pt, pv = np.array(peaks_t), np.array(peaks_v)
    slope = np.polyfit(pt, pv, 1)[0]
    return float(-slope / (4.0 * k * k)), float(2.0 * np.mean(np.diff(pt)))


CASE = StandingWave()
