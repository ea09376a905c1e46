// Particle store: structure of arrays shared by every method (SPH, MPS).
#pragma once
#include <cstdint>
#include <vector>
#include <cstddef>

namespace pcbench {

/// What a particle is. Fluid moves by the equations of motion; wall particles carry the wall
/// condition (DBC density, Adami pressure, MPS PPE); dummy particles are outer wall layers
/// that only complete the kernel support (MPS keeps them out of the PPE).
enum Kind : std::uint8_t { FLUID = 0, WALL = 1, DUMMY = 2 };

/// Structure of arrays. Arrays listed in `for_each_persistent` are reordered together when the
/// store is sorted by cell; the rest are rates recomputed every step.
struct ParticleStore {
  // persistent state
  std::vector<double> x, y, vx, vy, rho, mass;
  std::vector<double> x_ref, y_ref;          ///< position at t = 0 (for wall motion); empty without moving walls
  std::vector<double> vx_old, vy_old, rho_old; ///< integrator memory (Verlet k-1 / PC start of step)
  std::vector<std::uint8_t> kind;
  std::vector<std::int32_t> group;           ///< wall group index (-1 for fluid)
  std::vector<std::int64_t> id;              ///< stable particle id (order of creation)
  // derived / rates (not reordered)
  std::vector<double> p, cs, ax, ay, drho, xsph_vx, xsph_vy, mu_max, x_start, y_start;

  std::size_t size() const { return x.size(); }

  /// Heap bytes held by the arrays (capacity).
  std::size_t heap_bytes() const {
    std::size_t b = kind.capacity() + group.capacity() * sizeof(std::int32_t) + id.capacity() * sizeof(std::int64_t);
    for (const auto* v : {&x, &y, &vx, &vy, &rho, &mass, &x_ref, &y_ref, &vx_old, &vy_old, &rho_old,
                          &p, &cs, &ax, &ay, &drho, &xsph_vx, &xsph_vy, &mu_max, &x_start, &y_start})
      b += v->capacity() * sizeof(double);
    return b;
  }

  template <class F> void for_each_persistent_double(F&& f) {
    f(x); f(y); f(vx); f(vy); f(rho); f(mass); f(x_ref); f(y_ref); f(vx_old); f(vy_old); f(rho_old);
  }

  void resize_rates() {
    const std::size_t n = size();
    for (auto* v : {&p, &cs, &ax, &ay, &drho, &xsph_vx, &xsph_vy, &mu_max, &x_start, &y_start}) v->assign(n, 0.0);
  }

  /// Drop the particles with keep[i] == 0, keeping the order of the rest: every array of the
  /// store's length (persistent and rate; p carries the MPS warm start) shrinks with it, arrays a
  /// case does not use stay empty.
  void compact(const std::vector<std::uint8_t>& keep) {
    const std::size_t n = size();
    auto shrink = [&](auto& a) {
      if (a.size() != n) return;
      std::size_t k = 0;
      for (std::size_t i = 0; i < n; ++i)
        if (keep[i]) a[k++] = a[i];
      a.resize(k);
    };
    for_each_persistent_double(shrink);
    shrink(kind); shrink(group); shrink(id);
    for (auto* v : {&p, &cs, &ax, &ay, &drho, &xsph_vx, &xsph_vy, &mu_max, &x_start, &y_start}) shrink(*v);
  }

  /// Apply a gather permutation: new[i] = old[perm[i]]. `scratch` avoids allocation per call.
  /// Called inside no parallel region; each array's gather is split over the threads.
  void permute(const std::vector<std::int64_t>& perm, std::vector<double>& scratch,
               std::vector<std::int64_t>& scratch_i) {
    const std::size_t n = size();
    const std::int64_t* __restrict P = perm.data();
    scratch.resize(n);
    scratch_i.resize(n);
#pragma omp parallel
    {
      for_each_persistent_double([&](std::vector<double>& a) {
        if (a.size() != n) return;  // an array this case does not use (x_ref without moving walls)
        const double* __restrict src = a.data();
        double* __restrict dst = scratch.data();
#pragma omp for schedule(static)
        for (std::size_t i = 0; i < n; ++i) dst[i] = src[P[i]];
#pragma omp single
        a.swap(scratch);
      });
#pragma omp for schedule(static)
      for (std::size_t i = 0; i < n; ++i) scratch_i[i] = id[P[i]];
#pragma omp single
      id.swap(scratch_i);
#pragma omp for schedule(static)
      for (std::size_t i = 0; i < n; ++i)
        scratch_i[i] = static_cast<std::int64_t>(static_cast<std::uint32_t>(group[P[i]])) << 8 | kind[P[i]];
#pragma omp for schedule(static)
      for (std::size_t i = 0; i < n; ++i) {
        group[i] = static_cast<std::int32_t>(static_cast<std::uint32_t>(scratch_i[i] >> 8));
        kind[i] = static_cast<std::uint8_t>(scratch_i[i] & 0xff);
      }
    }
  }
};

}  // namespace pcbench
