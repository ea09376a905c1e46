"""Particle lattices for fluid blocks and multi-layer walls.

Convention: a wall's inner face is the geometric boundary (x = 0 for the left wall of a tank);
the first wall layer sits dp/2 behind it and fluid particles start dp/2 in front of it, so a
fluid particle touching the wall is one dp from the first wall layer.
"""
from __future__ import annotations

from dataclasses import dataclass, field

import numpy as np

FLUID, WALL, DUMMY = 0, 1, 2


def lattice_block(x0: float, y0: float, nx: int, ny: int, dp: float) -> tuple[np.ndarray, np.ndarray]:
    """Cell-centred square lattice of nx * ny particles filling [x0, x0+nx dp] x [y0, y0+ny dp]."""
    ix, iy = np.meshgrid(np.arange(nx), np.arange(ny), indexing="xy")
    return (x0 + (ix.ravel() + 0.5) * dp, y0 + (iy.ravel() + 0.5) * dp)


@dataclass
class WallSet:
    """Wall particles of several groups; kind WALL for the first layer, DUMMY for outer layers."""

    x: list = field(default_factory=list)
    y: list = field(default_factory=list)
    kind: list = field(default_factory=list)
    group: list = field(default_factory=list)
    group_names: list[str] = field(default_factory=list)

    def add_group(self, name: str) -> int:
        self.group_names.append(name)
        return len(self.group_names) - 1

    def add(self, x, y, kind, group: int) -> None:
        x = np.atleast_1d(np.asarray(x, float))
        y = np.atleast_1d(np.asarray(y, float))
        self.x.append(x)
        self.y.append(y)
        self.kind.append(np.broadcast_to(np.asarray(kind, np.uint8), x.shape).copy())
        self.group.append(np.full(x.shape, group, np.int32))

    def arrays(self):
        cat = (lambda a, dt: np.concatenate(a).astype(dt) if a else np.zeros(0, dt))
        return cat(self.x, float), cat(self.y, float), cat(self.kind, np.uint8), cat(self.group, np.int32)


def tank(walls: WallSet, group: int, length: float, height: float, dp: float, layers: int,
         lid: bool = False) -> None:
    """Rectangular tank with inner faces x = 0, x = length, y = 0 (and y = height with a lid).

    Layer k (0 = first) lies (k + 1/2) dp behind each face; corners are filled so the kernel
    support is complete there.
    """
    nx = int(round(length / dp))
    ny = int(round(height / dp))
    for k in range(layers):
        kind = WALL if k == 0 else DUMMY
        off = (k + 0.5) * dp
        # bottom (and lid) rows span the side walls' layers so corners are closed
        xs = np.arange(-layers, nx + layers) * dp + 0.5 * dp
        walls.add(xs, np.full(xs.shape, -off), kind, group)
        if lid:
            walls.add(xs, np.full(xs.shape, height + off), kind, group)
        ys = (np.arange(ny) + 0.5) * dp
        walls.add(np.full(ys.shape, -off), ys, kind, group)
        walls.add(np.full(ys.shape, length + off), ys, kind, group)


def vertical_wall(walls: WallSet, group: int, x_face: float, height: float, dp: float, layers: int,
                  facing: int = +1) -> None:
    """Vertical wall of `layers` layers whose face x = x_face faces +x (facing = +1: fluid on its
    right, e.g. a piston) or -x (facing = -1: an end wall), from the bed y = 0 up to `height`."""
    ys = (np.arange(int(round(height / dp))) + 0.5) * dp
    for k in range(layers):
        walls.add(np.full(ys.shape, x_face - facing * (k + 0.5) * dp), ys, WALL if k == 0 else DUMMY,
                  group)


def flat_bed(walls: WallSet, group: int, x0: float, x1: float, dp: float, layers: int) -> None:
    """Horizontal bed with face y = 0 from x0 to x1 (whole dp cells), `layers` layers below it."""
    n = int(round((x1 - x0) / dp))
    xs = x0 + (np.arange(n) + 0.5) * dp
    for k in range(layers):
        walls.add(xs, np.full(xs.shape, -(k + 0.5) * dp), WALL if k == 0 else DUMMY, group)


def sparse_sites(nx: int, ny: int, spacings) -> np.ndarray:
    """Mask (ny, nx) over the cell-centred lattice_block(x0, y0, nx, ny, dp) of a porous block of
    fixed particles: the block is cut along x into len(spacings) segments of equal length, and
    segment k takes every spacings[k]-th site in x (from its own first column) and in y, a lattice
    spacings[k] dp apart on fluid-lattice sites (porosity 1 - 1 / spacing^2 by the dp^2 cells)."""
    ix, iy = np.meshgrid(np.arange(nx), np.arange(ny), indexing="xy")
    mask = np.zeros((ny, nx), bool)
    edges = np.linspace(0, nx, len(spacings) + 1).round().astype(int)
    for m, a, b in zip(spacings, edges[:-1], edges[1:]):
        seg = (ix >= a) & (ix < b)
        mask |= seg & ((ix - a) % m == 0) & (iy % m == 0)
    return mask


def graded_spacings(first: int, last: int) -> list[int]:
    """Lattice spacings of a graded block, one per segment, stepping by one from `first` at the
    entrance to `last` at the far end (a single segment when they are equal)."""
    step = -1 if last < first else 1
    return list(range(first, last + step, step))
