"""Dam break (thesis 3.1, Table 1; Koshizuka & Oka 1996; Martin & Moyce 1952).

A water column of width L and height 2L at the left end of a tank 4L long. The front tip
distance from the left wall, ``front_x``, is the kinematic output compared with the experiments
in the normalisation ``T = t sqrt(2 g / L)``, ``Z = front_x / L``.

Cases of this module:

- ``dambreak`` (:class:`DamBreak`): the thesis' dam break, front position against Martin &
  Moyce (1952) and Koshizuka & Oka (1996);
- ``dambreak_pressure`` (:class:`DamBreakPressure`): impact pressure on the downstream wall,
  L = 0.4 m (thesis 3.3, Table 3);
- ``buchner`` (:class:`Buchner`): impact pressure against the MARIN experiment (Buchner 2002),
  with the momentum balance of the run-up on the downstream wall.
"""
from __future__ import annotations

import numpy as np

from ..analysis import momentum
from ..params import Param, ParameterError, parse_probes
from .base import (Case, Geometry, require_fits, require_probes_in_tank, require_resolved,
                   water_block_in_tank)


class DamBreak(Case):
    """2D dam break: a water column L x 2L released at the left end of a tank 4L long.

    Source: thesis section 3.1 and Table 1; the front position is compared with the
    experiments of Martin & Moyce (1952) and Koshizuka & Oka (1996) in ``T = t sqrt(2 g / L)``,
    ``Z = front_x / L``.

    Key parameters (defaults):

    - ``column_width`` L = 0.15 m and ``column_height`` 2L = 0.30 m;
    - ``tank_length`` 4L = 0.60 m and ``tank_height`` 3L = 0.45 m (assumed: the thesis gives
      none); the tank is open at the top;
    - ``dp`` = 0.00375 m (3200 fluid particles), ``t_end`` = 3 s;
    - ``probes``: pressure probes ``NAME:X,Y`` (fluid-interpolated) or ``NAME:X,Y@wall`` (read
      from the wall particles over ``sensor_size``), none by default.

    Timeseries column of its own: ``front_x`` (m), see :meth:`diagnostics`. Accuracy metric:
    ``front_rms_error`` (:meth:`error_metrics`).
    """

    name = "dambreak"
    description = "2D dam break: column L x 2L released in a tank 4L long (thesis 3.1)"
    case_params = [
        Param("column_width", 0.15, "m", "water column width L", low=0.0, low_open=True),
        Param("column_height", 0.30, "m", "water column height (2L)", low=0.0, low_open=True),
        Param("tank_length", 0.60, "m", "tank inner length (4L)", low=0.0, low_open=True),
        Param("tank_height", 0.45, "m", "tank inner height (3L, assumed: the thesis gives none)",
              low=0.0, low_open=True),
        Param("dp", 0.00375, "m", "initial particle spacing (3200 fluid particles)", low=0.0,
              low_open=True),
        Param("t_end", 3.0, "s", "simulated time", low=0.0, low_open=True, high=1e4),
        Param("probes", [], "m", "pressure probes NAME:X,Y;NAME:X,Y@wall (fluid-interpolated, or "
              "read from the wall particles over sensor_size)", kind=list, parse=parse_probes),
    ]

    def validate(self, v: dict) -> None:
        """Check that the column fits the tank, dp resolves it and the probes lie in the tank.

        Parameters
        ----------
        v : dict
            Resolved parameter values.

        Raises
        ------
        pcbench.ParameterError
            When the column is wider than the tank or taller than its walls, dp leaves fewer
            than two particles across the column's width or height, or a probe lies outside the
            tank.
        """
        require_fits(v, "column_width", "tank_length", "the column width")
        require_fits(v, "column_height", "tank_height", "the column height")
        require_resolved(v, "column_width", "column_height")
        require_probes_in_tank(v["probes"], v["tank_length"], v["tank_height"])

    def build(self, v: dict) -> Geometry:
        """The water column at rest in the left-bottom corner of the open-top tank.

        Parameters
        ----------
        v : dict
            Resolved parameter values.

        Returns
        -------
        Geometry
            See :func:`~pcbench.cases.base.water_block_in_tank` (one wall group, ``"tank"``).
        """
        return water_block_in_tank(v, v["column_width"], v["column_height"], v["tank_length"],
                                   v["tank_height"])

    def diagnostics(self, v: dict, geom: Geometry, state: dict) -> dict:
        """The front position.

        Parameters
        ----------
        v : dict
            Resolved parameter values.
        geom : Geometry
            The case's geometry.
        state : dict
            Solver state (per-particle arrays).

        Returns
        -------
        dict
            ``front_x``: the x of the furthest fluid particle plus dp/2 (its extent), measured
            from the left wall's face, m.
        """
        fl = state["kind"] == 0
        # front tip: the furthest fluid particle plus half a spacing (its extent), from x = 0
        return {"front_x": float(state["x"][fl].max() + 0.5 * v["dp"])}

    accuracy_defaults = {"t_end": 0.3}   # T = t sqrt(2 g / L) = 3.07: the Martin & Moyce range
    primary_metric = "front_rms_error"

    def characteristic_velocity(self, v: dict) -> float:
        """``sqrt(g H)`` of the column, H its height (Ritter's front runs at ``2 sqrt(g H)``).

        Parameters
        ----------
        v : dict
            Resolved parameter values.

        Returns
        -------
        float
            ``sqrt(g * column_height)``, m/s; the stress maps' scale too.
        """
        return float(np.sqrt(v["g"] * v["column_height"]))

    def error_metrics(self, v: dict, ts, manifest: dict) -> dict:
        """The front position against Martin & Moyce (1952).

        Parameters
        ----------
        v : dict
            Resolved parameter values of the run.
        ts : pandas.DataFrame
            The run's timeseries (column ``front_x``).
        manifest : dict
            The run's manifest (unused).

        Returns
        -------
        dict
            ``front_rms_error`` and ``front_max_error``: the RMS and the largest magnitude of the
            relative error of ``Z = front_x / L`` over ``T = t sqrt(2 g / L)`` in [1.5, 3], see
            :func:`pcbench.analysis.front.front_error_summary`; NaN when the run ends before
            T = 1.5.
        """
        from ..analysis.front import front_error_summary
        s = front_error_summary(ts, v["column_width"], v["g"], "martin_moyce_1952")
        return {"front_rms_error": s["rms_rel_error"], "front_max_error": s["max_abs_rel_error"]}


