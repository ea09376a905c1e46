"""Drive a case with a method: validate input, build, step, record, write the run folder; resume a
run folder from its last checkpoint.

A run folder holds what a run writes (``RUN_OUTPUTS``):

- ``manifest.json``: case, method, every resolved parameter, versions, machine, particle counts,
  status and timings (see :attr:`RunResult.manifest`);
- ``timeseries.csv``: one row per output time (every ``output_dt`` seconds and at ``t_end``),
  flushed as it is written, so a killed run keeps every row up to its last output time;
- ``snapshots/NNNNNN.npz`` (and ``.vtu`` with ``snapshots.pvd`` when ``vtk`` is on): the particles
  every ``snapshot_dt`` seconds;
- ``checkpoints/NNNNNN.npz`` with ``checkpoint_dt`` > 0: the solver state from which :func:`resume`
  continues a killed or interrupted run.

The public entry points are :func:`run`, :func:`resume` and :func:`load` (also exported as
``pcbench.run``, ``pcbench.resume`` and ``pcbench.load``); each returns a :class:`RunResult`.
"""
from __future__ import annotations

import datetime as _dt
import math
import os
import platform
import re
import shutil
import signal
import subprocess
import sys
import tempfile
import threading
import time
import zipfile
from dataclasses import dataclass
from pathlib import Path

import numpy as np
import pandas as pd

from . import __version__, _core
from .analysis.energy import STAGES as ENERGY_STAGES  # stages the core books outside the pair terms
from .analysis.walls import WallDiagnostics
from .cases import get_case
from .cases.geometry import DUMMY, WALL
from .io.output import (SnapshotWriter, TimeseriesWriter, checkpoint_files, iter_snapshots,
                        read_checkpoint, read_timeseries, truncate_timeseries, write_checkpoint,
                        write_json_atomic)
from .methods import get_method
from .params import ParameterError
from .motion import group_frame
from .probes import ProbeSet

# what a run writes into its folder (removed by overwrite); other files there are the user's
RUN_OUTPUTS = ("manifest.json", "timeseries.csv", "snapshots", "snapshots.pvd", "checkpoints")
LOCK_FILE = ".pcbench.lock"


@dataclass
class RunResult:
    """A run folder opened for analysis: its manifest, its timeseries and its snapshots.

    Returned by :func:`run`, :func:`resume` and :func:`load`. The object holds what was read when
    it was made; a run still being written by another process is not followed (call
    :func:`load` again).

    Examples
    --------
    >>> import pcbench
    >>> # the folder of pcbench.run("dambreak", out="runs/db", dp=0.02, t_end=0.1, vtk=False)
    >>> result = pcbench.load("runs/db")
    >>> result.ok
    True
    >>> result.manifest["particles"]["fluid"]
    120
    >>> result.timeseries[["t", "front_x"]].iloc[-1].round(3).tolist()
    [0.1, 0.217]
    """

    #: The run folder.
    out: Path
    #: The parsed ``manifest.json``. Keys include ``case``, ``method``, ``parameters`` (every
    #: resolved parameter, SI units), ``pcbench_version``, ``git_commit``, ``started`` and
    #: ``finished`` (ISO 8601 local time), ``machine``, ``particles`` (counts of ``fluid``,
    #: ``wall``, ``dummy`` and ``total``), ``threads``, ``probes``, ``steps``, ``simulated_time``
    #: (s), ``wall_seconds_step_loop`` (s), ``ns_per_particle_step``, ``phase_seconds`` (s per
    #: solver phase), ``snapshots``, ``collisions``, ``particles_out`` and ``status`` with its
    #: ``message``. ``status`` is one of ``"running"`` (being written, or killed: see
    #: :attr:`killed`), ``"completed"``, ``"interrupted"`` (Ctrl-C) or ``"unstable"``
    #: (stopped by a stability check; ``message`` says which and where). A resumed run also
    #: lists ``resumed_from``.
    manifest: dict
    #: The rows of ``timeseries.csv``, one per output time. Columns include ``t`` (s), ``dt``
    #: (s), ``step``, the case's own diagnostics (e.g. ``front_x`` in m for the dam break),
    #: ``max_density_error`` (``max abs(rho / rho0 - 1)``), ``kinetic_energy`` and
    #: ``potential_energy`` (J per metre of width), the particle-order measures ``nn_p10`` and
    #: ``nn_min`` (in dp), the wall diagnostics ``crossed_walls`` and ``gap_<face>`` (m), the
    #: energy budget (``energy_*``, J/m, see :func:`energy_budget_columns`), the collision
    #: model's impulses (N s/m), ``particles_out``, one column per probe (pressure in Pa,
    #: elevation in m) and method-specific columns. Empty for a run that wrote no row.
    timeseries: pd.DataFrame

    def snapshots(self):
        """Iterate over the run's particle snapshots in time order.

        Each snapshot is read from ``snapshots/NNNNNN.npz`` only when the iterator reaches it, so
        a long run's snapshots need not fit in memory together.

        Yields
        ------
        dict
            ``t`` (float, s) and the per-particle arrays ``x``, ``y`` (m), ``vx``, ``vy`` (m/s),
            ``rho`` (kg/m^3), ``p`` (Pa) and ``kind`` (0 fluid, 1 wall, 2 dummy wall layer, 3 a
            fluid particle removed from the run, kept where it left).

        Examples
        --------
        >>> import pcbench
        >>> first = next(pcbench.load("runs/db").snapshots())
        >>> first["t"], sorted(first)
        (0.0, ['kind', 'p', 'rho', 't', 'vx', 'vy', 'x', 'y'])
        """
        return iter_snapshots(self.out)

    @property
    def ok(self) -> bool:
        """bool: True when the run reached ``t_end`` (manifest status ``"completed"``)."""
        return self.manifest["status"] == "completed"

    @property
    def killed(self) -> bool:
        """bool: True when the run was killed before it could finish its manifest.

        The manifest still says ``"running"`` but no process holds the folder's lock (SIGKILL,
        power loss, an out-of-memory kill). :func:`resume` continues such a run from its latest
        checkpoint.
        """
        return self.manifest["status"] == "running" and not folder_in_use(self.out)

    @property
    def incomplete(self) -> bool:
        """bool: True when the run stopped before ``t_end`` without going unstable.

        That is, killed or interrupted (status ``"running"`` or ``"interrupted"``): :func:`resume`
        continues it. An unstable run is not incomplete in this sense: resuming would repeat it.
        """
        return self.manifest["status"] in ("running", "interrupted")


