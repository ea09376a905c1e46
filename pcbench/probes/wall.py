"""Wall sensors. Pressure sensors (probe kind `wall`): the mean pressure of the first-layer wall
particles (kind WALL) whose position lies within a footprint of length `sensor_size` along the
wall, centred on the probe point (on the wall face), carried from the particle centres (dp/2
behind the face) to the face by the force balance of thesis eq 58: P_face = P_w + rho_w (g - a_w)
. (r_face - r_w), with the lever turned with the wall's rotation and a_w the wall's prescribed
acceleration. Without it a bottom sensor reads rho g dp/2 high (2 % at dp = 0.02 m, depth 0.5 m).
Members are chosen once from the initial geometry by particle id, so a sensor on a moving wall
group moves with it. The wall direction at the point is the principal axis of the first-layer wall
particles within 3 dp (robust on straight walls; at a corner pick a point at least sensor_size/2 +
dp away from it).

Force sensors (probe kind `force`): the force the fluid exerts through the method's pair terms
(Solver.wall_pair_forces) on every wall particle, all layers, behind the same stretch of face,
its component along the wall normal (out of the fluid) divided by the stretch's length (the
first-layer members times dp): a pressure-equivalent load. The first layer's pressure is not the
load the method puts on the wall (the deeper layers carry part of it); this is.
The collision model's share of the load is not in it (see collision_impulse)."""
from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from ..motion import LAB, Frame
from ..params import ParameterError

WALL = 1


@dataclass
class WallSensor:
    name: str
    x: float
    y: float
    members: np.ndarray    # particle ids (= indices of the state arrays)
    lever: np.ndarray      # r_face - r_w of each member (m) at t = 0, along the normal into the fluid
    g: float = 9.81
    group: int = -1        # wall group of the members (their frame)

    def read(self, state: dict, frame: Frame = LAB) -> float:
        """Mean pressure at the wall face over the footprint (eq 58 from each particle centre)."""
        p = state["p"][self.members]
        rho = state["rho"][self.members]
        lx, ly = frame.rotate(self.lever[:, 0], self.lever[:, 1])
        awx, awy = frame.acceleration(state["x"][self.members], state["y"][self.members])
        return float(np.mean(p + rho * ((0.0 - awx) * lx + (-self.g - awy) * ly)))

    def read_particles(self, state: dict) -> float:
        """Mean pressure of the footprint's wall particles themselves (at dp/2 behind the face)."""
        return float(np.mean(state["p"][self.members]))


@dataclass
class ForceSensor:
    name: str
    x: float
    y: float
    members: np.ndarray    # ids of every wall particle (any layer) behind the stretch of face
    normal: np.ndarray     # unit normal out of the fluid into the wall, at t = 0
    length: float          # stretch of face (m): first-layer members times dp
    group: int = -1

    def read(self, fx: np.ndarray, fy: np.ndarray, frame: Frame = LAB) -> float:
        """Normal load per unit length (Pa) on the stretch: sum of the members' pair forces . n / length."""
        nx, ny = frame.rotate(self.normal[0], self.normal[1])
        return float((np.sum(fx[self.members]) * nx + np.sum(fy[self.members]) * ny) / self.length)


def _footprint(gx: np.ndarray, gy: np.ndarray, px: float, py: float, size: float, dp: float):
    d2 = (gx - px) ** 2 + (gy - py) ** 2
    near = np.flatnonzero(d2 <= (3.0 * dp) ** 2)
    if near.size < 2:
        nearest = float(np.sqrt(d2.min())) if d2.size else float("inf")
        raise ParameterError("probes", f"wall probe at ({px:g}, {py:g}): no wall within 3 dp = {3 * dp:g} m "
                                       f"(nearest first-layer wall particle {nearest:.3g} m away); "
                                       "allowed: a point on a wall face")
    pts = np.column_stack([gx[near] - gx[near].mean(), gy[near] - gy[near].mean()])
    _, vecs = np.linalg.eigh(pts.T @ pts)
    t = vecs[:, -1]                                 # tangent: the principal axis
    n = np.array([-t[1], t[0]])
    rel = np.column_stack([gx - px, gy - py])
    along, across = rel @ t, rel @ n
    tol = 1e-9 * dp
    sel = np.flatnonzero((np.abs(along) <= 0.5 * size + tol) & (np.abs(across) <= dp + tol))
    # lever r_face - r_w: the normal component of (probe point - particle), the point on the face
    lever = np.outer(-across[sel], n)
    return sel, lever, t, n


def _first_layer_footprints(probes: list[dict], on: str, geom, dp: float, sensor_size: float):
    """For each probe with this `on`: the probe, the first-layer wall particles of its footprint
    (ids), their levers, the wall tangent and normal at the point, the footprint's wall group and
    the footprint length used. A probe with no wall particle near it is a ParameterError."""
    size = sensor_size if sensor_size > 0 else 2.0 * dp
    first = np.flatnonzero(geom.kind == WALL)
    gx, gy = geom.x[first], geom.y[first]
    for p in probes:
        if p.get("on", "fluid") != on:
            continue
        sel, lever, t, n = _footprint(gx, gy, p["x"], p["y"], size, dp)
        if sel.size == 0:
            raise ParameterError("probes", f"{on} probe {p['name']} at ({p['x']}, {p['y']}): no "
                                           f"first-layer wall particle within a footprint of {size:g} m")
        yield p, first[sel], lever, t, n, int(np.unique(geom.group[first[sel]])[0]), size


def wall_sensors(probes: list[dict], geom, dp: float, sensor_size: float, g: float = 9.81) -> list[WallSensor]:
    """Build the wall sensors of the probes with on == 'wall'."""
    return [WallSensor(p["name"], p["x"], p["y"], ids, lever, g, group)
            for p, ids, lever, _, _, group, _ in _first_layer_footprints(probes, "wall", geom, dp, sensor_size)]


def force_sensors(probes: list[dict], geom, dp: float, sensor_size: float) -> list[ForceSensor]:
    """Build the force sensors of the probes with on == 'force': the first-layer footprint as for a
    pressure sensor, then every wall particle of the same group within the footprint's stretch
    along the wall and up to 6 dp behind the face (beyond the reach of any fluid kernel)."""
    walls = np.flatnonzero(geom.kind != 0)
    tol = 1e-9 * dp
    out = []
    for p, ids, _, t, n, group, size in _first_layer_footprints(probes, "force", geom, dp, sensor_size):
        if np.median((geom.x[ids] - p["x"]) * n[0] + (geom.y[ids] - p["y"]) * n[1]) < 0:
            n = -n                                   # n points from the face into the wall
        rx, ry = geom.x[walls] - p["x"], geom.y[walls] - p["y"]
        along, depth = rx * t[0] + ry * t[1], rx * n[0] + ry * n[1]
        members = walls[(np.abs(along) <= 0.5 * size + tol) & (depth >= -tol) & (depth <= 6.0 * dp)
                        & (geom.group[walls] == group)]
        out.append(ForceSensor(p["name"], p["x"], p["y"], members, n, ids.size * dp, group))
    return out