CASE = DamBreak()


class DamBreakPressure(DamBreak):
    """Dam-break impact pressure on the downstream wall, L = 0.4 m.

    Source: thesis section 3.3 and its collision study (Table 3).

    Key parameters (defaults, on top of :class:`DamBreak`'s):

    - ``column_width`` L = 0.4 m, ``column_height`` 0.8 m (2L, assumed);
    - ``tank_length`` 2.5L = 1.0 m, ``tank_height`` 1.2 m (3L, assumed: the thesis gives none);
    - ``dp`` = 0.01 m (3200 fluid particles); SPH ``alpha`` = 0.01, ``c0`` = 55 m/s;
    - ``probes``: ``P`` at P = (2.5L, 0.25L) = (1.0, 0.1) m on the right wall (read from the
      wall particles) and ``P_fluid`` at (0.99, 0.1) m in the fluid; columns in Pa.
    """

    name = "dambreak_pressure"
    description = "dam-break impact pressure at P = (2.5L, 0.25L), L = 0.4 m (thesis 3.3, Table 3)"
    defaults = {"column_width": 0.4, "column_height": 0.8, "tank_length": 1.0,
                "tank_height": 1.2,  # 3L, assumed (the thesis gives none)
                "dp": 0.01, "alpha": 0.01, "c0": 55.0,
                "probes": parse_probes("P:1.0,0.1@wall;P_fluid:0.99,0.1")}

    def error_metrics(self, v: dict, ts, manifest: dict) -> dict:
        """The front against Martin & Moyce (1952) while it runs free: the tank is only 2.5
        column widths long, so the comparison ends at the last measured point more than L / 4
        before the downstream wall. It starts at T = 1.4, as late as the dam break's window
        allows: before it the experiment's front lags every simulation (the release of its
        column took time; the dam break reports those points apart).

        Parameters
        ----------
        v : dict
            Resolved parameter values of the run.
        ts : pandas.DataFrame
            The run's timeseries (column ``front_x``).
        manifest : dict
            The run's manifest (unused).

        Returns
        -------
        dict
            ``front_rms_error`` and ``front_max_error`` over ``T = t sqrt(2 g / L)`` from 1.4 to
            that point (three measured points in the default tank) (:func:`pcbench.analysis.front.front_error_summary`); NaN when the run
            ends before it or no measured point lies in the window.
        """
        from ..analysis.front import front_error_summary
        from ..reference import load_reference
        L = v["column_width"]
        exp = load_reference("dambreak_front_martin_moyce_1952").data
        free = exp[exp["Z"] < v["tank_length"] / L - 0.25]
        nan = {"front_rms_error": float("nan"), "front_max_error": float("nan")}
        if free.empty:
            return nan
        T_end = float(free["T"].max())
        if float(ts["t"].max()) * np.sqrt(2.0 * v["g"] / L) < T_end:
            return nan
        s = front_error_summary(ts, L, v["g"], "martin_moyce_1952", t_range=(1.4, T_end))
        return {"front_rms_error": s["rms_rel_error"], "front_max_error": s["max_abs_rel_error"]}


