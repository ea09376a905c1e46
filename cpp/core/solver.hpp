// The interface every method implements (WCSPH, MPS) and the machinery they share: the step loop
// with its state checks, the end-of-step pipeline (wall motion, regularisers, step modifiers),
// moving wall groups and the queries of probes and gauges. A method keeps only its physics.
#pragma once
#include <cstdint>
#include <limits>
#include <map>
#include <stdexcept>
#include <memory>
#include <string>
#include <utility>
#include <vector>

#include "core/cell_list.hpp"
#include "core/particles.hpp"
#include "core/regulariser.hpp"
#include "core/timers.hpp"
#include "walls/collision.hpp"
#include "walls/motion.hpp"
#include "zones/step_modifier.hpp"

namespace pcbench {

/// Per-step options that are runtime branches (collision model, Shepard filter). A build with
/// -DPCBENCH_STRIP_OPTIONAL_TERMS=ON removes them, only to show by benchmark that a case without
/// them pays nothing for their presence (`pcbench bench --compare-core`).
#ifdef PCBENCH_STRIP_OPTIONAL_TERMS
inline constexpr bool kOptionalTermsCompiled = false;
#else
inline constexpr bool kOptionalTermsCompiled = true;
#endif

/// Why a run stopped early. `ok` means no instability was detected.
struct StepStatus {
  bool ok = true;
  std::string reason;      ///< "nan", "density", "domain", "parts_out" (removals over the budget)
  std::int64_t particle = -1;  ///< particle id
  double x = 0, y = 0, value = 0, t = 0;
  std::int64_t step = 0;
};

/// Fluid particles removed from the store after leaving the domain or the density bounds
/// (parts_out_max > 0), with
/// their state when they left. Ids are never reused; the store keeps only the others.
struct RemovedParticles {
  std::vector<std::int64_t> id;
  std::vector<double> x, y, vx, vy, rho, mass, t;
  std::size_t size() const { return id.size(); }
};

struct AdvanceResult {
  std::int64_t steps = 0;  ///< steps taken in this call
  double t = 0;            ///< simulated time reached
  StepStatus status;
};

class Solver {
 public:
  virtual ~Solver() = default;

  void set_particles(std::vector<double> x, std::vector<double> y, std::vector<double> vx,
                     std::vector<double> vy, std::vector<double> rho, std::vector<double> mass,
                     std::vector<std::uint8_t> kind, std::vector<std::int32_t> group);
  int add_wall_group(const WallGroup& g) {
    groups_.push_back(g);
    if (g.collision_a > 0.0) use_collision_model();
    return static_cast<int>(groups_.size()) - 1;
  }
  /// Append a regulariser that acts at the end of every step, after the wall motion and the ones
  /// registered before it.
  void add_regulariser(std::shared_ptr<Regulariser> r) { regularisers_.push_back(std::move(r)); }
  const std::vector<std::shared_ptr<Regulariser>>& regularisers() const { return regularisers_; }
  /// Append a zone that acts on the particles at the end of every step (damping zone, ...).
  void add_step_modifier(std::shared_ptr<StepModifier> m) { modifiers_.push_back(std::move(m)); }
  const std::vector<std::shared_ptr<StepModifier>>& step_modifiers() const { return modifiers_; }

  /// Run until simulated time >= t_target (the last step is shortened to land on it) or until
  /// `max_steps` steps were taken, or until the state goes unstable.
  AdvanceResult advance(double t_target, std::int64_t max_steps);

  /// Particles-out policy: a fluid particle found outside the domain box (a jet over a wall, a
  /// splash through the open top) or with its density outside [1 - dev, 1 + dev] rho0 (a splash
  /// particle rarefied by a wall it leaves; DualSPHysics' RhopOut limits do the same) is removed
  /// and recorded, and the run stops ("parts_out") only when the removed share of the initial
  /// fluid exceeds `fraction`. 0 (the default) stops at the first such particle ("domain",
  /// "density"). Wall particles outside the domain always stop it.
  void set_parts_out_max(double fraction) {
    if (!(fraction >= 0.0 && fraction < 1.0))
      throw std::invalid_argument("parts_out_max must lie in [0, 1)");
    parts_out_max_ = fraction;
  }
  double parts_out_max() const { return parts_out_max_; }
  const RemovedParticles& removed_particles() const { return out_; }
  /// Particles the case created (store plus removed); ids run over 0 .. num_created - 1.
  std::size_t num_created() const { return n_created_; }
  std::size_t num_fluid_created() const { return n_fluid_created_; }

