// Helpers for the compiled-variant lists (wcsph_thesis.cpp, wcsph_modern.cpp): one entry per wall
// treatment for a (kernel, Terms) pair.
#pragma once
#include <vector>

#include "sph/wcsph_impl.hpp"

namespace pcbench::sph {

template <class K, class T, WallTreatment W>
std::unique_ptr<Solver> make_variant(const SPHParams& p) { return std::make_unique<WCSPH<K, T, W>>(p); }

template <class K, class T>
void add_both_walls(std::vector<SPHVariant>& out, const char* kernel) {
  out.push_back({kernel, WallTreatment::DBC, T::Diffusion::kind, T::kLaminar, T::kXSPH, T::Pressure::kind,
                 &make_variant<K, T, WallTreatment::DBC>});
  out.push_back({kernel, WallTreatment::Adami, T::Diffusion::kind, T::kLaminar, T::kXSPH, T::Pressure::kind,
                 &make_variant<K, T, WallTreatment::Adami>});
}

void add_thesis_variants(std::vector<SPHVariant>& out);
void add_modern_variants(std::vector<SPHVariant>& out);

}  // namespace pcbench::sph
