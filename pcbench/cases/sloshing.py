"""Sloshing tanks: a closed rectangular tank, partly filled, moved as a rigid body (sway along x
or roll about a pivot), harmonic or from a measured record.

- `sloshing`: the thesis' tank (3.2, 4.3): 0.6 m x 0.3 m, fill 0.1175 m, X = 0.05 sin(2 pi t / 1.3),
  12 s; SPH alpha 0.1, c0 50 m/s, Adami wall with the collision model (a 0.92, b 0.2; the lid its
  own group with a 1.0, b 0.4); MPS nu 1e-6. The first natural period, 2 pi / sqrt(g k tanh(k d)),
  k = pi / l, is 1.19 s: the 1.3 s forcing is near resonance. Probe P: the thesis' figure giving
  P's position is lost. We put P on the left wall at the still-water level (0.1175 m), moving
  with the tank: the run-up passes it twice per cycle, so it sees the impacts (dry, then struck),
  the standard placement of a lateral-impact sensor (SPHERIC Test 10 puts its sensor 1 at the
  still level too). Its height is a parameter (`probes`). Fluid count: pcbench's wall particles
  sit dp/2 behind the face, so the tank holds 240 x 47 = 11,280 fluid particles at dp 0.0025
  (DualSPHysics, which puts them on the face, fills 239 x 47 = 11,233, the thesis' count).
- `sloshing_faltinsen`: Faltinsen et al. (2000): tank 1.73 m, depth 0.6 m (height 1.15 m as
  PySPH sets it up), sway A = 0.032 m, T = 1.3 s from rest (d = A (cos w t - 1), the velocity
  -A w sin w t of the stored experiment's header); elevation gauge 0.05 m from the left wall,
  moving with the tank.
- `sloshing_spheric10`: SPHERIC Benchmark Test 10, water, lateral impact: tank 0.900 m x 0.508 m,
  depth 0.093 m, rolled about the centre of the tank bottom by the measured roll record; pressure
  sensor 1 on the left wall at 0.093 m. The record's sign: taken as our counter-clockwise angle
  (motion_table_scale = +1). With the opposite sign (the record's header reads its positive roll
  as lowering the +x wall) the simulated left-wall impacts come half a period late (measured at
  dp 0.006: 3.2, 4.85, 6.45 s against 2.38, 4.07, 5.67, 7.31 s in the experiment); with +1 they
  fall within 0.07 s of the experiment's.
"""
from __future__ import annotations

import math

import numpy as np

from ..motion import harmonic, read_motion_record, swept_box, tabulated, wall_motion
from ..params import Param, ParameterError, parse_probes
from .base import Case, Geometry, require_fits, require_probes_in_tank, require_resolved
from .geometry import DUMMY, WALL, WallSet, lattice_block, tank

MOTIONS = ("sway", "roll")


def _probe_param(default: str) -> Param:
    return Param("probes", parse_probes(default), "m", "probes NAME:X,Y[@fluid|@wall|@eta][~tank] in "
                 "the tank's frame at t = 0 (see `pcbench params`)", kind=list, parse=parse_probes)


