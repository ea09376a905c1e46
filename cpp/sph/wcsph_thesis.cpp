// The thesis' pair terms (artificial viscosity eq 24, optional XSPH eq 26 and Molteni-Colagrossi
// delta-SPH) for every kernel and both walls: 4 x 2 x 2 x 2 = 32 instances, what the thesis'
// studies and the stability map sweep.
#include "sph/wcsph_variants.hpp"

namespace pcbench::sph {

namespace {
template <class K>
void add_kernel(std::vector<SPHVariant>& out, const char* name) {
  add_both_walls<K, Terms<NoDiffusion, ArtificialViscosity, false>>(out, name);
  add_both_walls<K, Terms<NoDiffusion, ArtificialViscosity, true>>(out, name);
  add_both_walls<K, Terms<MolteniColagrossi, ArtificialViscosity, false>>(out, name);
  add_both_walls<K, Terms<MolteniColagrossi, ArtificialViscosity, true>>(out, name);
}
}  // namespace

void add_thesis_variants(std::vector<SPHVariant>& out) {
  add_kernel<kernels::Wendland>(out, "wendland");
  add_kernel<kernels::CubicSpline>(out, "cubic");
  add_kernel<kernels::Quadratic>(out, "quadratic");
  add_kernel<kernels::Gaussian>(out, "gaussian");
}

}  // namespace pcbench::sph
