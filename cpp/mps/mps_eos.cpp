// Weakly-compressible MPS (MPSParams::pressure = eos): the MPS operators of eq 8-10 in an explicit
// step, the density from continuity with a diffusive term and the pressure from a linear equation of
// state (Shakibaeinia & Jin 2010; EWC-MPS, Jandaghian & Shakibaeinia 2020). No pressure solve: the
// step is bound by the speed of sound, as in WCSPH. It shares the time step (MPSBase::time_step) and
// the regularisers with the semi-implicit path (mps.cpp), whose own terms it does not touch.
#include <algorithm>
#include <cmath>

#include "mps/mps_impl.hpp"

namespace pcbench {

// The step: neighbours and surface flags (shifting needs them), then a symplectic Euler step of the
// acoustic pair (rho, u): the density first, from the velocity at the start of the step, then the
// velocity from the pressure of the new density, then the position from the new velocity. Both
// rates from the start-of-step state (forward Euler for the pair) grow every acoustic mode by
// sqrt(1 + (omega dt)^2) a step: the still tank went unstable at 0.8 s. Then the regularisers of
// the PPE path.
bool MPSBase::step_eos(double t_target) {
  {
    ScopedPhase ph(timers_, "neighbours");
    sort_keeping_pressure();
    build_neighbours();
    number_density_and_surface();
  }
  double dt;
  {
    ScopedPhase ph(timers_, "rates");
    dt = time_step(t_target);
    density_eos(dt);          // rho^{k+1} from u^k
    wall_pressure_eos();      // walls from P(rho^{k+1})
    acceleration_eos();       // a from P(rho^{k+1})
  }
  {
    ScopedPhase ph(timers_, "update");
    integrate_eos(dt);
  }
  regularise(dt);
  end_step(dt);
  return true;
}

// Wall and dummy pressure from the fluid within re_n (Adami et al. 2012 eq 27 with the MPS
// weight): P_w = sum_f w_wf (P_f + rho_f (g - a_w) . (r_w - r_f)) / sum_f w_wf; 0 without fluid
// neighbours. The gradient takes max(P_w, 0) (a wall does not pull); the stored P_w, which the
// outputs read, is not clipped, so that a time mean over its noise is not biased upwards. Dummy
// rows of the neighbour list are empty, so the cells are searched here.
void MPSBase::wall_pressure_eos() {
  const std::size_t n = s_.size();
  const double rn2 = p_.re_n * p_.re_n;
#pragma omp parallel for schedule(dynamic, 64)
  for (std::size_t i = 0; i < n; ++i) {
    if (s_.kind[i] == FLUID) continue;
    double ax = 0.0, ay = 0.0;
    wall_acceleration(i, ax, ay);
    const double gx = p_.gx - ax, gy = p_.gy - ay, xi = s_.x[i], yi = s_.y[i];
    double sw = 0, sp = 0;
    cells_.for_each_candidate(xi, yi, [&](std::size_t j) {
      if (s_.kind[j] != FLUID) return;
      const double dx = xi - s_.x[j], dy = yi - s_.y[j], r2 = dx * dx + dy * dy;
      if (r2 >= rn2) return;
      const double w = weight_n(std::sqrt(r2));
      sw += w;
      sp += w * (s_.p[j] + s_.rho[j] * (gx * dx + gy * dy));
    });
    s_.p[i] = sw > 0 ? sp / sw : 0.0;
  }
}

// Continuity with eq 9 and the density diffusion, at the start-of-step positions and velocities:
//   drho_i/dt = -rho_i (d/n0) sum_j (u_ij . r_ij) w_ij / r^2
//             + delta h c0 (2d / (n0 lambda0)) sum_fluid j [(rho_j - rho_i) - rho0 g . r_ij / c0^2] w_ij
// The last term is the density diffusion (Molteni & Colagrossi 2009 in MPS form, the hydrostatic
// difference subtracted as Fourtakas et al. 2019 do) on re_n. Walls enter with their velocity.
// Then rho += dt drho and P = c0^2 (rho - rho0) for every fluid particle; on free-surface particles
// (eq 36-37) the density is held at or above rho0, the dynamic free-surface condition P >= 0 of
// weakly-compressible MPS (Shakibaeinia & Jin 2010): without it a splash particle rarefies under
// tension (a closed-tank dam break at dp 0.02 stopped at 0.64 s on a density error of -0.42).
void MPSBase::density_eos(double dt) {
  const std::size_t n = s_.size();
  drho_eos_.resize(n);  // written for every fluid particle, read only for them
  const double cg = gradient_constant();
  const double c_diff = p_.eos_delta * 0.5 * p_.re_n * p_.eos_c0 * mps::laplacian_constant(lat_n_, 1.0);
  const double rho0 = p_.rho0, c2 = p_.eos_c0 * p_.eos_c0;
  const double hgx = rho0 * p_.gx / c2, hgy = rho0 * p_.gy / c2;
  const double rho_surface_max = rho0 * (1.0 + std::hypot(p_.gx, p_.gy) * p_.re_n / c2);
#pragma omp parallel for schedule(static)
  for (std::size_t i = 0; i < n; ++i) {
    if (s_.kind[i] != FLUID) continue;
    const double xi = s_.x[i], yi = s_.y[i], uxi = s_.vx[i], uyi = s_.vy[i], rhoi = s_.rho[i];
    double div = 0, diff = 0;
    for (std::int64_t k = nb_.n_start[i]; k < nb_.n_start[i + 1]; ++k) {
      const std::size_t j = nb_.n_j[k];
      div += (s_.vx[j] - uxi) * nb_.n_ex[k] + (s_.vy[j] - uyi) * nb_.n_ey[k];
      if (s_.kind[j] == FLUID)
        diff += ((s_.rho[j] - rhoi) - (hgx * (s_.x[j] - xi) + hgy * (s_.y[j] - yi))) * nb_.n_w[k];
    }
    drho_eos_[i] = -rhoi * cg * div + c_diff * diff;
  }
#pragma omp parallel for schedule(static)
  for (std::size_t i = 0; i < n; ++i) {
    if (s_.kind[i] != FLUID) continue;
    s_.rho[i] += dt * drho_eos_[i];
    if (surface_[i]) s_.rho[i] = std::min(std::max(s_.rho[i], rho0), rho_surface_max);
    s_.p[i] = c2 * (s_.rho[i] - rho0);  // linear equation of state
  }
}

// Acceleration of every fluid particle, at the start-of-step positions and velocities and the
// pressure of the new density (a wall or dummy neighbour's clipped at 0):
//   du_i/dt = -(1/rho_i) (d/n0) sum_j (P_i + P_j + Q_ij) w_ij r_ij / r^2 + nu <lap u>_i + g
// eq 8 in the symmetric form, which conserves momentum pair by pair, and eq 10 on re_lap. Q_ij is
// Monaghan's artificial viscosity (eq 24) as a pair pressure, acting on approaching pairs only:
// Q_ij = rho0 alpha c0 h max(0, -u_ij . r_ij) / (r^2 + 0.01 h^2), h = re_n / 2. Wall and dummy
// particles enter the gradient with their extrapolated pressure, the Laplacian with their
// velocity (no slip).
void MPSBase::acceleration_eos() {
  const std::size_t n = s_.size();
  ax_eos_.resize(n);  // written for every fluid particle, read only for them
  ay_eos_.resize(n);
  const double cg = gradient_constant();
  const double c_visc = laplacian_constant(p_.nu);
  const double h = 0.5 * p_.re_n, c_q = p_.rho0 * p_.eos_alpha * p_.eos_c0 * h, eps = 0.01 * h * h;
  const bool q_on = p_.eos_alpha > 0;
  const bool book = has_moving_walls_;
  // the Laplacian's list: the near list itself where it would repeat it (lap_is_near)
  const bool near = lap_is_near();
  const std::int64_t* lap_start = near ? nb_.n_start.data() : nb_.lap_start.data();
  const std::int32_t* lap_j = near ? nb_.n_j.data() : nb_.lap_j.data();
  const double* lap_w = near ? nb_.n_w.data() : nb_.lap_w.data();
  double power = 0;
#pragma omp parallel for schedule(static) reduction(+ : power)
  for (std::size_t i = 0; i < n; ++i) {
    if (s_.kind[i] != FLUID) continue;
    const double uxi = s_.vx[i], uyi = s_.vy[i], pi = s_.p[i], rhoi = s_.rho[i];
    double gx = 0, gy = 0, pw = 0;
    for (std::int64_t k = nb_.n_start[i]; k < nb_.n_start[i + 1]; ++k) {
      const std::size_t j = nb_.n_j[k];
      const double ex = nb_.n_ex[k], ey = nb_.n_ey[k];
      double pij = pi + (s_.kind[j] == FLUID ? s_.p[j] : std::max(0.0, s_.p[j]));  // walls push only
      if (q_on) {
        const double dx = s_.x[j] - s_.x[i], dy = s_.y[j] - s_.y[i];
        const double ur = (s_.vx[j] - uxi) * dx + (s_.vy[j] - uyi) * dy;
        if (ur < 0) pij -= c_q * ur / (dx * dx + dy * dy + eps);
      }
      gx += pij * ex;
      gy += pij * ey;
      if (book && s_.kind[j] != FLUID) pw -= cg * pij * (ex * s_.vx[j] + ey * s_.vy[j]) / rhoi;
    }
    double lx = 0, ly = 0;
    for (std::int64_t k = lap_start[i]; k < lap_start[i + 1]; ++k) {
      const std::size_t j = lap_j[k];
      const double w = lap_w[k], dux = s_.vx[j] - uxi, duy = s_.vy[j] - uyi;
      lx += dux * w;
      ly += duy * w;
      if (book && s_.kind[j] != FLUID) pw += c_visc * w * (dux * s_.vx[j] + duy * s_.vy[j]);
    }
    ax_eos_[i] = -cg * gx / rhoi + c_visc * lx + p_.gx;
    ay_eos_[i] = -cg * gy / rhoi + c_visc * ly + p_.gy;
    power += s_.mass[i] * pw;
  }
  wall_power_eos_ = power;
}

// u^{k+1} = u^k + dt a, x^{k+1} = x^k + dt u^{k+1}; the moving walls' work at the step's rates.
void MPSBase::integrate_eos(double dt) {
  const std::size_t n = s_.size();
#pragma omp parallel for schedule(static)
  for (std::size_t i = 0; i < n; ++i) {
    if (s_.kind[i] != FLUID) continue;
    s_.vx[i] += dt * ax_eos_[i];
    s_.vy[i] += dt * ay_eos_[i];
    s_.x[i] += dt * s_.vx[i];
    s_.y[i] += dt * s_.vy[i];
  }
  wall_work_ += dt * wall_power_eos_;
}

// F_w = sum_fluid j m_j (d/n0) (P_j + max(P_w, 0) + Q_jw) w r_jw / r^2 / rho_j, r_jw = x_w - x_j: minus
// the pair term that acceleration_eos gives fluid j from wall particle w, at the current state
// (the pressure recomputed from the density, the walls' from the fluid, as the next step would).
std::pair<std::vector<double>, std::vector<double>> MPSBase::wall_pair_forces() {
  if (p_.pressure != MPSPressure::EOS) return Solver::wall_pair_forces();
  sort_keeping_pressure();
  const std::size_t n = s_.size();
  const double c2 = p_.eos_c0 * p_.eos_c0;
#pragma omp parallel for schedule(static)
  for (std::size_t i = 0; i < n; ++i)
    if (s_.kind[i] == FLUID) s_.p[i] = c2 * (s_.rho[i] - p_.rho0);
  wall_pressure_eos();
  std::vector<double> fx(n, 0.0), fy(n, 0.0);
  const double cg = gradient_constant(), rn2 = p_.re_n * p_.re_n;
  const double h = 0.5 * p_.re_n, c_q = p_.rho0 * p_.eos_alpha * p_.eos_c0 * h, eps = 0.01 * h * h;
#pragma omp parallel for schedule(dynamic, 64)
  for (std::size_t i = 0; i < n; ++i) {
    if (s_.kind[i] == FLUID) continue;
    const double xi = s_.x[i], yi = s_.y[i], pw = std::max(0.0, s_.p[i]);
    double sx = 0, sy = 0;
    cells_.for_each_candidate(xi, yi, [&](std::size_t j) {
      if (s_.kind[j] != FLUID) return;
      const double dx = xi - s_.x[j], dy = yi - s_.y[j], r2 = dx * dx + dy * dy;
      if (r2 >= rn2 || !(r2 > 0)) return;
      double pjw = s_.p[j] + pw;
      const double ur = (s_.vx[i] - s_.vx[j]) * dx + (s_.vy[i] - s_.vy[j]) * dy;
      if (c_q > 0 && ur < 0) pjw -= c_q * ur / (r2 + eps);
      const double f = s_.mass[j] * cg * pjw * weight_n(std::sqrt(r2)) / (r2 * s_.rho[j]);
      sx += f * dx;
      sy += f * dy;
    });
    fx[i] = sx;
    fy[i] = sy;
  }
  return {fx, fy};
}

}  // namespace pcbench
