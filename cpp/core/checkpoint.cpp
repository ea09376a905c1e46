// Solver::checkpoint / Solver::restore: the complete solver state as named arrays of doubles
// (integer arrays and scalars converted exactly: ids and step counts stay below 2^53).
#include <cmath>
#include <iterator>
#include <stdexcept>

#include "core/solver.hpp"

namespace pcbench {

namespace {

template <class T>
std::vector<double> to_doubles(const std::vector<T>& a) {
  return std::vector<double>(a.begin(), a.end());
}

const std::vector<double>& entry(const Solver::StateMap& state, const std::string& key) {
  const auto it = state.find(key);
  if (it == state.end()) throw std::invalid_argument("restore: the checkpoint has no '" + key + "'");
  return it->second;
}

double scalar(const Solver::StateMap& state, const std::string& key) {
  const auto& v = entry(state, key);
  if (v.size() != 1)
    throw std::invalid_argument("restore: '" + key + "' has " + std::to_string(v.size()) +
                                " values; allowed: 1");
  return v[0];
}

/// An integer-valued entry of `n` values in [lo, hi], converted to T.
template <class T>
std::vector<T> integers(const Solver::StateMap& state, const std::string& key, std::size_t n, double lo,
                        double hi) {
  const auto& v = entry(state, key);
  if (v.size() != n)
    throw std::invalid_argument("restore: '" + key + "' has " + std::to_string(v.size()) +
                                " values; allowed: " + std::to_string(n) + " (this solver's particles)");
  std::vector<T> out(n);
  for (std::size_t i = 0; i < n; ++i) {
    if (!(v[i] >= lo && v[i] <= hi) || v[i] != std::floor(v[i]))
      throw std::invalid_argument("restore: '" + key + "' holds " + std::to_string(v[i]) +
                                  "; allowed: integers in [" + std::to_string(static_cast<long long>(lo)) +
                                  ", " + std::to_string(static_cast<long long>(hi)) + "]");
    out[i] = static_cast<T>(v[i]);
  }
  return out;
}

}  // namespace

Solver::StateMap Solver::checkpoint() const {
  StateMap state;
  state["x"] = s_.x; state["y"] = s_.y; state["vx"] = s_.vx; state["vy"] = s_.vy;
  state["rho"] = s_.rho; state["mass"] = s_.mass; state["x_ref"] = s_.x_ref; state["y_ref"] = s_.y_ref;
  state["vx_old"] = s_.vx_old; state["vy_old"] = s_.vy_old; state["rho_old"] = s_.rho_old;
  state["p"] = s_.p;  // MPS warm-starts its pressure solve from it
  state["kind"] = to_doubles(s_.kind);
  state["group"] = to_doubles(s_.group);
  state["id"] = to_doubles(s_.id);
  state["t"] = {t_};
  state["dt"] = {dt_};
  state["step"] = {static_cast<double>(step_)};
  state["collision_count"] = {static_cast<double>(collision_->count())};
  state["collision_impulse"] = collision_->impulse();
  // fluid particles removed after leaving the domain (empty unless parts_out_max > 0)
  state["out_id"] = to_doubles(out_.id);
  state["out_x"] = out_.x; state["out_y"] = out_.y; state["out_vx"] = out_.vx; state["out_vy"] = out_.vy;
  state["out_rho"] = out_.rho; state["out_mass"] = out_.mass; state["out_t"] = out_.t;
  // the energy budget's accumulators, so that a resumed run's budget continues
  for (const auto& [name, e] : energy_exchange_) state["energy_" + name] = {e};
  state["wall_work"] = {wall_work_};
  state["energy_start"] = {energy_start_};
  method_checkpoint(state);
  return state;
}

void Solver::restore(const StateMap& state) {
  const std::size_t n_case = n_created_;
  if (s_.size() != n_case)
    throw std::invalid_argument("restore: this solver has already removed particles; allowed: a solver "
                                "fresh from its case");
  // check everything before changing anything
  const std::size_t n = entry(state, "x").size();  // particles in the store at the checkpoint
  const bool has_out = state.count("out_id") > 0;  // absent in checkpoints without removals
  const std::size_t n_out = has_out ? entry(state, "out_id").size() : 0;
  if (n + n_out != n_case)
    throw std::invalid_argument("restore: the checkpoint holds " + std::to_string(n) + " particles and " +
                                std::to_string(n_out) + " removed ones; allowed: " + std::to_string(n_case) +
                                " in all (this solver's case)");
  const char* names[] = {"x", "y", "vx", "vy", "rho", "mass", "x_ref", "y_ref", "vx_old", "vy_old", "rho_old", "p"};
  std::vector<double>* arrays[] = {&s_.x, &s_.y, &s_.vx, &s_.vy, &s_.rho, &s_.mass, &s_.x_ref, &s_.y_ref,
                                   &s_.vx_old, &s_.vy_old, &s_.rho_old, &s_.p};
  for (std::size_t k = 0; k < std::size(names); ++k) {
    const bool ref = k == 6 || k == 7;
    const std::size_t want = ref && !has_moving_walls_ ? 0 : n;
    const auto& v = entry(state, names[k]);
    if (v.size() != want)
      throw std::invalid_argument(std::string("restore: '") + names[k] + "' has " + std::to_string(v.size()) +
                                  " values; allowed: " + std::to_string(want) + " (the checkpoint's particles" +
                                  (ref ? "; empty without moving walls)" : ")"));
  }
  const char* out_names[] = {"out_x", "out_y", "out_vx", "out_vy", "out_rho", "out_mass", "out_t"};
  if (has_out)
    for (const char* key : out_names)
      if (entry(state, key).size() != n_out)
        throw std::invalid_argument(std::string("restore: '") + key + "' has " +
                                    std::to_string(entry(state, key).size()) + " values; allowed: " +
                                    std::to_string(n_out) + " (as many as out_id)");
  const double max_id = static_cast<double>(n_case) - 1;
  auto kind = integers<std::uint8_t>(state, "kind", n, 0, DUMMY);
  auto group = integers<std::int32_t>(state, "group", n, -1, static_cast<double>(groups_.size()) - 1);
  auto id = integers<std::int64_t>(state, "id", n, 0, max_id);
  auto out_id = has_out ? integers<std::int64_t>(state, "out_id", n_out, 0, max_id) : std::vector<std::int64_t>{};
  // the same particles as this solver's case: every id once, with its kind and wall group;
  // removed ones were fluid
  std::vector<std::size_t> now_at(n_case);
  for (std::size_t i = 0; i < n_case; ++i) now_at[static_cast<std::size_t>(s_.id[i])] = i;
  std::vector<std::uint8_t> seen(n_case, 0);
  auto claim = [&](std::int64_t pid) {
    const auto k = static_cast<std::size_t>(pid);
    if (seen[k]) throw std::invalid_argument("restore: particle id " + std::to_string(k) + " appears twice");
    seen[k] = 1;
    return now_at[k];
  };
  for (std::size_t i = 0; i < n; ++i) {
    const std::size_t j = claim(id[i]);
    if (kind[i] != s_.kind[j] || group[i] != s_.group[j])
      throw std::invalid_argument("restore: particle id " + std::to_string(id[i]) +
                                  " has another kind or wall group than in this solver's case");
  }
  for (std::size_t i = 0; i < n_out; ++i)
    if (s_.kind[claim(out_id[i])] != FLUID)
      throw std::invalid_argument("restore: removed particle id " + std::to_string(out_id[i]) +
                                  " is not a fluid particle of this solver's case");
  const double step = scalar(state, "step"), collisions = scalar(state, "collision_count");
  const double t = scalar(state, "t"), dt = scalar(state, "dt");

  for (std::size_t k = 0; k < std::size(names); ++k) *arrays[k] = entry(state, names[k]);
  s_.kind = std::move(kind);
  s_.group = std::move(group);
  s_.id = std::move(id);
  for (auto* v : {&s_.cs, &s_.ax, &s_.ay, &s_.drho, &s_.xsph_vx, &s_.xsph_vy, &s_.mu_max, &s_.x_start, &s_.y_start})
    if (!v->empty()) v->assign(n, 0.0);  // rates: recomputed by the next step
  out_ = RemovedParticles{};
  if (has_out) {
    out_.id = std::move(out_id);
    out_.x = entry(state, "out_x"); out_.y = entry(state, "out_y");
    out_.vx = entry(state, "out_vx"); out_.vy = entry(state, "out_vy");
    out_.rho = entry(state, "out_rho"); out_.mass = entry(state, "out_mass"); out_.t = entry(state, "out_t");
  }
  t_ = t;
  dt_ = dt;
  energy_exchange_.clear();  // absent in checkpoints written before the energy budget: zero
  for (const auto& [key, v] : state)
    if (key.rfind("energy_", 0) == 0 && key != "energy_start" && v.size() == 1) energy_exchange_[key.substr(7)] = v[0];
  if (state.count("energy_start") && state.at("energy_start").size() == 1) energy_start_ = state.at("energy_start")[0];
  wall_work_ = state.count("wall_work") && state.at("wall_work").size() == 1 ? state.at("wall_work")[0] : 0.0;
  step_ = static_cast<std::int64_t>(step);
  // the impulse is a diagnostic: absent from older checkpoints, restarted from zero then
  const auto imp = state.find("collision_impulse");
  collision_->set_state(static_cast<std::int64_t>(collisions),
                        imp != state.end() && imp->second.size() == 2 * groups_.size() ? imp->second
                                                                                       : std::vector<double>{});
  method_restore(state);

  // Rebuild the neighbour index, carrying p by particle (the sort does not move rate arrays).
  // The sort is stable, so the next step's own sort gives the same order as without this one.
  sort_keeping_pressure();
}

}  // namespace pcbench
