"""What a case is: parameters with defaults, a geometry builder and its own diagnostics.

A case is an instance of a :class:`Case` subclass, registered by name in
:data:`pcbench.cases.CASES`. It declares its parameters (``case_params``, on top of the
parameters every case has, ``COMMON``, and those of the method), checks them
(:meth:`Case.validate`), builds the particles and walls (:meth:`Case.build`, a
:class:`Geometry`), adds its own columns to each timeseries row (:meth:`Case.diagnostics`)
and, for ``pcbench bench --accuracy``, measures a run's error against its experiment or
analytic answer (:meth:`Case.error_metrics`).

Parameters common to every case (``COMMON``; a case may change their defaults):

- ``dp`` (m): initial particle spacing;
- ``t_end`` (s): simulated time;
- ``rho0`` (kg/m^3): reference density; ``g`` (m/s^2): gravitational acceleration, downwards;
- ``wall_layers``: wall particle layers (the first is the wall, the outer ones dummy particles);
- ``output_dt``, ``snapshot_dt``, ``checkpoint_dt`` (s): intervals of timeseries rows,
  particle snapshots and checkpoints (0: none);
- ``vtk``: also write VTU snapshots; ``threads``: OpenMP threads (0: all cores);
- ``sensor_size`` (m): footprint of wall pressure probes;
- ``parts_out_max``: share of the fluid that may leave the domain or the density bounds
  before the run stops; ``max_density_deviation``: the bound on ``abs(rho / rho0 - 1)``.
"""
from __future__ import annotations

from dataclasses import dataclass, field

import numpy as np

from ..params import Param, ParameterError, ParamSet

# Parameters every case has (physics constants and run control). A case may override defaults.
COMMON = [
    Param("dp", 0.01, "m", "initial particle spacing", low=0.0, low_open=True),
    Param("t_end", 1.0, "s", "simulated time", low=0.0, low_open=True, high=1e4),
    Param("rho0", 1000.0, "kg/m^3", "reference density", low=0.0, low_open=True),
    Param("g", 9.81, "m/s^2", "gravitational acceleration (downwards)", low=0.0, high=100.0),
    Param("wall_layers", 3, "-", "wall particle layers (first = wall, outer = dummy)", kind=int,
          low=1, high=8),
    Param("output_dt", 0.005, "s", "interval of timeseries.csv rows", low=0.0, low_open=True),
    Param("snapshot_dt", 0.05, "s", "interval of particle snapshots (npz + vtu)", low=0.0,
          low_open=True),
    Param("checkpoint_dt", 0.0, "s",
          "interval of checkpoints (checkpoints/NNNNNN.npz, the last two kept; written at the first "
          "output time at or after each multiple) from which `pcbench resume` continues a killed "
          "run; 0 = off", low=0.0),
    Param("vtk", True, "-", "also write VTU snapshots with a PVD index (ParaView)", kind=bool),
    Param("threads", 0, "-", "OpenMP threads (0 = all cores)", kind=int, low=0, high=1024),
    Param("sensor_size", 0.0, "m",
          "wall pressure probes (NAME:X,Y@wall): footprint length along the wall; the probe reads "
          "the mean pressure of the first-layer wall particles within it. 0 = 2 dp (the two wall "
          "particles either side of the point)", low=0.0),
    Param("parts_out_max", 0.0, "-",
          "particles out: a fluid particle that leaves the domain (a jet over a wall, a splash out of "
          "the open top) or the density bounds of max_density_deviation (a splash particle rarefied "
          "by the wall it leaves, as DualSPHysics' RhopOut) is removed, counted (particles_out in each "
          "row and the manifest; particles_out_by_density in the manifest) and kept in the snapshots "
          "with kind 3 at the place it left; the run stops only when more than this share of the "
          "fluid has gone. 0 = stop at the first such particle", low=0.0, high=0.5),
    Param("max_density_deviation", 0.2, "-",
          "stop as unstable when a fluid particle's |rho/rho0 - 1| exceeds this", low=0.0,
          low_open=True, high=10.0),
]


