// MPS step loop (thesis 2.7.2). MPSBase holds the weight-independent algorithm; the weight is a
// template parameter only of the neighbour-list build (MPS<W>), which caches w_ij once per step
// for every term. Instantiated in mps.cpp for the three weights of eq 17-19.
#pragma once
#include <omp.h>

#include <Eigen/IterativeLinearSolvers>
#include <Eigen/Sparse>
#include <array>
#include <cmath>
#include <cstdint>
#include <limits>
#include <map>
#include <stdexcept>
#include <string>
#include <vector>

#include "mps/mps.hpp"
#include "mps/pcg.hpp"
#include "mps/weights.hpp"
#include "walls/collision.hpp"

namespace pcbench {

/// Neighbour lists of one step in CSR form (rows = store order, columns ascending).
/// Near list (r < re_n): w_ij and e_ij = w_ij r_ij / |r_ij|^2 with r_ij = x_j - x_i (MPS convention),
/// used by the number density (eq 7), divergence (eq 9) and gradient (eq 8).
/// With the higher-order source also n_dwr = (dw/dr) / r (empty otherwise).
/// Laplacian list (r < re_lap): the pair coefficient lap_w, w_ij for eq 10 or hl_pair(r_ij) for HL.
struct MPSNeighbours {
  std::vector<std::int64_t> n_start, lap_start;
  std::vector<std::int32_t> n_j, lap_j;
  std::vector<double> n_w, n_ex, n_ey, n_dwr, lap_w;
  void clear_entries() {
    n_j.clear(); lap_j.clear(); n_w.clear(); n_ex.clear(); n_ey.clear(); n_dwr.clear(); lap_w.clear();
  }
};

/// Fill `nb` for every fluid and wall particle of the store (cell list already built); dummy rows
/// stay empty (dummies are only neighbours). Each thread collects a contiguous block of rows,
/// then copies it into the shared CSR arrays. kDW: also cache (dw/dr)/r; kHL: the Laplacian pair
/// coefficient is hl_pair, not w (compile-time, so the standard scheme's loop is unchanged).
/// kNoLap: no Laplacian list (its rows stay empty): the weakly-compressible scheme with re_lap = re_n
/// takes its Laplacian from the near list.
template <bool kDW, bool kHL, class W, bool kNoLap = false>
void build_mps_neighbours(const ParticleStore& s, const CellList& cells, const W& wn, const W& wl,
                          MPSNeighbours& nb, std::vector<MPSNeighbours>& local) {
  const std::size_t n = s.size();
  nb.n_start.assign(n + 1, 0);
  nb.lap_start.assign(n + 1, 0);
  const double rn2 = wn.re * wn.re, rl2 = kNoLap ? rn2 : wl.re * wl.re, tiny = 1e-24 * rl2;
  const int nthreads = omp_get_max_threads();
  if (static_cast<int>(local.size()) < nthreads) local.resize(nthreads);
#pragma omp parallel num_threads(nthreads)
  {
    const int nt = omp_get_num_threads(), t = omp_get_thread_num();
    const std::size_t b = n * t / nt, e = n * (t + 1) / nt;
    MPSNeighbours& L = local[t];
    L.clear_entries();
    for (std::size_t i = b; i < e; ++i) {
      const double xi = s.x[i], yi = s.y[i];
      std::int64_t cn = 0, cl = 0;
      if (s.kind[i] == DUMMY) { nb.n_start[i + 1] = 0; nb.lap_start[i + 1] = 0; continue; }  // no dummy row is ever used
      cells.for_each_candidate(xi, yi, [&](std::size_t j) {
        if (j == i) return;
        const double dx = s.x[j] - xi, dy = s.y[j] - yi, r2 = dx * dx + dy * dy;
        if (r2 >= rl2) return;
        const double r = std::sqrt(r2);
        if constexpr (!kNoLap) {
          L.lap_j.push_back(static_cast<std::int32_t>(j));
          if constexpr (kHL) L.lap_w.push_back(mps::hl_pair(wl, r));
          else L.lap_w.push_back(wl.w(r));
          ++cl;
        }
        if (r2 < rn2) {
          const double w = wn.w(r), f = r2 > tiny ? w / r2 : 0.0;
          L.n_j.push_back(static_cast<std::int32_t>(j));
          L.n_w.push_back(w);
          L.n_ex.push_back(dx * f);
          L.n_ey.push_back(dy * f);
          if constexpr (kDW) L.n_dwr.push_back(r2 > tiny ? wn.dw(r) / r : 0.0);
          ++cn;
        }
      });
      nb.n_start[i + 1] = cn;
      nb.lap_start[i + 1] = cl;
    }
#pragma omp barrier
#pragma omp single
    {
      for (std::size_t i = 0; i < n; ++i) {
        nb.n_start[i + 1] += nb.n_start[i];
        nb.lap_start[i + 1] += nb.lap_start[i];
      }
      nb.n_j.resize(nb.n_start[n]); nb.n_w.resize(nb.n_start[n]);
      nb.n_ex.resize(nb.n_start[n]); nb.n_ey.resize(nb.n_start[n]);
      nb.n_dwr.resize(kDW ? nb.n_start[n] : 0);
      nb.lap_j.resize(nb.lap_start[n]); nb.lap_w.resize(nb.lap_start[n]);
    }
    const std::int64_t on = nb.n_start[b], ol = nb.lap_start[b];
    std::copy(L.n_j.begin(), L.n_j.end(), nb.n_j.begin() + on);
    std::copy(L.n_w.begin(), L.n_w.end(), nb.n_w.begin() + on);
    std::copy(L.n_ex.begin(), L.n_ex.end(), nb.n_ex.begin() + on);
    std::copy(L.n_ey.begin(), L.n_ey.end(), nb.n_ey.begin() + on);
    if constexpr (kDW) std::copy(L.n_dwr.begin(), L.n_dwr.end(), nb.n_dwr.begin() + on);
    std::copy(L.lap_j.begin(), L.lap_j.end(), nb.lap_j.begin() + ol);
    std::copy(L.lap_w.begin(), L.lap_w.end(), nb.lap_w.begin() + ol);
  }
}

class MPSBase : public Solver {
 public:
  using SpMat = Eigen::SparseMatrix<double, Eigen::RowMajor, int>;

