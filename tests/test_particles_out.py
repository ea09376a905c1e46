"""Particles-out policy: a fluid particle that leaves the domain (or the density bounds) stops the
run by default; with parts_out_max > 0 it is removed, counted per row and in the manifest, kept in the snapshots with
kind 3 where it left, and the run stops only when the removed share passes the budget.

The case: a dam break whose column is as high as the tank (0.2 m x 0.6 m in a tank 0.3 m long and
0.6 m high): the run-up on the right wall overtops the left wall near t = 0.9 s and a few particles
fly out of the domain, which ends (h_factor 1.5, 3 wall layers) 6.5 dp beyond the tank's sides.
"""
import json
import shutil

import numpy as np
import pytest

import pcbench
from pcbench import _core, runner
from pcbench.stress import parse_instability

OVERTOP = {"dp": 0.01, "column_width": 0.2, "column_height": 0.6, "tank_length": 0.3,
           "tank_height": 0.6, "t_end": 1.1, "output_dt": 0.01, "snapshot_dt": 0.1, "vtk": False,
           "threads": 1}


def _outside(x, y, domain):
    xmin, xmax, ymin, ymax = domain
    return (x < xmin) | (x > xmax) | (y < ymin) | (y > ymax)


@pytest.fixture(scope="module")
def default_stop(tmp_path_factory):
    return pcbench.run("dambreak", out=tmp_path_factory.mktemp("po") / "stop", **OVERTOP)


@pytest.fixture(scope="module")
def removed(tmp_path_factory):
    return pcbench.run("dambreak", out=tmp_path_factory.mktemp("po") / "remove", parts_out_max=0.2,
                       checkpoint_dt=0.25, **OVERTOP)


def test_default_policy_stops_at_the_first_particle_leaving_the_domain(default_stop):
    m = default_stop.manifest
    print(f"\ndefault policy: {m['message']}")
    assert m["status"] == "unstable" and "a particle left the domain" in m["message"]
    assert m["particles_out"] == 0
    assert parse_instability(m["message"])["detector"] == "domain"


def test_removed_particles_are_counted_and_the_rest_run_on_unchanged(default_stop, removed):
    m, ts = removed.manifest, removed.timeseries
    n_fluid = m["particles"]["fluid"]
    print(f"\nparts_out_max 0.2: {m['status']}, {m['particles_out']} of {n_fluid} fluid particles removed "
          f"({100 * m['particles_out_fraction']:.2f} %), first at t = "
          f"{ts['t'][ts['particles_out'] > 0].iloc[0]:.2f} s")
    assert m["status"] == "completed" and m["particles_out"] > 0
    assert m["particles_out_fraction"] == pytest.approx(m["particles_out"] / n_fluid)
    out = ts["particles_out"].to_numpy()
    assert out[0] == 0 and np.all(np.diff(out) >= 0) and out[-1] == m["particles_out"]
    # up to the first removal the run is the default one: the first row that counts a removed
    # particle is the first output time after the default run stopped
    t_stop = parse_instability(default_stop.manifest["message"])["t"]
    t_first = ts["t"][ts["particles_out"] > 0].iloc[0]
    assert t_stop <= t_first < t_stop + OVERTOP["output_dt"] + 1e-9
    before = ts["t"] < t_stop
    np.testing.assert_array_equal(ts["kinetic_energy"][before].to_numpy(),
                                  default_stop.timeseries["kinetic_energy"][before].to_numpy())


def test_snapshots_keep_removed_particles_with_kind_3_where_they_left(removed):
    m = removed.manifest
    last = list(removed.snapshots())[-1]
    kind = last["kind"]
    n_out = int(np.sum(kind == _core.KIND_OUT))
    assert n_out == m["particles_out"]
    assert kind.size == m["particles"]["total"]  # every particle of the case, in id order
    for key in ("x", "y", "vx", "vy", "rho", "p"):
        assert np.all(np.isfinite(last[key])), key
    case, _, values = runner.resolve("dambreak", **OVERTOP)
    geom = case.build(values)
    gone = kind == _core.KIND_OUT
    assert np.all(_outside(last["x"][gone], last["y"][gone], geom.domain))
    assert not np.any(_outside(last["x"][~gone], last["y"][~gone], geom.domain))
    # the fluid left in the tank is the rest of the fluid
    assert int(np.sum(kind == 0)) == m["particles"]["fluid"] - n_out