def resolve(case: str, method: str = "sph", **params) -> tuple:
    """Validate all parameters of a run without running it (nothing is written).

    Parameters
    ----------
    case : str
        Case name (see ``pcbench cases``), e.g. ``"dambreak"``.
    method : str, optional
        ``"sph"`` (default) or ``"mps"``.
    **params
        Case and method parameters by name, in the units ``pcbench params CASE`` lists; any not
        given take the case's defaults. A method's ``scheme`` preset and ``c0_factor`` are
        applied here.

    Returns
    -------
    tuple
        ``(case, method, values)``: the :class:`~pcbench.cases.base.Case` object, the method
        module and the dict of every resolved parameter.

    Raises
    ------
    pcbench.ParameterError
        For an unknown case, method or parameter, a value out of range, or an inconsistent
        combination (e.g. both ``c0`` and ``c0_factor``, or ``snapshot_dt < output_dt``).
    """
    c = get_case(case)
    m = get_method(method)
    pset = c.param_set(m.PARAMS, method)
    values = pset.resolve(params, context=f"case '{case}' with method '{method}'")
    if hasattr(m, "apply_scheme"):   # a method's preset of terms (SPH: scheme=low_dissipation)
        m.apply_scheme(values, params)
    if values.get("c0_factor", 0.0) > 0.0:  # c0 from the scene's velocity scale (Mach 1 / c0_factor)
        if "c0" in params:
            raise ParameterError("c0_factor", f"{values['c0_factor']:g} and c0 = {values['c0']:g} m/s are both set; "
                                 "allowed: one of them (c0_factor 0 keeps c0 as set)")
        values["c0"] = values["c0_factor"] * c.characteristic_velocity(values)
    if values.get("pressure") == "eos" and not values["eos_c0"] > 0.0:   # weakly-compressible MPS:
        values["eos_c0"] = values["eos_c0_factor"] * c.characteristic_velocity(values)  # c0 from the scene
    c.validate(values)
    m.validate_parameters(values)
    if values["snapshot_dt"] < values["output_dt"]:
        raise ParameterError("snapshot_dt", f"{values['snapshot_dt']} < output_dt = {values['output_dt']}; "
                             "allowed: snapshot_dt >= output_dt")
    return c, m, values


def _checkout_commit() -> str | None:
    """HEAD of the git checkout the package is imported from (an editable install), else None."""
    source = Path(__file__).resolve().parent.parent
    if not (source / "pyproject.toml").is_file():
        return None  # an installed copy (site-packages): a git repository around it is not its source
    try:
        r = subprocess.run(["git", "-C", str(source), "rev-parse", "--show-toplevel", "HEAD"],
                           capture_output=True, text=True, timeout=5)
    except (OSError, subprocess.SubprocessError):
        return None
    lines = r.stdout.split()
    if r.returncode != 0 or len(lines) != 2 or Path(lines[0]).resolve() != source:
        return None
    return lines[1]


def git_commit() -> str:
    """The source commit that the running pcbench was built from.

    Returns
    -------
    str
        40 hex digits: the live checkout's HEAD when pcbench is imported from a git checkout
        (an editable install), else the commit recorded when the compiled core was built, else
        ``"unknown"``.
    """
    commit = _checkout_commit() or getattr(_core, "__git_commit__", "unknown")
    return commit if re.fullmatch(r"[0-9a-f]{40}", commit) else "unknown"


def fluid_diagnostics(state: dict, rho0: float, g: float = 9.81, dp: float | None = None) -> dict:
    """Density error, energies and particle order of the fluid in the domain.

    The kinetic plus potential energy against its start is the energy the scheme dissipated
    (see :func:`energy_budget_columns` for where it went).

    Parameters
    ----------
    state : dict
        Particle arrays of a solver state: ``kind``, ``rho`` (kg/m^3), ``vx``, ``vy`` (m/s),
        ``mass`` (kg per metre of width), ``x``, ``y`` (m). Only fluid particles (kind 0) count.
    rho0 : float
        Reference density, kg/m^3.
    g : float, optional
        Gravitational acceleration, m/s^2.
    dp : float, optional
        Initial particle spacing, m. With it, the particle order is measured too.

    Returns
    -------
    dict
        ``max_density_error``: ``max abs(rho / rho0 - 1)`` (0 without fluid);
        ``kinetic_energy``: ``sum m v^2 / 2``, J/m; ``potential_energy``: ``sum m g y`` from
        ``y = 0``, J/m. With `dp` also ``nn_p10`` and ``nn_min``, the tenth percentile and the
        least of the fluid particles' nearest-fluid-neighbour distances, in units of dp (1 on the
        starting lattice; a clumping distribution falls below it while the mean density still
        reads rho0); NaN without fluid.
    """
    fl = state["kind"] == 0
    rho = state["rho"][fl]
    v2 = state["vx"][fl] ** 2 + state["vy"][fl] ** 2
    m = state["mass"][fl]
    out = {"max_density_error": float(np.max(np.abs(rho / rho0 - 1.0))) if rho.size else 0.0,
           "kinetic_energy": float(0.5 * np.sum(m * v2)),
           "potential_energy": float(g * np.sum(m * state["y"][fl]))}
    if dp is not None:
        nn = nearest_neighbour_distances(state["x"][fl], state["y"][fl])
        out["nn_p10"] = float(np.percentile(nn, 10)) / dp if nn.size else float("nan")
        out["nn_min"] = float(nn.min()) / dp if nn.size else float("nan")
    return out


