"""Energy budget (timeseries energy_* columns): the work of moving walls and what each end-of-step
stage (collision model, damping zone, shifting) takes from the fluid, checked against the fluid's
own energy and against the wall load the force sensor reads, so that a scheme's loss
(energy_scheme_loss) is what its pair terms and integrator dissipate and nothing else.

Coarse, short runs: a tank swayed well below its first natural period (6 s against 1.19 s), in
which the water follows the tank and a conservative scheme turns all the tank's work into the
water's energy; a piston flume with its damping zone."""
import numpy as np
import pytest

import pcbench
from conftest import require_ok, run_case

SWAY = {"dp": 0.01, "t_end": 3.0, "amplitude": 0.02, "period": 6.0, "ramp_periods": 0.5,
        "output_dt": 0.01, "probes": ""}
WORK_TOL = 0.02  # share of the largest energy gain; measured 0.0104 (SPH-Adami, dp 0.01)


@pytest.fixture(scope="module")
def swayed_sph(tmp_path_factory):
    return require_ok(run_case("sloshing", tmp_path_factory.mktemp("sway"), "sph", threads=2, **SWAY))


def _energy_gain(ts):
    e = ts["kinetic_energy"] + ts["potential_energy"]
    return (e - e.iloc[0]).to_numpy()


@pytest.mark.acceptance
def test_sph_wall_work_equals_the_energy_gain_of_slowly_swayed_water_within_2_percent(swayed_sph):
    ts = swayed_sph.timeseries
    gain, work = _energy_gain(ts), ts["energy_wall_work"].to_numpy()
    scale = np.abs(gain).max()
    dev = np.abs(work - gain - ts["energy_collision"].to_numpy()).max() / scale
    print(f"\nswayed tank, SPH-Adami dp 0.01: wall work {work[-1]:.5f} J/m, energy gain {gain[-1]:.5f} J/m, "
          f"largest |work + collision - gain| = {dev:.4f} of the largest gain (gate {WORK_TOL})")
    assert work[-1] > 0.5 * scale  # the tank did the work: the water's energy came from it
    assert dev <= WORK_TOL


def test_sph_wall_work_is_the_wall_load_times_the_tank_velocity_integrated(swayed_sph):
    """The core books the work step by step from the pair forces; the force sensor's columns
    (the fluid's pair force on each wall group, at the output rows) times the tank's prescribed
    velocity, integrated by the trapezoid rule over the rows, must give the same work."""
    ts = swayed_sph.timeseries
    case, _, v = pcbench.runner.resolve("sloshing", "sph", **SWAY)
    motion = case.motion(v)
    t = ts["t"].to_numpy()
    vx = np.array([motion.at(float(s)).vx for s in t])
    groups = [c[len("wall_pair_force_x_"):] for c in ts if c.startswith("wall_pair_force_x_")]
    fx = sum(ts[f"wall_pair_force_x_{g}"].to_numpy() for g in groups)  # on the walls, from the fluid
    work = np.concatenate([[0.0], np.cumsum(0.5 * np.diff(t) * (-(fx * vx)[1:] - (fx * vx)[:-1]))])
    booked = ts["energy_wall_work"].to_numpy()
    dev = np.abs(booked - work).max() / np.abs(booked).max()
    print(f"\nwall work booked {booked[-1]:.5f} J/m, from the sensor {work[-1]:.5f} J/m, largest difference "
          f"{dev:.4f} of the largest (gate 0.01; measured 0.0028 at output_dt 0.01)")
    assert dev <= 0.01


def test_damping_zone_never_adds_energy_and_collision_model_takes_energy_in_net(tmp_path):
    """v *= exp(-sigma dt) can only lower the fluid's energy: its booked change never rises. The
    inelastic collision model (restitution b < 1) removes energy in net; its position correction
    may lift a particle, so its booked change is not monotone step by step. A flume whose piston
    feeds a wave into its damping zone."""
    r = require_ok(run_case("wavemaker", tmp_path, "mps", dp=0.05, t_end=4.0, output_dt=0.05,
                            flume_length=3.0, end="damping", threads=2))
    ts = r.timeseries
    damping, coll = ts["energy_damping"].to_numpy(), ts["energy_collision"].to_numpy()
    print(f"\nflume MPS dp 0.05, 4 s: piston work {ts['energy_wall_work'].iloc[-1]:.3f} J/m, damping "
          f"{damping[-1]:.3f}, collisions {coll[-1]:.3f}, scheme loss {ts['energy_scheme_loss'].iloc[-1]:.3f}")
    assert damping[-1] < 0 and np.all(np.diff(damping) <= 1e-12)
    assert coll[-1] < 0
    assert ts["energy_wall_work"].iloc[-1] > 0  # the piston feeds the wave


def test_budget_summary_shares_against_a_hand_made_timeseries():
    """energy_budget_summary on a synthetic timeseries: 10 J/m of wall work and 2 J/m of potential
    energy released make the supply; the loss share is the scheme loss over it."""
    import pandas as pd

    from pcbench.analysis.energy import energy_budget_summary
    ts = pd.DataFrame({"t": [0.0, 1.0], "kinetic_energy": [0.0, 6.0], "potential_energy": [5.0, 3.0],
                       "energy_wall_work": [0.0, 10.0], "energy_collision": [0.0, -1.0],
                       "energy_damping": [0.0, -2.0], "energy_scheme_loss": [0.0, 3.0]})
    b = energy_budget_summary(ts)
    assert b["supplied"] == pytest.approx(12.0) and b["released"] == pytest.approx(2.0)
    assert b["scheme_loss_share"] == pytest.approx(0.25)
    assert b["shifting"] == 0.0 and b["damping"] == -2.0
    assert energy_budget_summary(ts.drop(columns="energy_scheme_loss")) is None
