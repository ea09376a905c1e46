"""Moving Particle Semi-implicit method (thesis 2.2.2, 2.5.2, 2.7.2; Koshizuka & Oka 1996;
Tanaka & Masunaga 2010; Lee et al. 2011): parameters and construction of the compiled solver.

Timeseries columns added by the solver (Solver.step_diagnostics): ppe_iterations and ppe_residual
(true relative residual |b - A P| / |b|) of the last step before the row; ppe_iterations_max and
ppe_residual_max over the steps since the previous row; ppe_iterations_total since the start;
ppe_unknowns, surface_particles (fluid), number_density_error_max (max |n/n0 - 1| of fluid off
the surface) of the last step; collisions_interval (pairs corrected by eq 35 since the previous
row; `collisions` counts them since the start, as for SPH).
A pressure solve that ends above ppe_tol stops the run as unstable (reason "ppe")."""
from __future__ import annotations

import numpy as np

from .. import _core
from ..params import Param, ParameterError, ParamSet, fill_core_params
from .walls import COLLISION_WALL, attach_case

# Presets (what `scheme=NAME` sets where the run does not): standard = the parameters as they stand
# (the thesis' semi-implicit MPS with this tree's defaults); weakly_compressible = the explicit
# weakly-compressible MPS (pressure=eos) without the fluid-fluid collision model, the wall contact
# guard at 0.8 dp (at the default 0.97 dp the guard took 9 % of a Buchner run-up's released energy
# at dp 0.02, at 0.8 dp 0.5 %), and a number-density radius of 3.1 dp (at 2.1 dp, about 12
# neighbours, the run-up lost 8.3 % before impact, at 3.1 dp 2.6 %) with the wall layers that cover it;
# the viscous Laplacian on the same radius, so that it is taken from the near list and only one list
# is built (264 ns per particle-step on the dam break, one thread; 534 with two lists to 4.1 dp).
SCHEMES = {
    "standard": {},
    "weakly_compressible": {"pressure": "eos", "fluid_collisions": False, "collision_a": 0.8,
                            "re_n_factor": 3.1, "re_lap_factor": 3.1},
}


def _scheme_help() -> str:
    return "; ".join(f"{name} = " + ", ".join(f"{k} {v}" for k, v in sets.items())
                     for name, sets in SCHEMES.items() if sets)


