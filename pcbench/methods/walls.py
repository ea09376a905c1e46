"""What every method hands the compiled solver from a case: wall groups (with their motion and
collision settings), step modifiers (zones), and the particles."""
from __future__ import annotations

from .. import _core
from ..params import Param

# The collision model's law against walls, a parameter of both methods.
COLLISION_WALL = Param(
    "collision_wall", "equal_mass", "-", "collision model against walls: equal_mass = eq 35 as the thesis "
    "writes it (the fluid particle takes half of (1 + b) v_n, so it keeps no rebound even at b = 1); rigid = "
    "the wall as an infinite mass, v' = v - (1 + b) v_n (rigid-body impulse law: b = 1 reflects the normal "
    "velocity, conserving energy)", kind=str, choices=("equal_mass", "rigid"))


def wall_groups_with_collision(values: dict, geom) -> list:
    """Copies of the case's wall groups with their collision model (eq 35) set: the case's
    per-group override (geom.extra["collision"][name] = (a, b), e.g. a stronger lid for sloshing)
    or else the method parameters collision_a / collision_b, and collision_wall (equal_mass: eq 35
    as the thesis writes it; rigid: the wall as an infinite mass). Groups the case names in
    geom.extra["tensionless_groups"] never hold a negative Adami wall pressure. The case's
    geometry is not modified, so one geometry can feed several solvers (benchmark repeats, sweeps)."""
    overrides = geom.extra.get("collision", {})
    groups = []
    for g in geom.wall_groups:
        a, b = overrides.get(g.name, (values["collision_a"], values["collision_b"]))
        c = _core.WallGroup()
        c.name, c.motion = g.name, g.motion
        c.collision_a, c.collision_b = float(a), float(b)
        rigid = values.get("collision_wall", COLLISION_WALL.default) == "rigid"
        if hasattr(c, "collision_rigid"):
            c.collision_rigid = rigid
        elif rigid:  # an older core (bench --compare-core) knows equal masses only
            raise AttributeError("this build of pcbench._core predates collision_wall; allowed here: "
                                 "collision_wall='equal_mass'")
        c.tension = g.name not in geom.extra.get("tensionless_groups", ())
        groups.append(c)
    return groups


def attach_case(solver, values: dict, geom, rho) -> "_core.Solver":
    """Add the case's wall groups and step modifiers to a new solver and set its particles (at
    rest unless the case gives geom.extra["initial_velocity"] = (vx, vy), density `rho`, mass
    rho0 dp^2). Returns the solver."""
    import numpy as np

    for g in wall_groups_with_collision(values, geom):
        solver.add_wall_group(g)
    for zone in geom.step_modifiers:
        solver.add_step_modifier(zone)
    solver.set_parts_out_max(values["parts_out_max"])
    n = len(geom.x)
    vx, vy = geom.extra.get("initial_velocity", (np.zeros(n), np.zeros(n)))
    solver.set_particles(geom.x, geom.y, np.asarray(vx, float), np.asarray(vy, float), np.asarray(rho, float),
                         np.full(n, values["rho0"] * values["dp"] ** 2), geom.kind, geom.group)
    return solver