def energy_budget_columns(budget: dict) -> dict:
    """Timeseries columns of the core's energy budget.

    All are in J per metre of width, cumulative since ``t = 0``, and on every row

    ``E(t) = E(0) + energy_wall_work + sum(energy_<stage>) - energy_scheme_loss``

    with ``E = KE + PE`` the fluid's mechanical energy.

    Parameters
    ----------
    budget : dict
        The solver's energy budget (``solver.energy_budget()``): ``wall_work``, one entry per
        stage of :data:`pcbench.analysis.energy.STAGES` and ``scheme_loss``; missing entries read 0.

    Returns
    -------
    dict
        ``energy_wall_work``: the work of moving walls on the fluid; ``energy_<stage>``: what
        each stage changed the fluid's mechanical energy by (negative: took energy away);
        ``energy_scheme_loss``: what the pair terms and the time integration lost,
        ``E(0)`` plus the work and changes above minus ``E(t)``.

    Raises
    ------
    RuntimeError
        When `budget` has a stage that :data:`~pcbench.analysis.energy.STAGES` does not list (it
        would have no column).
    """
    out = {"energy_wall_work": float(budget.get("wall_work", 0.0))}
    for name in ENERGY_STAGES:
        out[f"energy_{name}"] = float(budget.get(name, 0.0))
    other = set(budget) - set(ENERGY_STAGES) - {"wall_work", "scheme_loss"}
    if other:
        raise RuntimeError(f"energy budget: stage(s) {sorted(other)} have no column; add them to ENERGY_STAGES")
    out["energy_scheme_loss"] = float(budget.get("scheme_loss", 0.0))
    return out


def nearest_neighbour_distances(x: np.ndarray, y: np.ndarray) -> np.ndarray:
    """Each point's distance to its nearest other point.

    Parameters
    ----------
    x, y : numpy.ndarray
        Point coordinates, m.

    Returns
    -------
    numpy.ndarray
        One distance per point (m); empty for fewer than two points.
    """
    if x.size < 2:
        return np.empty(0)
    from scipy.spatial import cKDTree

    d, _ = cKDTree(np.column_stack([x, y])).query(np.column_stack([x, y]), k=2)
    return d[:, 1]


# ---- the run folder ---------------------------------------------------------------------------

def folder_in_use(out: Path) -> bool:
    """Whether a pcbench process is writing this run folder.

    Parameters
    ----------
    out : path-like
        The run folder.

    Returns
    -------
    bool
        True when a live process holds the folder's advisory lock (``.pcbench.lock``). The
        operating system drops the lock when that process dies, so a killed run's folder reads
        False. Always False where advisory locks are unavailable.
    """
    path = Path(out) / LOCK_FILE
    if not path.exists():
        return False
    try:
        import fcntl
    except ImportError:  # no advisory locks here: assume nobody holds it
        return False
    with open(path, "a") as fh:
        try:
            fcntl.flock(fh, fcntl.LOCK_EX | fcntl.LOCK_NB)
        except OSError:
            return True
        fcntl.flock(fh, fcntl.LOCK_UN)
    return False


class _FolderLock:
    """Held while a process writes a run folder; the OS releases it when the process dies."""

    def __init__(self, out: Path, field: str = "out"):
        self._fh = open(out / LOCK_FILE, "a")
        try:
            import fcntl
        except ImportError:
            return
        try:
            fcntl.flock(self._fh, fcntl.LOCK_EX | fcntl.LOCK_NB)
        except OSError:
            self._fh.close()
            raise ParameterError(field, f"{out} is being written by another pcbench process") from None

    def release(self) -> None:
        self._fh.close()


def check_run_folder(out: Path, overwrite: bool = False, field: str = "out") -> None:
    """Check that `out` can take a new run; writes nothing.

    Parameters
    ----------
    out : path-like
        The intended run folder (it need not exist yet).
    overwrite : bool, optional
        Accept a folder that already holds a run (its outputs will be replaced).
    field : str, optional
        Parameter name that a :class:`~pcbench.ParameterError` reports.

    Raises
    ------
    pcbench.ParameterError
        When `out` is a file, lies under a file, is not writable, already holds a run (one of
        ``RUN_OUTPUTS``) and `overwrite` is False, or is being written by another pcbench
        process.
    """
    out = Path(out)
    if out.exists() and not out.is_dir():
        raise ParameterError(field, f"{out} is a file; allowed: a folder (new, or one without a run)")
    existing = out
    while not existing.exists() and existing != existing.parent:
        existing = existing.parent
    if not existing.is_dir():
        raise ParameterError(field, f"{out} lies under the file {existing}; allowed: a folder path")
    if not os.access(existing, os.W_OK | os.X_OK):
        raise ParameterError(field, f"cannot write in {existing} (permission denied); allowed: a "
                             "writable place")
    if out.is_dir():
        held = [name for name in RUN_OUTPUTS if (out / name).exists()]
        if held and not overwrite:
            raise ParameterError(field, f"{out} already holds a run ({', '.join(held)}); allowed: a "
                                 "folder without one, or overwrite=True (--overwrite) to replace it")
        if folder_in_use(out):
            raise ParameterError(field, f"{out} is being written by another pcbench process")