PARAMS = ParamSet([
    Param("scheme", "standard", "-", "preset: standard = the parameters as they stand (the thesis' "
          "semi-implicit MPS); " + _scheme_help() + ", and wall_layers to cover re_n, wherever the run "
          "does not set them itself", kind=str, choices=tuple(SCHEMES)),
    Param("nu", 1e-6, "m^2/s", "kinematic viscosity (eq 27; water 1e-6)", low=0.0, high=10.0, cpp=True),
    Param("weight", "sextic", "-", "MPS weight function (eq 17 koshizuka, 18 gaussian, 19 sextic)",
          kind=str, choices=("sextic", "koshizuka", "gaussian")),
    Param("re_n_factor", 2.1, "dp", "radius re / dp of number density and gradient (Table 1: 2.1)",
          low=1.0, high=6.0, low_open=True),
    Param("re_lap_factor", 4.1, "dp", "radius re / dp of the Laplacian (Table 1: 4.1)",
          low=1.0, high=8.0, low_open=True),
    Param("relaxation", 0.01, "-", "relaxation coefficient gamma of the mixed PPE source term (eq 34)",
          low=0.0, high=1.0, cpp=True),
    Param("compressibility", 0.0, "1/Pa", "artificial compressibility alpha = 1/(rho0 c^2) of the PPE "
          "(Ikeda et al. 2001; Kondo & Koshizuka 2011): lap P - alpha rho0/dt^2 (P - P_previous) = "
          "source; 1e-7 is c = 100 m/s; 0 = off (the thesis)", low=0.0, high=1e-3, cpp=True),
    Param("divergence", "eq9", "-", "divergence of u* in the PPE source: eq9 (thesis eq 9) or hs, "
          "the higher-order source -(1/n0) Dn/Dt (Khayyer & Gotoh 2009)", kind=str, choices=("eq9", "hs"),
          cpp=True),
    Param("ecs", False, "-", "error-compensating source (Khayyer & Gotoh 2011): corrects the number-"
          "density error in proportion to the rate at which it changes", kind=bool, cpp=True),
    Param("laplacian", "eq10", "-", "Laplacian of the PPE and the viscous term: eq10 (thesis) or hl, "
          "the higher-order Laplacian (Khayyer & Gotoh 2010), normalised on the lattice",
          kind=str, choices=("eq10", "hl"), cpp=True),
    Param("shifting", 0.0, "-", "particle shifting coefficient A (Lind et al. 2012): dr = -A dp |u| dt "
          "grad C, tangential on the free surface, at most 0.1 dp a step; 0 = off", low=0.0, high=20.0,
          cpp=True),
    Param("ds_distance", 0.0, "dp", "dynamic stabilisation (Tsuruta, Khayyer & Gotoh 2013): fluid closer "
          "than ds_distance dp to a particle is pushed apart by a velocity increment that conserves "
          "momentum between fluid pairs; 0 = off", low=0.0, high=1.0, cpp=True),
    Param("ds_relaxation", 0.5, "-", "share of the gap below ds_distance closed per step by dynamic "
          "stabilisation (split between the two particles of a fluid pair)", low=0.0, high=1.0,
          low_open=True, cpp=True),
    Param("fluid_collisions", True, "-", "the collision model (eq 35) also between fluid particles "
          "(the thesis); off: only against walls", kind=bool),
    Param("beta1", 0.97, "-", "free surface if n < beta1 n0 (eq 36) ...", low=0.0, high=1.0,
          low_open=True, high_open=True, cpp=True),
    Param("beta2", 0.85, "-", "... or N < beta2 N0, N neighbours within re_n (eq 37)", low=0.0,
          high=1.0, low_open=True, high_open=True, cpp=True),
    Param("surface_rule", "either", "-", "free surface when either eq 36 or eq 37 holds (Lee et al. "
          "2011), or only when both hold (the thesis' wording; unstable at walls, see mps.cpp)",
          kind=str, choices=("either", "both")),
    Param("ppe_tol", 1e-8, "-", "relative residual |b - A P| / |b| of the pressure solve", low=0.0,
          low_open=True, high=1e-2, cpp=True),
    Param("ppe_max_iter", 2000, "-", "iteration cap of the conjugate-gradient pressure solve",
          kind=int, low=1, cpp=True),
    Param("ppe_preconditioner", "jacobi", "-", "CG preconditioner: Jacobi (diagonal) or Eigen's "
          "incomplete Cholesky (5x fewer iterations, but its factorisation costs more than it saves)",
          kind=str, choices=("ic", "jacobi")),
    Param("gradient", "pmin", "-", "pressure gradient of the velocity correction: pmin = eq 8 with "
          "P_min_i (Koshizuka & Oka 1996, the thesis); cmps = (P_i + P_j) - (P_min_i + P_min_j), "
          "antisymmetric, conserving momentum (Khayyer & Gotoh 2008)", kind=str, choices=("pmin", "cmps"),
          cpp=True),
    Param("gradient_correction", True, "-", "multiply the pressure gradient by the inverse of its "
          "moment matrix (corrective matrix, Khayyer & Gotoh 2011): exact for linear pressure also "
          "where the free surface or the dummy layers cut the support", kind=bool, cpp=True),
    Param("gradient_dry_walls", False, "-", "dry wall particles (wall particles on the free surface, "
          "P = 0 by convention) enter the pressure gradient, its corrective matrix and P_min (the "
          "thesis); off: left out, since as P_min their zero pushes wetted particles at the water line "
          "out of the water", kind=bool, cpp=True),
    Param("clip_negative_pressure", True, "-", "set negative solved pressures to 0 in the velocity "
          "correction (Koshizuka & Oka 1996): the pressure only pushes particles apart; outputs keep "
          "the solved pressure", kind=bool, cpp=True),
    Param("surface_extrapolation", True, "-", "free-surface particles carry the pressure of their "
          "depth, max(0, -n . grad P) dp/2 (the surface lies dp/2 beyond their centre, along the "
          "outward normal n), instead of P = 0 at their centre", kind=bool, cpp=True),
    Param("dummy_pressure", "hydrostatic", "-", "hydrostatic: dummy layers enter the PPE Laplacian as "
          "ghosts carrying the row particle's pressure plus rho0 (g - a_w) . (r_d - r_i), the Neumann "
          "wall condition of the projection method, and the walls' intermediate velocity carries gravity; "
          "outside: dummies are left out of the Laplacian (the thesis)",
          kind=str, choices=("outside", "hydrostatic")),
    Param("pressure", "ppe", "-", "where the pressure comes from: ppe = the pressure Poisson equation "
          "(thesis 2.7.2); eos = weakly-compressible MPS (Shakibaeinia & Jin 2010; Jandaghian & "
          "Shakibaeinia 2020): density from continuity (eq 9) with a diffusive term, P = c0^2 (rho - rho0), "
          "an explicit step bound by dt <= cfl dp / (c0 + v_max), momentum-conserving eq 8 with P_i + P_j",
          kind=str, choices=("ppe", "eos"), cpp=True),
    Param("eos_c0_factor", 20.0, "-", "pressure=eos: c0 = eos_c0_factor U, U the case's characteristic "
          "velocity (as SPH's c0_factor): the Mach number is 1 / eos_c0_factor. An impact compresses the "
          "water by about its speed over c0 (water hammer): at 10 a dam-break front meeting its wall "
          "passed the density bound of 0.2", low=1.0, high=200.0),
    Param("eos_c0", 0.0, "m/s", "pressure=eos: speed of sound of P = c0^2 (rho - rho0); 0 = eos_c0_factor U "
          "(what the run then records)", low=0.0, high=2000.0, cpp=True),
    Param("eos_delta", 0.1, "-", "pressure=eos: density diffusion delta of delta h c0 lap(rho - rho_H), "
          "h = re_n / 2, hydrostatic part removed (Fourtakas et al. 2019 in MPS form); 0 = off",
          low=0.0, high=1.0, cpp=True),
    Param("eos_alpha", 0.0, "-", "pressure=eos: Monaghan's artificial viscosity (eq 24) as a pair pressure "
          "on approaching pairs, rho0 alpha c0 h max(0, -u_ij . r_ij) / (r^2 + 0.01 h^2), h = re_n / 2; "
          "0 = off", low=0.0, high=1.0, cpp=True),
    Param("cfl", 0.2, "-", "Courant number: dt <= cfl dp / v_max (pressure=eos: cfl dp / (c0 + v_max))",
          low=0.0, high=1.0, low_open=True, cpp=True),
    Param("dt_max", 1e-3, "s", "largest time step", low=0.0, low_open=True, high=1.0, cpp=True),
    Param("collision_a", 0.97, "dp", "collision range a dp (eq 35; Lee et al. via the thesis: 0.97); "
          "fluid-fluid, and walls whose group sets none; 0 = off", low=0.0, high=1.5, cpp=True),
    Param("collision_b", 0.2, "-", "collision restitution b (eq 35; Lee et al.: 0.2)", low=0.0,
          high=1.0, cpp=True),
    COLLISION_WALL,
    Param("wall", "mps", "-", "wall treatment: wall particles in the PPE, dummy layers behind them (dummy_pressure)",
          kind=str, choices=("mps",)),
])


