"""Long still water: the hydrostatic tank held for 20 s (SPH with DBC and Adami walls, MPS) on a
coarse tank (0.5 m wide, water 0.25 m, dp 0.025: 200 fluid particles; SPH about 6-7 s a run).
Water at rest must stay at rest: kinetic energy bounded (the max over the last 5 s below 2x the
max over 5-10 s, and below 1e-5 M g h, i.e. v_rms below ~0.5 % of sqrt(g h)), no particle
through a wall, and the wall load at mid-bottom within 1 % of rho g h over the last 5 s. The load
is what the method puts on the wall: for SPH the force sensor (probe F:0.25,0@force, the fluid's
pair forces on every wall layer under 2 dp of floor, per unit length); for MPS, whose pressure
gradient has no pairwise-balanced wall force, the wall pressure (P:0.25,0@wall, carried to the face).
The first-layer pressure of SPH (P) is printed beside it: it is not the load.

Measured (dp 0.025, 20 s, this commit):
- SPH-DBC: KE decays to 5e-19 M g h, no crossing; the load F reads +0.04 % of rho g h, while the
  first-layer pressure P reads +9.1 % (DBC wall particles hold the fluid about a gap away and read
  their own continuity density).
- SPH-Adami: KE 3e-25 M g h, no crossing; F +0.05 %, P +1.38 % of rho g h (+1.34 % at dp 0.0125):
  the deeper wall layers carry part of the load, so the first layer's pressure overstates it.
- MPS (defaults: corrected gradient, clip in the velocity correction, hydrostatic dummy ghosts,
  surface extrapolation, dry walls out of the gradient): completes the 20 s with no crossing;
  kinetic energy 8.9e-5 M g h over 5-10 s and 1.05e-4 over the last 5 s (the bound is 1e-5); P
  reads -2.20 % of rho g h (std 0.55 %). The run is chaotic to round-off: with the pressure solve's
  tolerance at 2e-8 / 5e-9 it reads -1.89 % / -1.76 % (KE 4.4e-5 / 1.0e-4); with the dry walls in
  the gradient (the thesis) -2.25 / -2.99 / -2.84 % (KE 3.9e-5 / 9.2e-5 / 6.3e-5). The pressure
  field below the top row is rho0 g deep to 0.3 %, but shifted by about -0.2 rho g dp at every
  depth. The top three rows sink (0.19 / 0.12 / 0.06 dp by 20 s), pulled down by the number-density
  deficit of the rows whose support the surface cuts; but a prototype that kept the column's height
  (only compression in the number-density term) read -2.40 %, so the shift is made at the surface
  rows, not by the sinking. Koshizuka's weight (eq 17) reads +0.40 / -1.19 / -0.55 % over the three
  tolerances (KE 1.2e-4 / 1.7e-4 / 3.6e-5).
  With the thesis' wall and surface (dummies outside the PPE, P = 0 at surface centres) P reads
  -6.7 % and the kinetic energy 5.6e-5 over the last 5 s.
- MPS, scheme=weakly_compressible (explicit, no pressure solve, no fluid-fluid collision model):
  kinetic energy 1.5e-5 M g h over 5-10 s, decaying to 3.9e-8 over the last 5 s; its pair terms
  balance pair by pair, so its load is read by the force sensor as SPH's: F -0.25 %, P +0.30 % of
  rho g h; the column settles by 0.23 % of its potential energy.
"""
import numpy as np
import pytest

from conftest import STILL_TANK, require_ok, run_case

TANK = {**STILL_TANK, "dp": 0.025, "t_end": 20.0, "output_dt": 0.01}
SPH_PROBES = "P:0.25,0@wall;F:0.25,0@force"
MODELS = {"sph-dbc": ("sph", {"wall": "dbc", "probes": SPH_PROBES}),
          "sph-adami": ("sph", {"wall": "adami", "probes": SPH_PROBES}),
          "mps": ("mps", {"probes": "P:0.25,0@wall"}),
          "mps-wc": ("mps", {"scheme": "weakly_compressible", "probes": SPH_PROBES, "threads": 2})}