def create_run_folder(out: Path, overwrite: bool = False, field: str = "out") -> None:
    """Create the run folder `out`, after the checks of :func:`check_run_folder`.

    Parameters
    ----------
    out : pathlib.Path
        The run folder; parent folders are created as needed.
    overwrite : bool, optional
        Remove a previous run's outputs (``RUN_OUTPUTS``) first; any other file stays.
    field : str, optional
        Parameter name that a :class:`~pcbench.ParameterError` reports.

    Raises
    ------
    pcbench.ParameterError
        As :func:`check_run_folder`, or when the folder cannot be created.
    """
    check_run_folder(out, overwrite, field)
    try:
        out.mkdir(parents=True, exist_ok=True)
    except OSError as exc:
        raise ParameterError(field, f"cannot create {out}: {exc.strerror}; allowed: a writable place") from None
    for name in RUN_OUTPUTS:
        path = out / name
        if path.is_dir():
            shutil.rmtree(path)
        elif path.exists():
            path.unlink()


# ---- the step loop, shared by run and resume --------------------------------------------------

_TIME_TOL = 1e-12
# Test hook: with PCBENCH_TEST_HOLD_AT=T in the environment, a run holds after its first output row
# at t >= T (and the snapshot and checkpoint due there), writes HOLD_MARKER ({"t": ...}, atomically)
# into its run folder and waits until it is killed or interrupted, so that a test's signal always
# lands mid-run.
HOLD_ENV, HOLD_MARKER = "PCBENCH_TEST_HOLD_AT", "held-for-test.json"


