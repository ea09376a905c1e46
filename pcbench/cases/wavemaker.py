"""Wave flume: a piston wave maker at the left of a flat flume, the far end a solid wall, a physical
sponge or a numerical damping zone; elevation gauges along the flume.

- `wavemaker`: the thesis' flume (Table 4): depth h = 1 m, dp 0.02, T = 1 s, piston
  X = 0.08 h sin(2 pi t / T) (stroke S = 0.16 m), SPH alpha 0.003, c0 150 m/s, collision model
  a 0.8, b 0.2, 60 s. The piston's face rests at x = piston_x; `flume_length` is the distance from
  it to the end wall (end=wall: 9.46 m, 473 x 50 = 23,650 fluid particles at dp 0.02, the thesis'
  count) or to the start of the absorber (end=sponge or damping), which is added beyond it
  followed by a solid wall. The stroke is given (`stroke`) or follows from a target height
  (`wave_height` > 0) by the first-order Biesel transfer function (thesis eq 61). A measured piston
  record (`motion_table`, column `motion_table_column`) is added to the harmonic part.
- The sponge (end=sponge): the thesis' figure of its sponge is lost. Ours is a porous block of
  fixed particles (own wall group "sponge", kind WALL: SPH DBC integrates their density like any
  wall particle, the Adami wall extrapolates their pressure, MPS puts them in the PPE) on the fluid
  lattice taking every `sponge_spacing`-th site in x and y (porosity 1 - 1/spacing^2: 0.96 at the
  default 5), from the bed to `sponge_height` above it, `sponge_length` long; fluid fills its pores.
  Its particles never hold a negative Adami pressure (the group is tensionless, as are the bed
  and end wall; see the smoothing-length note): a rod's dry top extrapolates -rho g times its
  height above the water, and with the h = 2 dp kernel that pulled the surface into it until the
  density check stopped the run (t = 1.7 s on the flume below).
  The spacing was chosen by measurement (depth 0.3 m, dp 0.02, T 1.5 s, H 0.03 m, a 3 m block,
  h = 2 dp, five gauges over t in [14, 20] s, a -march=native build): Kr 0.139 at spacing 4,
  0.093 at 5, 0.125 at 6, 0.177 at 7; a 4.5 m block at 5 reads 0.115. Rerun on the portable
  x86-64-v3 build (the same numbers on every such machine): 0.145 at 5 (0.085 at the wave's
  frequency alone), a 4.5 m block 0.111, a two-wavelength (4.68 m) block 0.167 over [14, 26] s.
  `sponge_spacing_end` grades the block (equal segments whose spacing steps by one from the
  entrance to the end): 8 to 4 read 0.107, 7 to 3 0.175. The pore flow is chaotic (the
  same block read 0.093 and 0.145 on two builds), so differences of 0.03-0.05 are within what
  the separation resolves in this short window. With the thesis kernel (sqrt(2) dp) the same scan read
  0.54 at 2 (a dense block reflects like a wall), 0.10 at 4, 0.11 at 5, 0.065 at 6, 0.029 at 7 and
  0.18 at 8 (too sparse: the wave crosses it, meets the end wall and crosses back).
  The thesis' sponge flume holds 29,275 fluid particles; ours holds what `pcbench run` reports.
- The damping zone (end=damping): fluid velocities relax as dv/dt = -sigma v with sigma ramped
  quadratically from 0 to `damping_sigma` over `damping_length` (cpp/zones/step_modifier.hpp;
  Israeli & Orszag 1981).
- Smoothing length: SPH flumes default to h = 2 dp (`h_factor` 2, so `wall_layers` 4 to cover the
  support 2h), not the thesis' sqrt(2) dp (Table 1). Measured on the linear flume (depth 0.3 m,
  T 1.5 s, H 0.03 m, dp 0.02, c0 17, alpha 0.01, 13 gauges over three wavelengths): h = sqrt(2) dp
  loses 23.5 % of the height over 3 L and reads L +5.6 % of Airy; 1.7 dp loses 7.2 % (L +1.7 %);
  2 dp loses 5.4 % (L +1.2 %, H +2.7 % of Biesel), and at dp 0.01 2.4 % (L +0.7 %); with the
  fixed walls tensionless (below) 5.9 % (L +0.9 %, H +3.3 %). The loss at
  sqrt(2) dp is neither the artificial viscosity, c0, the time step nor the collision model (each
  varied alone), and grows at dp 0.01 (32.5 %): too few neighbours (about 25) for the Wendland
  kernel in a wave only a few dp high. A 2 dp kernel costs 1.3x the step time at dp 0.02.
- Tension: the flume's fixed walls (group "flume": bed and end wall) and the sponge never hold a
  negative Adami pressure; the piston does (it draws the water after it as it retracts). A dry
  wall particle above the water line extrapolates -rho g times its height above it: adhesion no
  water has. With the end wall's tension the damping-zone flume (3 m, 2 L zone) reflected Kr
  0.067 (sigma 2.5 / 5 / 20: 0.072 / 0.070 / 0.082; a 3 L zone 0.062), without it 0.012.
- Gauges: the thesis' figure giving its two gauge positions is lost; ours (parameters, `probes`)
  sit 4.0 m and 4.4 m from the piston (dx = 0.26 L at T = 1 s, inside Goda & Suzuki's
  0.05 < dx / L < 0.45).
- `wavemaker_ciemito`: the CIEMito flume (reference_data/waves_piston_ciemito.csv): depth 0.31 m,
  piston face at x = 1.0 m driven by the measured `piston_x`, gauges WG1 x = 1.38 m and
  WG2 x = 2.83 m, a damping zone beyond x = 4 m (the flume's structure there is not published).
  SPH defaults as the thesis flume's (Adami wall, h = 2 dp). Measured at dp 0.0155 (c0 20,
  alpha 0.01), WG1 / WG2 over the windows before reflections: DBC walls with h = sqrt(2) dp read
  H -11.9 % / -33.3 % of the experiment (RMS 8.6 % / 18.0 % of H); DBC with 2 dp -7.6 % / -15.6 %;
  Adami with 2 dp +0.3 % / -8.9 % (RMS 7.2 % / 8.8 %): a DBC bed carries the artificial viscosity
  (a no-slip bed under a boundary layer about 1 dp thick), the Adami bed does not.
"""
from __future__ import annotations


