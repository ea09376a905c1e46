"""One registry of probe kinds (params.PROBE_KINDS), each probe one timeseries column:

- fluid: kernel-normalised fluid pressure at a point (Solver.interpolate_pressure, compiled);
- wall: mean first-layer wall-particle pressure over a sensor footprint (probes.wall);
- force: normal load per unit length of the fluid's pair forces on every wall layer behind a
  stretch of face (Solver.wall_pair_forces, one compiled call per output; probes.wall);
- eta: free-surface elevation gauge on a vertical line: the top-most height where the kernel-summed
  fluid fraction (Solver.fluid_fraction) crosses 0.5, by linear interpolation between samples
  dp/4 apart, minus the gauge point's y (so a gauge placed at the still level reads eta). A dry
  line reads its bottom (eta = y_bottom - y); the line spans the case's gauge range.

A fluid probe or gauge fixed in the lab reads at its point; one attached to a wall group (`~tank`)
has its point (and the gauge its line direction) in the group's frame and moves with it. Wall
probes move with their wall particles. All fluid probes are one compiled call per output, and so
are all gauge lines.
"""
from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from ..motion import group_frame, group_index
from ..params import ParameterError
from .wall import force_sensors, wall_sensors

GAUGE_KERNEL_H = 2.0 ** 0.5   # h / dp of the gauge's Wendland kernel (the SPH default, Table 1)


@dataclass
class ElevationGauge:
    name: str
    x: float                   # in its frame
    y_still: float             # still level (reading = level - y_still)
    y_low: float               # line from y_low to y_high in its frame
    y_high: float
    frame: str | None

    def samples(self, dp: float) -> np.ndarray:
        n = max(int(np.ceil((self.y_high - self.y_low) / (0.25 * dp))), 2) + 1
        return np.linspace(self.y_low, self.y_high, n)


def surface_crossing(s: np.ndarray, phi: np.ndarray) -> float:
    """Top-most position along the line where phi falls through 0.5 (phi sampled at s, bottom first)."""
    wet = phi >= 0.5
    if not wet.any():
        return float(s[0])
    k = int(np.flatnonzero(wet)[-1])
    if k == s.size - 1:
        return float(s[-1])
    f0, f1 = phi[k], phi[k + 1]
    return float(s[k] + (f0 - 0.5) / (f0 - f1) * (s[k + 1] - s[k]))


class ProbeSet:
    """Every probe of a run, read together at output time."""

    def __init__(self, probes: list[dict], geom, dp: float, sensor_size: float, g: float,
                 gauge_range: tuple[float, float] | None = None):
        self.probes = probes
        self.geom, self.dp = geom, dp
        for p in probes:
            if p.get("frame"):
                group_index(geom, p["frame"])           # ParameterError for an unknown group
        self.fluid = [p for p in probes if p["on"] == "fluid"]
        self.walls = wall_sensors(probes, geom, dp, sensor_size, g)
        self.forces = force_sensors(probes, geom, dp, sensor_size)
        lo, hi = gauge_range if gauge_range is not None else (geom.domain[2], geom.domain[3])
        self.gauges = []
        for p in probes:
            if p["on"] != "eta":
                continue
            if not lo <= p["y"] <= hi:
                raise ParameterError("probes", f"gauge {p['name']}: still level y = {p['y']} outside the "
                                               f"gauge range [{lo:g}, {hi:g}] m")
            self.gauges.append(ElevationGauge(p["name"], p["x"], p["y"], lo, hi, p.get("frame")))

    def read(self, solver, state: dict, pair_forces: tuple | None = None) -> dict:
        """Every probe's value; pair_forces: Solver.wall_pair_forces() if already computed."""
        values: dict[str, float] = {}
        if self.fluid:
            xs, ys = [], []
            for p in self.fluid:
                x, y = group_frame(solver, self.geom, p.get("frame")).to_lab(p["x"], p["y"])
                xs.append(float(x))
                ys.append(float(y))
            values.update(zip((p["name"] for p in self.fluid), solver.interpolate_pressure(xs, ys)))
        names = [g.name for g in self.geom.wall_groups]
        for w in self.walls:
            frame = group_frame(solver, self.geom, names[w.group]) if w.group >= 0 else None
            values[w.name] = w.read(state, frame) if frame is not None else w.read(state)
        if self.forces:
            fx, fy = pair_forces if pair_forces is not None else (np.asarray(a) for a in solver.wall_pair_forces())
            for f in self.forces:
                frame = group_frame(solver, self.geom, names[f.group]) if f.group >= 0 else None
                values[f.name] = f.read(fx, fy, frame) if frame is not None else f.read(fx, fy)
        if self.gauges:
            lines, pts_x, pts_y = [], [], []
            for gg in self.gauges:
                s = gg.samples(self.dp)
                x, y = group_frame(solver, self.geom, gg.frame).to_lab(np.full(s.size, gg.x), s)
                lines.append(s)
                pts_x.append(np.asarray(x, float))
                pts_y.append(np.asarray(y, float))
            phi = np.asarray(solver.fluid_fraction(np.concatenate(pts_x), np.concatenate(pts_y),
                                                   GAUGE_KERNEL_H))
            k = 0
            for gg, s in zip(self.gauges, lines):
                values[gg.name] = surface_crossing(s, phi[k:k + s.size]) - gg.y_still
                k += s.size
        return {p["name"]: values[p["name"]] for p in self.probes}   # columns in the user's order

    def manifest(self) -> dict:
        return {w.name: [int(i) for i in w.members] for w in self.walls + self.forces}
