// Moving Particle Semi-implicit method (thesis 2.2.2, 2.5.2, 2.7.2; Koshizuka & Oka 1996;
// Tanaka & Masunaga 2010; Lee et al. 2011). Compile-time choice: the weight function (eq 17-19).
// Everything after the neighbour list (which caches the weights) is weight-independent code.
#pragma once
#include <memory>
#include <string>
#include <vector>

#include "core/solver.hpp"

namespace pcbench {

enum class PPEPreconditioner { IncompleteCholesky = 0, Jacobi = 1 };
/// Pressure gradient of the velocity correction: `pmin` is eq 8 with P_min_i in place of P_i
/// (Koshizuka & Oka 1996; the thesis); `cmps` is the antisymmetric form of Khayyer & Gotoh (2008),
/// (P_i + P_j) - (P_min_i + P_min_j), which conserves linear momentum pair by pair.
enum class PressureGradient { PMin = 0, CMPS = 1 };
/// Divergence of u* in the PPE source: `eq9` the thesis' eq 9 (sum (u_ij . r_ij) w / r^2); `hs` the
/// higher-order source of Khayyer & Gotoh (2009), -(1/n0) Dn/Dt with Dn/Dt = sum (dw/dr) (r_ij . u_ij) / r,
/// the time derivative of the number density itself.
enum class PPEDivergence { Eq9 = 0, HS = 1 };
/// Laplacian of the PPE and the viscous term: `eq10` the thesis' eq 10; `hl` the higher-order
/// Laplacian of Khayyer & Gotoh (2010), sum phi_ij (d2w/dr2 - (1/r) dw/dr) in 2D.
enum class LaplacianModel { Eq10 = 0, HL = 1 };
/// Where the pressure comes from: `ppe` the pressure Poisson equation (thesis 2.7.2, semi-implicit);
/// `eos` the weakly-compressible MPS (Shakibaeinia & Jin 2010; EWC-MPS, Jandaghian & Shakibaeinia
/// 2020): an explicit step with the density from continuity and P = c0^2 (rho - rho0).
enum class MPSPressure { PPE = 0, EOS = 1 };

struct MPSParams {
  double dp = 0.01;
  double rho0 = 1000.0;
  double gx = 0.0, gy = -9.81;
  double nu = 1e-6;                ///< kinematic viscosity (eq 27)
  double re_n = 0.021;             ///< radius for number density and gradient (Table 1: 2.1 dp)
  double re_lap = 0.041;           ///< radius for the Laplacian (Table 1: 4.1 dp)
  double relaxation = 0.01;        ///< gamma of the mixed source term (eq 34; Tanaka & Masunaga 2010)
  /// Artificial compressibility alpha = 1/(rho0 c^2), 1/Pa (Ikeda et al. 2001; Kondo & Koshizuka
  /// 2011): the PPE becomes lap P^{k+1} - (alpha rho0/dt^2)(P^{k+1} - P^k) = source, the
  /// compressible continuity (1/(rho0 c^2)) DP/Dt = -div u; in still water P^{k+1} = P^k is kept,
  /// so it damps the pressure's step-to-step jumps without biasing it. 0 = off (the thesis).
  double compressibility = 0.0;
  PPEDivergence divergence = PPEDivergence::Eq9;
  /// Error-compensating source (Khayyer & Gotoh 2011): adds -(rho0/dt) (|eps| D^k + |D^k| eps) to the
  /// source, eps = n^k/n0 - 1 and D^k = (1/n0) Dn/Dt at the step's start: the number-density error
  /// is corrected in proportion to how fast it changes, and not at all in still water.
  bool ecs = false;
  LaplacianModel laplacian = LaplacianModel::Eq10;
  /// Particle shifting (Lind et al. 2012, in MPS form): after the position update each fluid
  /// particle moves by -D grad C, C = (1/n0) sum_j w_ij its concentration and D = shifting dp |u_i| dt
  /// (Lind's A); on and next to the free surface only along it (the normal part removed); a shift
  /// is capped at 0.1 dp. 0 = off.
  double shifting = 0.0;
  /// Dynamic stabilisation (Tsuruta, Khayyer & Gotoh 2013): fluid pairs closer than ds_distance dp
  /// (and fluid closer than that to a wall or dummy particle) are pushed apart along their axis by
  /// a velocity increment du_i = -(ds_relaxation / (2 dt)) sum_j (l - r_ij) e_ij (the whole
  /// increment for a wall neighbour, which does not move), applied to the velocity and, times dt,
  /// to the position: momentum-conserving between fluid pairs, no restitution loss. 0 = off.
  double ds_distance = 0.0;
  double ds_relaxation = 0.5;
  double beta1 = 0.97;             ///< free surface if n < beta1 n0 (eq 36) ...
  double beta2 = 0.85;             ///< ... or N < beta2 N0 (eq 37)
  bool surface_both = false;       ///< true: surface only when both eq 36 and eq 37 hold
  double ppe_tol = 1e-8;           ///< relative residual |b - A P| / |b| of the PPE solve
  int ppe_max_iter = 1000;
  PPEPreconditioner preconditioner = PPEPreconditioner::Jacobi;
  PressureGradient gradient = PressureGradient::PMin;
  /// Multiply the gradient by the inverse of its own moment matrix, C_i = (d/n0 sum w r (x) r / r^2)^-1
  /// (corrective matrix, Khayyer & Gotoh 2011), so that it is exact for linear fields also where the
  /// support is cut by the free surface or the dummy layers.
  bool gradient_correction = true;
  /// Dry wall particles (wall particles flagged as free surface: above the water line, P = 0 by
  /// convention) in the pressure gradient, its corrective matrix and P_min (the thesis). Default
  /// off: as P_min their zero turned the pressure of wetted particles at the water line into a
  /// push out of the water (0.2 g at a still tank's top corners).
  bool gradient_dry_walls = false;
  /// Set negative solved pressures to 0 in the velocity correction (Koshizuka & Oka 1996): the
  /// pressure then only pushes, never pulls particles into clusters. The stored (output) pressure
  /// stays the PPE's solution: a time mean of max(P, 0) over a noisy field is biased upwards.
  bool clip_negative_pressure = true;
  /// Free-surface particles carry the pressure of their depth instead of P = 0: the free surface
  /// lies dp/2 beyond a surface particle's centre, so P_s = max(0, -n . grad P) dp/2, with n the
  /// outward normal and grad P the corrected gradient of the previous step's pressure field.
  bool surface_extrapolation = true;
  /// Dummy layers enter the PPE Laplacian as ghosts that carry the row particle's pressure plus
  /// the hydrostatic rise rho0 (g - a_w) . (r_d - r_i), a Neumann condition dP/dn = rho0 (g - a_w) . n
  /// at the wall; the walls' intermediate velocity then carries gravity too, u*_w = u_w + dt g
  /// (so that u^{n+1}_w = u*_w - dt grad P / rho0 is the prescribed wall velocity).
  bool dummy_hydrostatic = true;
  double cfl = 0.2;                ///< dt <= cfl dp / v_max
  double dt_max = 1e-3;
  MPSPressure pressure = MPSPressure::PPE;
  /// pressure = eos: speed of sound of P = c0^2 (rho - rho0) (m/s); the step is also held to
  /// dt <= cfl dp / (c0 + v_max).
  double eos_c0 = 0.0;
  /// pressure = eos: density diffusion coefficient delta of D_i = delta h c0 lap(rho - rho_H)_i,
  /// h = re_n / 2, the hydrostatic part rho_H subtracted pair by pair (Fourtakas et al. 2019, in the
  /// MPS Laplacian of eq 10 on re_n; Jandaghian & Shakibaeinia 2020 eq 14 without the correction).
  double eos_delta = 0.1;
  /// pressure = eos: Monaghan's artificial viscosity (eq 24) as a pair pressure on approaching
  /// pairs, rho0 alpha c0 h max(0, -u_ij . r_ij) / (r^2 + 0.01 h^2), h = re_n / 2; 0 = off.
  double eos_alpha = 0.0;
  /// pressure = eos: a fluid particle's density outside [1 - dev, 1 + dev] rho0 stops the run.
  double max_density_deviation = 0.2;
  double collision_a = 0.97;       ///< fluid-fluid collision range a dp (eq 35); 0 = off
  double collision_b = 0.2;        ///< fluid-fluid restitution (eq 35)
  Box domain;
};

/// Factory: picks the compiled instance for the weight ("sextic", "koshizuka", "gaussian").
std::unique_ptr<Solver> make_mps(const MPSParams& p, const std::string& weight);

namespace mps {
/// Laplacian of a scalar at every particle: "eq10" (n0, lambda0 from the square lattice of dp) or
/// "hl" (Khayyer & Gotoh 2010, normalised on the lattice).
std::vector<double> laplacian(const std::vector<double>& x, const std::vector<double>& y,
                              const std::vector<double>& phi, double re, double dp,
                              const std::string& weight, const std::string& model = "eq10");
/// Divergence of a velocity at every particle: "eq9" or "hs" (-(1/n0) Dn/Dt, Khayyer & Gotoh 2009).
std::vector<double> divergence(const std::vector<double>& x, const std::vector<double>& y,
                               const std::vector<double>& ux, const std::vector<double>& uy, double re,
                               double dp, const std::string& weight, const std::string& model = "eq9");
/// Eq 8 gradient (without the P_min correction) at every particle: (gx, gy); `corrected` multiplies
/// it by the corrective matrix (MPSParams::gradient_correction).
std::pair<std::vector<double>, std::vector<double>> gradient(const std::vector<double>& x,
                                                             const std::vector<double>& y,
                                                             const std::vector<double>& phi, double re,
                                                             double dp, const std::string& weight,
                                                             bool corrected = false);
/// n0, lambda0 and N0 of the square lattice for a weight and radius.
std::vector<double> lattice_constants(double re, double dp, const std::string& weight);
}  // namespace mps

}  // namespace pcbench