@dataclass
class Geometry:
    """The particles and walls of a case at ``t = 0``, as :meth:`Case.build` returns them."""

    #: Particle x positions, m (fluid first, then wall particles).
    x: np.ndarray
    #: Particle y positions, m (y = 0 is the floor's face in the tank cases).
    y: np.ndarray
    #: Particle kind (uint8), 0 fluid, 1 wall (first layer), 2 dummy (outer wall layers).
    kind: np.ndarray
    #: Wall group index of each wall particle into `wall_groups` (int32); -1 for fluid.
    group: np.ndarray
    #: One ``_core.WallGroup`` per group (name, motion, collision settings).
    wall_groups: list
    #: ``(xmin, xmax, ymin, ymax)`` in m; a particle leaving it is removed from the run (or
    #: stops it, see ``parts_out_max``).
    domain: tuple
    #: Free-surface height above each particle at the start, m (for the hydrostatic start).
    surface_y: np.ndarray
    #: ``(xmin, xmax, ymin, ymax)`` of the tank's inside in m (``ymax`` may be ``inf`` for an
    #: open top); fluid outside it has crossed a wall (``crossed_walls``).
    inner_box: tuple | None = None
    #: Case-specific values (actual depth on the lattice, probe particle indices, ...).
    extra: dict = field(default_factory=dict)
    #: Wall group whose frame `inner_box`, the wall gaps and tank-fixed probes are in (a moving
    #: tank); None for the lab frame.
    frame_group: str | None = None
    #: ``(y_low, y_high)`` in m of elevation gauge lines, in their frame.
    gauge_range: tuple | None = None
    #: Faces (``"left"``, ``"bottom"``, ``"right"``, ``"top"``) whose fluid-wall gap is recorded.
    wall_faces: tuple = ("left", "bottom", "right")
    #: ``_core.StepModifier`` zones applied each step (e.g. a damping zone).
    step_modifiers: list = field(default_factory=list)