  explicit MPSBase(const MPSParams& p);

  std::vector<double> interpolate_pressure(const std::vector<double>& px,
                                           const std::vector<double>& py) override;
  std::map<std::string, double> step_diagnostics() const override;
  /// pressure = eos only: the fluid's force on each wall and dummy particle through the pair terms
  /// of acceleration_eos (pressure and artificial viscosity, equal and opposite on the pair), the
  /// wall load (mps_eos.cpp). The semi-implicit scheme's eq 8 with P_min is not pairwise balanced.
  std::pair<std::vector<double>, std::vector<double>> wall_pair_forces() override;
  bool has_wall_pair_forces() const override { return p_.pressure == MPSPressure::EOS; }

 protected:
  StepStatus take_step(double t_target) override;
  void begin_advance() override;
  std::size_t method_heap_bytes() const override;
  /// The cumulative pressure-solve iterations carry across a checkpoint (the rest is per step).
  void method_checkpoint(StateMap& state) const override { state["ppe_iterations_total"] = {total_iters_}; }
  void method_restore(const StateMap& state) override {
    const auto it = state.find("ppe_iterations_total");
    if (it == state.end() || it->second.size() != 1)
      throw std::invalid_argument("restore: the checkpoint has no 'ppe_iterations_total' (MPS)");
    total_iters_ = it->second[0];
  }
  /// Sort is done; fill nb_ (with the weights cached).
  virtual void build_neighbours() = 0;
  /// The higher-order source or the error-compensating source needs (dw/dr)/r in the cache.
  bool needs_dw() const { return p_.divergence == PPEDivergence::HS || p_.ecs; }
  /// The weakly-compressible scheme with re_lap = re_n and the eq 10 Laplacian: its Laplacian list
  /// would repeat the near list (the same pairs and weights), so it is not built.
  bool lap_is_near() const {
    return p_.pressure == MPSPressure::EOS && p_.re_lap == p_.re_n && p_.laplacian == LaplacianModel::Eq10;
  }
  /// Weight of radius re_n (probe interpolation) and its derivative dw/dr (particle shifting).
  virtual double weight_n(double r) const = 0;
  virtual double weight_n_dw(double r) const = 0;

  MPSParams p_;
  mps::LatticeConstants lat_n_, lat_lap_;  ///< set by the derived constructor
  MPSNeighbours nb_;
  std::vector<MPSNeighbours> nb_local_;

