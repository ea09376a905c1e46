#include "core/solver.hpp"

#include <cmath>
#include <stdexcept>

#include "core/kernels.hpp"

namespace pcbench {

void Solver::set_particles(std::vector<double> x, std::vector<double> y, std::vector<double> vx,
                           std::vector<double> vy, std::vector<double> rho, std::vector<double> mass,
                           std::vector<std::uint8_t> kind, std::vector<std::int32_t> group) {
  const std::size_t n = x.size();
  for (auto* v : {&y, &vx, &vy, &rho, &mass})
    if (v->size() != n) throw std::invalid_argument("set_particles: arrays of different length");
  if (kind.size() != n || group.size() != n) throw std::invalid_argument("set_particles: arrays of different length");
  for (std::size_t i = 0; i < n; ++i) {
    if (kind[i] != FLUID && (group[i] < 0 || group[i] >= static_cast<int>(groups_.size())))
      throw std::invalid_argument("set_particles: wall particle refers to an undefined wall group");
  }
  s_.x = std::move(x); s_.y = std::move(y); s_.vx = std::move(vx); s_.vy = std::move(vy);
  s_.rho = std::move(rho); s_.mass = std::move(mass); s_.kind = std::move(kind); s_.group = std::move(group);
  has_moving_walls_ = false;
  for (const auto& g : groups_) has_moving_walls_ = has_moving_walls_ || g.motion.moving();
  // reference positions only where walls move (16 bytes per particle otherwise unused)
  if (has_moving_walls_) { s_.x_ref = s_.x; s_.y_ref = s_.y; }
  else { std::vector<double>().swap(s_.x_ref); std::vector<double>().swap(s_.y_ref); }
  s_.vx_old = s_.vx; s_.vy_old = s_.vy; s_.rho_old = s_.rho;
  s_.id.resize(n);
  for (std::size_t i = 0; i < n; ++i) s_.id[i] = static_cast<std::int64_t>(i);
  n_created_ = n;
  n_fluid_created_ = 0;
  for (std::size_t i = 0; i < n; ++i) n_fluid_created_ += s_.kind[i] == FLUID;
  out_ = RemovedParticles{};
  energy_exchange_.clear();
  wall_work_ = 0;
  collision_->reset_impulse(groups_.size());
  s_.resize_rates();
  group_kin_.assign(groups_.size(), RigidKinematics{});
  apply_wall_motion(t_);  // wall velocities at the start (a motion may start moving)
  energy_start_ = fluid_mechanical_energy();
  release_unused_arrays();
}

AdvanceResult Solver::advance(double t_target, std::int64_t max_steps) {
  AdvanceResult res;
  begin_advance();
  while (t_ < t_target - 1e-12 && res.steps < max_steps) {
    StepStatus st = take_step(t_target);
    ++res.steps;
    if (st.ok) {
      ScopedPhase ph(timers_, "check");
      std::int64_t n_left = 0;
      st = check_state(rho0_, max_density_deviation_, n_left);
      if (st.ok && n_left > 0) st = remove_left_particles(rho0_, max_density_deviation_);
    }
    if (!st.ok) { res.status = st; break; }
  }
  res.t = t_;
  return res;
}

void Solver::end_step(double dt) {
  t_ += dt;
  dt_ = dt;
  ++step_;
  apply_wall_motion(t_);
  // the energy budget: one sum of the fluid's energy before the first stage that acts and one
  // after each (the wall motion and after_wall_motion, e.g. Shepard's density filter, leave it as
  // it is); a regulariser that does not act this step costs neither
  double e = 0.0;
  bool have_e = false;
  auto energy_before = [&] {
    if (!have_e) { e = fluid_mechanical_energy(); have_e = true; }
    return e;
  };
  if constexpr (kOptionalTermsCompiled) {
    RegulariserContext ctx{s_, cells_, groups_, dp_, dt};
    for (auto& r : regularisers_) {
      if (!r->acts_at(step_)) {
        energy_exchange_[r->name()];  // its budget line exists from the first step on
        continue;
      }
      ScopedPhase ph(timers_, r->name());
      const double before = energy_before();
      r->apply(ctx);
      e = book_energy(r->name(), before);
    }
  }
  after_wall_motion(dt);
  for (auto& m : modifiers_) {
    ScopedPhase ph(timers_, m->name());
    const double before = energy_before();
    m->apply(s_, t_, dt);
    e = book_energy(m->name(), before);
  }
}

void Solver::apply_wall_motion(double t) {
  if (!has_moving_walls_) return;
  for (std::size_t g = 0; g < groups_.size(); ++g) group_kin_[g] = groups_[g].motion.at(t);
  const std::size_t n = s_.size();
#pragma omp parallel for schedule(static)
  for (std::size_t i = 0; i < n; ++i) {
    if (s_.kind[i] == FLUID) continue;
    const std::size_t g = static_cast<std::size_t>(s_.group[i]);
    const PointMotion pm = point_motion(groups_[g].motion, group_kin_[g], s_.x_ref[i], s_.y_ref[i]);
    s_.x[i] = pm.x; s_.y[i] = pm.y;
    s_.vx[i] = pm.vx; s_.vy[i] = pm.vy;
  }
}

void Solver::sort_keeping_pressure() {
  const std::size_t n = s_.size();
  p_by_id_.resize(n_created_);
  for (std::size_t i = 0; i < n; ++i) p_by_id_[s_.id[i]] = s_.p[i];
  cells_.sort_and_build(s_);
  for (std::size_t i = 0; i < n; ++i) s_.p[i] = p_by_id_[s_.id[i]];
}

std::vector<double> Solver::fluid_fraction(const std::vector<double>& px, const std::vector<double>& py,
                                           double h_factor) {
  if (px.size() != py.size()) throw std::invalid_argument("fluid_fraction: px and py differ in length");
  sort_keeping_pressure();
  const double h = h_factor * dp_;
  if (2.0 * h > cells_.cell_size() * cells_.reach() * (1.0 + 1e-9))
    throw std::invalid_argument("fluid_fraction: kernel support 2h exceeds the neighbour search reach");
  const kernels::Wendland k(h);
  const double r2max = 4.0 * h * h, inv_rho0 = 1.0 / rho0_;
  std::vector<double> out(px.size(), 0.0);
#pragma omp parallel for schedule(dynamic, 16)
  for (std::size_t q = 0; q < px.size(); ++q) {
    double phi = 0;
    cells_.for_each_candidate(px[q], py[q], [&](std::size_t j) {
      if (s_.kind[j] != FLUID) return;
      const double dx = px[q] - s_.x[j], dy = py[q] - s_.y[j], r2 = dx * dx + dy * dy;
      if (r2 >= r2max) return;
      phi += s_.mass[j] * inv_rho0 * k.W(std::sqrt(r2));
    });
    out[q] = phi;
  }
  return out;
}

StepStatus Solver::check_state(double rho0, double max_dev, std::int64_t& n_left) const {
  const std::size_t n = s_.size();
  const bool may_remove = parts_out_max_ > 0.0;
  std::int64_t bad = -1;  // largest bad index, found in parallel
  std::int64_t left = 0;  // fluid particles outside the domain that the policy removes
#pragma omp parallel for schedule(static) reduction(max : bad) reduction(+ : left)
  for (std::size_t i = 0; i < n; ++i) {
    const bool finite = std::isfinite(s_.x[i]) && std::isfinite(s_.y[i]) && std::isfinite(s_.vx[i]) &&
                        std::isfinite(s_.vy[i]) && std::isfinite(s_.rho[i]);
    const bool inside = domain_.contains(s_.x[i], s_.y[i]);
    const bool dens = s_.kind[i] != FLUID || std::fabs(s_.rho[i] / rho0 - 1.0) <= max_dev;
    if (finite && !(inside && dens) && may_remove && s_.kind[i] == FLUID) { ++left; continue; }
    if (!(finite && inside && dens)) bad = std::max<std::int64_t>(bad, static_cast<std::int64_t>(i));
  }
  n_left = left;
  StepStatus st;
  if (bad < 0) return st;
  const std::size_t i = static_cast<std::size_t>(bad);
  st.ok = false;
  st.particle = s_.id[i];
  st.x = s_.x[i]; st.y = s_.y[i]; st.t = t_; st.step = step_;
  const bool finite = std::isfinite(s_.x[i]) && std::isfinite(s_.y[i]) && std::isfinite(s_.vx[i]) &&
                      std::isfinite(s_.vy[i]) && std::isfinite(s_.rho[i]);
  if (!finite) { st.reason = "nan"; st.value = std::numeric_limits<double>::quiet_NaN(); }
  else if (!domain_.contains(s_.x[i], s_.y[i])) { st.reason = "domain"; st.value = 0; }
  else { st.reason = "density"; st.value = s_.rho[i] / rho0 - 1.0; }
  return st;
}

StepStatus Solver::remove_left_particles(double rho0, double max_dev) {
  const std::size_t n = s_.size();
  std::vector<std::uint8_t> keep(n, 1);
  std::size_t last = n;
  for (std::size_t i = 0; i < n; ++i) {
    if (s_.kind[i] != FLUID) continue;
    if (domain_.contains(s_.x[i], s_.y[i]) && std::fabs(s_.rho[i] / rho0 - 1.0) <= max_dev) continue;
    keep[i] = 0;
    last = i;
    energy_exchange_["parts_out"] -= s_.mass[i] * (0.5 * (s_.vx[i] * s_.vx[i] + s_.vy[i] * s_.vy[i]) -
                                                   gx_ * s_.x[i] - gy_ * s_.y[i]);
    out_.id.push_back(s_.id[i]);
    out_.x.push_back(s_.x[i]); out_.y.push_back(s_.y[i]);
    out_.vx.push_back(s_.vx[i]); out_.vy.push_back(s_.vy[i]);
    out_.rho.push_back(s_.rho[i]); out_.mass.push_back(s_.mass[i]);
    out_.t.push_back(t_);
  }
  StepStatus st;
  if (last == n) return st;
  st.particle = s_.id[last];
  st.x = s_.x[last]; st.y = s_.y[last];
  s_.compact(keep);
  sort_keeping_pressure();  // the neighbour index held the removed particles
  const double share = n_fluid_created_ ? static_cast<double>(out_.size()) / n_fluid_created_ : 1.0;
  if (share > parts_out_max_) {
    st.ok = false;
    st.reason = "parts_out";
    st.value = share;
    st.t = t_; st.step = step_;
  } else {
    st.particle = -1; st.x = st.y = 0;
  }
  return st;
}

}  // namespace pcbench