def apply_scheme(values: dict, given: dict) -> None:
    """Fill the `scheme` preset into resolved `values`, except the parameters in `given` (what the
    run set explicitly); the wall layers grow to cover the preset's number-density radius. Runs in
    runner.resolve before every other check."""
    preset = SCHEMES[values["scheme"]]
    for name, value in preset.items():
        if name not in given:
            values[name] = value
    if "re_n_factor" in preset and "wall_layers" not in given and values.get("wall_layers") is not None:
        values["wall_layers"] = max(values["wall_layers"], int(np.ceil(values["re_n_factor"] + 0.5 - 1e-9)))


def validate_parameters(values: dict) -> None:
    """Cross-field checks of resolved parameters (run by `resolve`, so before anything runs): a
    first-layer wall particle (dp/2 behind the face) needs wall/dummy layers out to re_n."""
    layers = values.get("wall_layers")
    need = int(np.ceil(values["re_n_factor"] + 0.5 - 1e-9))
    if layers is not None and layers < need:
        raise ParameterError("wall_layers", f"{layers} layer(s) do not cover the number-density radius "
                             f"re_n = {values['re_n_factor']:g} dp of the wall particles; allowed: "
                             f"wall_layers >= {need} for MPS")


def build_solver(values: dict, geom) -> "_core.Solver":
    """Create the MPS solver for resolved parameters `values` (checked by validate_parameters)
    and a case Geometry."""
    dp = values["dp"]
    p = fill_core_params(_core.MPSParams(), PARAMS, values)
    p.dp = dp
    p.rho0 = values["rho0"]
    p.gx, p.gy = 0.0, -values["g"]
    p.re_n = values["re_n_factor"] * dp
    p.re_lap = values["re_lap_factor"] * dp
    if not values["fluid_collisions"]:
        p.collision_a = 0.0  # eq 35 only against walls (their groups carry collision_a)
    p.surface_both = values["surface_rule"] == "both"
    p.dummy_hydrostatic = values["dummy_pressure"] == "hydrostatic"
    p.preconditioner = getattr(_core.PPEPreconditioner, values["ppe_preconditioner"])
    p.domain = _core.Box(*geom.domain)
    rho = np.full(len(geom.x), values["rho0"])
    if values["pressure"] == "eos":
        p.max_density_deviation = values["max_density_deviation"]
        fl = geom.kind == 0   # hydrostatic start, the linear state law: rho = rho0 (1 + g depth / c0^2)
        depth = np.clip(geom.surface_y[fl] - geom.y[fl], 0.0, None)
        rho[fl] = values["rho0"] * (1.0 + values["g"] * depth / values["eos_c0"] ** 2)
    solver = _core.make_mps(p, values["weight"])
    return attach_case(solver, values, geom, rho)
