r"""Wall load against the horizontal momentum balance of a control volume (CV) around a run-up.

The CV is the fluid between a vertical section x = x_c and the downstream wall (x = L). Its
horizontal momentum balance per unit width (gravity is vertical, floor shear neglected):

.. math::

    F_{wall}(t) = \Phi(t) - \frac{dM}{dt}, \qquad
    \Phi = \int_0^h (p + \rho u^2) \, dy \ \text{at} \ x_c, \qquad
    M = \int_{CV} \rho u \, dA

(Reynolds transport theorem; e.g. Chanson 2004, The Hydraulics of Open Channel Flow, ch. 3).
Averaged over a window [t1, t2]: mean F_wall = mean Phi - (M(t2) - M(t1)) / (t2 - t1).

Particle estimates (per unit width, 2D):

- F_wall: the wall pressure summed over the first-layer particles of the wall, times their
  spacing dp (the wall face is a line of particles dp apart), with each particle's pressure
  carried to the face as the wall sensors do (thesis eq 58; horizontal lever on a vertical wall,
  so gravity adds nothing);
- Phi: ``(1 / delta) sum V_i (p_i + rho_i u_i^2)`` over the fluid particles with
  ``abs(x_i - x_c) < delta / 2``, ``V_i = m_i / rho_i``: the slab average of the flux density
  times the depth;
- the inflow depth ``sum V_i / delta`` and velocity ``sum m_i u_i / sum m_i`` over the same
  slab, against Ritter's dam-break solution (Ritter 1892; e.g. Chanson 2004, eq 17.8-17.9).
"""
from __future__ import annotations

import numpy as np

FLUID, WALL = 0, 1


def face_particles(x: np.ndarray, y: np.ndarray, kind: np.ndarray, x_face: float, dp: float,
                   y_top: float) -> np.ndarray:
    """Indices of the first-layer wall particles of a vertical wall.

    Parameters
    ----------
    x, y : numpy.ndarray
        Particle positions, m.
    kind : numpy.ndarray
        Particle kinds (1 = first wall layer).
    x_face : float
        x of the wall face, m; the first layer's centres lie dp/2 beyond it.
    dp : float
        Particle spacing, m.
    y_top : float
        Height up to which particles count (from the floor face y = 0), m.

    Returns
    -------
    numpy.ndarray
        Indices of the wall particles with ``0 < y < y_top``.
    """
    return np.flatnonzero((kind == WALL) & (np.abs(x - (x_face + 0.5 * dp)) < 0.25 * dp)
                          & (y > 0.0) & (y < y_top))


def wall_force(p: np.ndarray, members: np.ndarray, dp: float) -> float:
    """Horizontal force per unit width on a vertical wall: the sum of its face pressures times dp.

    Parameters
    ----------
    p : numpy.ndarray
        Particle pressures, Pa.
    members : numpy.ndarray
        Indices of the wall's first-layer particles (:func:`face_particles`).
    dp : float
        Particle spacing along the wall, m.

    Returns
    -------
    float
        Force, N/m.

    Examples
    --------
    >>> import numpy as np
    >>> wall_force(np.array([1000.0, 2000.0, 3000.0]), np.array([0, 2]), 0.01)
    40.0
    """
    return float(np.sum(p[members]) * dp)