class Sloshing(Case):
    """A closed rectangular tank, partly filled, moved as a rigid body: impacts on the side wall.

    Source: thesis sections 3.2 and 4.3 (the thesis' tank). The tank sways along x or rolls
    about a pivot, harmonically (with an optional ramp) and/or by a measured record; the wall
    probes move with it. The first natural period of the default tank,
    ``2 pi / sqrt(g k tanh(k d))`` with ``k = pi / l``, is 1.19 s, so the 1.3 s forcing is near
    resonance. See the module docstring for the placement of probe P.

    Key parameters (defaults):

    - ``tank_length`` 0.6 m, ``tank_height`` 0.3 m (closed by a lid), ``depth`` 0.1175 m;
    - ``dp`` 0.0025 m (11,280 fluid particles), ``t_end`` 12 s, ``output_dt`` 0.002 s;
    - ``motion`` ``"sway"`` or ``"roll"``; ``amplitude`` 0.05 (m for sway, degrees for roll);
      ``period`` 1.3 s; ``phase`` (deg) in ``d = A (sin(2 pi t / T + phase) - sin(phase))``;
      ``ramp_periods``; ``pivot_x``, ``pivot_y`` (m, roll pivot in the tank frame; ``pivot_x``
      < 0 is the centre of the bottom);
    - ``motion_table`` (a CSV record, t in s and the displacement in m or the angle in deg) and
      ``motion_table_scale``;
    - ``lid_collision_a`` (dp) and ``lid_collision_b``: the lid's collision model (eq 35);
    - ``probes``: ``P`` on the left wall at the still-water level, y = 0.1175 m, and
      ``P_fluid`` in the fluid beside it, both moving with the tank;
    - SPH: ``alpha`` 0.1, ``c0`` 50 m/s, Adami walls, collision model a 0.92, b 0.2; MPS:
      ``nu`` 1e-6 m^2/s.
    """

    name = "sloshing"
    description = "sloshing tank under sway or roll: impact pressure on the side wall (thesis 3.2, 4.3)"
    case_params = [
        Param("tank_length", 0.6, "m", "tank inner length", low=0.0, low_open=True),
        Param("tank_height", 0.3, "m", "tank inner height (closed by a lid)", low=0.0, low_open=True),
        Param("depth", 0.1175, "m", "still-water fill depth", low=0.0, low_open=True),
        Param("dp", 0.0025, "m", "initial particle spacing", low=0.0, low_open=True),
        Param("t_end", 12.0, "s", "simulated time", low=0.0, low_open=True, high=1e4),
        Param("motion", "sway", "-", "rigid motion of the tank: sway (along x) or roll (about the pivot)",
              kind=str, choices=MOTIONS),
        Param("amplitude", 0.05, "m or deg", "harmonic amplitude: m for sway, degrees for roll; 0 with "
              "a motion_table", low=0.0, high=1e3),
        Param("period", 1.3, "s", "harmonic period", low=0.0, low_open=True, high=1e3),
        Param("phase", 0.0, "deg", "harmonic phase: d = A (sin(2 pi t / T + phase) - sin(phase))",
              low=-360.0, high=360.0),
        Param("ramp_periods", 0.0, "periods", "smooth start of the harmonic motion over this many "
              "periods (0 = none)", low=0.0, high=100.0),
        Param("pivot_x", -1.0, "m", "roll pivot x in the tank frame (< 0: the centre of the bottom)",
              low=-1e3, high=1e3),
        Param("pivot_y", 0.0, "m", "roll pivot y in the tank frame", low=-1e3, high=1e3),
        Param("motion_table", "", "-", "CSV record of the motion (t in s, then the displacement in m "
              "for sway or the angle in deg for roll), added to the harmonic part; a file name of "
              "reference_data/ or a path; empty = none", kind=str),
        Param("motion_table_scale", 1.0, "-", "factor on the table's motion column (e.g. -1 to turn "
              "a clockwise-positive roll into our counter-clockwise angle)", low=-1e3, high=1e3),
        Param("lid_collision_a", 1.0, "dp", "collision range a of the lid's wall group (eq 35), used "
              "when the collision model is on (collision_a > 0)", low=0.0, high=2.0),
        Param("lid_collision_b", 0.4, "-", "collision restitution b of the lid", low=0.0, high=1.0),
        _probe_param("P:0,0.1175@wall;P_fluid:0.0025,0.1175~tank"),
    ]
    defaults = {"output_dt": 0.002, "snapshot_dt": 0.1}
    method_defaults = {"sph": {"alpha": 0.1, "c0": 50.0, "wall": "adami", "collision_a": 0.92,
                               "collision_b": 0.2},
                       "mps": {"nu": 1e-6}}

    def validate(self, v: dict) -> None:
        """Check the fill, the resolution, the probes and the motion record.

        Parameters
        ----------
        v : dict
            Resolved parameter values.

        Raises
        ------
        pcbench.ParameterError
            When the fill exceeds the tank, dp does not resolve the tank or the depth, a probe
            lies outside the tank or names a wall group other than ``tank`` or ``lid``, or the
            motion table cannot be read.
        """
        require_fits(v, "depth", "tank_height", "the fill depth")
        require_resolved(v, "tank_length", "depth")
        require_probes_in_tank(v["probes"], v["tank_length"], v["tank_height"])
        for p in v["probes"]:
            if p.get("frame") not in (None, "tank", "lid"):
                raise ParameterError("probes", f"probe {p['name']}: wall group {p['frame']!r}; allowed: "
                                               "tank or lid")
        if v["motion_table"]:
            self.motion_record(v)  # read and check it now, before anything runs

    def motion_record(self, v: dict):
        """The motion table, read and scaled.

        Parameters
        ----------
        v : dict
            Resolved parameter values (``motion_table``, ``motion_table_scale``, ``motion``).

        Returns
        -------
        t : numpy.ndarray
            Times, s.
        value : numpy.ndarray
            Displacement in m (sway) or angle in rad (roll), times ``motion_table_scale``.

        Raises
        ------
        pcbench.ParameterError
            When the table cannot be read or has fewer than two columns.
        """
        df = read_motion_record(v["motion_table"])
        path = df.attrs["path"]
        if df.shape[1] < 2:
            raise ParameterError("motion_table", f"{path} needs two columns (t, motion), has {df.shape[1]}")
        t = df.iloc[:, 0].to_numpy(float)
        val = df.iloc[:, 1].to_numpy(float) * v["motion_table_scale"]
        if v["motion"] == "roll":
            val = np.radians(val)
        return t, val

    def motion(self, v: dict):
        """The tank's rigid motion: the harmonic part plus the recorded one.

        Parameters
        ----------
        v : dict
            Resolved parameter values.

        Returns
        -------
        _core.WallMotion
            About the pivot (the centre of the bottom unless ``pivot_x`` >= 0), built by
            :func:`pcbench.motion.wall_motion`.
        """
        L = v["tank_length"]
        pivot = (L / 2 if v["pivot_x"] < 0 else v["pivot_x"], v["pivot_y"])
        harmonics, tables = [], []
        if v["amplitude"] > 0:
            amp = {"amplitude_x": v["amplitude"]} if v["motion"] == "sway" else \
                  {"amplitude_theta": math.radians(v["amplitude"])}
            harmonics.append(harmonic(**amp, period=v["period"], phase=math.radians(v["phase"]),
                                      ramp_time=v["ramp_periods"] * v["period"]))
        if v["motion_table"]:
            t, val = self.motion_record(v)
            tables.append(tabulated(t, x=val) if v["motion"] == "sway" else tabulated(t, theta=val))
        return wall_motion(pivot, harmonics, tables)

    def build(self, v: dict) -> Geometry:
        """The fluid and the closed tank, two wall groups moving together.

        Parameters
        ----------
        v : dict
            Resolved parameter values.

        Returns
        -------
        Geometry
            Wall groups ``"tank"`` (floor and sides) and ``"lid"``, both with the tank's motion;
            the domain is the box swept by the moving tank up to ``t_end``; the frame group is
            ``"tank"``. ``extra`` holds the depth and tank length on the lattice (m) and, with
            the collision model on, the lid's collision settings.
        """
        from .. import _core

        dp, layers = v["dp"], v["wall_layers"]
        L, H = v["tank_length"], v["tank_height"]
        nx, ny = int(round(L / dp)), int(round(v["depth"] / dp))
        fx, fy = lattice_block(0.0, 0.0, nx, ny, dp)
        walls = WallSet()
        tank(walls, walls.add_group("tank"), nx * dp, H, dp, layers)
        lid = walls.add_group("lid")
        xs = np.arange(-layers, nx + layers) * dp + 0.5 * dp
        for k in range(layers):
            walls.add(xs, np.full(xs.shape, H + (k + 0.5) * dp), WALL if k == 0 else DUMMY, lid)
        wx, wy, wk, wg = walls.arrays()
        motion = self.motion(v)
        groups = []
        for name in walls.group_names:
            g = _core.WallGroup()
            g.name, g.motion = name, motion
            groups.append(g)
        margin = (layers + 2) * dp + 2 * v.get("h_factor", 1.5) * dp
        domain = swept_box((0.0, nx * dp, 0.0, H), motion, v["t_end"], margin)
        extra = {"depth": ny * dp, "tank_length": nx * dp}
        if v["collision_a"] > 0:
            extra["collision"] = {"lid": (v["lid_collision_a"], v["lid_collision_b"])}
        n_f = fx.size
        return Geometry(np.concatenate([fx, wx]), np.concatenate([fy, wy]),
                        np.concatenate([np.zeros(n_f, np.uint8), wk]),
                        np.concatenate([np.full(n_f, -1, np.int32), wg]), groups, domain,
                        np.full(n_f + wx.size, ny * dp), inner_box=(0.0, nx * dp, 0.0, H), extra=extra,
                        frame_group="tank", gauge_range=(0.0, H))

    def diagnostics(self, v: dict, geom: Geometry, state: dict) -> dict:
        """No columns of its own: the probes and wall diagnostics say what the tank does.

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
            Empty.
        """
        return {}

    # the thesis' own duration: seven whole periods after the two of start-up (with 6 s, three
    # impacts, the period read their jitter: 0.25 % at dp 0.01, 3.7 % at dp 0.005)
    accuracy_defaults = {"t_end": 12.0}
    metric_skip_cycles = 2
    primary_metric = "impact_period_error"

    def characteristic_velocity(self, v: dict) -> float:
        """The larger of ``sqrt(g h)`` and the tank's peak speed.

        Parameters
        ----------
        v : dict
            Resolved parameter values.

        Returns
        -------
        float
            ``max(sqrt(g h), u_tank)`` in m/s, ``u_tank = A w`` for sway and ``theta w`` times the
            distance from the pivot to a top corner for roll (``w = 2 pi / period``); with a
            recorded motion ``sqrt(g h)`` alone.
        """
        u = math.sqrt(v["g"] * v["depth"])
        w = 2.0 * math.pi / v["period"]
        if v["amplitude"] > 0 and not v["motion_table"]:
            if v["motion"] == "sway":
                u = max(u, v["amplitude"] * w)
            else:
                u = max(u, math.radians(v["amplitude"]) * w * math.hypot(0.5 * v["tank_length"], v["tank_height"]))
        return u

    def error_metrics(self, v: dict, ts, manifest: dict) -> dict:
        """The period of the impacts on probe P against the forcing period.

        Parameters
        ----------
        v : dict
            Resolved parameter values of the run.
        ts : pandas.DataFrame
            The run's timeseries (column ``P``, Pa).
        manifest : dict
            The run's manifest (unused).

        Returns
        -------
        dict
            ``impact_period_error``: ``abs(T_impacts / period - 1)`` after the first
            ``metric_skip_cycles`` (2) cycles of start-up, ``T_impacts`` from
            :func:`pcbench.analysis.sloshing.thesis_impacts`; NaN without a probe P or for a run
            shorter than two periods after the start-up.
        """
        from ..analysis.sloshing import thesis_impacts
        skip = self.metric_skip_cycles
        if "P" not in ts or float(ts["t"].max()) < (skip + 2.0) * v["period"]:
            return {"impact_period_error": float("nan")}
        st = thesis_impacts(ts, v["period"], skip_cycles=skip)
        return {"impact_period_error": abs(st.period / v["period"] - 1.0)}


