"""The control-volume tools of pcbench.analysis.momentum on inputs with known answers."""
import numpy as np
import pandas as pd
import pytest

from pcbench.analysis import momentum as mo

G, RHO = 9.81, 1000.0


def test_ritter_depth_and_velocity_at_the_dam_and_the_front():
    H = 0.6
    c0 = np.sqrt(G * H)
    h, u = mo.ritter(1.2, 0.5, 1.2, H)           # at the dam: h = 4H/9, u = 2 c0 / 3
    assert h == pytest.approx(4 * H / 9, rel=1e-12) and u == pytest.approx(2 * c0 / 3, rel=1e-12)
    h, u = mo.ritter(1.2 + 2 * c0 * 0.5 - 1e-9, 0.5, 1.2, H)  # at the front: h -> 0, u -> 2 c0
    assert h == pytest.approx(0.0, abs=1e-9) and u == pytest.approx(2 * c0, rel=1e-6)
    h, u = mo.ritter([0.0, 10.0], 0.2, 1.2, H)   # reservoir the backward wave has not reached; dry bed
    np.testing.assert_array_equal(h, [H, 0.0])
    np.testing.assert_array_equal(u, [0.0, 0.0])


def _layer(depth, u, dp):
    """A lattice of fluid particles in a layer of `depth`, velocity u, hydrostatic pressure."""
    xs = np.arange(0.5 * dp, 2.0, dp)
    ys = np.arange(0.5 * dp, depth, dp)
    x, y = (a.ravel() for a in np.meshgrid(xs, ys))
    n = x.size
    return {"x": x, "y": y, "vx": np.full(n, u), "vy": np.zeros(n), "rho": np.full(n, RHO),
            "mass": np.full(n, RHO * dp * dp), "p": RHO * G * (depth - y), "kind": np.zeros(n, np.uint8)}


def test_section_flux_depth_and_velocity_of_a_uniform_layer_within_1pct():
    depth, u, dp = 0.1, 2.5, 0.0025
    sec = mo.section(_layer(depth, u, dp), 1.0, 2 * dp)
    exact = RHO * G * depth ** 2 / 2 + RHO * depth * u ** 2   # int (p + rho u^2) dy
    assert sec["flux"] == pytest.approx(exact, rel=0.01)
    assert sec["depth"] == pytest.approx(depth, rel=0.01)
    assert sec["velocity"] == pytest.approx(u, rel=1e-12)


def test_window_balance_of_a_steadily_filling_volume():
    t = np.linspace(0.0, 1.0, 501)
    flux = np.full_like(t, 800.0)
    momentum = 50.0 - 120.0 * t                    # dM/dt = -120 N/m
    force = np.full_like(t, 920.0)                 # = flux - dM/dt
    b = mo.window_balance(t, force, flux, momentum, 0.2, 0.8)
    assert b["dMdt"] == pytest.approx(-120.0, rel=1e-9)
    assert b["balance"] == pytest.approx(920.0, rel=1e-9) and b["ratio"] == pytest.approx(1.0, rel=1e-9)
    with pytest.raises(ValueError, match="fewer than 2 rows"):
        mo.window_balance(t, force, flux, momentum, 2.0, 3.0)


def test_wall_force_of_hydrostatic_face_pressures_is_rho_g_h2_over_2_within_1pct():
    dp, h = 0.005, 0.5
    y = np.arange(0.5 * dp, 1.0, dp)
    p = np.clip(RHO * G * (h - y), 0.0, None)
    assert mo.wall_force(p, np.arange(y.size), dp) == pytest.approx(RHO * G * h * h / 2, rel=0.01)


def test_energy_loss_is_zero_when_energy_is_conserved_and_the_lost_share_otherwise():
    t = np.linspace(0, 1, 11)
    pe = 1000.0 - 400.0 * t
    ts = pd.DataFrame({"t": t, "potential_energy": pe, "kinetic_energy": 400.0 * t})
    assert mo.energy_loss_fraction(ts, 0.5) == pytest.approx(0.0, abs=1e-12)
    ts["kinetic_energy"] = 300.0 * t                 # a quarter of the release lost
    assert mo.energy_loss_fraction(ts, 0.5) == pytest.approx(0.25, rel=1e-12)
