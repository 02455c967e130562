#pragma once
// Smoothing-length rules: each fills p.dh_dt after the pair rates are known.
// Pair terms use h_ij = (h_i + h_j)/2, so any rule keeps momentum exact.
#include <cstddef>

#include "physics/particles.hpp"

namespace sph::physics {

/// h stays as set up (the paper's 2D runs).
struct ConstantSmoothingLength {
  template <int Dim>
  void rates(Particles<Dim>& p) const {
    for (std::size_t i = 0; i < p.size(); ++i) p.dh_dt[i] = 0.0;
  }
};

}  // namespace sph::physics