class SloshingFaltinsen(Sloshing):
    """Sloshing under sway from rest: the free-surface elevation near the left wall.

    Source: Faltinsen, Rognebakke, Lukovsky & Timokha (2000), J. Fluid Mech. 407, 201-234
    (Fig. 7, digitised as in PySPH), with the tank height as PySPH sets it up. The motion
    ``d = A (cos w t - 1)`` (``phase`` 90 deg) starts from rest, as the stored experiment's
    header gives the velocity ``-A w sin w t``.

    Key parameters (defaults):

    - ``tank_length`` 1.73 m, ``tank_height`` 1.15 m, ``depth`` 0.6 m;
    - sway ``amplitude`` A = 0.032 m, ``period`` 1.3 s, ``phase`` 90 deg;
    - ``dp`` 0.01 m, ``t_end`` 10 s, ``output_dt`` 0.01 s;
    - ``probes``: elevation gauge ``eta`` 0.05 m from the left wall (m above the still level
      0.6 m, moving with the tank) and ``P_left`` on the left wall at y = 0.6 m (Pa);
    - SPH: ``alpha`` 0.05, ``c0`` 30 m/s, Adami walls, collision model a 0.92, b 0.2.
    """

    name = "sloshing_faltinsen"
    description = "sloshing, Faltinsen et al. (2000): elevation 0.05 m from the left wall vs experiment"
    defaults = {"tank_length": 1.73, "tank_height": 1.15, "depth": 0.6, "amplitude": 0.032,
                "period": 1.3, "phase": 90.0, "dp": 0.01, "t_end": 10.0, "output_dt": 0.01,
                "snapshot_dt": 0.25, "probes": parse_probes("eta:0.05,0.6@eta~tank;P_left:0,0.6@wall")}
    method_defaults = {"sph": {"alpha": 0.05, "c0": 30.0, "wall": "adami", "collision_a": 0.92,
                               "collision_b": 0.2},
                       "mps": {"nu": 1e-6}}
    accuracy_defaults = {"t_end": 10.0}
    primary_metric = "elevation_rms_error"

    def error_metrics(self, v: dict, ts, manifest: dict) -> dict:
        """The elevation at gauge ``eta`` against the experiment.

        Parameters
        ----------
        v : dict
            Resolved parameter values of the run.
        ts : pandas.DataFrame
            The run's timeseries (column ``eta``, m).
        manifest : dict
            The run's manifest (unused).

        Returns
        -------
        dict
            ``elevation_rms_error``: the RMS of simulated minus measured elevation over the
            experiment's times within the run, relative to the experiment's largest
            ``abs(eta)`` there (:func:`pcbench.analysis.sloshing.faltinsen_error`); NaN
            without the gauge.
        """
        from ..analysis.sloshing import faltinsen_error
        if "eta" not in ts:
            return {"elevation_rms_error": float("nan")}
        return {"elevation_rms_error": faltinsen_error(ts, "eta")["rms_rel"]}


