"""Wall diagnostics on the state at output time (numpy + a k-d tree, cheap next to a step):

- ``crossed_walls``: cumulative number of fluid particles ever found outside the tank's inner box
  (Geometry.inner_box), each particle counted once (thesis Fig. 24).
- ``gap_<wall>``: the fluid-wall gap (thesis Fig. 11, 28), in m. For each first-layer wall particle
  of a wall with fluid within 2h, the distance from the wall face to the nearest fluid particle
  centre (over fluid particles within 2h whose offset along the wall is at most dp), minus dp/2
  (the centre of a fluid particle touching the face sits dp/2 from it); averaged along the wall.
  NaN when no part of that wall is wet.

Both are evaluated in the frame of the case's tank (Geometry.frame_group, e.g. a sloshing tank's
group): positions are mapped back to the tank's t = 0 frame first, so a moving or rolling tank
is judged by its own walls.
"""
from __future__ import annotations

import numpy as np
from scipy.spatial import cKDTree

FLUID, WALL = 0, 1
# face name -> (axis of the normal, sign of the normal into the fluid)
_FACES = {"left": (0, +1.0), "right": (0, -1.0), "bottom": (1, +1.0), "top": (1, -1.0)}


class WallDiagnostics:
    """The wall diagnostics of a case's geometry, kept between output times.

    Parameters
    ----------
    geom : pcbench.cases.base.Geometry
        The case's geometry; its ``inner_box`` (None: no diagnostics) and first-layer wall
        particles are used.
    dp : float
        Particle spacing, m.
    h : float
        Smoothing length, m; fluid within 2h of a wall particle counts for its gap.
    faces : tuple of str, optional
        Faces whose gap is recorded: ``"left"``, ``"right"``, ``"bottom"``, ``"top"``.

    Attributes
    ----------
    crossed : numpy.ndarray
        Boolean per particle: found outside the inner box at some output time (checkpointed
        with the run).
    walls : dict
        Face name to ``(wall particle indices, normal axis, normal sign into the fluid)``.
    """

    def __init__(self, geom, dp: float, h: float, faces: tuple[str, ...] = ("left", "bottom", "right")):
        self.dp, self.radius = dp, 2.0 * h
        self.box = geom.inner_box
        n = geom.x.size
        self.crossed = np.zeros(n, bool)
        self.walls: dict[str, tuple[np.ndarray, int, float]] = {}
        if self.box is None:
            return
        xmin, xmax, ymin, ymax = self.box
        wall = geom.kind == WALL
        x, y = geom.x, geom.y
        sel = {"left": wall & (x < xmin) & (y > ymin) & (y < ymax),
               "right": wall & (x > xmax) & (y > ymin) & (y < ymax),
               "bottom": wall & (y < ymin) & (x > xmin) & (x < xmax),
               "top": wall & (y > ymax) & (x > xmin) & (x < xmax)}
        for f in faces:
            ids = np.flatnonzero(sel[f])
            if ids.size:
                axis, sign = _FACES[f]
                self.walls[f] = (ids, axis, sign)

    def evaluate(self, state: dict, frame=None) -> dict:
        """The wall diagnostics of a state (updates :attr:`crossed`).

        Parameters
        ----------
        state : dict
            Solver state: per-particle ``kind``, ``x``, ``y`` (m).
        frame : pcbench.motion.Frame, optional
            Maps lab positions to the tank's t = 0 frame (a moving tank); None for a fixed one.

        Returns
        -------
        dict
            ``crossed_walls`` (int, with an inner box) and ``gap_<face>`` (m, NaN when no part
            of that wall is wet) for each recorded face.
        """
        out: dict[str, float] = {}
        fl = state["kind"] == FLUID
        x, y = state["x"], state["y"]
        if frame is not None:
            x, y = frame.to_ref(x, y)
        fx, fy = x[fl], y[fl]
        if self.box is not None:
            xmin, xmax, ymin, ymax = self.box
            outside = (fx < xmin) | (fx > xmax) | (fy < ymin) | (fy > ymax)
            self.crossed[np.flatnonzero(fl)[outside]] = True
            out["crossed_walls"] = int(self.crossed.sum())
        if not self.walls or fx.size == 0:
            return out
        tree = cKDTree(np.column_stack([fx, fy]))
        fpos = (fx, fy)
        for f, (ids, axis, sign) in self.walls.items():
            wpos = np.column_stack([x[ids], y[ids]])
            nbrs = tree.query_ball_point(wpos, self.radius)
            samples = []
            for k, js in enumerate(nbrs):
                if not js:
                    continue
                js = np.asarray(js)
                normal = sign * (fpos[axis][js] - wpos[k, axis]) - 0.5 * self.dp   # from the face
                along = np.abs(fpos[1 - axis][js] - wpos[k, 1 - axis])
                ok = along <= self.dp
                if ok.any():
                    samples.append(normal[ok].min() - 0.5 * self.dp)
            out[f"gap_{f}"] = float(np.mean(samples)) if samples else float("nan")
        return out
