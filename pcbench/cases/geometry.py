"""Particle lattices for fluid blocks and multi-layer walls.

Particle kinds: ``FLUID`` = 0, ``WALL`` = 1 (first wall layer), ``DUMMY`` = 2 (outer layers).

Convention: a wall's inner face is the geometric boundary (x = 0 for the left wall of a tank);
the first wall layer sits dp/2 behind it and fluid particles start dp/2 in front of it, so a
fluid particle touching the wall is one dp from the first wall layer.
"""
from __future__ import annotations

from dataclasses import dataclass, field

import numpy as np

FLUID, WALL, DUMMY = 0, 1, 2


def lattice_block(x0: float, y0: float, nx: int, ny: int, dp: float) -> tuple[np.ndarray, np.ndarray]:
    """Cell-centred square lattice of ``nx * ny`` particles.

    Parameters
    ----------
    x0, y0 : float
        Lower-left corner of the block, m.
    nx, ny : int
        Particles along x and y.
    dp : float
        Particle spacing, m.

    Returns
    -------
    x : numpy.ndarray
        x positions (m) filling ``[x0, x0 + nx dp]``, each particle at the centre of its
        ``dp x dp`` cell, x varying fastest.
    y : numpy.ndarray
        y positions (m) filling ``[y0, y0 + ny dp]``.

    Examples
    --------
    >>> x, y = lattice_block(0.0, 0.0, 2, 1, 0.1)
    >>> x.tolist(), y.tolist()
    ([0.05, 0.15000000000000002], [0.05, 0.05])
    """
    ix, iy = np.meshgrid(np.arange(nx), np.arange(ny), indexing="xy")
    return (x0 + (ix.ravel() + 0.5) * dp, y0 + (iy.ravel() + 0.5) * dp)


@dataclass
class WallSet:
    """Wall particles of several groups: kind ``WALL`` for the first layer, ``DUMMY`` beyond.

    Particles are collected call by call (:meth:`add`) and joined by :meth:`arrays`.
    """

    #: x positions (m) of the particles added so far, one array per :meth:`add` call.
    x: list = field(default_factory=list)
    #: y positions (m), likewise.
    y: list = field(default_factory=list)
    #: Kinds (``WALL`` or ``DUMMY``), likewise.
    kind: list = field(default_factory=list)
    #: Group ids, likewise.
    group: list = field(default_factory=list)
    #: Group names; a group's id is its index here.
    group_names: list[str] = field(default_factory=list)

    def add_group(self, name: str) -> int:
        """Declare a wall group.

        Parameters
        ----------
        name : str
            Group name (e.g. ``"tank"``, ``"piston"``).

        Returns
        -------
        int
            The group's id, for :meth:`add`.
        """
        self.group_names.append(name)
        return len(self.group_names) - 1

    def add(self, x, y, kind, group: int) -> None:
        """Add wall particles.

        Parameters
        ----------
        x, y : float or array_like
            Positions, m.
        kind : int or array_like
            ``WALL`` or ``DUMMY``, one for all or one per particle.
        group : int
            Group id from :meth:`add_group`.
        """
        x = np.atleast_1d(np.asarray(x, float))
        y = np.atleast_1d(np.asarray(y, float))
        self.x.append(x)
        self.y.append(y)
        self.kind.append(np.broadcast_to(np.asarray(kind, np.uint8), x.shape).copy())
        self.group.append(np.full(x.shape, group, np.int32))

    def arrays(self):
        """All particles added, concatenated.

        Returns
        -------
        x : numpy.ndarray
            x positions, m (float).
        y : numpy.ndarray
            y positions, m (float).
        kind : numpy.ndarray
            Kinds (uint8).
        group : numpy.ndarray
            Group ids (int32).
        """
        cat = (lambda a, dt: np.concatenate(a).astype(dt) if a else np.zeros(0, dt))
        return cat(self.x, float), cat(self.y, float), cat(self.kind, np.uint8), cat(self.group, np.int32)


