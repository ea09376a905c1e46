// The explicit list of compiled WCSPH instances (wcsph_thesis.cpp, wcsph_modern.cpp) and the
// factory that picks one by the parameters' switches.
#include <stdexcept>

#include "sph/wcsph.hpp"
#include "sph/wcsph_variants.hpp"

namespace pcbench {

namespace {
const char* diffusion_name(DensityDiffusion d) {
  switch (d) {
    case DensityDiffusion::None: return "none";
    case DensityDiffusion::MolteniColagrossi: return "molteni";
    case DensityDiffusion::Fourtakas: return "fourtakas";
  }
  return "?";
}
}  // namespace

const std::vector<SPHVariant>& sph_variants() {
  static const std::vector<SPHVariant> list = [] {
    std::vector<SPHVariant> v;
    sph::add_thesis_variants(v);
    sph::add_modern_variants(v);
    return v;
  }();
  return list;
}

std::unique_ptr<Solver> make_wcsph(const SPHParams& p, const std::string& kernel) {
  const DensityDiffusion diffusion = p.delta != 0.0 ? p.diffusion : DensityDiffusion::None;
  const bool laminar = p.nu != 0.0, xsph = p.xsph_eps != 0.0;
  for (const auto& v : sph_variants())
    if (v.kernel == kernel && v.wall == p.wall && v.diffusion == diffusion && v.laminar == laminar &&
        v.xsph == xsph && v.pressure == p.pair_pressure)
      return v.make(p);
  throw std::invalid_argument(std::string("no compiled SPH instance for kernel ") + kernel + ", diffusion " +
                              diffusion_name(diffusion) + (laminar ? ", laminar viscosity" : "") +
                              (xsph ? ", XSPH" : "") +
                              (p.pair_pressure == PairPressure::Riemann ? ", Riemann pair pressure" : "") +
                              " (sph_variants() lists the compiled ones)");
}

}  // namespace pcbench
