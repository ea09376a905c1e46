// Low-dissipation pair terms, no XSPH, for the Wendland and cubic kernels and both walls:
// Fourtakas density diffusion with artificial viscosity (small alpha) or with laminar viscosity,
// and the Riemann pair pressure (its own continuity flux, no delta term) with either viscosity:
// 4 x 2 x 2 = 16 instances.
#include "sph/wcsph_variants.hpp"

namespace pcbench::sph {

namespace {
template <class K>
void add_modern_kernel(std::vector<SPHVariant>& out, const char* name) {
  add_both_walls<K, Terms<Fourtakas, ArtificialViscosity, false>>(out, name);
  add_both_walls<K, Terms<Fourtakas, LaminarViscosity, false>>(out, name);
  add_both_walls<K, Terms<NoDiffusion, ArtificialViscosity, false, RiemannPressure>>(out, name);
  add_both_walls<K, Terms<NoDiffusion, LaminarViscosity, false, RiemannPressure>>(out, name);
}
}  // namespace

void add_modern_variants(std::vector<SPHVariant>& out) {
  add_modern_kernel<kernels::Wendland>(out, "wendland");
  add_modern_kernel<kernels::CubicSpline>(out, "cubic");
}

}  // namespace pcbench::sph