def pressure_profile(p: np.ndarray, y: np.ndarray, members: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """The pressure profile along a wall.

    Parameters
    ----------
    p : numpy.ndarray
        Particle pressures, Pa.
    y : numpy.ndarray
        Particle heights, m.
    members : numpy.ndarray
        Indices of the wall particles.

    Returns
    -------
    height : numpy.ndarray
        Heights of the members, m, increasing.
    pressure : numpy.ndarray
        Their pressures, Pa, in the same order.
    """
    order = np.argsort(y[members])
    return y[members][order], p[members][order]


def section(state: dict, x_c: float, delta: float) -> dict:
    """Slab estimates of the flow through the section x = x_c.

    Parameters
    ----------
    state : dict
        Solver state: per-particle ``kind``, ``x`` (m), ``rho`` (kg/m^3), ``mass`` (kg/m),
        ``vx`` (m/s), ``p`` (Pa).
    x_c : float
        x of the section, m.
    delta : float
        Width of the slab centred on the section, m.

    Returns
    -------
    dict
        ``flux``: momentum flux Phi, N/m; ``depth``: m; ``velocity``: mass-weighted mean
        horizontal velocity, m/s (0 for an empty slab).
    """
    fl = (state["kind"] == FLUID) & (np.abs(state["x"] - x_c) < 0.5 * delta)
    rho, m, u, p = state["rho"][fl], state["mass"][fl], state["vx"][fl], state["p"][fl]
    vol = m / rho
    return {"flux": float(np.sum(vol * (p + rho * u * u)) / delta),
            "depth": float(np.sum(vol) / delta),
            "velocity": float(np.sum(m * u) / np.sum(m)) if m.size else 0.0}


def cv_momentum(state: dict, x_c: float) -> float:
    """Horizontal momentum of the fluid downstream of a section.

    Parameters
    ----------
    state : dict
        Solver state: per-particle ``kind``, ``x`` (m), ``mass`` (kg/m), ``vx`` (m/s).
    x_c : float
        x of the section, m.

    Returns
    -------
    float
        M, kg m/s per metre of width.
    """
    fl = (state["kind"] == FLUID) & (state["x"] > x_c)
    return float(np.sum(state["mass"][fl] * state["vx"][fl]))


def runup_height(state: dict, x_face: float, dp: float, width: float | None = None) -> float:
    """Run-up height on a wall: the highest fluid particle near its face.

    Parameters
    ----------
    state : dict
        Solver state: per-particle ``kind``, ``x``, ``y`` (m).
    x_face : float
        x of the wall face, m.
    dp : float
        Particle spacing, m.
    width : float, optional
        How far from the face particles count, m; default 2 dp.

    Returns
    -------
    float
        The height of the highest fluid particle with ``x > x_face - width``, plus dp/2 (its
        extent), m; 0 when none is there.
    """
    width = 2.0 * dp if width is None else width
    fl = (state["kind"] == FLUID) & (state["x"] > x_face - width)
    return float(state["y"][fl].max() + 0.5 * dp) if fl.any() else 0.0


def ritter(x: float | np.ndarray, t: float | np.ndarray, x_dam: float, H: float, g: float = 9.81):
    r"""Ritter's ideal dam break on a dry bed (Ritter 1892; e.g. Chanson 2004, eq 17.8-17.9).

    A reservoir of depth H behind ``x_dam`` is released at t = 0. With
    :math:`\xi = (x - x_{dam}) / t` and :math:`c_0 = \sqrt{g H}`, for
    :math:`-c_0 < \xi < 2 c_0`

    .. math::

        h = \frac{(2 c_0 - \xi)^2}{9 g}, \qquad u = \frac{2 (\xi + c_0)}{3};

    h = H, u = 0 behind the wave, and h = u = 0 ahead of the front.

    Parameters
    ----------
    x : float or numpy.ndarray
        Position, m.
    t : float or numpy.ndarray
        Time after the release, s (broadcast against `x`).
    x_dam : float
        Position of the dam, m.
    H : float
        Reservoir depth, m.
    g : float, optional
        Gravitational acceleration, m/s^2.

    Returns
    -------
    h : numpy.ndarray
        Depth, m.
    u : numpy.ndarray
        Depth-averaged velocity, m/s.

    Examples
    --------
    >>> h, u = ritter(0.0, 1.0, 0.0, 0.6)        # at the dam: h = 4 H / 9, u = 2 c0 / 3
    >>> round(float(h), 4), round(float(u), 4)
    (0.2667, 1.6174)
    """
    c0 = np.sqrt(g * H)
    xi = (np.asarray(x, float) - x_dam) / np.maximum(np.asarray(t, float), 1e-300)
    inside = (xi > -c0) & (xi < 2.0 * c0)
    h = np.where(inside, (2.0 * c0 - xi) ** 2 / (9.0 * g), np.where(xi <= -c0, H, 0.0))
    u = np.where(inside, 2.0 * (xi + c0) / 3.0, 0.0)
    return h, u


def window_balance(t: np.ndarray, force: np.ndarray, flux: np.ndarray, momentum: np.ndarray,
                   t1: float, t2: float) -> dict:
    """Time means over a window of the wall force and of the control volume's momentum balance.

    Parameters
    ----------
    t : numpy.ndarray
        Row times, s.
    force : numpy.ndarray
        Wall force per row, N/m.
    flux : numpy.ndarray
        Momentum flux Phi through the section per row, N/m.
    momentum : numpy.ndarray
        Momentum M of the control volume per row, kg m/s per m.
    t1, t2 : float
        The window, s.

    Returns
    -------
    dict
        ``wall_force`` (mean force) and ``flux`` (mean Phi), N/m; ``dMdt``:
        ``(M(t2) - M(t1)) / (t2 - t1)`` over the rows in the window, N/m; ``balance``:
        ``flux - dMdt``; ``ratio``: ``wall_force / balance`` (1 when the load balances the
        momentum).

    Raises
    ------
    ValueError
        With fewer than 2 rows in the window.
    """
    w = (t >= t1) & (t <= t2)
    if w.sum() < 2:
        raise ValueError(f"fewer than 2 rows in the window [{t1}, {t2}]")
    tw, mw = t[w], momentum[w]
    dmdt = (mw[-1] - mw[0]) / (tw[-1] - tw[0])
    f_wall, phi = float(np.mean(force[w])), float(np.mean(flux[w]))
    return {"wall_force": f_wall, "flux": phi, "dMdt": float(dmdt), "balance": phi - float(dmdt),
            "ratio": f_wall / (phi - float(dmdt))}


def energy_loss_fraction(ts, t: float) -> float:
    """Share of the potential energy released up to a time that the fluid no longer holds.

    ``(PE0 - PE - KE) / (PE0 - PE)`` at the row nearest to `t`: 0 for a scheme that conserves
    energy; the physical loss before a dam-break front meets a wall is small (viscous, at these
    scales a few per cent).

    Parameters
    ----------
    ts : pandas.DataFrame
        A run's timeseries (``t``, ``kinetic_energy``, ``potential_energy``).
    t : float
        Time, s.

    Returns
    -------
    float
        The share (dimensionless); NaN when no potential energy was released.
    """
    i = int(np.argmin(np.abs(ts["t"].to_numpy() - t)))
    pe0 = float(ts["potential_energy"].iloc[0])
    released = pe0 - float(ts["potential_energy"].iloc[i])
    return (released - float(ts["kinetic_energy"].iloc[i])) / released if released > 0 else float("nan")


def runup_summary(ts, v: dict, t1: float, t2: float) -> dict:
    """The run-up's momentum balance over a window, from a Buchner run's timeseries.

    Parameters
    ----------
    ts : pandas.DataFrame
        The timeseries of a ``buchner`` run, with the columns the case writes: ``wall_force``,
        ``cv_flux``, ``cv_momentum``, ``inflow_depth``, ``inflow_velocity``, ``runup``,
        ``front_x``, and where present ``collision_impulse_x_downstream``,
        ``wall_pair_force_x_downstream``, ``potential_energy``, ``kinetic_energy`` and the
        profile columns ``p_wall_y<centre>``.
    v : dict
        The run's parameters (``control_section``, ``column_width``, ``column_height``,
        ``tank_length``, ``dp``, ``g``).
    t1, t2 : float
        The window, s.

    Returns
    -------
    dict
        Forces in N/m, as window means:

        - ``wall_force_pressure``: the wall's pressure integral; ``wall_force_collision``: the
          collision model's share, the rate of its impulse into the downstream wall; their sum
          ``wall_force``;
        - ``flux``, ``dMdt`` and ``balance`` of the control volume (:func:`window_balance`);
          ``ratio = wall_force / balance``;
        - ``wall_force_sensor``: the window mean of the SPH force sensor's column
          ``wall_pair_force_x_downstream`` (the fluid's pair forces on every layer of that
          wall), NaN without it (MPS);
        - ``wall_load`` and ``ratio_load = wall_load / balance``: the method's load, the force
          sensor's where there is one (SPH), the pressure integral's otherwise (MPS), plus the
          collision share;
        - ``depth`` and ``depth_ritter`` (m), ``velocity`` and ``velocity_ritter`` (m/s): the
          inflow at the control section against Ritter's (:func:`ritter`);
        - ``runup``: mean run-up height, m; ``t_arrival``: when the front meets the wall, s
          (NaN if it does not);
        - ``energy_loss``: :func:`energy_loss_fraction` at ``t_arrival`` (NaN without it);
        - ``profile_y`` and ``profile_p``: the wall pressure profile, band heights (m) and
          time-mean pressures (Pa), as arrays.

    Raises
    ------
    ValueError
        With fewer than 2 rows in the window.
    """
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
