// MPS algorithm (thesis 2.7.2) and the named set of compiled weights (eq 17-19).
#include <algorithm>
#include <cmath>
#include <numeric>
#include <stdexcept>

#include "mps/mps_impl.hpp"
#include "probes/interpolate.hpp"

namespace pcbench {

MPSBase::MPSBase(const MPSParams& p) : p_(p) {
  if (!(p.re_n > 0 && p.re_lap > 0 && p.dp > 0)) throw std::invalid_argument("MPS: radii and dp must be > 0");
  domain_ = p.domain;
  cells_.configure(p.domain, std::max(p.re_n, p.re_lap));  // one cell list for both radii
  dp_ = p.dp;
  gx_ = p.gx; gy_ = p.gy;
  rho0_ = p.rho0;  // MPS keeps rho = rho0: no density check (max_density_deviation_ stays infinite)
  use_fluid_collisions(p.collision_a, p.collision_b);  // eq 35 between fluid particles
  if (p.pressure == MPSPressure::EOS) {
    if (!(p.eos_c0 > 0)) throw std::invalid_argument("MPS: pressure = eos needs eos_c0 > 0");
    max_density_deviation_ = p.max_density_deviation;  // the density is a state of the eos scheme
  }
}

void MPSBase::begin_advance() {
  interval_iters_max_ = 0;
  interval_resid_max_ = 0;
  collisions_at_interval_start_ = collision_count();
}

StepStatus MPSBase::take_step(double t_target) {
  StepStatus st;
  if (!step(t_target)) {
    st.ok = false;
    st.reason = "ppe";
    st.value = last_resid_;
    st.t = t_;
    st.step = step_;
  }
  return st;
}

bool MPSBase::step(double t_target) {
  if (p_.pressure == MPSPressure::EOS) return step_eos(t_target);
  {
    ScopedPhase ph(timers_, "neighbours");
    sort_keeping_pressure();  // the pressure follows its particle: it warm-starts the next solve
    build_neighbours();
    number_density_and_surface();
  }
  double dt;
  {
    ScopedPhase ph(timers_, "explicit");
    dt = time_step(t_target);
    explicit_step(dt);
  }
  {
    ScopedPhase ph(timers_, "ppe_assembly");
    assemble_ppe(dt);
  }
  {
    ScopedPhase ph(timers_, "ppe_solve");
    solve_ppe();
  }
  {
    ScopedPhase ph(timers_, "update");
    pressure_update(dt);
  }
  regularise(dt);
  end_step(dt);  // wall motion, collision model (eq 35, fluid-fluid and wall), step modifiers
  const bool ok = last_resid_ <= p_.ppe_tol;
  return ok;
}

// The method's own regularisers after the position update, each booked in the energy budget:
// dynamic stabilisation, then particle shifting (both schemes).
void MPSBase::regularise(double dt) {
  if (p_.ds_distance > 0) {
    ScopedPhase ph(timers_, "stabilisation");
    booked_stage("stabilisation", [&] { dynamic_stabilisation(dt); });
  }
  if (p_.shifting > 0) {
    ScopedPhase ph(timers_, "shifting");
    booked_stage("shifting", [&] { shift_particles(dt); });
  }
}

// Number density (eq 7), neighbour count, free-surface flag (eq 36-37). Default: surface when
// either n < beta1 n0 or N < beta2 N0 (Lee et al. 2011); `surface_both` requires both, as the
// thesis words it. With "both", wall particles at the water line with a number-density deficit
// but many neighbours stay in the PPE with a strongly negative source (suction) and the still
// tank blows up at dt = 3e-4. Dummy particles are never surface: they are outside the PPE.
void MPSBase::number_density_and_surface() {
  const std::size_t n = s_.size();
  n_.resize(n);
  count_n_.resize(n);
  surface_.resize(n);
  const double n_lim = p_.beta1 * lat_n_.n0, N_lim = p_.beta2 * lat_n_.N0;
  const double inv_n0 = 1.0 / lat_n_.n0;
  const bool both = p_.surface_both;
  int surf = 0;
  double nerr = 0;
#pragma omp parallel for schedule(static) reduction(+ : surf) reduction(max : nerr)
  for (std::size_t i = 0; i < n; ++i) {
    double ni = 0;
    for (std::int64_t k = nb_.n_start[i]; k < nb_.n_start[i + 1]; ++k) ni += nb_.n_w[k];
    const auto Ni = static_cast<std::int32_t>(nb_.n_start[i + 1] - nb_.n_start[i]);
    n_[i] = ni;
    count_n_[i] = Ni;
    const bool low_n = ni < n_lim, low_N = Ni < N_lim;
    const bool s = s_.kind[i] != DUMMY && (both ? (low_n && low_N) : (low_n || low_N));
    surface_[i] = s;
    if (s_.kind[i] == FLUID) {
      if (s) ++surf;
      else nerr = std::max(nerr, std::fabs(ni * inv_n0 - 1.0));
    }
  }
  last_surface_fluid_ = surf;
  last_n_error_ = nerr;
}

// dt = min(dt_max, cfl dp / v_max, 0.2 dp^2 / nu); the last steps before t_target are split
// evenly so that no step is much shorter than the others (the eq 34 number-density term scales
// with 1/dt^2). The weakly-compressible scheme (pressure = eos) is bound by the speed of sound
// too: cfl dp / (c0 + v_max), the CFL condition of its explicit step (thesis eq 38 in the MPS spacing).
double MPSBase::time_step(double t_target) const {
  const std::size_t n = s_.size();
  double v2max = 0;
#pragma omp parallel for schedule(static) reduction(max : v2max)
  for (std::size_t i = 0; i < n; ++i) {
    if (s_.kind[i] != FLUID) continue;
    v2max = std::max(v2max, s_.vx[i] * s_.vx[i] + s_.vy[i] * s_.vy[i]);
  }
  double dt = p_.dt_max;
  const double speed = (p_.pressure == MPSPressure::EOS ? p_.eos_c0 : 0.0) + std::sqrt(v2max);
  if (speed > 0) dt = std::min(dt, p_.cfl * p_.dp / speed);
  if (p_.nu > 0) dt = std::min(dt, 0.2 * p_.dp * p_.dp / p_.nu);
  // t_ accumulates round-off: a remainder within 1e-9 dt of dt is one step, not two half steps
  const double remaining = t_target - t_;
  if (remaining <= dt * (1.0 + 1e-9)) return remaining;
  if (remaining < 2.0 * dt) return 0.5 * remaining;
  return dt;
}

// u* = u + dt (nu lap u + g) for fluid (eq 27, Laplacian eq 10 with re_lap); walls keep the
// prescribed velocity, plus dt g with dummy_hydrostatic (their u* is then the velocity whose
// correction by the Neumann wall pressure gradient rho0 (g - a_w) gives back u_w + dt a_w).
// Wall and dummy neighbours enter the Laplacian with their velocity (no slip).
void MPSBase::explicit_step(double dt) {
  const std::size_t n = s_.size();
  ustar_x_.resize(n);
  ustar_y_.resize(n);
  const double c = laplacian_constant(p_.nu);
  const double wall_dvx = p_.dummy_hydrostatic ? dt * p_.gx : 0.0;
  const double wall_dvy = p_.dummy_hydrostatic ? dt * p_.gy : 0.0;
  const bool book = has_moving_walls_;
  double work = 0;  // energy budget: the moving walls' viscous work on the fluid
#pragma omp parallel for schedule(static) reduction(+ : work)
  for (std::size_t i = 0; i < n; ++i) {
    if (s_.kind[i] != FLUID) { ustar_x_[i] = s_.vx[i] + wall_dvx; ustar_y_[i] = s_.vy[i] + wall_dvy; continue; }
    const double vxi = s_.vx[i], vyi = s_.vy[i];
    double lx = 0, ly = 0, wv = 0;
    for (std::int64_t k = nb_.lap_start[i]; k < nb_.lap_start[i + 1]; ++k) {
      const std::size_t j = nb_.lap_j[k];
      const double w = nb_.lap_w[k];
      lx += (s_.vx[j] - vxi) * w;
      ly += (s_.vy[j] - vyi) * w;
      if (book && s_.kind[j] != FLUID) wv += ((s_.vx[j] - vxi) * s_.vx[j] + (s_.vy[j] - vyi) * s_.vy[j]) * w;
    }
    ustar_x_[i] = vxi + dt * (c * lx + p_.gx);
    ustar_y_[i] = vyi + dt * (c * ly + p_.gy);
    work += s_.mass[i] * dt * c * wv;
  }
  wall_work_ += work;
}

// Dirichlet pressure of the free-surface particles. Default P = 0 (thesis 2.7.2). With
// surface_extrapolation: the surface lies dp/2 beyond the particle's centre along its outward
// normal n (minus the number-density gradient direction), and the pressure there is 0, so
// P_s = max(0, -n . grad P) dp/2, with grad P the corrected gradient (Khayyer & Gotoh 2011) of the
// previous step's field (the particle's own previous P_s included) over its non-dummy neighbours
// (dry wall particles included: leaving them out here too cut the flume's MPS wave height from
// +1.2 % to -13 % of Biesel's).
// Where those neighbours do not span both directions (det M <= 1/4) P_s stays 0. Fluid only: a
// wall particle above the water line keeps 0.
void MPSBase::surface_pressure() {
  const std::size_t n = s_.size();
  if (!p_.surface_extrapolation) {  // stays all zero: (re)sized only when the store's size changes
    if (p_surface_.size() != n) p_surface_.assign(n, 0.0);
    return;
  }
  p_surface_.assign(n, 0.0);
  const double c_grad = gradient_constant(), half_dp = 0.5 * p_.dp;
  auto not_dummy = [this](std::size_t j) { return s_.kind[j] != DUMMY; };
#pragma omp parallel for schedule(static)
  for (std::size_t i = 0; i < n; ++i) {
    if (!surface_[i] || s_.kind[i] != FLUID) continue;
    const double pi = acting_pressure(i);
    const auto nrm = outward_normal(i);
    const double nn = std::hypot(nrm[0], nrm[1]);
    const auto m = moment_matrix(i, not_dummy);
    const double det = m[0] * m[2] - m[1] * m[1];
    if (!(det > 0.25) || !(nn > 0)) continue;
    const auto cm = mps::corrective_matrix(m[0], m[1], m[2]);
    const auto cg = corrected(cm, gradient_sum(i, not_dummy, [&](std::size_t j) { return acting_pressure(j) - pi; }));
    p_surface_[i] = std::max(0.0, -(nrm[0] * (c_grad * cg[0]) + nrm[1] * (c_grad * cg[1])) / nn) * half_dp;
  }
}

// PPE: A P = b with A = -lap (eq 10, re_lap; symmetric, positive definite when every connected
// set touches the surface) and b = -source + the known Dirichlet and ghost parts. Unknowns: fluid
// and wall particles off the free surface. Surface neighbours are Dirichlet (P = 0, or their
// extrapolated P_s: diagonal and right-hand side). Dummy neighbours are not unknowns. By default
// (the thesis) they do not enter the Laplacian, which the cut support then turns into a wall
// condition that only the number-density term closes. With dummy_hydrostatic they enter it as
// ghosts, P_d = P_i + rho0 (g - a_w) . (r_d - r_i): the Neumann condition dP/dn = rho0 (g - a_w) . n
// of the projection method, whose known part goes to the right-hand side (A stays symmetric).
void MPSBase::assemble_ppe(double dt) {
  surface_pressure();
  ppe_matrix(dt);
  ppe_source(dt);
}

void MPSBase::ppe_matrix(double dt) {
  const std::size_t n = s_.size();
  unknown_.assign(n, -1);
  row_particle_.clear();
  for (std::size_t i = 0; i < n; ++i) {
    if (s_.kind[i] != DUMMY && !surface_[i]) {
      unknown_[i] = static_cast<std::int32_t>(row_particle_.size());
      row_particle_.push_back(static_cast<std::int32_t>(i));
    }
  }
  const int nu = static_cast<int>(row_particle_.size());
  last_unknowns_ = nu;
  A_.resize(nu, nu);
  b_.resize(nu);
  x0_.resize(nu);
  // row sizes: the diagonal plus the unknown Laplacian neighbours
  std::vector<int>& row_nnz = row_nnz_;
  row_nnz.assign(static_cast<std::size_t>(nu) + 1, 0);
#pragma omp parallel for schedule(static)
  for (int r = 0; r < nu; ++r) {
    const std::size_t i = row_particle_[r];
    int c = 1;
    for (std::int64_t k = nb_.lap_start[i]; k < nb_.lap_start[i + 1]; ++k) c += unknown_[nb_.lap_j[k]] >= 0;
    row_nnz[r + 1] = c;
  }
  for (int r = 0; r < nu; ++r) row_nnz[r + 1] += row_nnz[r];
  A_.resizeNonZeros(row_nnz[nu]);
  int* outer_ptr = A_.outerIndexPtr();
  int* inner = A_.innerIndexPtr();
  double* val = A_.valuePtr();
  std::copy(row_nnz.begin(), row_nnz.end(), outer_ptr);

  const double c_lap = laplacian_constant(1.0);
  const double rho0 = p_.rho0;
  const bool ghosts = p_.dummy_hydrostatic;
  // artificial compressibility (MPSParams::compressibility): kappa on the diagonal, kappa P^k known
  const double kappa = p_.compressibility * rho0 / (dt * dt);
  if (ghosts) {  // g - a_w of every dummy, once per step (a_w costs a rigid-motion evaluation)
    ghost_gx_.resize(n);
    ghost_gy_.resize(n);
#pragma omp parallel for schedule(static)
    for (std::size_t i = 0; i < n; ++i) {
      double ax = 0.0, ay = 0.0;
      if (s_.kind[i] == DUMMY) wall_acceleration(i, ax, ay);
      ghost_gx_[i] = p_.gx - ax;
      ghost_gy_[i] = p_.gy - ay;
    }
  }
#pragma omp parallel for schedule(static)
  for (int r = 0; r < nu; ++r) {
    const std::size_t i = row_particle_[r];
    // Laplacian row (neighbours come in ascending store order, so columns are sorted)
    int pos = row_nnz[r];
    int diag_pos = -1;
    double diag = 0, dirichlet = 0;
    for (std::int64_t k = nb_.lap_start[i]; k < nb_.lap_start[i + 1]; ++k) {
      const std::size_t j = nb_.lap_j[k];
      if (s_.kind[j] == DUMMY) {
        if (ghosts)  // ghost P_j - P_i = rho0 (g - a_w) . (r_j - r_i), known: to the right-hand side
          dirichlet += c_lap * nb_.lap_w[k] * rho0 *
                       (ghost_gx_[j] * (s_.x[j] - s_.x[i]) + ghost_gy_[j] * (s_.y[j] - s_.y[i]));
        continue;
      }
      const double a = c_lap * nb_.lap_w[k];
      diag += a;
      const int uj = unknown_[j];
      if (uj < 0) { dirichlet += a * p_surface_[j]; continue; }
      if (diag_pos < 0 && uj > r) { diag_pos = pos++; }
      inner[pos] = uj;
      val[pos] = -a;
      ++pos;
    }
    if (diag_pos < 0) diag_pos = pos++;
    inner[diag_pos] = r;
    val[diag_pos] = diag;
    b_[r] = dirichlet;              // the known part; ppe_source subtracts the source
    if (kappa > 0.0) {
      val[diag_pos] += kappa;
      b_[r] += kappa * s_.p[i];
    }
    x0_[r] = acting_pressure(i);  // warm start
  }
}

// The source term of every PPE row, b_r = -source_i + (known part):
//   source_i = (1 - gamma) rho0/dt div u*_i + gamma rho0/dt^2 (n0 - n_i)/n0    (eq 34, Tanaka & Masunaga 2010)
//              [ - rho0/dt (|eps| D^k + |D^k| eps) ]                          (ECS, Khayyer & Gotoh 2011)
// with div u* from eq 9 or, with divergence = hs, -(1/n0) Dn/Dt (Khayyer & Gotoh 2009), all on re_n.
void MPSBase::ppe_source(double dt) {
  const int nu = last_unknowns_;
  const double c_div = gradient_constant();
  const double g = p_.relaxation, rho0 = p_.rho0, n0 = lat_n_.n0;
  const bool hs = p_.divergence == PPEDivergence::HS, ecs = p_.ecs;
#pragma omp parallel for schedule(static)
  for (int r = 0; r < nu; ++r) {
    const std::size_t i = row_particle_[r];
    double div = 0;
    if (hs) {
      div = -number_density_rate(i, ustar_x_, ustar_y_);  // div u* = -(1/n0) Dn/Dt (HS)
    } else {
      const double uxi = ustar_x_[i], uyi = ustar_y_[i];
      for (std::int64_t k = nb_.n_start[i]; k < nb_.n_start[i + 1]; ++k) {
        const std::size_t j = nb_.n_j[k];
        div += (ustar_x_[j] - uxi) * nb_.n_ex[k] + (ustar_y_[j] - uyi) * nb_.n_ey[k];
      }
      div *= c_div;
    }
    double rhs = (1.0 - g) * rho0 / dt * div + g * rho0 / (dt * dt) * (n0 - n_[i]) / n0;
    if (ecs) {  // error-compensating source (Khayyer & Gotoh 2011), with u^k and n^k of the step's start
      const double dk = number_density_rate(i, s_.vx, s_.vy), eps = n_[i] / n0 - 1.0;
      rhs -= rho0 / dt * (std::fabs(eps) * dk + std::fabs(dk) * eps);
    }
    b_[r] = -rhs + b_[r];
  }
}

void MPSBase::solve_ppe() {
  const int nu = last_unknowns_;
  if (nu == 0) {
    last_iters_ = 0;
    last_resid_ = 0;
    x_.resize(0);
  } else {
    x_ = Eigen::Map<const Eigen::VectorXd>(x0_.data(), nu);
    const bool ic = p_.preconditioner == PPEPreconditioner::IncompleteCholesky;
    if (ic) cg_ic_.compute(A_);
    const double bn = b_.norm();
    Eigen::VectorXd ax(nu);
    last_iters_ = 0;
    // CG stops on its recursive residual estimate; we accept on the true relative residual and
    // restart from the current iterate (at most 3 times) when round-off left it above ppe_tol.
    for (int attempt = 0; attempt < 4; ++attempt) {
      const int left = p_.ppe_max_iter - last_iters_;
      if (left <= 0) break;
      if (ic) {
        Eigen::VectorXd guess = x_;
        cg_ic_.setTolerance(p_.ppe_tol);
        cg_ic_.setMaxIterations(left);
        x_ = cg_ic_.solveWithGuess(b_, guess);
        last_iters_ += static_cast<int>(cg_ic_.iterations());
      } else {
        last_iters_ += mps::jacobi_pcg(A_, b_.data(), x_.data(), p_.ppe_tol, left, pcg_scratch_);
      }
      mps::spmv(A_, x_.data(), ax.data());
      last_resid_ = bn > 0 ? (b_ - ax).norm() / bn : ax.norm();
      if (!std::isfinite(last_resid_)) { last_resid_ = std::numeric_limits<double>::infinity(); break; }
      if (last_resid_ <= p_.ppe_tol) break;
    }
  }
  total_iters_ += last_iters_;
  interval_iters_max_ = std::max(interval_iters_max_, last_iters_);
  interval_resid_max_ = std::max(interval_resid_max_, last_resid_);
  const std::size_t n = s_.size();
  // the store keeps the PPE's solution; clip_negative_pressure acts where the velocity correction
  // reads it (acting_pressure), so outputs and time means see the unbiased field
#pragma omp parallel for schedule(static)
  for (std::size_t i = 0; i < n; ++i) s_.p[i] = unknown_[i] >= 0 ? x_[unknown_[i]] : p_surface_[i];
}

// u = u* - dt/rho0 grad P (eq 8 with re_n and P_min_i, the minimum over i and its fluid/wall
// neighbours, in place of P_i: the gradient then only pushes particles apart); x += u dt.
// With gradient = cmps the pair term is (P_i + P_j) - (P_min_i + P_min_j) (Khayyer & Gotoh 2008),
// antisymmetric in i, j. Dummy particles (P = 0 by convention, outside the PPE) and, unless
// gradient_dry_walls, dry wall particles (wall particles on the free surface) are left out of the
// gradient and P_min (in_gradient). With gradient_correction the sum is multiplied by the particle's
// corrective matrix (Khayyer & Gotoh 2011; mps::corrective_matrix).
void MPSBase::pressure_update(double dt) {
  const std::size_t n = s_.size();
  const double c = gradient_constant() * dt / p_.rho0;
  const bool cmps = p_.gradient == PressureGradient::CMPS;
  const bool correct = p_.gradient_correction;
  auto admit = [this](std::size_t j) { return in_gradient(j); };
  pmin_.resize(n);
  if (correct) { cxx_.assign(n, 1.0); cxy_.assign(n, 0.0); cyy_.assign(n, 1.0); }
#pragma omp parallel for schedule(static)
  for (std::size_t i = 0; i < n; ++i) {
    double pmin = acting_pressure(i);
    if (s_.kind[i] != DUMMY && (cmps || s_.kind[i] == FLUID))
      for (std::int64_t k = nb_.n_start[i]; k < nb_.n_start[i + 1]; ++k) {
        const std::size_t j = nb_.n_j[k];
        if (in_gradient(j)) pmin = std::min(pmin, acting_pressure(j));
      }
    pmin_[i] = pmin;
    if (correct && s_.kind[i] == FLUID) {  // over the gradient's neighbours (dummies left out)
      const auto m = moment_matrix(i, admit);
      const auto cm = mps::corrective_matrix(m[0], m[1], m[2]);
      cxx_[i] = cm[0]; cxy_[i] = cm[1]; cyy_[i] = cm[2];
    }
  }
  const bool book = has_moving_walls_;
  double work = 0;  // energy budget: the moving walls' pressure work on the fluid
#pragma omp parallel for schedule(static) reduction(+ : work)
  for (std::size_t i = 0; i < n; ++i) {
    if (s_.kind[i] != FLUID) continue;
    const double pmin = pmin_[i], pi = cmps ? acting_pressure(i) : 0.0;
    auto diff = [&](std::size_t j) {
      const double pj = acting_pressure(j);
      return cmps ? (pi + pj) - (pmin + pmin_[j]) : pj - pmin;
    };
    auto g = gradient_sum(i, admit, diff);
    if (book) {  // sum over wall j of the velocity change from j, (-c C g_j), times m_i v_j
      double wv = 0;
      for (std::int64_t k = nb_.n_start[i]; k < nb_.n_start[i + 1]; ++k) {
        const std::size_t j = nb_.n_j[k];
        if (s_.kind[j] == FLUID || !admit(j)) continue;
        double ux = s_.vx[j], uy = s_.vy[j];
        if (correct) { const auto cu = corrected({cxx_[i], cxy_[i], cyy_[i]}, {ux, uy}); ux = cu[0]; uy = cu[1]; }
        wv += diff(j) * (nb_.n_ex[k] * ux + nb_.n_ey[k] * uy);  // C symmetric: (C g_j) . v = g_j . (C v)
      }
      work -= s_.mass[i] * c * wv;
    }
    if (correct) g = corrected({cxx_[i], cxy_[i], cyy_[i]}, g);
    const double vx = ustar_x_[i] - c * g[0], vy = ustar_y_[i] - c * g[1];
    s_.vx[i] = vx;
    s_.vy[i] = vy;
    s_.x[i] += vx * dt;
    s_.y[i] += vy * dt;
  }
  wall_work_ += work;
}

// Particle shifting (Lind et al. 2012; in MPS form as in Jandaghian et al. 2021): dr_i = -D grad C_i,
// grad C_i = -(1/n0) sum_j (dw/dr) r_ij / r over all near neighbours (walls and dummies are
// material), D = shifting dp |u_i| dt. On and next to the free surface (a surface fluid particle
// among the neighbours) only the tangential part is kept (dr -= (dr . n) n, n the outward normal),
// so the cut support does not push particles out through the surface; |dr| <= 0.1 dp.
// Positions only: the velocity stays the particle's own (no Taylor correction).
void MPSBase::shift_particles(double dt) {
  const std::size_t n = s_.size();
  shift_x_.assign(n, 0.0);
  shift_y_.assign(n, 0.0);
  const double inv_n0 = 1.0 / lat_n_.n0, cap = 0.1 * p_.dp;
#pragma omp parallel for schedule(static)
  for (std::size_t i = 0; i < n; ++i) {
    if (s_.kind[i] != FLUID) continue;
    const double speed = std::hypot(s_.vx[i], s_.vy[i]);
    if (!(speed > 0)) continue;
    const double xi = s_.x[i], yi = s_.y[i];
    double cx = 0, cy = 0;
    for (std::int64_t k = nb_.n_start[i]; k < nb_.n_start[i + 1]; ++k) {
      const std::size_t j = nb_.n_j[k];
      const double dx = s_.x[j] - xi, dy = s_.y[j] - yi, r = std::hypot(dx, dy);
      if (!(r > 0)) continue;
      const double f = weight_n_dw(r) / r;
      cx -= f * dx;
      cy -= f * dy;
    }
    const double d = p_.shifting * p_.dp * speed * dt;
    double sx = -d * inv_n0 * cx, sy = -d * inv_n0 * cy;
    bool near_surface = surface_[i];
    for (std::int64_t k = nb_.n_start[i]; k < nb_.n_start[i + 1] && !near_surface; ++k) {
      const std::size_t j = nb_.n_j[k];
      near_surface = surface_[j] && s_.kind[j] == FLUID;
    }
    if (near_surface) {
      const auto nrm = outward_normal(i);
      const double nn = std::hypot(nrm[0], nrm[1]);
      if (nn > 0) {
        const double ux = nrm[0] / nn, uy = nrm[1] / nn, sn = sx * ux + sy * uy;
        sx -= sn * ux; sy -= sn * uy;
      }
    }
    const double len = std::hypot(sx, sy);
    if (len > cap) { sx *= cap / len; sy *= cap / len; }
    shift_x_[i] = sx;
    shift_y_[i] = sy;
  }
#pragma omp parallel for schedule(static)
  for (std::size_t i = 0; i < n; ++i) { s_.x[i] += shift_x_[i]; s_.y[i] += shift_y_[i]; }
}

// Dynamic stabilisation (Tsuruta, Khayyer & Gotoh 2013), see MPSParams::ds_distance. Pairs from the
// step's near list at their updated positions; increments gathered first, then applied (Jacobi).
void MPSBase::dynamic_stabilisation(double dt) {
  const std::size_t n = s_.size();
  shift_x_.assign(n, 0.0);
  shift_y_.assign(n, 0.0);
  const double l = p_.ds_distance * p_.dp, l2 = l * l, c = 0.5 * p_.ds_relaxation;
#pragma omp parallel for schedule(static)
  for (std::size_t i = 0; i < n; ++i) {
    if (s_.kind[i] != FLUID) continue;
    const double xi = s_.x[i], yi = s_.y[i];
    double dx_i = 0, dy_i = 0;
    for (std::int64_t k = nb_.n_start[i]; k < nb_.n_start[i + 1]; ++k) {
      const std::size_t j = nb_.n_j[k];
      const double dx = s_.x[j] - xi, dy = s_.y[j] - yi, r2 = dx * dx + dy * dy;
      if (!(r2 < l2) || !(r2 > 0)) continue;
      const double r = std::sqrt(r2), f = (s_.kind[j] == FLUID ? c : 2.0 * c) * (l - r) / r;
      dx_i -= f * dx;
      dy_i -= f * dy;
    }
    shift_x_[i] = dx_i;
    shift_y_[i] = dy_i;
  }
  const double inv_dt = 1.0 / dt;
#pragma omp parallel for schedule(static)
  for (std::size_t i = 0; i < n; ++i) {
    if (shift_x_[i] == 0.0 && shift_y_[i] == 0.0) continue;
    s_.x[i] += shift_x_[i]; s_.y[i] += shift_y_[i];
    s_.vx[i] += shift_x_[i] * inv_dt; s_.vy[i] += shift_y_[i] * inv_dt;
  }
}

std::vector<double> MPSBase::interpolate_pressure(const std::vector<double>& px, const std::vector<double>& py) {
  return interpolate_fluid_pressure(s_, cells_, p_.re_n, px, py,
                                    [this](std::size_t, double r) { return weight_n(r); });  // eq 7 weights
}

std::map<std::string, double> MPSBase::step_diagnostics() const {
  if (p_.pressure == MPSPressure::EOS) {
    // elastic energy of the linear state law, sum m c0^2 (rho/rho0 - 1)^2 / 2 (J/m): the part of the
    // total energy that compression stores, which kinetic plus potential energy leave out
    double e = 0;
    const double c2 = p_.eos_c0 * p_.eos_c0;
    for (std::size_t i = 0; i < s_.size(); ++i)
      if (s_.kind[i] == FLUID) { const double d = s_.rho[i] / p_.rho0 - 1.0; e += 0.5 * s_.mass[i] * c2 * d * d; }
    return {{"surface_particles", last_surface_fluid_},
            {"number_density_error_max", last_n_error_},
            {"elastic_energy", e},
            {"collisions", static_cast<double>(collision_count() - collisions_at_interval_start_)}};
  }
  return {{"ppe_iterations", last_iters_},
          {"ppe_residual", last_resid_},
          {"ppe_iterations_max", interval_iters_max_},
          {"ppe_residual_max", interval_resid_max_},
          {"ppe_iterations_total", total_iters_},
          {"ppe_unknowns", last_unknowns_},
          {"surface_particles", last_surface_fluid_},
          {"number_density_error_max", last_n_error_},
          {"collisions", static_cast<double>(collision_count() - collisions_at_interval_start_)}};
}

// ---- factory and operator checks -------------------------------------------------------------

std::size_t MPSBase::method_heap_bytes() const {
  auto nb_bytes = [](const MPSNeighbours& nb) {
    return (nb.n_start.capacity() + nb.lap_start.capacity()) * sizeof(std::int64_t) +
           (nb.n_j.capacity() + nb.lap_j.capacity()) * sizeof(std::int32_t) +
           (nb.n_w.capacity() + nb.n_ex.capacity() + nb.n_ey.capacity() + nb.lap_w.capacity()) * sizeof(double);
  };
  std::size_t b = nb_bytes(nb_);
  for (const auto& l : nb_local_) b += nb_bytes(l);
  for (const auto* v : {&n_, &p_by_id_, &ustar_x_, &ustar_y_, &x0_, &p_surface_, &shift_x_, &shift_y_, &pmin_, &cxx_, &cxy_, &cyy_, &ghost_gx_, &ghost_gy_}) b += v->capacity() * sizeof(double);  // p_by_id_: the base's sort scratch
  b += (count_n_.capacity() + unknown_.capacity() + row_particle_.capacity() + row_nnz_.capacity()) * sizeof(std::int32_t);
  b += surface_.capacity();
  b += static_cast<std::size_t>(A_.nonZeros()) * (sizeof(double) + sizeof(int)) +
       static_cast<std::size_t>(A_.outerSize() + 1) * sizeof(int);
  b += static_cast<std::size_t>(b_.size() + x_.size()) * sizeof(double);
  for (const auto* v : {&pcg_scratch_.r, &pcg_scratch_.z, &pcg_scratch_.p, &pcg_scratch_.q, &pcg_scratch_.inv_diag})
    b += v->capacity() * sizeof(double);
  return b;  // the incomplete-Cholesky factor (ppe_preconditioner=ic only) is not counted
}

std::unique_ptr<Solver> make_mps(const MPSParams& p, const std::string& weight) {
  if (weight == "sextic") return std::make_unique<MPS<mps::Sextic>>(p);
  if (weight == "koshizuka") return std::make_unique<MPS<mps::Koshizuka>>(p);
  if (weight == "gaussian") return std::make_unique<MPS<mps::Gaussian>>(p);
  throw std::invalid_argument("unknown MPS weight '" + weight + "' (allowed: sextic, koshizuka, gaussian)");
}

namespace mps {
namespace {

// Run f(i, j, r_ij = x_j - x_i components, w_ij) over all pairs within re (brute-force cell list).
template <class W, class F>
void for_pairs(const std::vector<double>& x, const std::vector<double>& y, const W& wf, F&& f) {
  const std::size_t n = x.size();
  if (y.size() != n) throw std::invalid_argument("x and y differ in length");
  if (n == 0) return;
  Box box{*std::min_element(x.begin(), x.end()) - wf.re, *std::max_element(x.begin(), x.end()) + wf.re,
          *std::min_element(y.begin(), y.end()) - wf.re, *std::max_element(y.begin(), y.end()) + wf.re};
  ParticleStore s;
  s.x = x; s.y = y;
  for (auto* v : {&s.vx, &s.vy, &s.rho, &s.mass, &s.x_ref, &s.y_ref, &s.vx_old, &s.vy_old, &s.rho_old})
    v->assign(n, 0.0);
  s.kind.assign(n, FLUID); s.group.assign(n, -1);
  s.id.resize(n); std::iota(s.id.begin(), s.id.end(), 0);
  CellList cl(box, wf.re);
  cl.sort_and_build(s);
  const double re2 = wf.re * wf.re;
  for (std::size_t i = 0; i < n; ++i) {
    cl.for_each_candidate(s.x[i], s.y[i], [&](std::size_t j) {
      if (j == i) return;
      const double dx = s.x[j] - s.x[i], dy = s.y[j] - s.y[i], r2 = dx * dx + dy * dy;
      if (r2 >= re2) return;
      f(static_cast<std::size_t>(s.id[i]), static_cast<std::size_t>(s.id[j]), dx, dy, wf.w(std::sqrt(r2)));
    });
  }
}

template <class W>
std::vector<double> laplacian_t(const std::vector<double>& x, const std::vector<double>& y,
                                const std::vector<double>& phi, double re, double dp, bool hl) {
  const W wf(re);
  const LatticeConstants c = lattice_constants(wf, dp);
  std::vector<double> out(x.size(), 0.0);
  for_pairs(x, y, wf, [&](std::size_t i, std::size_t j, double dx, double dy, double w) {
    out[i] += (phi[j] - phi[i]) * (hl ? hl_pair(wf, std::sqrt(dx * dx + dy * dy)) : w);
  });
  const double k = hl ? hl_laplacian_constant(c, 1.0) : laplacian_constant(c, 1.0);  // HL or eq 10
  for (auto& v : out) v *= k;
  return out;
}

template <class W>
std::vector<double> divergence_t(const std::vector<double>& x, const std::vector<double>& y,
                                 const std::vector<double>& ux, const std::vector<double>& uy, double re,
                                 double dp, bool hs) {
  const W wf(re);
  const LatticeConstants c = lattice_constants(wf, dp);
  std::vector<double> out(x.size(), 0.0);
  for_pairs(x, y, wf, [&](std::size_t i, std::size_t j, double dx, double dy, double w) {
    const double r2 = dx * dx + dy * dy, dot = (ux[j] - ux[i]) * dx + (uy[j] - uy[i]) * dy;
    out[i] += hs ? -wf.dw(std::sqrt(r2)) / std::sqrt(r2) * dot : dot * w / r2;  // HS: -(dw/dr)/r; eq 9: w/r^2
  });
  const double k = hs ? hs_divergence_constant(c) : kDim / c.n0;
  for (auto& v : out) v *= k;
  return out;
}

template <class W>
std::pair<std::vector<double>, std::vector<double>> gradient_t(const std::vector<double>& x, const std::vector<double>& y,
                                                               const std::vector<double>& phi, double re, double dp,
                                                               bool corrected) {
  const W wf(re);
  const LatticeConstants c = lattice_constants(wf, dp);
  const std::size_t n = x.size();
  std::vector<double> gx(n, 0.0), gy(n, 0.0), mxx(n, 0.0), mxy(n, 0.0), myy(n, 0.0);
  for_pairs(x, y, wf, [&](std::size_t i, std::size_t j, double dx, double dy, double w) {
    const double e = w / (dx * dx + dy * dy), f = (phi[j] - phi[i]) * e;  // eq 8
    gx[i] += f * dx;
    gy[i] += f * dy;
    mxx[i] += e * dx * dx; mxy[i] += e * dx * dy; myy[i] += e * dy * dy;  // moment matrix
  });
  const double k = kDim / c.n0;
  for (std::size_t i = 0; i < n; ++i) {
    gx[i] *= k; gy[i] *= k;
    if (!corrected) continue;
    const auto cm = corrective_matrix(k * mxx[i], k * mxy[i], k * myy[i]);
    const double ax = cm[0] * gx[i] + cm[1] * gy[i], ay = cm[1] * gx[i] + cm[2] * gy[i];
    gx[i] = ax; gy[i] = ay;
  }
  return {gx, gy};
}

}  // namespace

std::vector<double> laplacian(const std::vector<double>& x, const std::vector<double>& y,
                              const std::vector<double>& phi, double re, double dp, const std::string& weight,
                              const std::string& model) {
  if (phi.size() != x.size()) throw std::invalid_argument("phi and x differ in length");
  if (model != "eq10" && model != "hl") throw std::invalid_argument("unknown Laplacian '" + model + "' (allowed: eq10, hl)");
  const bool hl = model == "hl";
  if (weight == "sextic") return laplacian_t<Sextic>(x, y, phi, re, dp, hl);
  if (weight == "koshizuka") return laplacian_t<Koshizuka>(x, y, phi, re, dp, hl);
  if (weight == "gaussian") return laplacian_t<Gaussian>(x, y, phi, re, dp, hl);
  throw std::invalid_argument("unknown MPS weight '" + weight + "'");
}

std::vector<double> divergence(const std::vector<double>& x, const std::vector<double>& y,
                               const std::vector<double>& ux, const std::vector<double>& uy, double re, double dp,
                               const std::string& weight, const std::string& model) {
  if (ux.size() != x.size() || uy.size() != x.size()) throw std::invalid_argument("u and x differ in length");
  if (model != "eq9" && model != "hs") throw std::invalid_argument("unknown divergence '" + model + "' (allowed: eq9, hs)");
  const bool hs = model == "hs";
  if (weight == "sextic") return divergence_t<Sextic>(x, y, ux, uy, re, dp, hs);
  if (weight == "koshizuka") return divergence_t<Koshizuka>(x, y, ux, uy, re, dp, hs);
  if (weight == "gaussian") return divergence_t<Gaussian>(x, y, ux, uy, re, dp, hs);
  throw std::invalid_argument("unknown MPS weight '" + weight + "'");
}

std::pair<std::vector<double>, std::vector<double>> gradient(const std::vector<double>& x, const std::vector<double>& y,
                                                             const std::vector<double>& phi, double re, double dp,
                                                             const std::string& weight, bool corrected) {
  if (phi.size() != x.size()) throw std::invalid_argument("phi and x differ in length");
  if (weight == "sextic") return gradient_t<Sextic>(x, y, phi, re, dp, corrected);
  if (weight == "koshizuka") return gradient_t<Koshizuka>(x, y, phi, re, dp, corrected);
  if (weight == "gaussian") return gradient_t<Gaussian>(x, y, phi, re, dp, corrected);
  throw std::invalid_argument("unknown MPS weight '" + weight + "'");
}

std::vector<double> lattice_constants(double re, double dp, const std::string& weight) {
  LatticeConstants c;
  if (weight == "sextic") c = lattice_constants(Sextic(re), dp);
  else if (weight == "koshizuka") c = lattice_constants(Koshizuka(re), dp);
  else if (weight == "gaussian") c = lattice_constants(Gaussian(re), dp);
  else throw std::invalid_argument("unknown MPS weight '" + weight + "'");
  return {c.n0, c.lambda0, static_cast<double>(c.N0)};
}

}  // namespace mps
}  // namespace pcbench