class _Session:
    """A case's geometry, solver, diagnostics and run-folder writers, and the output schedule:
    rows at multiples of output_dt (and t_end; a multiple within half an output_dt before t_end
    gives way to t_end, so that no sliver of a step is left), snapshots at the first row at or
    after each multiple of snapshot_dt (and t_end), checkpoints at the first row at or after each
    multiple of checkpoint_dt. Indices, not sums, give the schedule, so a resumed run keeps it."""

    def __init__(self, case: str, method: str, c, m, v: dict):
        self.case, self.method, self.c, self.v = case, method, c, v
        self.geom = c.build(v)
        if v["threads"] > 0:
            _core.set_num_threads(v["threads"])
        self.threads = _core.get_max_threads()
        self.solver = m.build_solver(v, self.geom)
        self.probes = c.probes(v)
        self.probe_set = ProbeSet(self.probes, self.geom, v["dp"], v["sensor_size"], v["g"],
                                  self.geom.gauge_range)
        if self.probe_set.forces and not self.solver.has_wall_pair_forces:
            raise ParameterError("probes", f"force probe {self.probe_set.forces[0].name}: method {method} has "
                                           "no pairwise-balanced wall force (its pressure gradient acts on "
                                           "pressure differences); allowed: @force with sph, @wall with any method")
        self.walldiag = WallDiagnostics(self.geom, v["dp"], v.get("h_factor", 1.5) * v["dp"],
                                        self.geom.wall_faces)
        self.output_index = 1      # next row at output_index * output_dt
        self.snapshot_index = 1    # next snapshot at the first row at or after snapshot_index * snapshot_dt
        self.checkpoint_index = 1  # next checkpoint likewise with checkpoint_dt
        self.checkpoints = 0       # checkpoint files written (their numbering)
        self.wall_before = 0.0     # step-loop seconds of the run before a resume
        self.phase_before: dict = {}
        self.wall = 0.0
        self.hold_at = float(os.environ[HOLD_ENV]) if os.environ.get(HOLD_ENV) else None
        self.check_probe_names()

    def check_probe_names(self) -> None:
        """A probe named like another column of the run would overwrite it: that is bad input,
        found before anything is written (the columns are those of the row at t = 0)."""
        names = {q["name"] for q in self.probes}
        if not names:
            return
        solver = self.solver
        columns = set(self._method_columns(solver)) | set(self._columns(0.0, solver.state()))
        columns |= {f"wall_pair_force_{axis}_{group.name}" for group in self.geom.wall_groups for axis in "xy"}
        clash = sorted(names & columns)
        if clash:
            raise ParameterError("probes", f"probe name(s) {clash} are columns the run already writes; "
                                           "allowed: any other name")

    @staticmethod
    def _method_columns(solver) -> dict:
        """Method-specific columns (MPS: pressure-solve iterations, residual). The method's count
        of collisions since the previous row is `collisions_interval`: `collisions` is the count
        since the start for every method."""
        d = dict(solver.step_diagnostics())
        if "collisions" in d:
            d["collisions_interval"] = d.pop("collisions")
        return d

    def _columns(self, t: float, state: dict) -> dict:
        """Every column of a row but the wall pair forces', the probes' and the method's own."""
        solver, v = self.solver, self.v
        row = {"t": t, "dt": solver.last_dt, "step": solver.step_count}
        row.update(self.c.diagnostics(v, self.geom, state))
        row.update(fluid_diagnostics(state, v["rho0"], v["g"], v["dp"]))
        row.update(self.walldiag.evaluate(state, group_frame(solver, self.geom, self.geom.frame_group)))
        row["collisions"] = solver.collision_count
        row.update(energy_budget_columns(solver.energy_budget()))
        for g, group in enumerate(self.geom.wall_groups):  # the collision model's share of the wall load
            jx, jy = solver.collision_impulse(g)
            row[f"collision_impulse_x_{group.name}"], row[f"collision_impulse_y_{group.name}"] = jx, jy
        row["particles_out"] = solver.particles_out  # fluid removed: left the domain or the density bounds (cumulative)
        return row

    def record(self, t: float) -> dict:
        solver = self.solver
        state = solver.state()
        row = self._columns(t, state)
        forces = None
        if solver.has_wall_pair_forces:  # the load of each wall group through the pair terms (SPH)
            forces = tuple(np.asarray(a) for a in solver.wall_pair_forces())
            wall = np.isin(state["kind"], (WALL, DUMMY))  # removed particles (KIND_OUT) have no group
            ng = len(self.geom.wall_groups)
            for a, axis in zip(forces, "xy"):
                tot = np.bincount(state["group"][wall], weights=a[wall], minlength=ng)
                for g, group in enumerate(self.geom.wall_groups):
                    row[f"wall_pair_force_{axis}_{group.name}"] = float(tot[g])
        row.update(self.probe_set.read(solver, state, forces))  # probe columns in the user's order
        row.update(self._method_columns(solver))
        self.rows.append(row)
        return state

    def open_outputs(self, out: Path, manifest: dict, rows: int = 0, columns: list[str] | None = None,
                     snapshots: int = 0) -> None:
        self.out, self.manifest = out, manifest
        self.timeseries = TimeseriesWriter(out / "timeseries.csv", columns)
        self.rows = _RowSink(self.timeseries, rows)
        self.snaps = SnapshotWriter(out, self.v["vtk"], keep=snapshots)

    def write_progress(self) -> None:
        """The manifest with the steps and simulated time so far (status stays `running`)."""
        solver = self.solver
        self.manifest.update({"steps": solver.step_count, "simulated_time": solver.time,
                              "wall_seconds_step_loop": self.wall_before + self.wall,
                              "collisions": solver.collision_count, "snapshots": self.snaps.count,
                              **self.particles_out()})
        write_json_atomic(self.out / "manifest.json", self.manifest)

    def write_checkpoint(self) -> Path:
        meta = {"t": self.solver.time, "step": self.solver.step_count,
                "output_index": self.output_index, "snapshot_index": self.snapshot_index,
                "checkpoint_index": self.checkpoint_index, "checkpoints": self.checkpoints + 1,
                "snapshots": self.snaps.count, "timeseries_rows": self.rows.count,
                "wall_seconds_step_loop": self.wall_before + self.wall,
                "phase_seconds": _add_phases(self.phase_before, self.solver.timers()),
                "pcbench_version": __version__, "git_commit": self.manifest["git_commit"]}
        path = write_checkpoint(self.out, self.checkpoints, self.solver.checkpoint(), meta,
                                {"crossed_walls": self.walldiag.crossed})
        self.checkpoints += 1
        self.manifest["last_checkpoint"] = {"file": f"checkpoints/{path.name}", "t": meta["t"],
                                            "step": meta["step"]}
        return path

    def restore(self, solver_state: dict, meta: dict, arrays: dict) -> None:
        self.solver.restore(solver_state)
        self.walldiag.crossed[:] = arrays["crossed_walls"]
        self.output_index = meta["output_index"]
        self.snapshot_index = meta["snapshot_index"]
        self.checkpoint_index = meta["checkpoint_index"]
        self.checkpoints = meta["checkpoints"]
        self.wall_before = meta["wall_seconds_step_loop"]
        self.phase_before = meta["phase_seconds"]

    def step_loop(self, progress: bool) -> tuple[str, str]:
        """Advance to t_end, writing rows, snapshots and checkpoints. Returns (status, message)."""
        solver, v = self.solver, self.v
        t_end, out_dt, snap_dt, ckpt_dt = v["t_end"], v["output_dt"], v["snapshot_dt"], v["checkpoint_dt"]
        bar = None
        if progress:
            from tqdm import tqdm
            # the postfix inside the brackets: tqdm prefixes a non-empty postfix with ", "
            bar = tqdm(total=t_end, initial=solver.time, unit="s", unit_scale=False,
                       desc=f"{self.case}/{self.method}",
                       bar_format="{l_bar}{bar}| t={n:.3f}/{total:.3f} s [{elapsed}<{remaining}{postfix}]")
        with _StopRequest() as stop:
            return self._loop(bar, stop, t_end, out_dt, snap_dt, ckpt_dt)

    def _loop(self, bar, stop, t_end, out_dt, snap_dt, ckpt_dt) -> tuple[str, str]:
        solver = self.solver
        status, message = "completed", ""
        try:
            while solver.time < t_end - _TIME_TOL:
                if stop.requested:
                    raise KeyboardInterrupt
                target = min(self.output_index * out_dt, t_end)
                if t_end - target < 0.5 * out_dt:
                    # an output time just before t_end would leave a sliver of a last step, and
                    # MPS's number-density term scales with 1/dt^2 (a 1e-5 s step after 1e-3 s
                    # ones puts 145 rho g h on a still tank's floor): that row goes to t_end
                    target = t_end
                t0 = time.perf_counter()
                res = solver.advance(target, 2**62)
                self.wall += time.perf_counter() - t0
                if not res.status.ok:
                    status, message = "unstable", self._unstable_message(res.status)
                    break
                t = solver.time
                at_end = t >= t_end - _TIME_TOL
                if t >= self.output_index * out_dt - _TIME_TOL or at_end:
                    state = self.record(t)
                    self.output_index += 1
                    if t >= self.snapshot_index * snap_dt - 1e-9 or at_end:
                        self.snaps.write(t, state)
                        self.snapshot_index += 1
                        self.write_progress()
                    if ckpt_dt > 0 and not at_end and t >= self.checkpoint_index * ckpt_dt - 1e-9:
                        # capped: a checkpoint_dt of a few 1e-324 s (allowed: > 0) overflows t / dt
                        self.checkpoint_index = math.floor(min(t / ckpt_dt + 1e-9, 2.0**62)) + 1
                        self.write_checkpoint()
                        self.write_progress()
                    if self.hold_at is not None and t >= self.hold_at - _TIME_TOL and not at_end:
                        self._hold_for_test(stop)
                if bar is not None:
                    bar.n = min(t, t_end)
                    bar.set_postfix_str(f"steps={solver.step_count} dt={solver.last_dt:.2e}", refresh=False)
                    bar.refresh()
            if bar is not None and status == "completed":
                bar.n = t_end  # the last step lands on t_end up to rounding: show the bar full
                bar.refresh()
        except KeyboardInterrupt:
            status, message = "interrupted", "interrupted by the user"
        finally:
            if bar is not None:
                bar.close()
        return status, message

    def _hold_for_test(self, stop) -> None:
        """The PCBENCH_TEST_HOLD_AT hook: mark the folder, then wait for SIGKILL or SIGINT."""
        self.hold_at = None
        write_json_atomic(self.out / HOLD_MARKER, {"t": self.solver.time})
        while not stop.requested:
            time.sleep(0.01)

    def particles_out(self) -> dict:
        n = self.solver.particles_out
        rho = self.solver.removed_particles()["rho"] if n else np.empty(0)
        by_density = int(np.count_nonzero(np.abs(rho / self.v["rho0"] - 1.0) > self.v["max_density_deviation"]))
        return {"particles_out": n, "particles_out_fraction": n / max(self.solver.num_fluid_created, 1),
                "particles_out_by_density": by_density}

    def _unstable_message(self, st) -> str:
        v = self.v
        n_out, n_fluid = self.solver.particles_out, self.solver.num_fluid_created
        what = {"nan": "a non-finite value (NaN/inf)",
                "domain": "a particle left the domain",
                "parts_out": f"{n_out} fluid particle{'s' * (n_out != 1)} ({100 * st.value:.3g} % of {n_fluid}) "
                             f"left the domain or the density bounds, above parts_out_max = {100 * v['parts_out_max']:g} %; the last",
                "density": f"density error {st.value:+.3g} beyond ±{v['max_density_deviation']:g}",
                "ppe": f"the pressure Poisson solve did not converge (relative residual "
                       f"{st.value:.3g} > ppe_tol = {v.get('ppe_tol', float('nan')):g}; "
                       f"raise ppe_max_iter or reduce dt_max / cfl)"}.get(st.reason, st.reason)
        where = (f"{':' if st.reason == 'parts_out' else ';'} particle id {st.particle} at (x, y) = "
                 f"({st.x:.6g}, {st.y:.6g})" if st.particle >= 0 else "")
        return (f"unstable at t = {st.t:.6g} s (step {st.step}): {what}{where}. Last good "
                f"snapshot: snapshots/{self.snaps.count - 1:06d}.npz")

    def finish(self, status: str, message: str) -> RunResult:
        self.timeseries.close()
        solver = self.solver
        steps = solver.step_count
        wall = self.wall_before + self.wall
        self.manifest.update({
            "steps": steps, "simulated_time": solver.time, "wall_seconds_step_loop": wall,
            "ns_per_particle_step": (wall * 1e9 / (steps * self.geom.x.size)) if steps else None,
            "status": status, "message": message,
            "phase_seconds": _add_phases(self.phase_before, solver.timers()),
            "collisions": solver.collision_count, "snapshots": self.snaps.count,
            **self.particles_out(),
            "finished": _dt.datetime.now().isoformat(timespec="seconds"),
        })
        write_json_atomic(self.out / "manifest.json", self.manifest)
        return RunResult(self.out, self.manifest, read_timeseries(self.out / "timeseries.csv"))


