"""Wall load against the horizontal momentum balance of a control volume (CV) around a run-up.

The CV is the fluid between a vertical section x = x_c and the downstream wall (x = L). Its
horizontal momentum balance per unit width (gravity is vertical, floor shear neglected):

    F_wall(t) = Phi(t) - dM/dt,   Phi = int_0^h (p + rho u^2) dy at x_c,   M = int_CV rho u dA

(Reynolds transport theorem; e.g. Chanson 2004, The Hydraulics of Open Channel Flow, ch. 3).
Averaged over a window [t1, t2]: mean F_wall = mean Phi - (M(t2) - M(t1)) / (t2 - t1).

Particle estimates (per unit width, 2D):
- F_wall: the wall pressure summed over the first-layer particles of the wall, times their
  spacing dp (the wall face is a line of particles dp apart), with each particle's pressure
  carried to the face as the wall sensors do (thesis eq 58; horizontal lever on a vertical wall,
  so gravity adds nothing);
- Phi: (1 / delta) sum over fluid particles with |x_i - x_c| < delta/2 of V_i (p_i + rho_i u_i^2),
  V_i = m_i / rho_i: the slab average of the flux density times the depth;
- the inflow depth sum V_i / delta and velocity sum m_i u_i / sum m_i over the same slab, against
  Ritter's dam-break solution (Ritter 1892; e.g. Chanson 2004, eq 17.8-17.9).
"""
from __future__ import annotations

import numpy as np

FLUID, WALL = 0, 1


def face_particles(x: np.ndarray, y: np.ndarray, kind: np.ndarray, x_face: float, dp: float,
                   y_top: float) -> np.ndarray:
    """Indices of the first-layer wall particles of the vertical wall whose face is x = x_face
    (centres dp/2 beyond it), from the floor face y = 0 up to y_top."""
    return np.flatnonzero((kind == WALL) & (np.abs(x - (x_face + 0.5 * dp)) < 0.25 * dp)
                          & (y > 0.0) & (y < y_top))


def wall_force(p: np.ndarray, members: np.ndarray, dp: float) -> float:
    """Horizontal force per unit width (N/m) on a vertical wall: sum of its face pressures x dp."""
    return float(np.sum(p[members]) * dp)