def test_removals_over_the_budget_stop_the_run_with_count_and_share(tmp_path, removed):
    n_fluid = removed.manifest["particles"]["fluid"]
    budget = 0.5 / n_fluid  # less than one particle: the first removal passes it
    r = pcbench.run("dambreak", out=tmp_path / "budget", parts_out_max=budget, **OVERTOP)
    m = r.manifest
    print(f"\nbudget {budget:.2g}: {m['message']}")
    assert m["status"] == "unstable" and "above parts_out_max" in m["message"]
    assert m["particles_out"] >= 1 and f"of {n_fluid})" in m["message"]
    assert parse_instability(m["message"])["detector"] == "parts_out"


def test_resume_after_removals_is_bit_for_bit_the_uninterrupted_run(tmp_path, removed):
    out = tmp_path / "again"
    shutil.copytree(removed.out, out)
    manifest = json.loads((out / "manifest.json").read_text())
    ckpt_t = manifest["last_checkpoint"]["t"]
    assert ckpt_t > removed.timeseries["t"][removed.timeseries["particles_out"] > 0].iloc[0], \
        "the last checkpoint must hold removed particles"
    manifest["status"] = "running"  # as a killed run leaves it
    (out / "manifest.json").write_text(json.dumps(manifest))
    again = pcbench.resume(out)
    assert again.ok and again.manifest["particles_out"] == removed.manifest["particles_out"]
    assert again.manifest["steps"] == removed.manifest["steps"]
    a, b = list(removed.snapshots())[-1], list(again.snapshots())[-1]
    for key in ("x", "y", "vx", "vy", "rho", "p", "kind"):
        assert np.array_equal(a[key], b[key]), key


# a bound of 1 % on the density error: the run-up's impact on the right wall (t = 0.13 s)
# compresses some fluid beyond it, so the policy now removes particles that never left the domain
DENSE_BOUND = 0.01


def test_particles_beyond_the_density_bound_are_removed_and_counted_apart(tmp_path):
    stop = pcbench.run("dambreak", out=tmp_path / "stop", max_density_deviation=DENSE_BOUND, **OVERTOP)
    assert stop.manifest["status"] == "unstable"
    assert parse_instability(stop.manifest["message"])["detector"] == "density"
    r = pcbench.run("dambreak", out=tmp_path / "remove", max_density_deviation=DENSE_BOUND,
                    parts_out_max=0.2, **OVERTOP)
    m = r.manifest
    print(f"\ndensity bound {DENSE_BOUND}: default {stop.manifest['message']}\npolicy: {m['status']}, "
          f"{m['particles_out']} removed, {m['particles_out_by_density']} of them by density")
    assert m["status"] == "completed" and m["particles_out_by_density"] > 0
    # each removed particle left the domain or carried a density beyond the bound when it went
    case, _, values = runner.resolve("dambreak", **OVERTOP)
    domain = case.build(values).domain
    last = list(r.snapshots())[-1]
    out = last["kind"] == _core.KIND_OUT
    beyond = np.abs(last["rho"][out] / values["rho0"] - 1.0) > DENSE_BOUND
    assert int(out.sum()) == m["particles_out"]
    assert np.all(beyond | _outside(last["x"][out], last["y"][out], domain))
    assert int(beyond.sum()) == m["particles_out_by_density"]
    # until the default run stopped, the two runs are the same run
    t_stop = parse_instability(stop.manifest["message"])["t"]
    before = r.timeseries["t"] < t_stop
    np.testing.assert_array_equal(r.timeseries["kinetic_energy"][before].to_numpy(),
                                  stop.timeseries["kinetic_energy"][before].to_numpy())


@pytest.mark.parametrize("value", [-0.1, 0.6])
def test_parts_out_max_outside_its_range_is_refused(value):
    with pytest.raises(pcbench.ParameterError, match="parts_out_max"):
        runner.resolve("dambreak", parts_out_max=value)
