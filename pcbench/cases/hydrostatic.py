"""Hydrostatic tank (thesis 4.1, Fig. 24-26): water at rest in an open-top tank. The wall
pressure at mid-bottom is compared with rho g h; particles through the walls (crossed_walls)
and the fluid-wall gap are the boundary diagnostics.

Defaults (assumed where the thesis gives none): tank 1.0 m wide, water 0.5 m deep, walls
0.6 m high, dp = 0.01 m, 2 s, c0 = 30 m/s (> 10 sqrt(g h)). The fluid starts in hydrostatic
balance (density by the inverse Tait law), so only the lattice's discreteness settles.

Note the reading of a wall probe under Adami: a first-layer wall particle sits dp/2 below the
face, so its extrapolated pressure is ideally rho g (h + dp/2), not rho g h (1 % high at
dp = 0.02 m, depth 0.5 m).
"""
from __future__ import annotations

import numpy as np

from ..params import Param, parse_probes
from .base import Case, Geometry, require_fits, require_probes_in_tank, require_resolved, water_block_in_tank
from .geometry import WALL


class Hydrostatic(Case):
    """Water at rest in an open-top tank: the wall pressure at mid-bottom against ``rho g h``.

    Source: thesis section 4.1 (Fig. 24-26). Particles through the walls (``crossed_walls``) and
    the fluid-wall gap are the boundary diagnostics. The fluid starts in hydrostatic balance, so
    only the lattice's discreteness settles.

    Key parameters (defaults, assumed where the thesis gives none):

    - ``tank_length`` = 1.0 m (inner width), ``depth`` h = 0.5 m, ``tank_height`` = 0.6 m;
    - ``dp`` = 0.01 m, ``t_end`` = 2 s, ``output_dt`` = 0.01 s, ``snapshot_dt`` = 0.1 s;
    - ``c0`` = 30 m/s (above 10 sqrt(g h));
    - ``probes``: ``P_bottom`` on the bottom wall at x = 0.5 m and ``P_fluid_bottom`` in the
      fluid 0.01 m above it (Pa).
    """

    name = "hydrostatic"
    description = "water at rest in a tank: mid-bottom wall pressure vs rho g h (thesis 4.1)"
    case_params = [
        Param("tank_length", 1.0, "m", "tank inner width", low=0.0, low_open=True),
        Param("depth", 0.5, "m", "water depth h", low=0.0, low_open=True),
        Param("tank_height", 0.6, "m", "tank wall height (open top)", low=0.0, low_open=True),
        Param("dp", 0.01, "m", "initial particle spacing", low=0.0, low_open=True),
        Param("t_end", 2.0, "s", "simulated time", low=0.0, low_open=True, high=1e4),
        Param("probes", parse_probes("P_bottom:0.5,0@wall;P_fluid_bottom:0.5,0.01"), "m",
              "pressure probes NAME:X,Y;NAME:X,Y@wall (fluid-interpolated, or read from the wall "
              "particles over sensor_size)", kind=list, parse=parse_probes),
    ]
    defaults = {"c0": 30.0, "output_dt": 0.01, "snapshot_dt": 0.1}

    def validate(self, v: dict) -> None:
        """Check that the water fits the tank, dp resolves it and the probes lie in the tank.

        Parameters
        ----------
        v : dict
            Resolved parameter values.

        Raises
        ------
        pcbench.ParameterError
            When the depth exceeds the wall height, dp leaves fewer than two particles across
            the tank or the depth, or a probe lies outside the tank.
        """
        require_fits(v, "depth", "tank_height", "the water depth")
        require_resolved(v, "tank_length", "depth")
        require_probes_in_tank(v["probes"], v["tank_length"], v["tank_height"])

    def build(self, v: dict) -> Geometry:
        """The tank filled to the depth h, in hydrostatic balance.

        Parameters
        ----------
        v : dict
            Resolved parameter values.

        Returns
        -------
        Geometry
            The tank length rounded to whole dp and filled wall to wall; ``extra["mid_bottom"]``
            holds the indices of the first-layer bottom-wall particles nearest to mid-bottom
            (two when their count is even).
        """
        dp = v["dp"]
        L = int(round(v["tank_length"] / dp)) * dp
        geom = water_block_in_tank(v, L, v["depth"], L, v["tank_height"])
        # the first-layer wall particles nearest to mid-bottom (two when the count is even)
        first = (geom.kind == WALL) & (np.abs(geom.y + 0.5 * dp) < 1e-9 * dp + 1e-12)
        dist = np.abs(geom.x - 0.5 * L)
        geom.extra["mid_bottom"] = np.flatnonzero(first & (dist <= dist[first].min() + 1e-9))
        return geom

    def diagnostics(self, v: dict, geom: Geometry, state: dict) -> dict:
        """The free surface, the mid-bottom wall pressure and the fluid through the walls.

        Parameters
        ----------
        v : dict
            Resolved parameter values.
        geom : Geometry
            The geometry of :meth:`build` (with ``extra["mid_bottom"]``, the first-layer wall
            particles nearest to mid-bottom).
        state : dict
            Solver state (per-particle arrays).

        Returns
        -------
        dict
            ``surface_y``: the top fluid particle plus dp/2, m; ``p_wall_mid_bottom``: the mean
            pressure of the mid-bottom wall particles, Pa; ``p_hydrostatic_mid_bottom``:
            ``rho0 g h`` at those particles (dp/2 below the face), Pa;
            ``fluid_through_walls``: fluid particles outside the tank's inner box now.
        """
        fl = state["kind"] == 0
        mid = geom.extra["mid_bottom"]
        # rho g h at the mid-bottom wall particles themselves (dp/2 below the face)
        h = geom.extra["depth"] - float(np.mean(state["y"][mid]))
        x, y = state["x"][fl], state["y"][fl]
        xmin, xmax, ymin, _ = geom.inner_box
        return {"surface_y": float(y.max() + 0.5 * v["dp"]),
                "p_wall_mid_bottom": float(np.mean(state["p"][mid])),
                "p_hydrostatic_mid_bottom": v["rho0"] * v["g"] * h,
                "fluid_through_walls": int(np.sum((x < xmin) | (x > xmax) | (y < ymin)))}


    accuracy_defaults = {"t_end": 2.0}
    primary_metric = "wall_pressure_error"

    def characteristic_velocity(self, v: dict) -> float:
        """``sqrt(g h)``: the long-wave speed of the layer (the fluid itself is at rest).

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

    def error_metrics(self, v: dict, ts, manifest: dict) -> dict:
        """The wall pressure and the residual motion over the last quarter of the run.

        Parameters
        ----------
        v : dict
            Resolved parameter values of the run.
        ts : pandas.DataFrame
            The run's timeseries (``p_wall_mid_bottom``, ``kinetic_energy``).
        manifest : dict
            The run's manifest (its fluid particle count gives the fluid mass).

        Returns
        -------
        dict
            ``wall_pressure_error``: ``abs(p / (rho0 g (h + dp/2)) - 1)``, p the mean wall
            pressure at mid-bottom (its first-layer particles, dp/2 below the face);
            ``kinetic_energy``: the largest fluid kinetic energy over ``M g h``, M the fluid
            mass (0 for water at rest).
        """
        late = ts["t"] >= 0.75 * float(ts["t"].max())
        h = v["depth"] + 0.5 * v["dp"]
        p = float(ts["p_wall_mid_bottom"][late].mean())
        mgh = v["rho0"] * manifest["particles"]["fluid"] * v["dp"] ** 2 * v["g"] * v["depth"]
        return {"wall_pressure_error": abs(p / (v["rho0"] * v["g"] * h) - 1.0),
                "kinetic_energy": float(ts["kinetic_energy"][late].max()) / mgh}


CASE = Hydrostatic()