def tank(walls: WallSet, group: int, length: float, height: float, dp: float, layers: int,
         lid: bool = False) -> None:
    """Rectangular tank with inner faces x = 0, x = length, y = 0 (and y = height with a lid).

    Layer k (0 = first) lies (k + 1/2) dp behind each face; corners are filled so the kernel
    support is complete there.

    Parameters
    ----------
    walls : WallSet
        Where the particles go.
    group : int
        Their group id.
    length, height : float
        Inner length and wall height, m (rounded to whole dp).
    dp : float
        Particle spacing, m.
    layers : int
        Wall layers (the first ``WALL``, the others ``DUMMY``).
    lid : bool, optional
        Also close the top at y = height.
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
    """Vertical wall of `layers` layers from the bed y = 0 up to `height`.

    Parameters
    ----------
    walls : WallSet
        Where the particles go.
    group : int
        Their group id.
    x_face : float
        x of the wall face, m.
    height : float
        Wall height, m (rounded to whole dp).
    dp : float
        Particle spacing, m.
    layers : int
        Wall layers.
    facing : {+1, -1}, optional
        +1: the face looks towards +x (fluid on its right, e.g. a piston); -1: towards -x (an
        end wall).
    """
    ys = (np.arange(int(round(height / dp))) + 0.5) * dp
    for k in range(layers):
        walls.add(np.full(ys.shape, x_face - facing * (k + 0.5) * dp), ys, WALL if k == 0 else DUMMY,
                  group)


def flat_bed(walls: WallSet, group: int, x0: float, x1: float, dp: float, layers: int) -> None:
    """Horizontal bed with face y = 0 from x0 to x1 (whole dp cells), `layers` layers below it.

    Parameters
    ----------
    walls : WallSet
        Where the particles go.
    group : int
        Their group id.
    x0, x1 : float
        Extent of the bed, m.
    dp : float
        Particle spacing, m.
    layers : int
        Wall layers.
    """
    n = int(round((x1 - x0) / dp))
    xs = x0 + (np.arange(n) + 0.5) * dp
    for k in range(layers):
        walls.add(xs, np.full(xs.shape, -(k + 0.5) * dp), WALL if k == 0 else DUMMY, group)


def sparse_sites(nx: int, ny: int, spacings) -> np.ndarray:
    """Sites of a porous block of fixed particles on the fluid lattice.

    The block is cut along x into ``len(spacings)`` segments of equal length, and segment k takes
    every ``spacings[k]``-th site in x (from its own first column) and in y: a lattice
    ``spacings[k] dp`` apart on fluid-lattice sites, of porosity ``1 - 1 / spacing^2`` by the
    ``dp^2`` cells.

    Parameters
    ----------
    nx, ny : int
        Size of the block in lattice sites (as in :func:`lattice_block`).
    spacings : sequence of int
        Lattice spacing of each segment, in dp.

    Returns
    -------
    numpy.ndarray
        Boolean mask of shape ``(ny, nx)``, True at the block's particles.

    Examples
    --------
    >>> sparse_sites(4, 2, [2]).astype(int).tolist()
    [[1, 0, 1, 0], [0, 0, 0, 0]]
    """
    ix, iy = np.meshgrid(np.arange(nx), np.arange(ny), indexing="xy")
    mask = np.zeros((ny, nx), bool)
    edges = np.linspace(0, nx, len(spacings) + 1).round().astype(int)
    for m, a, b in zip(spacings, edges[:-1], edges[1:]):
        seg = (ix >= a) & (ix < b)
        mask |= seg & ((ix - a) % m == 0) & (iy % m == 0)
    return mask


def graded_spacings(first: int, last: int) -> list[int]:
    """Lattice spacings of a graded block, one per segment.

    Parameters
    ----------
    first, last : int
        Spacing at the entrance and at the far end, in dp.

    Returns
    -------
    list of int
        From `first` to `last` in steps of one (a single segment when they are equal).

    Examples
    --------
    >>> graded_spacings(8, 4)
    [8, 7, 6, 5, 4]
    """
    step = -1 if last < first else 1
    return list(range(first, last + step, step))
