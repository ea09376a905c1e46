// The pair terms of WCSPH as small types, bundled by `Terms<Diffusion, Viscosity, kXSPH>` and
// passed to WCSPH as one template parameter. Each type holds its constants (from SPHParams) and
// inline pair functions; the fluid pair loop (WCSPH::compute_rates) and the wall load
// (WCSPH::wall_pair_forces) call the same functions, so the force probe reads the dynamics'
// own forces. Pair quantities follow the pair loop's conventions:
//   r_ij = r_i - r_j, grad_i W_ij = r_ij F (F = W'(r)/r < 0), v_ij = v_i - v_j,
//   qd = 1 / ((r^2 + eta^2)(rho_i + rho_j)), inv_d = 1 / (r^2 + eta^2), eta^2 = 0.01 h^2.
// A term returns what the pair adds: a density rate (applied as -d V_j to i and +d V_i to j),
// a scalar along r_ij or a scalar along v_ij (both applied with m_j to i and -m_i to j).
#pragma once
#include <algorithm>
#include <cmath>

#include "sph/wcsph.hpp"

namespace pcbench::sph {

/// What the pair loop reads of a neighbour, packed into one 64-byte cache line.
struct alignas(64) PairRecord { double vx, vy, rho, c, m, pr, vol, fl; };

// ---- density diffusion (added to the continuity equation, eq 21), fluid-fluid pairs only ----

struct NoDiffusion {
  static constexpr DensityDiffusion kind = DensityDiffusion::None;
  explicit NoDiffusion(const SPHParams&) {}
  double pair(const PairRecord&, const PairRecord&, double, double, double, double, double) const { return 0.0; }
};

/// Molteni & Colagrossi (2009) eq 8: D_i = 2 delta h c0 sum_j (rho_j - rho_i) r_ji.grad_i W / r^2 V_j.
struct MolteniColagrossi {
  static constexpr DensityDiffusion kind = DensityDiffusion::MolteniColagrossi;
  double coef2;  ///< 2 delta h c0
  explicit MolteniColagrossi(const SPHParams& p) : coef2(2.0 * (p.delta * p.h * p.c0)) {}
  double pair(const PairRecord& pi, const PairRecord& pj, double, double, double r2, double F, double inv_d) const {
    return coef2 * (pj.rho - pi.rho) * r2 * F * inv_d;
  }
};

/// Fourtakas et al. (2019) eq 11-12: the Molteni-Colagrossi term on the dynamic density only,
/// rho_j - rho_i - rho^H_ji, so that a fluid at rest in hydrostatic balance diffuses nothing.
/// rho^H_ji = rho_j^H - rho_i^H from the Tait law linearised at rho0 (drho = dP / c0^2):
/// rho^H_ji = -rho0 g.r_ij / c0^2; the full inverse Tait law of the paper differs by a relative
/// (1 - 1/gamma) x / 2, x = rho0 |g| 2h / B, below 1e-3 at Mach 0.1.
struct Fourtakas {
  static constexpr DensityDiffusion kind = DensityDiffusion::Fourtakas;
  double coef2, hx, hy;  ///< 2 delta h c0; -rho0 g / c0^2
  explicit Fourtakas(const SPHParams& p)
      : coef2(2.0 * (p.delta * p.h * p.c0)), hx(-p.rho0 * p.gx / (p.c0 * p.c0)), hy(-p.rho0 * p.gy / (p.c0 * p.c0)) {}
  double pair(const PairRecord& pi, const PairRecord& pj, double dx, double dy, double r2, double F,
              double inv_d) const {
    return coef2 * (pj.rho - pi.rho - (hx * dx + hy * dy)) * r2 * F * inv_d;
  }
};

// ---- viscosity ----

/// Monaghan's artificial viscosity (eq 24): Pi_ij = -alpha c_ij mu_ij / rho_ij for v.r < 0,
/// written as -alpha h min(v.r, 0) (c_i + c_j) qd; returned as the scalar subtracted from
/// P_i/rho_i^2 + P_j/rho_j^2 along r_ij. `on` is 1 where the pair carries viscosity, else 0.
struct ArtificialViscosity {
  static constexpr bool kLaminar = false;
  double alpha_h;
  explicit ArtificialViscosity(const SPHParams& p) : alpha_h(p.alpha * p.h) {}
  double along_r(double vdotr, double c_sum, double qd, double on) const {
    return on * alpha_h * std::min(vdotr, 0.0) * c_sum * qd;
  }
  double along_v(double, double, double, double) const { return 0.0; }
  double timestep_limit(double) const { return 1e300; }
};

/// Artificial viscosity (eq 24, alpha may be 0) plus the laminar viscous term of Lo & Shao
/// (2002) eq 9 (Morris et al. 1997 in the SPH-consistent form of DualSPHysics):
///   a_i += sum_j m_j 4 nu (r_ij . grad_i W_ij) / ((rho_i + rho_j)(r^2 + eta^2)) v_ij,
/// returned as the scalar along v_ij, 4 nu r^2 F qd (F < 0: it damps v_ij). Time-step bound 0.125 h^2 / nu (Morris 1997).
struct LaminarViscosity : ArtificialViscosity {
  static constexpr bool kLaminar = true;
  double nu4, nu;
  explicit LaminarViscosity(const SPHParams& p) : ArtificialViscosity(p), nu4(4.0 * p.nu), nu(p.nu) {}
  double along_v(double r2, double F, double qd, double on) const { return on * nu4 * r2 * F * qd; }
  double timestep_limit(double h) const { return nu > 0.0 ? 0.125 * h * h / nu : 1e300; }
};

// ---- the momentum pair term: the scalar along r_ij that multiplies -m_j grad_i W_ij ----

/// eq 23: the symmetric pressure term P_i/rho_i^2 + P_j/rho_j^2 (PairRecord::pr).
struct SymmetricPressure {
  static constexpr PairPressure kind = PairPressure::Symmetric;
  explicit SymmetricPressure(const SPHParams&) {}
  double along_r(const PairRecord& pi, const PairRecord& pj, double, double) const { return pi.pr + pj.pr; }
};

/// The low-dissipation Riemann solver of Zhang, Hu & Adams (J. Comput. Phys. 335, 2017), the
/// linearised Riemann problem along the pair line with i the left and j the right state,
/// du = U_L - U_R = -v_ij . r_ij / r (> 0 when they approach):
///   momentum: 2 P* / (rho_i rho_j), P* = (P_i + P_j)/2 + rho_ij du min(eta max(du, 0), c_ij)/2,
///     i.e. their dissipation limiter beta = min(eta max(du, 0) / c_ij, 1) with eta = 3: no
///     dissipation where the pair separates, quadratic in du where it is compressed slowly;
///   continuity: 2 rho_i sum V_j (v_i - v*) . grad_i W, whose part beyond eq 21 is
///     rho_i / rho_ij sum V_j (P_i - P_j) r F / c_ij, the pressure jump of U* = U_avg + (P_L - P_R) /
///     (2 rho_ij c_ij), taken with rho_i ~ rho_ij so that it conserves mass pair by pair; its
///     hydrostatic part rho0 g . r_ij is removed as in Fourtakas et al. (2019), so that water at rest
///     beside a cut stencil diffuses nothing. Fluid-fluid pairs only, like the density diffusion.
struct RiemannPressure {
  static constexpr PairPressure kind = PairPressure::Riemann;
  static constexpr double kEta = 3.0;  ///< limiter slope (Zhang, Hu & Adams 2017)
  double gx_rho0, gy_rho0, flux2;  ///< rho0 g; 2 x the continuity flux's factor (1: the paper's)
  explicit RiemannPressure(const SPHParams& p)
      : gx_rho0(p.rho0 * p.gx), gy_rho0(p.rho0 * p.gy), flux2(2.0 * p.riemann_flux) {}
  double along_r(const PairRecord& pi, const PairRecord& pj, double vdotr, double r) const {
    const double du = -vdotr / r, c = 0.5 * (pi.c + pj.c), rho = 0.5 * (pi.rho + pj.rho);
    const double p_sum = pi.pr * pi.rho * pi.rho + pj.pr * pj.rho * pj.rho;
    const double diss = rho * du * std::min(kEta * std::max(du, 0.0), c);
    return (p_sum + diss) / (pi.rho * pj.rho);
  }
  /// The continuity flux as a density-diffusion rate d (applied as -d V_j to i, +d V_i to j).
  double density(const PairRecord& pi, const PairRecord& pj, double dx, double dy, double r, double F) const {
    const double dp_dyn = pi.pr * pi.rho * pi.rho - pj.pr * pj.rho * pj.rho - (gx_rho0 * dx + gy_rho0 * dy);
    return -flux2 * dp_dyn * r * F / (pi.c + pj.c);
  }
};

// ---- the bundle ----

/// The pair terms of one compiled WCSPH instance: density diffusion D, viscosity V, XSPH (eq 26)
/// and the momentum pair term P (eq 23 symmetric, or the Riemann solver); continuity is eq 21.
template <class D, class V, bool XSPH, class P = SymmetricPressure>
struct Terms {
  using Diffusion = D;
  using Viscosity = V;
  using Pressure = P;
  using Record = PairRecord;
  static constexpr bool kXSPH = XSPH;
  static constexpr bool kDiffusion = D::kind != DensityDiffusion::None;
  static constexpr bool kLaminar = V::kLaminar;
  static constexpr bool kRiemann = P::kind == PairPressure::Riemann;
  D diffusion;
  V viscosity;
  P pressure_term;
  explicit Terms(const SPHParams& p) : diffusion(p), viscosity(p), pressure_term(p) {}
  /// the momentum pair term along r_ij (eq 23 or the Riemann solver's 2 P* / (rho_i rho_j))
  double pressure(const PairRecord& pi, const PairRecord& pj, double vdotr, double r) const {
    return pressure_term.along_r(pi, pj, vdotr, r);
  }
};

}  // namespace pcbench::sph