 private:
  /// One step (thesis 2.7.2); false when the pressure solve did not converge.
  bool step(double t_target);
  void number_density_and_surface();
  double time_step(double t_target) const;
  void explicit_step(double dt);   // eq 27 with the eq 10 Laplacian -> u*
  void surface_pressure();          // Dirichlet value of the free-surface particles
  void assemble_ppe(double dt);    // surface pressure, matrix, source
  void ppe_matrix(double dt);      // unknowns, -lap (eq 10) [+ compressibility] and the known part of b
  void ppe_source(double dt);      // b -= source (PPESource)
  void solve_ppe();
  void pressure_update(double dt); // eq 8 with P_min, then x += u dt
  void shift_particles(double dt);  // particle shifting (MPSParams::shifting)
  void dynamic_stabilisation(double dt);  // MPSParams::ds_distance
  void regularise(double dt);       // dynamic stabilisation and shifting, booked (both schemes)
  // ---- weakly-compressible MPS (pressure = eos; mps_eos.cpp) ----
  bool step_eos(double t_target);
  void wall_pressure_eos();        // wall and dummy pressure from their fluid neighbours
  void density_eos(double dt);     // continuity (eq 9) with density diffusion: rho^{k+1}, P
  void acceleration_eos();         // eq 8 in the symmetric form, eq 10, g
  void integrate_eos(double dt);   // u^{k+1}, then x^{k+1}
  std::vector<double> ax_eos_, ay_eos_, drho_eos_;
  double wall_power_eos_ = 0;      // moving walls' power on the fluid in the step's rates
  /// The pressure the velocity correction acts with: the stored PPE solution, or max(P, 0) with
  /// clip_negative_pressure (Koshizuka & Oka 1996). The store keeps the solution itself, so that
  /// outputs and their time means are not biased by cutting off the negative half of the noise.
  double acting_pressure(std::size_t i) const {
    return p_.clip_negative_pressure ? std::max(s_.p[i], 0.0) : s_.p[i];
  }
  /// Whether neighbour j enters the pressure gradient, its corrective matrix and P_min: dummies
  /// never (outside the PPE); dry wall particles (wall particles on the free surface, whose P = 0
  /// is a convention, not a pressure) only with gradient_dry_walls.
  bool in_gradient(std::size_t j) const {
    return s_.kind[j] != DUMMY && (p_.gradient_dry_walls || s_.kind[j] != WALL || !surface_[j]);
  }
  /// f times the Laplacian's constant (eq 10: 2d / (n0 lambda0)).
  double laplacian_constant(double f) const {
    return p_.laplacian == LaplacianModel::HL ? mps::hl_laplacian_constant(lat_lap_, f)
                                              : mps::laplacian_constant(lat_lap_, f);
  }
  /// (1/n0) Dn/Dt of particle i for velocity (ux, uy) (Khayyer & Gotoh 2009):
  /// c_hs sum_j (dw/dr / r) (r_ij . u_ij), c_hs the lattice constant (mps::hs_divergence_constant).
  double number_density_rate(std::size_t i, const std::vector<double>& ux, const std::vector<double>& uy) const {
    double d = 0;
    const double xi = s_.x[i], yi = s_.y[i], uxi = ux[i], uyi = uy[i];
    for (std::int64_t k = nb_.n_start[i]; k < nb_.n_start[i + 1]; ++k) {
      const std::size_t j = nb_.n_j[k];
      d += nb_.n_dwr[k] * ((s_.x[j] - xi) * (ux[j] - uxi) + (s_.y[j] - yi) * (uy[j] - uyi));
    }
    return mps::hs_divergence_constant(lat_n_) * d;
  }
  /// d / n0 of the gradient (eq 8), divergence (eq 9) and moment matrix.
  double gradient_constant() const { return mps::kDim / lat_n_.n0; }
  /// Moment matrix M_i = d/n0 sum_j w_ij r_ij (x) r_ij / r_ij^2 over the near neighbours j that
  /// `admit` accepts: (mxx, mxy, myy); its inverse is the corrective matrix (Khayyer & Gotoh 2011).
  template <class Admit>
  std::array<double, 3> moment_matrix(std::size_t i, Admit admit) const {
    double mxx = 0, mxy = 0, myy = 0;
    const double xi = s_.x[i], yi = s_.y[i];
    for (std::int64_t k = nb_.n_start[i]; k < nb_.n_start[i + 1]; ++k) {
      const std::size_t j = nb_.n_j[k];
      if (!admit(j)) continue;
      const double dx = s_.x[j] - xi, dy = s_.y[j] - yi;
      mxx += nb_.n_ex[k] * dx; mxy += nb_.n_ex[k] * dy; myy += nb_.n_ey[k] * dy;
    }
    const double c = gradient_constant();
    return {c * mxx, c * mxy, c * myy};
  }
  /// The eq 8 sum sum_j diff(j) w_ij r_ij / r_ij^2 over the near neighbours j that `admit`
  /// accepts, without its d/n0 (the callers' constants differ).
  template <class Admit, class Diff>
  std::array<double, 2> gradient_sum(std::size_t i, Admit admit, Diff diff) const {
    double gx = 0, gy = 0;
    for (std::int64_t k = nb_.n_start[i]; k < nb_.n_start[i + 1]; ++k) {
      const std::size_t j = nb_.n_j[k];
      if (!admit(j)) continue;
      const double d = diff(j);
      gx += d * nb_.n_ex[k];
      gy += d * nb_.n_ey[k];
    }
    return {gx, gy};
  }
  /// C g for a symmetric corrective matrix (cxx, cxy, cyy).
  static std::array<double, 2> corrected(const std::array<double, 3>& cm, const std::array<double, 2>& g) {
    return {cm[0] * g[0] + cm[1] * g[1], cm[1] * g[0] + cm[2] * g[1]};
  }
  /// Outward direction of particle i (unnormalised): minus the sum of w_ij r_ij / r_ij^2 over all
  /// its near neighbours, dummies included (they count as material).
  std::array<double, 2> outward_normal(std::size_t i) const {
    double nx = 0, ny = 0;
    for (std::int64_t k = nb_.n_start[i]; k < nb_.n_start[i + 1]; ++k) { nx -= nb_.n_ex[k]; ny -= nb_.n_ey[k]; }
    return {nx, ny};
  }