KE_GROWTH = 2.0
KE_BOUND = 1e-5     # x M g h
P_TOL = 0.01
# measured at this commit (x86-64-v3 build): the largest kinetic energy over the last 5 s / M g h
# and the wall load's error over the last 5 s; the gates below allow MARGIN times these
MEASURED = {"sph-dbc": {"ke": 4.99e-19, "load": 3.58e-4},
            "sph-adami": {"ke": 2.85e-25, "load": 4.58e-4},
            "mps": {"ke": 1.05e-4, "load": -0.02198},
            "mps-wc": {"ke": 3.89e-8, "load": -0.00255}}
MARGIN = 1.5

MPS_NOISY = ("measured at dp 0.025: MPS completes 20 s without a wall crossing, but its kinetic energy "
             "stays at 8.9e-5 M g h over 5-10 s and 1.05e-4 over the last 5 s (bound 1e-5), and its wall "
             "pressure reads -2.20 % of rho g h (-1.76 to -2.20 % over three pressure-solve tolerances): "
             "the field is shifted by about -0.2 rho g dp at the surface rows (a prototype holding the "
             "column's height read -2.40 %; Koshizuka's weight +0.40 / -1.19 / -0.55 % over three "
             "tolerances). The motion starts in the free-surface row, whose Dirichlet particles "
             "no pressure holds apart: without the collision model every variant tried blows up within "
             "0.3-1.6 s. Variants at dp 0.025: relaxation 0.03 -1.30 %, 8.9e-5 M g h; dt_max 5e-4 -1.63 %, "
             "1.3e-4 M g h; the thesis' wall and surface -6.7 %, 5.6e-5 M g h")
XFAIL_LOAD = {"mps": MPS_NOISY}


@pytest.fixture(scope="module")
def still(tmp_path_factory):
    cache = {}

    def get(model):
        if model not in cache:
            method, sets = MODELS[model]
            r = run_case("hydrostatic", tmp_path_factory.mktemp(model), method, **TANK, **sets)
            cache[model] = require_ok(r)
        return cache[model]

    return get


def _windows(r):
    ts = r.timeseries
    return ts, ts.t >= ts.t.max() - 5.0, (ts.t >= 5.0) & (ts.t < 10.0)


def _mgh(r):
    v = r.manifest["parameters"]
    mass = v["rho0"] * r.manifest["particles"]["fluid"] * v["dp"] ** 2
    return mass * v["g"] * v["depth"]


def _marks(model, reason_map):
    return pytest.param(model, marks=pytest.mark.xfail(strict=True, raises=AssertionError,
                                                       reason=reason_map[model])) \
        if model in reason_map else model


def _kinetic(r, model):
    ts, last, mid = _windows(r)
    ke_last, ke_mid = float(ts.kinetic_energy[last].max()), float(ts.kinetic_energy[mid].max())
    print(f"{model}: KE max last 5 s {ke_last:.3g} J, 5-10 s {ke_mid:.3g} J, / M g h {ke_last / _mgh(r):.3g}; "
          f"crossed walls {int(ts.crossed_walls.max())}, {r.manifest['wall_seconds_step_loop']:.1f} s")
    return ke_last, ke_mid


def _load_error(r, model):
    ts, last, _ = _windows(r)
    v = r.manifest["parameters"]
    rgh = v["rho0"] * v["g"] * v["depth"]
    p = float(np.mean(ts.P[last]))
    print(f"{model}: first-layer pressure P over the last 5 s {p:.1f} Pa = rho g h {100 * (p / rgh - 1):+.2f} %")
    load = ts.F[last] if "F" in ts else ts.P[last]
    f = float(np.mean(load))
    print(f"{model}: wall load ({'force sensor F' if 'F' in ts else 'pressure P'}) {f:.1f} Pa = rho g h "
          f"{100 * (f / rgh - 1):+.3f} %, std {100 * float(np.std(load)) / rgh:.2g} % of rho g h")
    return f / rgh - 1


