// Collision model (thesis eq 35; Lee et al. 2011, MPS): when a fluid particle i comes closer than
// a*dp to a neighbour j while approaching it, the normal relative velocity is reversed with
// restitution b, shared between the two equal-mass particles:
//   v_i' = v_i - (1 + b)/2 ((v_i - v_j) . e_ij) e_ij,  e_ij = (x_j - x_i)/|x_j - x_i|.
// Against a wall group with collision_rigid the wall is a body of infinite mass (the impulse law
// of a rigid-body collision with restitution b): v_i' = v_i - (1 + b) ((v_i - v_w) . e_iw) e_iw.
// Wall neighbours take (a, b) of their wall group; fluid neighbours take (fluid_a, fluid_b)
// (MPS uses fluid-fluid collisions, SPH passes fluid_a = 0). Velocity changes are gathered first
// (Jacobi) so the result does not depend on thread order; positions move by dv * dt.
// The momentum a fluid particle gives up to a wall particle, m_i (1 + b)/2 v_n e_ij, is added to
// the wall group's collision impulse: the part of the wall load the model carries (it is not in
// the wall pressure).
#pragma once
#include <cmath>
#include <cstdint>
#include <utility>
#include <vector>

#include "core/cell_list.hpp"
#include "core/particles.hpp"
#include "core/regulariser.hpp"
#include "walls/motion.hpp"

namespace pcbench {

struct CollisionScratch {
  std::vector<double> dvx, dvy;
  std::vector<std::uint8_t> near_wall;
};

/// Without fluid-fluid collisions (SPH), only fluid particles within a*dp of a colliding wall
/// particle can collide: flag them from the (fewer) wall particles' side first.
inline void flag_near_walls(const ParticleStore& s, const CellList& cells,
                            const std::vector<WallGroup>& groups, double dp, std::vector<std::uint8_t>& near) {
  const std::size_t n = s.size();
  near.assign(n, 0);
#pragma omp parallel for schedule(dynamic, 256)
  for (std::size_t j = 0; j < n; ++j) {
    if (s.kind[j] == FLUID) continue;
    const double ra = groups[s.group[j]].collision_a * dp;
    if (ra <= 0.0) continue;
    const double xj = s.x[j], yj = s.y[j];
    cells.for_each_candidate(xj, yj, [&](std::size_t i) {
      if (s.kind[i] != FLUID) return;
      const double dx = s.x[i] - xj, dy = s.y[i] - yj;
      if (dx * dx + dy * dy < ra * ra) {
#pragma omp atomic write
        near[i] = 1;
      }
    });
  }
}

/// Returns the number of particle pairs that collided in this call; adds the impulse the fluid
/// gave each wall group to impulse[2 g], impulse[2 g + 1] (x, y; N s per unit width in 2D).
inline std::int64_t apply_collisions(ParticleStore& s, const CellList& cells,
                                     const std::vector<WallGroup>& groups, double dp, double dt,
                                     double fluid_a, double fluid_b, CollisionScratch& scr,
                                     std::vector<double>& impulse) {
  const std::size_t n = s.size();
  impulse.resize(2 * groups.size(), 0.0);
  const int ng2 = static_cast<int>(impulse.size());
  double* __restrict acc = impulse.data();
  scr.dvx.assign(n, 0.0);
  scr.dvy.assign(n, 0.0);
  const bool wall_only = fluid_a <= 0.0;
  if (wall_only) flag_near_walls(s, cells, groups, dp, scr.near_wall);
  std::int64_t hits = 0;
#pragma omp parallel for schedule(dynamic, 256) reduction(+ : hits, acc[:ng2])
  for (std::size_t i = 0; i < n; ++i) {
    if (s.kind[i] != FLUID || (wall_only && !scr.near_wall[i])) continue;
    const double xi = s.x[i], yi = s.y[i], vxi = s.vx[i], vyi = s.vy[i];
    double dvx = 0, dvy = 0;
    cells.for_each_candidate(xi, yi, [&](std::size_t j) {
      if (j == i) return;
      double a, b, share = 0.5;  // share of (1 + b) v_n that i takes: equal masses
      if (s.kind[j] == FLUID) { a = fluid_a; b = fluid_b; }
      else {
        const WallGroup& g = groups[s.group[j]];
        a = g.collision_a; b = g.collision_b;
        if (g.collision_rigid) share = 1.0;  // the wall as an infinite mass
      }
      if (a <= 0.0) return;
      const double ex = s.x[j] - xi, ey = s.y[j] - yi, r2 = ex * ex + ey * ey;
      const double ra = a * dp;
      if (r2 >= ra * ra || r2 <= 0.0) return;
      const double r = std::sqrt(r2);
      const double vn = ((vxi - s.vx[j]) * ex + (vyi - s.vy[j]) * ey) / r;  // > 0: approaching
      if (vn <= 0.0) return;
      const double k = share * (1.0 + b) * vn / r;  // eq 35
      dvx -= k * ex; dvy -= k * ey;
      if (s.kind[j] != FLUID) {  // the wall takes the momentum the fluid particle gives up
        const std::size_t g2 = 2 * static_cast<std::size_t>(s.group[j]);
        acc[g2] += s.mass[i] * k * ex; acc[g2 + 1] += s.mass[i] * k * ey;
      }
      ++hits;
    });
    scr.dvx[i] = dvx; scr.dvy[i] = dvy;
  }
#pragma omp parallel for schedule(static)
  for (std::size_t i = 0; i < n; ++i) {
    if (s.kind[i] != FLUID) continue;
    s.vx[i] += scr.dvx[i]; s.vy[i] += scr.dvy[i];
    s.x[i] += scr.dvx[i] * dt; s.y[i] += scr.dvy[i] * dt;
  }
  return hits;
}

/// The collision model as an end-of-step regulariser: fluid-fluid collisions with (fluid_a,
/// fluid_b) when fluid_a > 0 (MPS), wall collisions with each group's own (a, b). Keeps the
/// cumulative count of colliding pairs and the impulse each wall group received.
class CollisionModel final : public Regulariser {
 public:
  const char* name() const override { return "collision"; }
  void apply(RegulariserContext& c) override {
    count_ += apply_collisions(c.s, c.cells, c.groups, c.dp, c.dt, fluid_a_, fluid_b_, scratch_, impulse_);
  }
  std::size_t heap_bytes() const override {
    return (scratch_.dvx.capacity() + scratch_.dvy.capacity()) * sizeof(double) + scratch_.near_wall.capacity();
  }
  void set_fluid(double a, double b) { fluid_a_ = a; fluid_b_ = b; }
  /// Zero impulse for each of n_groups wall groups (a new particle set).
  void reset_impulse(std::size_t n_groups) { impulse_.assign(2 * n_groups, 0.0); }
  std::int64_t count() const { return count_; }
  const std::vector<double>& impulse() const { return impulse_; }
  /// Restore from a checkpoint (an empty impulse restarts it from zero at the next call).
  void set_state(std::int64_t count, std::vector<double> impulse) { count_ = count; impulse_ = std::move(impulse); }

 private:
  double fluid_a_ = 0.0, fluid_b_ = 0.0;
  std::int64_t count_ = 0;
  std::vector<double> impulse_;   ///< per wall group (x, y), cumulative
  CollisionScratch scratch_;
};

}  // namespace pcbench