  std::vector<double> n_, ustar_x_, ustar_y_, x0_;
  std::vector<double> p_surface_;         // Dirichlet pressure of each free-surface particle (0 elsewhere)
  std::vector<double> ghost_gx_, ghost_gy_;  // g - a_w of each dummy (dummy_hydrostatic)
  std::vector<double> pmin_;              // P_min of each particle over its non-dummy neighbours
  std::vector<double> shift_x_, shift_y_;  // particle shifts of the step (shifting > 0)
  std::vector<double> cxx_, cxy_, cyy_;   // corrective matrix of the gradient (gradient_correction)
  std::vector<std::int32_t> count_n_;     // N_i: neighbours within re_n
  std::vector<std::uint8_t> surface_;
  std::vector<std::int32_t> unknown_;     // PPE row of particle i, -1 = Dirichlet P = 0 / dummy
  std::vector<std::int32_t> row_particle_;
  std::vector<int> row_nnz_;
  SpMat A_;
  Eigen::VectorXd b_, x_;
  Eigen::ConjugateGradient<SpMat, Eigen::Lower | Eigen::Upper,
                           Eigen::IncompleteCholesky<double, Eigen::Lower, Eigen::NaturalOrdering<int>>>
      cg_ic_;
  mps::PCGScratch pcg_scratch_;  // Jacobi-preconditioned CG (mps/pcg.hpp)

  // diagnostics
  int last_iters_ = 0;
  double last_resid_ = 0;
  int interval_iters_max_ = 0;
  double interval_resid_max_ = 0;
  double total_iters_ = 0;
  std::int64_t collisions_at_interval_start_ = 0;
  int last_surface_fluid_ = 0, last_unknowns_ = 0;
  double last_n_error_ = 0;  ///< max |n/n0 - 1| over fluid particles off the surface
};

template <class W>
class MPS final : public MPSBase {
 public:
  explicit MPS(const MPSParams& p) : MPSBase(p), wn_(p.re_n), wl_(p.re_lap) {
    lat_n_ = mps::lattice_constants(wn_, p.dp);
    lat_lap_ = mps::lattice_constants(wl_, p.dp);
  }

 protected:
  void build_neighbours() override {
    const bool dw = needs_dw(), hl = p_.laplacian == LaplacianModel::HL;
    if (lap_is_near()) {
      if (dw) build_mps_neighbours<true, false, W, true>(s_, cells_, wn_, wl_, nb_, nb_local_);
      else build_mps_neighbours<false, false, W, true>(s_, cells_, wn_, wl_, nb_, nb_local_);
    } else if (dw && hl) build_mps_neighbours<true, true>(s_, cells_, wn_, wl_, nb_, nb_local_);
    else if (dw) build_mps_neighbours<true, false>(s_, cells_, wn_, wl_, nb_, nb_local_);
    else if (hl) build_mps_neighbours<false, true>(s_, cells_, wn_, wl_, nb_, nb_local_);
    else build_mps_neighbours<false, false>(s_, cells_, wn_, wl_, nb_, nb_local_);
  }
  double weight_n(double r) const override { return wn_.w(r); }
  double weight_n_dw(double r) const override { return wn_.dw(r); }

 private:
  W wn_, wl_;
};

}  // namespace pcbench