class _StopRequest:
    """SIGINT (Ctrl-C) during a run only sets `requested`, which the step loop reads between output
    times. With Python's own handler the KeyboardInterrupt can be lost (one raised inside a
    finaliser is printed as "Exception ignored" and dropped); an interrupted run was once seen
    to go on to t_end and exit 0. Outside the main thread (no signal handlers there) Python's
    KeyboardInterrupt is left as it is."""

    def __init__(self):
        self.requested = False
        self._previous = None

    def _handle(self, signum, frame):
        self.requested = True

    def __enter__(self):
        if threading.current_thread() is threading.main_thread():
            self._previous = signal.signal(signal.SIGINT, self._handle)
        return self

    def __exit__(self, *exc):
        if self._previous is not None:
            signal.signal(signal.SIGINT, self._previous)
        return False


class _RowSink:
    """Rows go to timeseries.csv as they are recorded; counts them."""

    def __init__(self, writer: TimeseriesWriter, count: int):
        self.writer, self.count = writer, count

    def append(self, row: dict) -> None:
        self.writer.append(row)
        self.count += 1


def _add_phases(a: dict, b: dict) -> dict:
    return {k: a.get(k, 0.0) + b.get(k, 0.0) for k in {**a, **b}}


def run(case: str, method: str = "sph", out: str | os.PathLike | None = None, progress: bool = False,
        overwrite: bool = False, **params) -> RunResult:
    """Run a case with a method to its ``t_end`` and write the run folder.

    All parameters are validated before anything is written. The run stops early, with its status
    in the manifest, when it goes unstable (a non-finite value, a particle out of the domain,
    too many particles lost, a density error beyond ``max_density_deviation``, an MPS pressure
    solve that does not converge) or is interrupted (Ctrl-C); every row and snapshot up to then
    is kept. Nothing is raised for an unstable or interrupted run: check :attr:`RunResult.ok`.

    Parameters
    ----------
    case : str
        Case name (``pcbench cases`` lists them), e.g. ``"dambreak"``, ``"sloshing"``,
        ``"wavemaker"``.
    method : str, optional
        ``"sph"`` (weakly compressible SPH, the default) or ``"mps"``.
    out : str or os.PathLike, optional
        Run folder. A new folder (or one without a run) is created; None makes a temporary
        folder named ``pcbench-<case>-*``.
    progress : bool, optional
        Show a progress bar (tqdm) on stderr.
    overwrite : bool, optional
        Accept a folder that already holds a run: its outputs (``RUN_OUTPUTS``) are replaced,
        other files are kept.
    **params
        Case and method parameters by name, in SI units as ``pcbench params CASE`` lists them
        (e.g. ``dp`` in m, ``t_end`` in s, ``c0`` in m/s); those not given take the case's
        defaults.

    Returns
    -------
    RunResult
        The finished run folder: manifest, timeseries and snapshots.

    Raises
    ------
    pcbench.ParameterError
        For an unknown case, method or parameter, a value out of its range, an inconsistent
        combination, or an `out` that cannot take the run (see :func:`check_run_folder`).

    See Also
    --------
    resume : Continue a killed or interrupted run.
    load : Open an existing run folder.

    Examples
    --------
    >>> import pcbench
    >>> result = pcbench.run("dambreak", method="sph", out="runs/db_sph", dp=0.02, t_end=0.1,
    ...                      vtk=False)
    >>> result.manifest["status"]
    'completed'
    >>> round(float(result.timeseries["front_x"].iloc[-1]), 3)   # front position, m
    0.217
    """
    c, m, v = resolve(case, method, **params)
    out = Path(out) if out is not None else Path(tempfile.mkdtemp(prefix=f"pcbench-{case}-"))
    check_run_folder(out, overwrite)
    session = _Session(case, method, c, m, v)
    create_run_folder(out, overwrite)
    lock = _FolderLock(out)
    geom = session.geom
    counts = {"fluid": int(np.sum(geom.kind == 0)), "wall": int(np.sum(geom.kind == 1)),
              "dummy": int(np.sum(geom.kind == 2))}
    manifest = {
        "case": case, "method": method, "parameters": v, "pcbench_version": __version__,
        "git_commit": git_commit(), "started": _dt.datetime.now().isoformat(timespec="seconds"),
        "machine": {"node": platform.node(), "processor": platform.processor() or platform.machine(),
                    "cpus": os.cpu_count()},
        "particles": {**counts, "total": int(geom.x.size)}, "threads": session.threads,
        "probes": session.probes,
        "wall_sensors": session.probe_set.manifest(),
        "moving_groups": [g.name for g in geom.wall_groups if g.motion.moving()],
        "frame_group": geom.frame_group,
        "step_modifiers": [z.name for z in geom.step_modifiers],
        "steps": 0, "simulated_time": 0.0, "wall_seconds_step_loop": 0.0, "ns_per_particle_step": None,
        "status": "running", "message": "", "phase_seconds": {},
    }
    try:
        write_json_atomic(out / "manifest.json", manifest)
        session.open_outputs(out, manifest)
        state = session.record(0.0)
        session.snaps.write(0.0, state)
        status, message = session.step_loop(progress)
        return session.finish(status, message)
    finally:
        lock.release()


