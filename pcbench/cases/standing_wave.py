"""Standing-wave decay: the first sloshing mode of a closed tank, small amplitude, no forcing.
What it measures is a scheme's numerical dissipation, as an effective kinematic viscosity.

Set-up: water of depth h in a tank of length L = pi / k (one half wavelength: the first mode),
k h = `kh` (1 by default). The fluid starts flat, in hydrostatic balance, with the velocity of the
linear standing wave at its zero crossing (eta = a cos(k x) sin(w t), t = 0):
  u = -a w cosh(k y) / sinh(k h) sin(k x),  v = a w sinh(k y) / sinh(k h) cos(k x)
(y above the bottom), w^2 = g k tanh(k h) (Lamb 1932 art. 227 and 257). Walls are free-slip
(Adami walls without wall viscosity, the default here), so viscous theory damps the amplitude
as exp(-gamma t) with gamma = 2 nu k^2 (Lamb 1932 art. 348, free surface and free-slip walls).
The kinetic energy peaks twice a period at a^2 scale, so a fit of ln(KE peaks) against t has
slope -2 gamma and gives nu_eff = gamma / (2 k^2). The thesis' artificial viscosity alone,
nu = alpha h c0 / 8 (2D, Monaghan 2005), predicts what the thesis scheme reads.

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
    defaults = {"c0": 15.0, "output_dt": 0.005, "snapshot_dt": 0.5, "wall": "adami"}
    accuracy_defaults = {"t_end": 8.25}
    primary_metric = "viscosity_over_water"

    def validate(self, v: dict) -> None:
        if v["depth"] < 4 * v["dp"]:
            raise ParameterError("dp", f"dp = {v['dp']} m leaves fewer than 4 particles over the depth "
                                 f"{v['depth']} m; allowed: dp <= depth / 4")
        if v["amplitude"] > 0.1 * v["depth"]:
            raise ParameterError("amplitude", f"{v['amplitude']} m is over a tenth of the depth: the "
                                 "linear theory the decay is read against fails; allowed: amplitude <= 0.1 depth")

    def geometry_numbers(self, v: dict) -> dict:
        """The lattice's own length, depth and wavenumber (L a whole number of dp)."""
        dp = v["dp"]
        h = round(v["depth"] / dp) * dp
        L = round(math.pi * v["depth"] / v["kh"] / dp) * dp
        k = math.pi / L
        omega = math.sqrt(v["g"] * k * math.tanh(k * h))
        return {"depth": h, "length": L, "k": k, "omega": omega, "period": 2 * math.pi / omega}

    def build(self, v: dict) -> Geometry:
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
        """sqrt(g h), the long-wave speed (the orbital speed a w is a hundred times smaller)."""
        return float(np.sqrt(v["g"] * v["depth"]))

    def diagnostics(self, v: dict, geom: Geometry, state: dict) -> dict:
        """eta_left: the surface at the left wall (top of the fluid within 2 dp of it) minus h."""
        fl = state["kind"] == 0
        near = fl & (state["x"] < 2.0 * v["dp"])
        top = float(state["y"][near].max() + 0.5 * v["dp"]) if np.any(near) else float("nan")
        return {"eta_left": top - geom.extra["depth"]}

    def error_metrics(self, v: dict, ts, manifest: dict) -> dict:
        """viscosity_over_water: nu_eff / 1e-6 m^2/s, nu_eff from the decay of the kinetic-energy
        peaks (module docstring), skipping the first period (the start's acoustic transient);
        excess_viscosity: (nu_eff - nu) / 1e-6, what the scheme adds to the physical nu it was given
        (SPH's laminar nu, 0 unless set: the thesis scheme's is all numerical; MPS's nu of eq 27); period_error: the period between
        kinetic-energy peaks (two a period) over the linear theory's, minus 1, in magnitude. NaN with fewer
        than four peaks after the first period."""
        n = self.geometry_numbers(v)
        t, ke = np.asarray(ts["t"], float), np.asarray(ts["kinetic_energy"], float)
        nu_eff, period = kinetic_energy_decay(t, ke, n["k"], n["period"])
        nu_set = float(v.get("nu", 0.0))   # the physical viscosity the run was given (SPH laminar, MPS eq 27)
        return {"viscosity_over_water": nu_eff / WATER_NU,
                "excess_viscosity": (nu_eff - nu_set) / WATER_NU,
                "period_error": abs(period / n["period"] - 1.0)}


def kinetic_energy_decay(t: np.ndarray, ke: np.ndarray, k: float, period: float) -> tuple[float, float]:
    """(nu_eff, period) from the kinetic energy of a standing wave: its peaks (one per half period,
    each the largest sample in a window of half a period, refined by a parabola through the three
    samples around it) after the first period; the slope of ln(peak) against time is -4 nu_eff k^2
    and twice their mean spacing is the period. (nan, nan) with fewer than four peaks."""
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