class SloshingSpheric10(Sloshing):
    """SPHERIC Benchmark Test 10, water, lateral impact: sensor-1 pressure under a measured roll.

    Source: Souto-Iglesias et al. (2015), SPHERIC Test 10. The tank rolls about the centre of its
    bottom by the measured roll record, taken as a counter-clockwise angle
    (``motion_table_scale`` = +1; the module docstring says why).

    Key parameters (defaults):

    - ``tank_length`` 0.900 m, ``tank_height`` 0.508 m, ``depth`` 0.093 m;
    - ``motion`` ``"roll"``, ``amplitude`` 0, ``motion_table``
      ``sloshing_roll_spheric10.csv`` (reference data);
    - ``dp`` 0.003 m, ``t_end`` 7.6 s, ``output_dt`` 0.001 s;
    - ``probes``: ``P1`` (sensor 1) on the left wall at z = 0.093 m, ``P1_fluid`` in the fluid
      beside it (Pa), and gauge ``eta_left`` 0.05 m from the left wall (m);
    - SPH: ``alpha`` 0.05, ``c0`` 20 m/s, Adami walls, collision model a 0.92, b 0.2.
    """

    name = "sloshing_spheric10"
    description = "sloshing, SPHERIC Test 10 (water, lateral impact): sensor-1 pressure vs experiment"
    defaults = {"tank_length": 0.9, "tank_height": 0.508, "depth": 0.093, "motion": "roll",
                "amplitude": 0.0, "motion_table": "sloshing_roll_spheric10.csv",
                "motion_table_scale": 1.0, "dp": 0.003, "t_end": 7.6, "output_dt": 0.001,
                "snapshot_dt": 0.1,
                "probes": parse_probes("P1:0,0.093@wall;P1_fluid:0.0039,0.093~tank;eta_left:0.05,0.093@eta~tank")}
    method_defaults = {"sph": {"alpha": 0.05, "c0": 20.0, "wall": "adami", "collision_a": 0.92,
                               "collision_b": 0.2},
                       "mps": {"nu": 1e-6}}


    accuracy_defaults = {"t_end": 7.6}
    primary_metric = "impact_peak_error"

    def error_metrics(self, v: dict, ts, manifest: dict) -> dict:
        """Sensor 1 (probe ``P1``) against the experiment, over the impacts within the run.

        Parameters
        ----------
        v : dict
            Resolved parameter values of the run.
        ts : pandas.DataFrame
            The run's timeseries (column ``P1``, Pa).
        manifest : dict
            The run's manifest (unused).

        Returns
        -------
        dict
            ``impact_peak_error`` and ``impact_impulse_error``:
            ``abs(mean simulated / mean measured - 1)`` of the impact peaks and pressure
            impulses (the experiment's 100 repeats spread by about 20 % on the first peak:
            errors below that are within the experiment); ``impact_time_shift_s``: the largest
            ``abs(t_sim - t_exp)`` of a peak, s. All NaN without ``P1`` or without an impact
            within the run.
        """
        from ..analysis.sloshing import spheric10_impacts, spheric10_summary
        nan = float("nan")
        if "P1" not in ts:
            return {"impact_peak_error": nan, "impact_impulse_error": nan, "impact_time_shift_s": nan}
        s = spheric10_summary(spheric10_impacts(ts, "P1"))
        if not s["impacts"]:
            return {"impact_peak_error": nan, "impact_impulse_error": nan, "impact_time_shift_s": nan}
        return {"impact_peak_error": abs(s["peak_rel_error"]), "impact_impulse_error": abs(s["impulse_rel_error"]),
                "impact_time_shift_s": s["max_abs_dt"]}


CASE = Sloshing()
PRESETS = (SloshingFaltinsen(), SloshingSpheric10())
