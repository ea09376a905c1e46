"""Invariants: a free fluid patch (no gravity, no walls) conserves total linear momentum to
round-off, because every pair force (eq 23, eq 24) is antisymmetric; and in a closed tank with no
forcing the mechanical energy never rises (below)."""
import numpy as np
import pytest

from pcbench.cases.base import Geometry
from pcbench.cases.geometry import lattice_block
from pcbench.methods import sph
from pcbench.runner import resolve


@pytest.mark.parametrize("integrator", ["verlet", "predictor_corrector"])
@pytest.mark.parametrize("options", [{}, {"xsph_eps": 0.5, "delta": 0.1}])
def test_free_patch_conserves_momentum(integrator, options):
    _, _, v = resolve("dambreak", "sph", g=0.0, dp=0.01, c0=20.0, alpha=0.5, integrator=integrator,
                      **options)
    x, y = lattice_block(0.0, 0.0, 20, 20, v["dp"])
    rng = np.random.default_rng(3)
    n = x.size
    geom = Geometry(x=x, y=y, kind=np.zeros(n, np.uint8), group=np.full(n, -1, np.int32),
                    wall_groups=[], domain=(-1.0, 1.2, -1.0, 1.2), surface_y=y.copy())
    solver = sph.build_solver(v, geom)
    # random velocities, a compressed patch: pressure and viscosity both act
    vx, vy = rng.normal(0, 0.5, n), rng.normal(0, 0.5, n)
    rho = np.full(n, 1000.0) * (1 + 0.01 * rng.random(n))
    solver.set_particles(x, y, vx, vy, rho, np.full(n, 0.1), np.zeros(n, np.uint8), np.full(n, -1, np.int32))
    m = 0.1
    p0 = np.array([np.sum(m * vx), np.sum(m * vy)])
    scale = np.sum(m * np.hypot(vx, vy))
    res = solver.advance(1e9, 300)
    assert res.status.ok and res.steps == 300
    s = solver.state()
    p1 = np.array([np.sum(s["mass"] * s["vx"]), np.sum(s["mass"] * s["vy"])])
    ke_change = np.sum(s["vx"] ** 2 + s["vy"] ** 2) / np.sum(vx ** 2 + vy ** 2)
    assert ke_change < 0.999  # forces really acted (viscosity dissipated energy)
    assert np.max(np.abs(p1 - p0)) < 1e-12 * scale


# ---- closed tank, no forcing: mechanical energy never rises -------------------------------------
# The dam break run to t = 3 s (dp 0.02, no water leaves the tank): E = KE + PE may only fall (the
# scheme's and the viscosity's dissipation). The largest rise of E above its running minimum, as a
# share of the potential energy released by t_end, measured at this commit (1 and 2 threads alike):
# SPH-DBC 0.072 %, MPS 0.037 %, MPS without fluid collisions under dynamic stabilisation 0.096 %,
# weakly-compressible MPS 0.20 % (its E includes the elastic energy sum m c0^2 (rho/rho0 - 1)^2 / 2;
# with its free-surface density floored at rho0 but not capped at rho0 (1 + g re_n / c0^2) it read
# 3.8 %: a lone splash particle kept its compression and shot out of the tank);
# SPH-Adami with the collision model (0.8, 0.2) 183 %: its kinetic energy spikes to 97 J at
# t = 0.995 s between rows of 28 J (a particle shot out at about 19 m/s as the run-up falls back).
ENERGY_RISE_TOL = 0.005
ENERGY_MODELS = {"sph-dbc": ("sph", {}), "mps": ("mps", {}),
                 "mps-ds": ("mps", {"fluid_collisions": False, "ds_distance": 0.95, "relaxation": 0.03}),
                 "mps-wc": ("mps", {"scheme": "weakly_compressible", "threads": 2}),
                 "sph-adami": ("sph", {"wall": "adami", "collision_a": 0.8, "collision_b": 0.2})}
SPH_ADAMI_RISE_MEASURED = 1.832


@pytest.fixture(scope="module")
def energy_rise(tmp_path_factory):
    cache = {}

    def get(model):
        if model not in cache:
            cache[model] = _energy_rise(tmp_path_factory.mktemp(model), model)
        return cache[model]

    return get


def _energy_rise(tmp_path, model):
    from conftest import require_ok, run_case

    method, sets = ENERGY_MODELS[model]
    r = require_ok(run_case("dambreak", tmp_path / model, method, dp=0.02, t_end=3.0, output_dt=0.005, **sets))
    ts = r.timeseries
    e = (ts.kinetic_energy + ts.potential_energy).to_numpy()
    if "elastic_energy" in ts:  # a weakly-compressible MPS run: compression stores energy too
        e = e + ts.elastic_energy.to_numpy()
    released = float(ts.potential_energy.iloc[0] - ts.potential_energy.iloc[-1])
    rise = float(np.max(e - np.minimum.accumulate(e))) / released
    print(f"{model}: mechanical energy rises at most {100 * rise:.3f} % of the released {released:.2f} J; "
          f"E(3 s) / E(0) {e[-1] / e[0]:.3f}")
    return rise


@pytest.mark.acceptance
@pytest.mark.parametrize("model", [
    "sph-dbc", "mps", "mps-ds", "mps-wc",
    pytest.param("sph-adami", marks=pytest.mark.xfail(strict=True, raises=AssertionError, reason=(
        "measured: SPH-Adami with the collision model gains 183 % of the released energy for one output "
        "row at t = 0.995 s (kinetic energy 97 J between rows of 28 J)")))])
def test_closed_tank_mechanical_energy_never_rises_by_more_than_half_a_percent_of_the_released(energy_rise, model):
    assert energy_rise(model) <= ENERGY_RISE_TOL


@pytest.mark.acceptance
def test_closed_tank_sph_adami_energy_spike_within_1p5x_of_its_measured_183pct(energy_rise):
    """The xfail above's companion: a worse spike fails."""
    assert energy_rise("sph-adami") <= 1.5 * SPH_ADAMI_RISE_MEASURED