def pressure_profile(p: np.ndarray, y: np.ndarray, members: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """(height, pressure) of the wall particles `members`, sorted by height."""
    order = np.argsort(y[members])
    return y[members][order], p[members][order]


def section(state: dict, x_c: float, delta: float) -> dict:
    """Slab estimates at the section x = x_c (slab width delta): momentum flux Phi (N/m), depth
    (m), mean horizontal velocity (m/s)."""
    fl = (state["kind"] == FLUID) & (np.abs(state["x"] - x_c) < 0.5 * delta)
    rho, m, u, p = state["rho"][fl], state["mass"][fl], state["vx"][fl], state["p"][fl]
    vol = m / rho
    return {"flux": float(np.sum(vol * (p + rho * u * u)) / delta),
            "depth": float(np.sum(vol) / delta),
            "velocity": float(np.sum(m * u) / np.sum(m)) if m.size else 0.0}


def cv_momentum(state: dict, x_c: float) -> float:
    """Horizontal momentum per unit width (kg m/s per m) of the fluid downstream of x_c."""
    fl = (state["kind"] == FLUID) & (state["x"] > x_c)
    return float(np.sum(state["mass"][fl] * state["vx"][fl]))


def runup_height(state: dict, x_face: float, dp: float, width: float | None = None) -> float:
    """Height of the highest fluid particle within `width` (default 2 dp) of the wall face, plus
    dp/2 (its extent); 0 when none is there."""
    width = 2.0 * dp if width is None else width
    fl = (state["kind"] == FLUID) & (state["x"] > x_face - width)
    return float(state["y"][fl].max() + 0.5 * dp) if fl.any() else 0.0


def ritter(x: float | np.ndarray, t: float | np.ndarray, x_dam: float, H: float, g: float = 9.81):
    """Ritter's ideal dam break on a dry bed (reservoir depth H behind x_dam, released at t = 0):
    depth h = (2 c0 - xi)^2 / (9 g) and velocity u = 2 (xi + c0) / 3 for -c0 < xi < 2 c0,
    xi = (x - x_dam) / t, c0 = sqrt(g H); h = H, u = 0 behind the wave, 0 ahead of the front."""
    c0 = np.sqrt(g * H)
    xi = (np.asarray(x, float) - x_dam) / np.maximum(np.asarray(t, float), 1e-300)
    inside = (xi > -c0) & (xi < 2.0 * c0)
    h = np.where(inside, (2.0 * c0 - xi) ** 2 / (9.0 * g), np.where(xi <= -c0, H, 0.0))
    u = np.where(inside, 2.0 * (xi + c0) / 3.0, 0.0)
    return h, u


def window_balance(t: np.ndarray, force: np.ndarray, flux: np.ndarray, momentum: np.ndarray,
                   t1: float, t2: float) -> dict:
    """Time means over [t1, t2] of the wall force and of the CV balance mean Phi - Delta M / Delta t."""
    w = (t >= t1) & (t <= t2)
    if w.sum() < 2:
        raise ValueError(f"fewer than 2 rows in the window [{t1}, {t2}]")
    tw, mw = t[w], momentum[w]
    dmdt = (mw[-1] - mw[0]) / (tw[-1] - tw[0])
    f_wall, phi = float(np.mean(force[w])), float(np.mean(flux[w]))
    return {"wall_force": f_wall, "flux": phi, "dMdt": float(dmdt), "balance": phi - float(dmdt),
            "ratio": f_wall / (phi - float(dmdt))}


def energy_loss_fraction(ts, t: float) -> float:
    """Share of the potential energy released up to time t that the fluid no longer holds as
    kinetic energy: (PE0 - PE - KE) / (PE0 - PE) from a run's timeseries (kinetic_energy,
    potential_energy). 0 for a scheme that conserves energy; the physical loss before a dam-break
    front meets a wall is small (viscous, at these scales a few per cent)."""
    i = int(np.argmin(np.abs(ts["t"].to_numpy() - t)))
    pe0 = float(ts["potential_energy"].iloc[0])
    released = pe0 - float(ts["potential_energy"].iloc[i])
    return (released - float(ts["kinetic_energy"].iloc[i])) / released if released > 0 else float("nan")


def runup_summary(ts, v: dict, t1: float, t2: float) -> dict:
    """The run-up's momentum balance over [t1, t2] from a Buchner run's timeseries (columns
    written by the case: wall_force, cv_flux, cv_momentum, inflow_depth, inflow_velocity, runup,
    collision_impulse_x_downstream, p_wall_y*) and its parameters `v`:

    wall_force_pressure and wall_force_collision (the collision model's share, the rate of its
    impulse into the downstream wall) and their sum wall_force; flux, dMdt and balance of the
    control volume; ratio = wall_force / balance; inflow depth and velocity against Ritter's at
    the control section; mean run-up height; energy_loss before the front meets the wall; and
    the wall pressure profile (heights, time-mean pressures). wall_force_sensor: the window mean of
    the SPH force sensor's column wall_pair_force_x_downstream (the fluid's pair forces on every
    layer of that wall), NaN without it (MPS). wall_load and ratio_load = wall_load / balance: the
    method's load, the force sensor's where there is one (SPH), the pressure integral's otherwise
    (MPS), plus the collision share."""
    t = ts["t"].to_numpy()
    b = window_balance(t, ts["wall_force"].to_numpy(), ts["cv_flux"].to_numpy(), ts["cv_momentum"].to_numpy(), t1, t2)
    w = (t >= t1) & (t <= t2)
    tw = t[w]
    col = "collision_impulse_x_downstream"
    f_coll = 0.0
    if col in ts:
        j = ts[col].to_numpy()[w]
        f_coll = float((j[-1] - j[0]) / (tw[-1] - tw[0]))
    h_r, u_r = ritter(v["control_section"], tw, v["column_width"], v["column_height"], v["g"])
    arrive = ts["front_x"].to_numpy() >= v["tank_length"] - 0.5 * v["dp"]
    t_arrive = float(t[int(np.argmax(arrive))]) if arrive.any() else float("nan")
    bands = sorted((float(c[len("p_wall_y"):]), c) for c in ts.columns if c.startswith("p_wall_y"))
    total = b["wall_force"] + f_coll
    sensor = (float(ts["wall_pair_force_x_downstream"].to_numpy()[w].mean())
              if "wall_pair_force_x_downstream" in ts else float("nan"))
    load = sensor + f_coll if np.isfinite(sensor) else total
    return {"wall_force_pressure": b["wall_force"], "wall_force_collision": f_coll, "wall_force": total,
            "flux": b["flux"], "dMdt": b["dMdt"], "balance": b["balance"], "ratio": total / b["balance"],
            "wall_force_sensor": sensor, "wall_load": load, "ratio_load": load / b["balance"],
            "depth": float(ts["inflow_depth"][w].mean()), "depth_ritter": float(h_r.mean()),
            "velocity": float(ts["inflow_velocity"][w].mean()), "velocity_ritter": float(u_r.mean()),
            "runup": float(ts["runup"][w].mean()), "t_arrival": t_arrive,
            "energy_loss": (energy_loss_fraction(ts, t_arrive)
                            if np.isfinite(t_arrive) and "potential_energy" in ts else float("nan")),
            "profile_y": np.array([y for y, _ in bands]),
            "profile_p": np.array([float(ts[c][w].mean()) for _, c in bands])}