  /// Kernel-normalised fluid pressure at points (probe type a): sum V_j P_j W / sum V_j W.
  virtual std::vector<double> interpolate_pressure(const std::vector<double>& px,
                                                   const std::vector<double>& py) = 0;

  /// Wall force sensor: the force (x, y) per unit width that the fluid exerts on each wall particle
  /// through the method's pair terms, at the current state, in store order (zero for fluid). SPH:
  /// pressure and artificial viscosity between fluid and wall (eq 23-24, the pair force
  /// -m_i m_j (P_i/rho_i^2 + P_j/rho_j^2 + Pi_ij) grad W, equal and opposite on the pair). Summed
  /// over every wall layer behind a stretch of wall face this is the load the method puts on that
  /// stretch, which the first layer's pressure is not. The collision model's share
  /// (collision_impulse) comes on top. Only for a method whose pair forces balance pair by pair:
  /// MPS's eq 8 gradient with P_min acts on pressure differences, so its wall pair terms are no
  /// load (they carry 7 % of the weight of still water); there the load is the wall pressure.
  virtual std::pair<std::vector<double>, std::vector<double>> wall_pair_forces() {
    throw std::logic_error("wall_pair_forces: this method's pair forces are not pairwise balanced; "
                           "read the wall load from the wall pressure");
  }
  virtual bool has_wall_pair_forces() const { return false; }

  /// Kernel-summed fluid volume fraction phi(x) = sum_j (m_j / rho0) W(|x - x_j|, h) over fluid j
  /// (Wendland, eq 16, h = h_factor dp, h_factor <= sqrt 2): about 1 inside the water, 0.5 on its
  /// surface, 0 in air. Elevation gauges find where it crosses 0.5 along their line.
  std::vector<double> fluid_fraction(const std::vector<double>& px, const std::vector<double>& py,
                                     double h_factor);

  /// Method-specific per-step diagnostics (e.g. MPS pressure-solve iterations and residual) that the
  /// runner merges into each timeseries row. Default: none.
  virtual std::map<std::string, double> step_diagnostics() const { return {}; }

  /// Heap bytes the solver holds: particle store, neighbour search, and the method's own
  /// work arrays (method_heap_bytes).
  std::size_t heap_bytes() const {
    std::size_t b = s_.heap_bytes() + cells_.heap_bytes() + method_heap_bytes();
    for (const auto& r : regularisers_) b += r->heap_bytes();
    return b;
  }

  double time() const { return t_; }
  std::int64_t step_count() const { return step_; }
  double last_dt() const { return dt_; }
  const ParticleStore& store() const { return s_; }
  PhaseTimers& timers() { return timers_; }
  const std::vector<WallGroup>& groups() const { return groups_; }
  /// Kinematics of wall group g at the current time (after the last step's wall motion).
  RigidKinematics group_kinematics(int g) const {
    return groups_.at(static_cast<std::size_t>(g)).motion.at(t_);
  }
  /// The prescribed acceleration a_w of every particle as the Adami wall uses it (zero for fluid
  /// and fixed walls), in store order: (ax, ay).
  std::pair<std::vector<double>, std::vector<double>> wall_acceleration_field() const {
    std::vector<double> ax(s_.size(), 0.0), ay(s_.size(), 0.0);
    for (std::size_t i = 0; i < s_.size(); ++i)
      if (s_.kind[i] != FLUID) wall_acceleration(i, ax[i], ay[i]);
    return {ax, ay};
  }
  /// Cumulative number of colliding (fluid, neighbour) pairs corrected by the collision model.
  std::int64_t collision_count() const { return collision_->count(); }
  /// Cumulative impulse (x, y) the collision model took from the fluid into wall group g since
  /// t = 0 (N s per unit width): its time derivative is the part of the wall load that the
  /// collision model carries, beside the wall pressure.
  std::pair<double, double> collision_impulse(int g) const {
    const std::size_t k = 2 * static_cast<std::size_t>(g);
    if (g < 0 || g >= static_cast<int>(groups_.size())) throw std::out_of_range("collision_impulse: no such wall group");
    const std::vector<double>& imp = collision_->impulse();
    if (k + 1 >= imp.size()) return {0.0, 0.0};
    return {imp[k], imp[k + 1]};
  }

