// End-of-step regularisers: corrections of the particle distribution that act after the position
// update and the wall motion (Solver::end_step; thesis 2.7.2 step 6 for the collision model, eq 35).
// Unlike a step modifier (a zone acting on the store alone) a regulariser reads the neighbour
// search, the wall groups, the spacing and the step: what the collision model, particle shifting
// and dynamic stabilisation need. A method registers the ones it uses; none registered costs one
// empty loop per step.
#pragma once
#include <cstddef>
#include <cstdint>
#include <vector>

#include "core/cell_list.hpp"
#include "core/particles.hpp"
#include "walls/motion.hpp"

namespace pcbench {

/// What a regulariser sees at the end of a step of length dt.
struct RegulariserContext {
  ParticleStore& s;
  const CellList& cells;                 ///< built for this step's positions (before the update)
  const std::vector<WallGroup>& groups;
  double dp, dt;
};

class Regulariser {
 public:
  virtual ~Regulariser() = default;
  virtual const char* name() const = 0;  ///< its phase in the timers
  virtual void apply(RegulariserContext& c) = 0;
  /// Whether it acts at the end of step `step` (counted from 1); on other steps the solver skips
  /// it and its energy bookkeeping.
  virtual bool acts_at(std::int64_t /*step*/) const { return true; }
  /// Heap bytes of its work arrays (Solver::heap_bytes).
  virtual std::size_t heap_bytes() const { return 0; }
};

}  // namespace pcbench
