// Low-dissipation pair terms: Fourtakas density diffusion with artificial viscosity (small alpha)
// or with laminar viscosity, no XSPH, for the Wendland and cubic kernels and both walls:
// 2 x 2 x 2 = 8 instances.
#include "sph/wcsph_variants.hpp"

namespace pcbench::sph {

namespace {
template <class K>
void add_modern_kernel(std::vector<SPHVariant>& out, const char* name) {
  add_both_walls<K, Terms<Fourtakas, ArtificialViscosity, false>>(out, name);
  add_both_walls<K, Terms<Fourtakas, LaminarViscosity, false>>(out, name);
}
}  // namespace

void add_modern_variants(std::vector<SPHVariant>& out) {
  add_modern_kernel<kernels::Wendland>(out, "wendland");
  add_modern_kernel<kernels::CubicSpline>(out, "cubic");
}

}  // namespace pcbench::sph