  /// Energy budget of the fluid (J per unit width, cumulative since t = 0): what each end-of-step
  /// stage (regulariser, step modifier, by its timer name; the method's own stages, e.g. MPS
  /// "shifting"; "parts_out" for removed particles) changed the fluid's mechanical energy
  /// E = sum m (v^2 / 2 - g . r) by, and "wall_work", the work of moving walls on the fluid
  /// (the rate sum over fluid-wall pairs of the force on the fluid times the wall velocity, eq 23
  /// and the viscous term for SPH, eq 8 and eq 10 for MPS). E(t) - E(0) minus their sum is what
  /// the pair terms and the time integration dissipated (or stored as compression in WCSPH):
  /// "scheme_loss" = E(0) + wall work + the stages' changes - E(t), positive for a loss.
  std::map<std::string, double> energy_budget() const {
    std::map<std::string, double> b = energy_exchange_;
    double booked = wall_work_;
    for (const auto& [name, e] : energy_exchange_) booked += e;
    b["wall_work"] = wall_work_;
    b["scheme_loss"] = energy_start_ + booked - fluid_mechanical_energy();
    return b;
  }

  /// Checkpoint and resume (core/checkpoint.cpp). `checkpoint` returns every persistent array of
  /// the store in store order (x, y, vx, vy, rho, mass, x_ref, y_ref, vx_old, vy_old, rho_old, p,
  /// kind, group, id; x_ref, y_ref empty without moving walls), the scalars t, dt, step,
  /// collision_count, and the method's own (method_checkpoint). `restore` loads it into a solver
  /// built from the same case and parameters: the run then continues bit for bit as the
  /// uninterrupted one at the same thread count. Rates are recomputed by every step, so not saved.
  using StateMap = std::map<std::string, std::vector<double>>;
  StateMap checkpoint() const;
  void restore(const StateMap& state);

 protected:
  virtual std::size_t method_heap_bytes() const { return 0; }
  /// Called at the end of set_particles: a method may release rate arrays it never uses.
  virtual void release_unused_arrays() {}
  /// Method state that carries from step to step, added to / read from a checkpoint (default: none).
  virtual void method_checkpoint(StateMap& /*state*/) const {}
  virtual void method_restore(const StateMap& /*state*/) {}

  /// One step of the method's physics, ending with end_step(dt). A method returns a failed
  /// status for its own detectors (MPS: the pressure solve); the shared state checks follow.
  virtual StepStatus take_step(double t_target) = 0;
  /// Method physics that runs after the wall motion at the end of a step (SPH: Shepard filter).
  virtual void after_wall_motion(double) {}
  /// Called at the start of every advance() (MPS resets its per-interval diagnostics).
  virtual void begin_advance() {}