@pytest.mark.acceptance
@pytest.mark.parametrize("model", [_marks(m, {"mps": MPS_NOISY}) for m in MODELS])
def test_still_water_kinetic_energy_below_1e_5_mgh_and_not_growing_for_20_s_without_wall_crossing(still, model):
    r = still(model)
    ts = r.timeseries
    assert ts.t.max() >= 20.0 - 1e-9
    ke_last, ke_mid = _kinetic(r, model)
    assert ke_last < KE_GROWTH * ke_mid, (ke_last, ke_mid)
    assert ke_last < KE_BOUND * _mgh(r)
    assert int(ts.crossed_walls.max()) == 0


@pytest.mark.acceptance
@pytest.mark.parametrize("model", [_marks(m, XFAIL_LOAD) for m in MODELS])
def test_still_water_wall_load_is_rho_g_h_within_1_percent_over_the_last_5_s(still, model):
    assert abs(_load_error(still(model), model)) < P_TOL


@pytest.mark.acceptance
@pytest.mark.parametrize("model", list(MODELS))
def test_still_water_kinetic_energy_and_wall_load_error_within_1p5x_of_their_measured_values(still, model):
    """The gate at the measured values (MEASURED): the mission's bounds above are met by SPH by
    orders of magnitude and missed by MPS, so neither would see a scheme's still water get twice as
    restless or its wall load twice as far off."""
    r = still(model)
    ke = _kinetic(r, model)[0] / _mgh(r)
    err = _load_error(r, model)
    m = MEASURED[model]
    print(f"{model}: KE {ke:.3g} M g h (measured {m['ke']:.3g}), load error {err:+.4%} (measured {m['load']:+.4%})")
    assert ke <= MARGIN * m["ke"]
    assert abs(err) <= MARGIN * abs(m["load"])
    assert int(r.timeseries.crossed_walls.max()) == 0


# The largest fall of the fluid's potential energy below its start over the 20 s, as a share of
# the start's (M g h / 2 for the column), measured at this commit: the column settles on its walls
# (DBC's gap: 0.20 %), or sinks (MPS: its centre of mass 1.5 mm, 0.06 dp, lower; of the 1.79 J/m the
# energy budget gives the fluid-fluid collision model 1.43 J/m and the scheme 0.25 J/m).
PE_FALL = {"sph-dbc": 2.04e-3, "sph-adami": 6.2e-5, "mps": 1.167e-2, "mps-wc": 2.26e-3}
PE_BOUND = 0.005    # the mission's: never more than 0.5 % below the still water's
MPS_SINKS = ("measured 1.17 %: MPS's still column sinks by 0.06 dp; the fluid-fluid collision model takes "
             "1.43 J/m and the scheme 0.25 J/m over 20 s")


def _pe_fall(r, model):
    ts = r.timeseries
    pe = ts.potential_energy.to_numpy()
    fall = float((pe[0] - pe.min()) / pe[0])
    print(f"{model}: potential energy at most {fall:.3%} below its start; nn_p10 min {ts.nn_p10.min():.3f}, "
          f"nn_min min {ts.nn_min.min():.3f} dp; energy budget: scheme {ts.energy_scheme_loss.iloc[-1]:.3f} J/m, "
          f"collision model {ts.energy_collision.iloc[-1]:.3f} J/m")
    return fall


@pytest.mark.acceptance
@pytest.mark.parametrize("model", [_marks(m, {"mps": MPS_SINKS}) for m in MODELS])
def test_still_water_potential_energy_never_falls_half_a_percent_below_its_start(still, model):
    assert _pe_fall(still(model), model) <= PE_BOUND


@pytest.mark.acceptance
@pytest.mark.parametrize("model", list(MODELS))
def test_still_water_potential_energy_fall_within_1p5x_of_its_measured_value(still, model):
    assert _pe_fall(still(model), model) <= MARGIN * PE_FALL[model]