class Case:
    """Base class of the cases: parameters with defaults, a geometry and the case's diagnostics.

    A concrete case sets the class attributes below and implements :meth:`build` (and usually
    :meth:`validate`, :meth:`diagnostics`, :meth:`characteristic_velocity` and
    :meth:`error_metrics`). One instance per case is registered in :data:`pcbench.cases.CASES`;
    cases hold no run state, so their methods take the resolved parameter values ``v`` (a dict,
    SI units) as an argument.
    """

    #: The case name given to :func:`pcbench.run` and the command line.
    name: str = ""
    #: One line for ``pcbench cases``.
    description: str = ""
    #: The case's own parameters (:class:`~pcbench.params.Param`, each with default, unit, doc and
    #: bounds); a parameter of the same name in ``COMMON`` is replaced. ``pcbench params CASE``
    #: lists them.
    #:
    #: :meta hide-value:
    case_params: list[Param] = []
    #: Overrides of the defaults of ``COMMON`` and method parameters for this case.
    defaults: dict = {}
    #: ``{method name: {parameter: default}}``, applied on top of `defaults` for that method.
    method_defaults: dict = {}

    def param_set(self, method_params: ParamSet, method: str | None = None) -> ParamSet:
        """The full parameter set of this case run with a method.

        Parameters
        ----------
        method_params : pcbench.params.ParamSet
            The method's parameters.
        method : str, optional
            The method's name, which selects its entry of `method_defaults`.

        Returns
        -------
        pcbench.params.ParamSet
            The case's parameters, then those of ``COMMON`` the case does not redefine, then the
            method's, each with this case's default where `defaults` or `method_defaults` set one.
        """
        names = {p.name for p in self.case_params}
        common = [p for p in COMMON if p.name not in names]
        defaults = {**self.defaults, **self.method_defaults.get(method, {})}
        merged = []
        for p in self.case_params + common + method_params.params:
            if p.name in defaults:
                p = Param(**{**p.__dict__, "default": defaults[p.name]})
            merged.append(p)
        return ParamSet(merged)

    def validate(self, v: dict) -> None:
        """Check the resolved parameters across fields (each field's range is checked before).

        Parameters
        ----------
        v : dict
            Resolved parameter values, SI units.

        Raises
        ------
        pcbench.ParameterError
            When the values do not fit together (e.g. a water column taller than its tank, fewer
            than two particles across a length, a probe outside the tank).
        """

    def build(self, v: dict) -> Geometry:
        """Build the particles and walls at ``t = 0``.

        Parameters
        ----------
        v : dict
            Resolved parameter values, SI units.

        Returns
        -------
        Geometry
            Fluid and wall particles, wall groups with their motions, the domain and the case's
            extra values.

        Raises
        ------
        NotImplementedError
            In the base class.
        """
        raise NotImplementedError

    def diagnostics(self, v: dict, geom: Geometry, state: dict) -> dict:
        """The case's own timeseries columns at one output time.

        Parameters
        ----------
        v : dict
            Resolved parameter values, SI units.
        geom : Geometry
            The case's geometry as built.
        state : dict
            Solver state: per-particle arrays ``x``, ``y`` (m), ``vx``, ``vy`` (m/s), ``rho``
            (kg/m^3), ``p`` (Pa), ``mass`` (kg/m), ``kind``, ``group``.

        Returns
        -------
        dict
            Column name to value (float or int); empty in the base class.
        """
        return {}

    def probes(self, v: dict) -> list[dict]:
        """The case's probes.

        Parameters
        ----------
        v : dict
            Resolved parameter values.

        Returns
        -------
        list of dict
            One dict per probe as parsed from the ``probes`` parameter (``name``, ``x``, ``y``
            in m, and where given ``on`` and ``frame``); empty when the case has none.
        """
        return list(v.get("probes", []))

    # ---- runtime against error (pcbench bench --accuracy --case NAME) --------------------------
    #: Settings of a ``pcbench bench --accuracy`` grid point that the user did not set (e.g.
    #: a shorter ``t_end``).
    accuracy_defaults: dict = {}
    #: The key of :meth:`error_metrics` that the runtime-against-error Pareto front is drawn
    #: for; empty for a case without one.
    primary_metric: str = ""
    #: How the primary metric is printed: value x scale, then the unit (a fraction in %; a
    #: ratio such as the standing wave's viscosity over water's as it is).
    primary_metric_scale: float = 100.0
    primary_metric_unit: str = "%"

    def format_error(self, value: float) -> str:
        """The primary metric's value as the report and ``bench --accuracy`` print it, e.g.
        ``2.25 %``, or ``9.14e+03 x water`` for the standing wave."""
        x = self.primary_metric_scale * float(value)
        return f"{x:.2f} {self.primary_metric_unit}" if abs(x) < 1e4 else f"{x:.3g} {self.primary_metric_unit}"

    def characteristic_velocity(self, v: dict) -> float:
        """The flow's velocity scale U.

        With the SPH parameter ``c0_factor`` set, the speed of sound is ``c0 = c0_factor U``;
        the stress maps use U as their scale too.

        Parameters
        ----------
        v : dict
            Resolved parameter values, SI units.

        Returns
        -------
        float
            U, m/s.

        Raises
        ------
        NotImplementedError
            For a case that declares no characteristic velocity.
        """
        raise NotImplementedError(f"case {self.name} declares no characteristic velocity")

    def error_metrics(self, v: dict, ts, manifest: dict) -> dict:
        """The run's errors against the case's experiment or analytic answer.

        Used by ``pcbench bench --accuracy``. Each error is computed from the parameters `v` as
        the case states them, never from what the run wrote about its own physics.

        Parameters
        ----------
        v : dict
            Resolved parameter values of the run, SI units.
        ts : pandas.DataFrame
            The run's timeseries (:attr:`pcbench.RunResult.timeseries`).
        manifest : dict
            The run's manifest (:attr:`pcbench.RunResult.manifest`).

        Returns
        -------
        dict
            Metric name to value, each relative unless its name gives a unit (0: exact); NaN
            where the run is too short or lacks the probe the metric reads. Empty in the base
            class. `primary_metric` names one of the keys.
        """
        return {}