  /// The shared end of every step: time and step count, wall motion to the new time, the
  /// regularisers (the collision model, eq 35, after the position update: thesis Appendix B,
  /// 2.7.2 step 6), the method's after_wall_motion, then the step modifiers.
  void end_step(double dt);
  /// Register the collision model (eq 35) as a regulariser, once; `fluid_a` > 0 also makes fluid
  /// particles collide with each other (MPS).
  void use_collision_model() {
    if (!collision_registered_) { regularisers_.push_back(collision_); collision_registered_ = true; }
  }
  void use_fluid_collisions(double fluid_a, double fluid_b) {
    collision_->set_fluid(fluid_a, fluid_b);
    if (fluid_a > 0.0) use_collision_model();
  }
  /// Place the wall particles of moving groups at time t: position and velocity from the group's
  /// rigid motion (x = p0 + d + R r0, v = d' + omega x r).
  void apply_wall_motion(double t);
  /// Prescribed acceleration a_w of wall particle i at time t (zero for a fixed group):
  /// a = d'' + alpha x r - omega^2 r (for the Adami wall, eq 58-59).
  inline void wall_acceleration(std::size_t i, double& ax, double& ay) const {
    if (!has_moving_walls_) { ax = ay = 0.0; return; }
    const std::size_t g = static_cast<std::size_t>(s_.group[i]);
    const PointMotion pm = point_motion(groups_[g].motion, group_kin_[g], s_.x_ref[i], s_.y_ref[i]);
    ax = pm.ax; ay = pm.ay;
  }
  /// Mechanical energy of the fluid in the store, sum m (v^2 / 2 - g . r) (zero height at y = 0).
  double fluid_mechanical_energy() const {
    const std::size_t n = s_.size();
    double e = 0;
#pragma omp parallel for schedule(static) reduction(+ : e)
    for (std::size_t i = 0; i < n; ++i)
      if (s_.kind[i] == FLUID)
        e += s_.mass[i] * (0.5 * (s_.vx[i] * s_.vx[i] + s_.vy[i] * s_.vy[i]) - gx_ * s_.x[i] - gy_ * s_.y[i]);
    return e;
  }
  /// Book the change of the fluid's mechanical energy since `e_before` under `name` in the energy
  /// budget; returns the energy now (the next stage's `e_before`).
  double book_energy(const char* name, double e_before) {
    const double e = fluid_mechanical_energy();
    energy_exchange_[name] += e - e_before;
    return e;
  }
  /// Run a stage that changes the fluid's velocities or positions outside the pair terms and book
  /// its change of mechanical energy under `name`.
  template <class F>
  void booked_stage(const char* name, F&& stage) {
    const double e0 = fluid_mechanical_energy();
    stage();
    book_energy(name, e0);
  }
  /// Sort the store by cell for queries between steps, keeping each particle's pressure with it
  /// (pressure is not a persistent array: MPS warm-starts its solve from it).
  void sort_keeping_pressure();
  /// NaN, density out of [1-dev, 1+dev] rho0 for fluid, or a particle outside the domain box.
  /// With parts_out_max > 0 a (finite) fluid particle outside the box or the density bounds is no
  /// failure: it is counted in `n_left` for remove_left_particles.
  StepStatus check_state(double rho0, double max_dev, std::int64_t& n_left) const;
  /// Remove the fluid particles outside the domain or the density bounds from the store (recorded
  /// in out_), then stop ("parts_out") if the removed share of the fluid passed parts_out_max.
  StepStatus remove_left_particles(double rho0, double max_dev);

  ParticleStore s_;
  std::vector<WallGroup> groups_;
  std::vector<RigidKinematics> group_kin_;  ///< kinematics of each group at the last apply_wall_motion
  std::vector<std::shared_ptr<StepModifier>> modifiers_;
  std::vector<std::shared_ptr<Regulariser>> regularisers_;
  CellList cells_;
  Box domain_;
  PhaseTimers timers_;
  double t_ = 0, dt_ = 0;
  double dp_ = 0.01, rho0_ = 1000.0;          ///< set by the method: spacing, reference density
  double max_density_deviation_ = std::numeric_limits<double>::infinity();  ///< state check on fluid density
  std::int64_t step_ = 0;
  bool has_moving_walls_ = false;
  double gx_ = 0.0, gy_ = -9.81;             ///< gravity, set by the method (energy budget)
  std::map<std::string, double> energy_exchange_;  ///< energy budget by stage (energy_budget)
  double wall_work_ = 0;                     ///< work of moving walls on the fluid since t = 0
  double energy_start_ = 0;                  ///< the fluid's mechanical energy at t = 0
  /// the collision model (eq 35): always held for its count and impulse, applied only once
  /// registered (some wall group, or the fluid, has collision_a > 0)
  std::shared_ptr<CollisionModel> collision_ = std::make_shared<CollisionModel>();
  bool collision_registered_ = false;
  std::vector<double> p_by_id_;      ///< scratch of sort_keeping_pressure
  RemovedParticles out_;             ///< fluid particles removed after leaving the domain
  double parts_out_max_ = 0.0;       ///< share of the fluid that may be removed before the run stops
  std::size_t n_created_ = 0, n_fluid_created_ = 0;
};

}  // namespace pcbench