import numpy as np

from ..analysis.waves import breaking_height, stroke_for_height, wavelength
from ..motion import piston_motion, read_motion_record, travel_x
from ..params import Param, ParameterError, parse_probes
from .base import Case, Geometry, require_resolved
from .geometry import (FLUID, WALL, WallSet, flat_bed, graded_spacings, lattice_block, sparse_sites,
                       vertical_wall)

ENDS = ("wall", "sponge", "damping")


class Wavemaker(Case):
    """Piston wave flume: wave generation, absorption and reflection.

    Source: thesis section 4.4 and Table 4. A piston at the left of a flat flume makes regular
    waves (first-order Biesel transfer function, thesis eq 61); the far end is a solid wall, a
    physical sponge (a porous block of fixed particles) or a numerical damping zone (Israeli &
    Orszag 1981), each before a solid wall; elevation gauges read the waves along the flume (see
    the module docstring for the choices and measurements behind the defaults).

    Key parameters (defaults):

    - ``depth`` h = 1 m; ``flume_length`` 9.46 m from the piston's rest face to the end wall
      (or to the start of the absorber); ``flume_height`` 0 (= 2 h); ``piston_x`` 0 m;
    - ``stroke`` S = 0.16 m (full excursion, piston ``X = 0.08 sin(2 pi t / T)`` m), or
      ``wave_height`` H > 0 (m) setting the stroke by Biesel; ``period`` T = 1 s;
      ``ramp_periods`` 2;
    - ``motion_table`` and ``motion_table_column``: a measured piston displacement (m) added to
      the harmonic part;
    - ``end``: ``"wall"``, ``"sponge"`` (``sponge_length`` 3 m, ``sponge_spacing`` 5 dp,
      ``sponge_spacing_end``, ``sponge_height``) or ``"damping"`` (``damping_length``, 0 = two
      wavelengths; ``damping_sigma`` 10 1/s);
    - ``dp`` 0.02 m (23,650 fluid particles with the end wall), ``t_end`` 60 s;
    - ``probes``: elevation gauges ``G1`` and ``G2`` 4.0 m and 4.4 m from the piston (m above
      the still level);
    - SPH: ``alpha`` 0.003, ``c0`` 150 m/s, Adami walls, collision model a 0.8, b 0.2,
      ``h_factor`` 2 with ``wall_layers`` 4; MPS: ``nu`` 1e-6 m^2/s.

    Accuracy metric: ``wave_height_error`` (:meth:`error_metrics`).
    """

    name = "wavemaker"
    description = "piston wave flume: wave generation, absorption and reflection (thesis 4.4, Table 4)"
    case_params = [
        Param("depth", 1.0, "m", "still-water depth h", low=0.0, low_open=True),
        Param("flume_length", 9.46, "m", "piston rest face to the end wall (end=wall) or to the start "
              "of the absorber (sponge, damping)", low=0.0, low_open=True),
        Param("flume_height", 0.0, "m", "height of the piston and end walls; 0 = 2 depth", low=0.0),
        Param("piston_x", 0.0, "m", "x of the piston face at rest", low=-1e3, high=1e3),
        Param("stroke", 0.16, "m", "piston stroke S (full excursion, twice the amplitude); thesis "
              "0.16 h", low=0.0, high=100.0),
        Param("wave_height", 0.0, "m", "target wave height H; > 0 sets the stroke by Biesel (thesis "
              "eq 61) instead of `stroke`", low=0.0, high=100.0),
        Param("period", 1.0, "s", "wave (piston) period T", low=0.0, low_open=True, high=100.0),
        Param("ramp_periods", 2.0, "periods", "smooth start of the piston over this many periods",
              low=0.0, high=100.0),
        Param("motion_table", "", "-", "CSV record of the piston displacement (t in s, column "
              "`motion_table_column` in m), added to the harmonic part; a file of reference_data/ "
              "or a path; empty = none", kind=str),
        Param("motion_table_column", "piston_x", "-", "column of motion_table holding the "
              "displacement", kind=str),
        Param("end", "wall", "-", "far end: solid wall, physical sponge (porous block of fixed "
              "particles) or numerical damping zone, each before a solid wall", kind=str, choices=ENDS),
        Param("sponge_length", 3.0, "m", "end=sponge: length of the porous block", low=0.0,
              low_open=True),
        Param("sponge_spacing", 5, "dp", "end=sponge: lattice spacing of the block's particles "
              "(porosity 1 - 1/spacing^2); with sponge_spacing_end, the spacing at its entrance",
              kind=int, low=2, high=10),
        Param("sponge_spacing_end", 0, "dp", "end=sponge: graded block, the spacing at its far end: "
              "the block is cut into equal segments whose spacings step by one from sponge_spacing "
              "to this; 0 = a uniform block", kind=int, low=0, high=10),
        Param("sponge_height", 0.0, "m", "end=sponge: block height above the bed; 0 = 1.5 depth",
              low=0.0),
        Param("damping_length", 0.0, "m", "end=damping: zone length; 0 = two linear wavelengths "
              "of `period`", low=0.0),
        Param("damping_sigma", 10.0, "1/s", "end=damping: relaxation rate sigma_max at the zone's "
              "end", low=0.0, low_open=True, high=1e4),
        Param("dp", 0.02, "m", "initial particle spacing", low=0.0, low_open=True),
        Param("t_end", 60.0, "s", "simulated time", low=0.0, low_open=True, high=1e4),
        Param("probes", parse_probes("G1:4.0,1.0@eta;G2:4.4,1.0@eta"), "m", "probes NAME:X,Y[@fluid|"
              "@wall|@eta][~piston] in the lab; gauges NAME:X,Y@eta read eta above the still level "
              "Y", kind=list, parse=parse_probes),
    ]
    defaults = {"output_dt": 0.01, "snapshot_dt": 1.0}
    method_defaults = {"sph": {"alpha": 0.003, "c0": 150.0, "wall": "adami", "collision_a": 0.8,
                               "collision_b": 0.2, "h_factor": 2.0, "wall_layers": 4},
                       "mps": {"nu": 1e-6}}

    # ---------------------------------------------------------------- runtime against error
    accuracy_defaults = {"t_end": 12.0}
    primary_metric = "wave_height_error"

    def characteristic_velocity(self, v: dict) -> float:
        """``sqrt(g h)``: the long-wave speed of the flume.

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
        """Wave height and period at the first elevation gauge against the piston's.

        The waves are taken after the ramped train is established at the gauge:
        ``(ramp_periods + 1) T`` plus the travel from the piston at the group velocity.

        Parameters
        ----------
        v : dict
            Resolved parameter values of the run.
        ts : pandas.DataFrame
            The run's timeseries (the gauge's column, m).
        manifest : dict
            The run's manifest (unused).

        Returns
        -------
        dict
            ``wave_height_error``: ``abs(H / H_Biesel - 1)``, H the mean zero up-crossing height,
            ``H_Biesel`` the target height or Biesel's height of the stroke (thesis eq 61);
            ``period_error``: ``abs(T_mean / period - 1)``. NaN without an elevation gauge
            (probe ``@eta``), with a motion table, for a run that ends less than two periods
            after the train is established, or with fewer than two waves.
        """
        from ..analysis import waves
        nan = {"wave_height_error": float("nan"), "period_error": float("nan")}
        gauges = [q for q in v["probes"] if q.get("on") == "eta" and q["name"] in ts]
        if not gauges or v["motion_table"]:
            return nan
        q, T, h = gauges[0], v["period"], v["depth"]
        t0 = (v["ramp_periods"] + 1.0) * T + (q["x"] - v["piston_x"]) / waves.group_velocity(T, h, v["g"])
        if float(ts["t"].max()) < t0 + 2.0 * T:
            return nan
        st = waves.zero_up_crossing(ts["t"], ts[q["name"]], t_start=t0)
        if st.n_waves < 2:
            return nan
        kh = waves.dispersion_wavenumber(T, h, v["g"]) * h
        target = v["wave_height"] if v["wave_height"] > 0 else self.stroke(v) * waves.biesel_height_to_stroke(kh)
        return {"wave_height_error": abs(st.H_mean / target - 1.0), "period_error": abs(st.T_mean / T - 1.0)}

    # ---------------------------------------------------------------- parameters
    def stroke(self, v: dict) -> float:
        """The harmonic stroke: given, or from the target height by Biesel (thesis eq 61).

        Parameters
        ----------
        v : dict
            Resolved parameter values.

        Returns
        -------
        float
            Stroke S (full excursion), m: ``stroke``, or with ``wave_height`` > 0 the stroke of
            :func:`pcbench.analysis.waves.stroke_for_height`.
        """
        if v["wave_height"] > 0:
            return float(stroke_for_height(v["wave_height"], v["period"], v["depth"], v["g"]))
        return v["stroke"]

    def absorber_length(self, v: dict) -> float:
        """Length of the absorber beyond ``flume_length``.

        Parameters
        ----------
        v : dict
            Resolved parameter values.

        Returns
        -------
        float
            m: ``sponge_length`` for ``end="sponge"``; ``damping_length`` (0: two linear
            wavelengths of ``period``) for ``end="damping"``; 0 for ``end="wall"``.
        """
        if v["end"] == "sponge":
            return v["sponge_length"]
        if v["end"] == "damping":
            return v["damping_length"] or 2.0 * float(wavelength(v["period"], v["depth"], v["g"]))
        return 0.0

    def height(self, v: dict) -> float:
        """Height of the piston and end walls: ``flume_height``, or twice the depth when 0 (m)."""
        return v["flume_height"] or 2.0 * v["depth"]

    def validate(self, v: dict) -> None:
        """Check the resolution, the walls, the target height, the sponge, probes and motion.

        Parameters
        ----------
        v : dict
            Resolved parameter values.

        Raises
        ------
        pcbench.ParameterError
            When dp leaves fewer than 4 particles over the depth or the flume, ``flume_height``
            does not exceed the depth, ``wave_height`` reaches the breaking limit (Miche 1944),
            the sponge is not resolved or ``sponge_spacing_end`` is 1, a probe lies outside the
            flume or names a wall group other than ``piston``, the motion table cannot be read,
            or the piston does not move at all.
        """
        require_resolved(v, "depth", "flume_length", per=4)
        if v["flume_height"] and v["flume_height"] <= v["depth"]:
            raise ParameterError("flume_height", f"{v['flume_height']} m does not exceed the depth "
                                 f"{v['depth']} m; allowed: flume_height > depth (or 0)")
        if v["wave_height"] > 0:
            hb = float(breaking_height(v["period"], v["depth"], v["g"]))
            if v["wave_height"] >= hb:
                raise ParameterError("wave_height", f"{v['wave_height']} m reaches the breaking limit "
                                     f"{hb:.3g} m (Miche 1944) at T = {v['period']} s, h = {v['depth']} m; "
                                     f"allowed: 0 < wave_height < {hb:.3g}")
        if v["end"] == "sponge":
            last = v["sponge_spacing_end"]
            if last == 1:
                raise ParameterError("sponge_spacing_end", "1 fills the block; allowed: 0 (uniform) "
                                                           "or 2 .. 10")
            spacings = graded_spacings(v["sponge_spacing"], last or v["sponge_spacing"])
            require_resolved(v, "sponge_length", per=2 * sum(spacings))
        x_lo, x_hi = v["piston_x"], v["piston_x"] + v["flume_length"] + self.absorber_length(v)
        for p in v["probes"]:
            if p.get("frame") not in (None, "piston"):
                raise ParameterError("probes", f"probe {p['name']}: wall group {p['frame']!r}; "
                                               "allowed: piston")
            if not (x_lo < p["x"] <= x_hi and 0 <= p["y"] <= self.height(v)):
                raise ParameterError("probes", f"probe {p['name']} at ({p['x']}, {p['y']}) is outside "
                                     f"the flume ({x_lo:g}, {x_hi:g}] x [0, {self.height(v):g}] m")
        if v["motion_table"]:
            self.piston_record(v)
        if v["stroke"] == 0 and v["wave_height"] == 0 and not v["motion_table"]:
            raise ParameterError("stroke", "the piston does not move; allowed: stroke > 0, "
                                 "wave_height > 0 or a motion_table")

    def piston_record(self, v: dict):
        """The measured piston displacement of ``motion_table``.

        Parameters
        ----------
        v : dict
            Resolved parameter values (``motion_table``, ``motion_table_column``).

        Returns
        -------
        t : numpy.ndarray
            Times, s.
        x : numpy.ndarray
            Piston displacement from its rest position, m.

        Raises
        ------
        pcbench.ParameterError
            When the table cannot be read or lacks the column.
        """
        col = v["motion_table_column"]
        df = read_motion_record(v["motion_table"])
        path = df.attrs["path"]
        if col not in df.columns:
            raise ParameterError("motion_table_column", f"{path.name} has no column {col!r}; allowed: "
                                 f"{', '.join(map(str, df.columns[1:]))}")
        return df.iloc[:, 0].to_numpy(float), df[col].to_numpy(float)

    def motion(self, v: dict):
        """The piston's motion: the ramped harmonic stroke plus the recorded displacement.

        Parameters
        ----------
        v : dict
            Resolved parameter values.

        Returns
        -------
        _core.WallMotion
            Built by :func:`pcbench.motion.piston_motion`.
        """
        table = self.piston_record(v) if v["motion_table"] else None
        return piston_motion(self.stroke(v), v["period"], v["ramp_periods"] * v["period"], table)

    # ---------------------------------------------------------------- geometry
    def build(self, v: dict) -> Geometry:
        """The fluid, the bed and end wall, the piston and the absorber.

        Parameters
        ----------
        v : dict
            Resolved parameter values.

        Returns
        -------
        Geometry
            Wall groups ``"flume"`` (bed, running under the piston's whole travel, and end
            wall), ``"piston"`` (moving) and, for ``end="sponge"``, ``"sponge"``; a damping zone
            as a step modifier for ``end="damping"``. ``extra`` holds the depth on the lattice,
            the stroke, ``x_end`` and ``x_absorber`` (m), the piston travel and the sponge's
            spacings, porosity and particle count.
        """
        from .. import _core

        dp, layers, h = v["dp"], v["wall_layers"], v["depth"]
        x0 = v["piston_x"]
        height = self.height(v)
        nx = int(round((v["flume_length"] + self.absorber_length(v)) / dp))
        ny = int(round(h / dp))
        x_end = x0 + nx * dp
        x_absorb = x0 + int(round(v["flume_length"] / dp)) * dp
        motion = self.motion(v)
        back, fwd = travel_x(motion, v["t_end"])
        x_bed0 = x0 + back - (layers + 2) * dp        # the bed runs under the piston's whole travel
        x_bed0 = x0 - np.ceil((x0 - x_bed0) / dp) * dp

        fx, fy = lattice_block(x0, 0.0, nx, ny, dp)
        walls = WallSet()
        flume = walls.add_group("flume")
        flat_bed(walls, flume, x_bed0, x_end + layers * dp, dp, layers)
        vertical_wall(walls, flume, x_end, height, dp, layers, facing=-1)
        piston = walls.add_group("piston")
        vertical_wall(walls, piston, x0, height, dp, layers, facing=+1)
        # the fixed bed and end wall never pull (tensionless); the piston keeps eq 59's tension,
        # which draws the water after it as it retracts
        extra = {"depth": ny * dp, "stroke": self.stroke(v), "x_end": x_end, "x_absorber": x_absorb,
                 "piston_travel": (back, fwd), "tensionless_groups": ("flume",)}
        modifiers = []
        if v["end"] == "sponge":
            top = v["sponge_height"] or 1.5 * h
            spacings = graded_spacings(v["sponge_spacing"], v["sponge_spacing_end"] or v["sponge_spacing"])
            n_s = int(round((x_end - x_absorb) / dp))
            ny_s = int(round(top / dp))
            sx, sy = lattice_block(x_absorb, 0.0, n_s, ny_s, dp)
            pick = sparse_sites(n_s, ny_s, spacings)
            sponge = walls.add_group("sponge")
            walls.add(sx[pick.ravel()], sy[pick.ravel()], WALL, sponge)
            ix = np.rint((fx - x_absorb) / dp - 0.5).astype(int)   # fluid sites occupied by the block
            iy = np.rint(fy / dp - 0.5).astype(int)
            inside = (ix >= 0) & (ix < n_s) & (iy >= 0) & (iy < ny_s)
            taken = np.zeros(fx.size, bool)
            taken[inside] = pick[iy[inside], ix[inside]]
            fx, fy = fx[~taken], fy[~taken]
            extra.update(sponge_spacings=spacings,
                         sponge_porosity=[1.0 - 1.0 / m ** 2 for m in spacings] if len(spacings) > 1
                         else 1.0 - 1.0 / spacings[0] ** 2, sponge_particles=int(pick.sum()))
            extra["tensionless_groups"] += ("sponge",)
        elif v["end"] == "damping":
            modifiers.append(_core.DampingZone(x_absorb, x_end, v["damping_sigma"]))
            extra["damping_zone"] = (x_absorb, x_end, v["damping_sigma"])

        wx, wy, wk, wg = walls.arrays()
        groups = []
        for name in walls.group_names:
            g = _core.WallGroup()
            g.name = name
            if name == "piston":
                g.motion = motion
            groups.append(g)
        margin = (layers + 2) * dp + 2 * v.get("h_factor", 1.5) * dp
        domain = (x_bed0 - margin, x_end + layers * dp + margin, -margin, 3.0 * height + margin)
        n_f = fx.size
        return Geometry(np.concatenate([fx, wx]), np.concatenate([fy, wy]),
                        np.concatenate([np.full(n_f, FLUID, np.uint8), wk]),
                        np.concatenate([np.full(n_f, -1, np.int32), wg]), groups, domain,
                        np.full(n_f + wx.size, ny * dp),
                        inner_box=(x0 + back - dp, x_end, 0.0, np.inf), extra=extra,
                        gauge_range=(0.0, height), wall_faces=("bottom", "right"),
                        step_modifiers=modifiers)


class WavemakerCiemito(Wavemaker):
    """The CIEMito wave flume driven by its measured piston record: gauges WG1 and WG2.

    Source: the CIEMito flume experiment (Laboratori d'Enginyeria Maritima, Universitat
    Politecnica de Catalunya), regular waves of period 1.0 s, as distributed with DualSPHysics
    (reference data ``waves_piston_ciemito.csv``). The structure beyond x = 4 m is not published,
    so the waves are absorbed there; compare before its reflections arrive (see the module
    docstring).

    Key parameters (defaults):

    - ``depth`` 0.31 m, ``piston_x`` 1.0 m, ``flume_length`` 3.0 m (to x = 4 m), then a damping
      zone (``end="damping"``); ``flume_height`` 0.6 m;
    - ``stroke`` 0 and ``motion_table`` ``waves_piston_ciemito.csv`` (column ``piston_x``, m):
      the piston follows the measured displacement alone;
    - ``dp`` 0.01 m, ``t_end`` 10 s, ``output_dt`` 0.01 s;
    - ``probes``: gauges ``WG1`` at x = 1.38 m and ``WG2`` at x = 2.83 m (m above the still
      level);
    - SPH: ``alpha`` 0.01, ``c0`` 20 m/s, Adami walls, collision model a 0.8, b 0.2,
      ``h_factor`` 2 with ``wall_layers`` 4.
    """

    name = "wavemaker_ciemito"
    description = "piston wave flume, CIEMito experiment: gauges WG1, WG2 vs measured elevation"
    defaults = {"depth": 0.31, "piston_x": 1.0, "flume_length": 3.0, "flume_height": 0.6,
                "stroke": 0.0, "motion_table": "waves_piston_ciemito.csv", "end": "damping",
                "dp": 0.01, "t_end": 10.0, "output_dt": 0.01, "snapshot_dt": 0.5,
                "probes": parse_probes("WG1:1.38,0.31@eta;WG2:2.83,0.31@eta")}
    method_defaults = {"sph": {"alpha": 0.01, "c0": 20.0, "wall": "adami", "collision_a": 0.8,
                               "collision_b": 0.2, "h_factor": 2.0, "wall_layers": 4},
                       "mps": {"nu": 1e-6}}
    #: Comparison windows (s) per gauge: the waves established, the reflections from the
    #: unpublished structure beyond x = 4 m not yet back.
    GAUGE_WINDOWS = {"WG1": (3.0, 6.5), "WG2": (3.5, 5.0)}
    accuracy_defaults = {"t_end": 6.5}
    primary_metric = "gauge_rms_error"

    def error_metrics(self, v: dict, ts, manifest: dict) -> dict:
        """Each gauge's elevation against the experiment, before reflections return.

        Parameters
        ----------
        v : dict
            Resolved parameter values of the run.
        ts : pandas.DataFrame
            The run's timeseries (gauge columns ``WG1``, ``WG2``, m).
        manifest : dict
            The run's manifest (unused).

        Returns
        -------
        dict
            ``wg1_rms_error`` and ``wg2_rms_error``: the RMS difference from the measured
            elevation over the gauge's window (:attr:`GAUGE_WINDOWS`) relative to the measured
            mean wave height (:func:`pcbench.analysis.waves.gauge_rms_error`); NaN for a gauge
            the run lacks or a run that ends before the window; ``gauge_rms_error``, their mean.
        """
        from ..analysis.waves import gauge_rms_error
        from ..reference import load_reference
        exp = load_reference("waves_piston_ciemito").data
        out = {}
        for g, (t0, t1) in self.GAUGE_WINDOWS.items():
            key = f"{g.lower()}_rms_error"
            if g not in ts or float(ts["t"].max()) < t1:
                out[key] = float("nan")
                continue
            out[key] = gauge_rms_error(ts["t"], ts[g], exp["t"], exp[g.lower()], t0, t1)["rms_over_H"]
        out["gauge_rms_error"] = float(np.mean([out["wg1_rms_error"], out["wg2_rms_error"]]))
        return out


CASE = Wavemaker()
PRESETS = (WavemakerCiemito(),)