class Buchner(DamBreak):
    """Dam break against the MARIN experiment (Buchner 2002), sensor P1 on the downstream wall.

    Source: Buchner (2002), PhD thesis, TU Delft (the MARIN experiment; the digitised curve as
    PySPH carries it), as compared by PySPH, Proteus and Adami et al. (2012). Outputs are
    compared in ``tstar = t sqrt(g / H)`` and ``pstar = p / (rho g H)``.

    Key parameters (defaults):

    - ``column_width`` 1.2 m, ``column_height`` H = 0.6 m;
    - ``tank_length`` 3.22 m, ``tank_height`` 2.0 m (assumed: the run-up must not overtop it);
    - ``dp`` = 0.01 m, ``t_end`` = 1.85 s, ``output_dt`` = 0.002 s; SPH ``c0`` = 50 m/s
      (about 20 sqrt(g H), assumed) and ``alpha`` = 0.02 (assumed);
    - ``probes``: two readings of P1 on the right wall, ``P1`` at y = 0.16 m (the sensor centre
      as TrixiParticles places it) and ``P1_02H`` at 0.2 H = 0.12 m (where PySPH, which carries
      the digitised curve used here, and Proteus compare this experiment; Adami et al. (2012)
      also shift the probe below the sensor), and ``P1_fluid`` at (3.21, 0.16) m in the fluid;
    - ``control_section`` (m, default 3.0): the upstream face of the control volume around
      the run-up, for the momentum balance (:mod:`pcbench.analysis.momentum`);
    - ``profile_dy`` (m, default 0.02): height of the bands of the downstream-wall pressure
      profile (0: off).
    """

    name = "buchner"
    description = "dam break, impact pressure P1 on the right wall vs Buchner (2002)"
    defaults = {"column_width": 1.2, "column_height": 0.6, "tank_length": 3.22, "tank_height": 2.0,
                "dp": 0.01, "t_end": 1.85, "alpha": 0.02, "c0": 50.0, "output_dt": 0.002,
                "probes": parse_probes("P1:3.22,0.16@wall;P1_02H:3.22,0.12@wall;P1_fluid:3.21,0.16")}
    case_params = DamBreak.case_params + [
        Param("control_section", 3.0, "m",
              "x of the upstream face of the control volume around the run-up (to the right wall): "
              "each row records the momentum flux through it, the volume's momentum, the inflow "
              "depth and velocity there (pcbench.analysis.momentum)", low=0.0, low_open=True),
        Param("profile_dy", 0.02, "m",
              "height of the bands of the downstream-wall pressure profile: each row records the mean "
              "wall pressure of every band up to the column height (columns p_wall_y<centre>); 0 = off",
              low=0.0),
    ]

    accuracy_defaults = {"t_end": 5.2 / np.sqrt(9.81 / 0.6)}   # tstar 5.2: the window [3, 5] T and beyond
    primary_metric = "p1_plateau_error"

    def error_metrics(self, v: dict, ts, manifest: dict) -> dict:
        """Errors against Buchner (2002), in ``tstar = t sqrt(g / H)``, ``pstar = p / (rho g H)``.

        Parameters
        ----------
        v : dict
            Resolved parameter values of the run.
        ts : pandas.DataFrame
            The run's timeseries (columns ``P1``, ``P1_02H`` and those of :meth:`diagnostics`).
        manifest : dict
            The run's manifest (unused).

        Returns
        -------
        dict
            All relative, NaN where the run lacks the probe or ends before ``tstar = 5``
            (every key but the first):

            - ``impact_time_error``: the first time P1 exceeds ``pstar = 0.25`` against the
              experiment's (whose pre-impact rows are noise up to 0.163);
            - ``p1_plateau_error``: the time mean of ``P1_02H`` (0.2 H) over ``tstar`` in
              [3, 5] against the experiment's;
            - ``wall_load_error``: ``abs(load / (flux - dM/dt) - 1)`` over ``tstar`` in [3, 5],
              the momentum balance of the run-up (load: the method's own, force sensor or
              pressure integral, plus the collision share; see
              :func:`pcbench.analysis.momentum.runup_summary`);
            - ``inflow_depth_error``: the depth at the control section against Ritter's;
            - ``energy_loss``: the share of the released potential energy not held as kinetic
              energy when the front meets the wall.
        """
        from ..analysis.impacts import first_crossing
        from ..reference import load_reference
        H, g, rho = v["column_height"], v["g"], v["rho0"]
        T = np.sqrt(H / g)
        out = dict.fromkeys(("impact_time_error", "p1_plateau_error", "wall_load_error", "inflow_depth_error",
                             "energy_loss"), float("nan"))
        ref = load_reference("dambreak_pressure_buchner_2002_p1").data
        tstar = ts["t"].to_numpy() / T
        if "P1" in ts:
            t_sim = first_crossing(tstar, ts["P1"].to_numpy() / (rho * g * H), 0.25)
            t_exp = first_crossing(ref["tstar"].to_numpy(), ref["pstar"].to_numpy(), 0.25)
            out["impact_time_error"] = abs(t_sim / t_exp - 1.0)
        if float(ts["t"].max()) < 5.0 * T:
            return out
        win, ref_win = (tstar >= 3.0) & (tstar <= 5.0), (ref["tstar"] >= 3.0) & (ref["tstar"] <= 5.0)
        if "P1_02H" in ts:
            sim = float(ts["P1_02H"].to_numpy()[win].mean()) / (rho * g * H)
            out["p1_plateau_error"] = abs(sim / float(ref["pstar"][ref_win].mean()) - 1.0)
        s = momentum.runup_summary(ts, v, 3.0 * T, 5.0 * T)
        out.update(wall_load_error=abs(s["ratio_load"] - 1.0), inflow_depth_error=abs(s["depth"] / s["depth_ritter"] - 1.0),
                   energy_loss=s["energy_loss"])
        return out

    def validate(self, v: dict) -> None:
        """The dam break's checks, and the control section between the column and the wall.

        Parameters
        ----------
        v : dict
            Resolved parameter values.

        Raises
        ------
        pcbench.ParameterError
            As :meth:`DamBreak.validate`, or on ``control_section`` when it does not lie between
            the column and the right wall less 2 dp.
        """
        super().validate(v)
        if not (v["column_width"] < v["control_section"] < v["tank_length"] - 2.0 * v["dp"]):
            raise ParameterError("control_section", f"{v['control_section']} m; allowed: between the column "
                                 f"({v['column_width']} m) and the right wall less 2 dp "
                                 f"({v['tank_length'] - 2.0 * v['dp']:g} m)")

    def build(self, v: dict) -> Geometry:
        """The tank of the dam break, its downstream wall a wall group of its own.

        Every layer of the downstream wall above the floor forms the group ``"downstream"``, so
        that the collision model's share of its load is recorded apart from the floor's
        (``collision_impulse_x_downstream``).

        Parameters
        ----------
        v : dict
            Resolved parameter values.

        Returns
        -------
        Geometry
            With ``extra["right_face"]`` (indices of the downstream wall's first-layer
            particles) and ``extra["profile_bands"]`` (column name to the indices in each band).
        """
        from .. import _core

        geom = super().build(v)
        geom.extra["right_face"] = momentum.face_particles(geom.x, geom.y, geom.kind, v["tank_length"], v["dp"],
                                                           v["tank_height"])
        wall = _core.WallGroup()
        wall.name = "downstream"
        geom.wall_groups.append(wall)
        geom.group[(geom.kind != 0) & (geom.x > v["tank_length"]) & (geom.y > 0.0)] = len(geom.wall_groups) - 1
        face, dy = geom.extra["right_face"], v["profile_dy"]
        bands = {}
        if dy > 0:
            for k in range(int(np.ceil(v["column_height"] / dy - 1e-9))):
                yc = (k + 0.5) * dy
                members = face[np.abs(geom.y[face] - yc) <= 0.5 * dy + 1e-9 * v["dp"]]
                if members.size:
                    bands[f"p_wall_y{yc:.3f}"] = members
        geom.extra["profile_bands"] = bands
        return geom

    def diagnostics(self, v: dict, geom: Geometry, state: dict) -> dict:
        """The front position and the run-up's momentum balance.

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
            ``front_x`` (m); from :mod:`pcbench.analysis.momentum`: ``wall_force``, the
            right-wall pressure force (N/m); ``cv_flux``, the momentum flux Phi through the
            control section (N/m); ``cv_momentum``, the control volume's momentum M (kg m/s per
            metre of width); ``inflow_depth`` (m) and ``inflow_velocity`` (m/s) at the control
            section; ``runup``, the run-up height on the wall (m); and one ``p_wall_y<centre>``
            column per profile band, its mean wall pressure (Pa).
        """
        out = super().diagnostics(v, geom, state)
        dp, xc = v["dp"], v["control_section"]
        sec = momentum.section(state, xc, 2.0 * dp)
        out.update({"wall_force": momentum.wall_force(state["p"], geom.extra["right_face"], dp),
                    "cv_flux": sec["flux"], "cv_momentum": momentum.cv_momentum(state, xc),
                    "inflow_depth": sec["depth"], "inflow_velocity": sec["velocity"],
                    "runup": momentum.runup_height(state, v["tank_length"], dp)})
        p = state["p"]
        out.update({name: float(np.mean(p[members])) for name, members in geom.extra["profile_bands"].items()})
        return out


PRESETS = (DamBreakPressure(), Buchner())