def require_fits(v: dict, inner: str, outer: str, what: str) -> None:
    """Check that one length does not exceed another (e.g. a water column inside its tank).

    Parameters
    ----------
    v : dict
        Resolved parameter values.
    inner, outer : str
        Names of the two lengths (m) in `v`.
    what : str
        How the message names `inner`.

    Raises
    ------
    pcbench.ParameterError
        When ``v[inner] > v[outer]``.
    """
    if v[inner] > v[outer]:
        raise ParameterError(inner, f"{what} ({v[inner]} m) exceeds {outer} ({v[outer]} m); "
                             f"allowed: {inner} <= {outer}")


def require_resolved(v: dict, *names: str, per: int = 2) -> None:
    """Check that the particle spacing resolves each named length.

    Parameters
    ----------
    v : dict
        Resolved parameter values (with ``dp`` in m).
    *names : str
        Names of lengths (m) in `v`.
    per : int, optional
        Least number of particles across each length.

    Raises
    ------
    pcbench.ParameterError
        On ``dp`` when ``v[name] < per * dp`` for one of the names.
    """
    for name in names:
        if v[name] < per * v["dp"]:
            raise ParameterError("dp", f"dp = {v['dp']} m leaves fewer than {per} particles across "
                                 f"{name} = {v[name]} m; allowed: dp <= {name}/{per}")


def require_probes_in_tank(probes: list[dict], length: float, height: float) -> None:
    """Check that every probe lies in the tank ``[0, length] x [0, height]``.

    Parameters
    ----------
    probes : list of dict
        Parsed probes, each with ``name``, ``x`` and ``y`` (m).
    length, height : float
        Tank inner length and height, m.

    Raises
    ------
    pcbench.ParameterError
        On ``probes`` for the first probe outside the tank.
    """
    for p in probes:
        if not (0 <= p["x"] <= length and 0 <= p["y"] <= height):
            raise ParameterError("probes", f"probe {p['name']} at ({p['x']}, {p['y']}) is outside "
                                 f"the tank [0, {length}] x [0, {height}]")


def water_block_in_tank(v: dict, block_width: float, block_height: float, tank_length: float,
                        tank_height: float, extra: dict | None = None) -> Geometry:
    """A water block at rest in the left-bottom corner of an open-top tank.

    The block's size is rounded to whole particle spacings; the tank is one wall group,
    ``"tank"``. The domain reaches five tank heights above the floor so that splashes may fly.

    Parameters
    ----------
    v : dict
        Resolved parameter values (``dp``, ``wall_layers``, optionally ``h_factor``).
    block_width, block_height : float
        Size of the water block, m.
    tank_length, tank_height : float
        Inner size of the tank, m.
    extra : dict, optional
        More entries for :attr:`Geometry.extra`.

    Returns
    -------
    Geometry
        With ``extra["block_width"]`` and ``extra["depth"]``, the block's size on the lattice
        (m), and a hydrostatic start (``surface_y`` the block height).
    """
    from .. import _core
    from .geometry import WallSet, lattice_block, tank

    dp, layers = v["dp"], v["wall_layers"]
    nx, ny = int(round(block_width / dp)), int(round(block_height / dp))
    fx, fy = lattice_block(0.0, 0.0, nx, ny, dp)
    walls = WallSet()
    tank(walls, walls.add_group("tank"), tank_length, tank_height, dp, layers)
    wx, wy, wk, wg = walls.arrays()
    x = np.concatenate([fx, wx])
    y = np.concatenate([fy, wy])
    kind = np.concatenate([np.zeros(fx.size, np.uint8), wk])
    group = np.concatenate([np.full(fx.size, -1, np.int32), wg])
    g = _core.WallGroup()
    g.name = "tank"
    margin = (layers + 1) * dp + 2 * v.get("h_factor", 1.5) * dp
    domain = (-margin, tank_length + margin, -margin, 5.0 * tank_height + margin)
    return Geometry(x, y, kind, group, [g], domain, np.full(x.size, ny * dp),
                    inner_box=(0.0, tank_length, 0.0, np.inf),  # open top
                    extra={"block_width": nx * dp, "depth": ny * dp, **(extra or {})})
