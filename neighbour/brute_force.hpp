#pragma once
// Brute-force O(n^2) half pair list: the test oracle for the kd-tree and the
// Verlet list, never used in a run.
#include <cstddef>

#include "neighbour/pair_list.hpp"

namespace sph::neighbour {

template <int Dim>
HalfPairList brute_force_pairs(const double* x, std::size_t n, double radius) {
  HalfPairList list;
  list.row_begin.assign(n + 1, 0);
  const double radius_sq = radius * radius;
  for (std::size_t i = 0; i < n; ++i) {
    for (std::size_t j = i + 1; j < n; ++j) {
      double r2 = 0.0;
      for (int a = 0; a < Dim; ++a) {
        const double d = x[Dim * i + a] - x[Dim * j + a];
        r2 += d * d;
      }
      if (r2 < radius_sq) list.partner.push_back(static_cast<HalfPairList::Index>(j));
    }
    list.row_begin[i + 1] = list.partner.size();
  }
  list.finish();
  return list;
}

}  // namespace sph::neighbour