def check_resumable(out: str | os.PathLike, field: str = "out") -> dict:
    """Check that :func:`resume` can continue the run in `out`.

    Parameters
    ----------
    out : str or os.PathLike
        The run folder.
    field : str, optional
        Parameter name that a :class:`~pcbench.ParameterError` reports.

    Returns
    -------
    dict
        The folder's manifest.

    Raises
    ------
    pcbench.ParameterError
        Saying why not: no or unreadable ``manifest.json``, a completed or unstable run, a run
        still being written by a live process, or no checkpoint (a run written with
        ``checkpoint_dt = 0``, or one that stopped before its first checkpoint).
    """
    import json

    out = Path(out)
    path = out / "manifest.json"
    if not path.is_file():
        raise ParameterError(field, f"{out} holds no run (no manifest.json); allowed: a run folder")
    try:
        manifest = json.loads(path.read_text())
    except ValueError as exc:
        raise ParameterError(field, f"{path} is not valid JSON ({exc})") from None
    status = manifest.get("status")
    if status == "completed":
        raise ParameterError(field, f"the run in {out} is completed (t = {manifest.get('simulated_time')} s); "
                             "nothing to resume")
    if status == "unstable":
        raise ParameterError(field, f"the run in {out} stopped as unstable ({manifest.get('message')}); "
                             "resuming would repeat it: change the parameters and run again")
    if folder_in_use(out):
        raise ParameterError(field, f"{out} is being written by a running pcbench process")
    if not checkpoint_files(out):
        every = manifest.get("parameters", {}).get("checkpoint_dt", 0)
        why = (f"it stopped before its first checkpoint (checkpoint_dt = {every:g} s): run it again"
               if every else "allowed: a run folder written with checkpoint_dt > 0")
        raise ParameterError(field, f"{out} has no checkpoint (checkpoints/NNNNNN.npz); {why}")
    return manifest


def resume(out: str | os.PathLike, progress: bool = False, field: str = "out") -> RunResult:
    """Continue a killed or interrupted run from its latest checkpoint to ``t_end``.

    The case and solver are rebuilt from the manifest's parameters, rows and snapshots written
    after the checkpoint are dropped, and the output schedule goes on as in the uninterrupted
    run. The manifest records each resumption under ``resumed_from``, with a warning when the
    pcbench version or source commit differs from the one the run started with (the
    continuation then need not match an uninterrupted run bit for bit). A damaged latest
    checkpoint is skipped in favour of the one before.

    Parameters
    ----------
    out : str or os.PathLike
        The run folder, written with ``checkpoint_dt`` > 0.
    progress : bool, optional
        Show a progress bar (tqdm) on stderr.
    field : str, optional
        The name the errors give the folder (``"DIR"`` for ``pcbench resume DIR``).

    Returns
    -------
    RunResult
        The run folder after the continuation.

    Raises
    ------
    pcbench.ParameterError
        When the run cannot be resumed (see :func:`check_resumable`), no checkpoint reads
        back, or the checkpoint does not fit the case rebuilt from the manifest.

    Examples
    --------
    >>> import pcbench
    >>> r = pcbench.load("runs/sloshing")   # doctest: +SKIP
    >>> r.killed                            # doctest: +SKIP
    True
    >>> pcbench.resume("runs/sloshing").ok  # doctest: +SKIP
    True

    Here ``runs/sloshing`` stands for a run written with ``checkpoint_dt`` > 0 and killed
    mid-way.
    """
    out = Path(out)
    manifest = check_resumable(out, field=field)
    c, m, v = resolve(manifest["case"], manifest["method"], **manifest["parameters"])
    session = _Session(manifest["case"], manifest["method"], c, m, v)
    lock = _FolderLock(out, field=field)
    try:
        solver_state, meta, arrays, used = _latest_readable_checkpoint(out, field=field)
        try:
            session.restore(solver_state, meta, arrays)
        except (ValueError, KeyError) as exc:
            raise ParameterError(field, f"checkpoints/{used.name} does not fit the case rebuilt from "
                                 f"the manifest ({exc})") from None
        for later in checkpoint_files(out):
            if later.name > used.name:
                later.unlink()  # unreadable: a newer one is written from the restored state
        columns = truncate_timeseries(out / "timeseries.csv", meta["timeseries_rows"])
        entry = {"checkpoint": f"checkpoints/{used.name}", "t": meta["t"], "step": meta["step"],
                 "started": _dt.datetime.now().isoformat(timespec="seconds"),
                 "pcbench_version": __version__, "git_commit": git_commit()}
        changed = [f"{key} {manifest.get(key)} -> {entry[key]}" for key in ("pcbench_version", "git_commit")
                   if manifest.get(key) != entry[key]]
        if changed:
            entry["warning"] = ("resumed with another build than the run started with (" + "; ".join(changed) +
                                "): the continuation need not match an uninterrupted run bit for bit")
            print(f"pcbench: warning: {entry['warning']}", file=sys.stderr)
        manifest.setdefault("resumed_from", []).append(entry)
        manifest.update({"status": "running", "message": "", "threads": session.threads,
                         "last_checkpoint": {"file": entry["checkpoint"], "t": meta["t"], "step": meta["step"]}})
        session.open_outputs(out, manifest, rows=meta["timeseries_rows"], columns=columns,
                             snapshots=meta["snapshots"])
        session.write_progress()
        status, message = session.step_loop(progress)
        return session.finish(status, message)
    finally:
        lock.release()


def _latest_readable_checkpoint(out: Path, field: str = "out"):
    """(solver state, meta, arrays, path) of the newest checkpoint that reads back."""
    problems = []
    for path in reversed(checkpoint_files(out)):
        try:
            return (*read_checkpoint(path), path)
        except (OSError, ValueError, KeyError, EOFError, zipfile.BadZipFile) as exc:  # damaged: the one before
            problems.append(f"{path.name}: {exc}")
    raise ParameterError(field, f"no readable checkpoint in {out / 'checkpoints'} ({'; '.join(problems)})")


def load(out: str | os.PathLike) -> RunResult:
    """Open an existing run folder.

    Works for a run in any state, also one that was killed: the timeseries holds every row
    written up to then.

    Parameters
    ----------
    out : str or os.PathLike
        The run folder.

    Returns
    -------
    RunResult
        Its manifest and timeseries (snapshots are read on demand).

    Raises
    ------
    FileNotFoundError
        When the folder holds no ``manifest.json``.

    Examples
    --------
    >>> import pcbench
    >>> r = pcbench.load("runs/db")
    >>> r.manifest["case"], r.ok
    ('dambreak', True)
    """
    import json

    out = Path(out)
    manifest = json.loads((out / "manifest.json").read_text())
    return RunResult(out, manifest, read_timeseries(out / "timeseries.csv"))
