#pragma once
// An ordering of points along a space-filling (Morton, Z-order) curve over
// cells of a given edge: points close in space get close indices. The
// caller reorders its data by it before building the pair list, so that a
// row's partners sit near it in memory and most pairs fall inside one block
// of the list (pair_list.hpp). Geometry only.
#include <algorithm>
#include <cstddef>
#include <cstdint>
#include <utility>
#include <vector>

#include "neighbour/parallel_sort.hpp"

namespace sph::neighbour {

/// Lower and upper corners of points [first, last) of x (Dim interleaved
/// doubles each); both 0 when the range is empty.
template <int Dim>
void bounding_box(const double* x, std::size_t first, std::size_t last, double (&lo)[Dim], double (&hi)[Dim]) {
  for (int a = 0; a < Dim; ++a) lo[a] = hi[a] = first < last ? x[Dim * first + a] : 0.0;
  for (std::size_t i = first; i < last; ++i)
    for (int a = 0; a < Dim; ++a) lo[a] = std::min(lo[a], x[Dim * i + a]), hi[a] = std::max(hi[a], x[Dim * i + a]);
}

/// Interleave the low `bits` bits of each of the Dim cell coordinates.
template <int Dim>
std::uint64_t morton_key(const std::uint64_t (&cell)[Dim]) {
  constexpr int bits = 64 / Dim;
  std::uint64_t key = 0;
  for (int b = bits - 1; b >= 0; --b)
    for (int a = Dim - 1; a >= 0; --a) key = (key << 1) | ((cell[a] >> b) & 1u);
  return key;
}

/// order[k] = index of the point that comes k-th along the curve through cells
/// of edge `cell` (ties, points in one cell, keep their current order, so the
/// result depends on the points alone). `keyed` is scratch.
template <int Dim>
void spatial_order(const double* x, std::size_t n, double cell, std::vector<std::size_t>& order,
                   std::vector<std::pair<std::uint64_t, std::size_t>>& keyed) {
  constexpr int bits = 64 / Dim;
  const std::uint64_t top = bits >= 64 ? ~std::uint64_t{0} : (std::uint64_t{1} << bits) - 1;
  double lo[Dim], hi[Dim];
  bounding_box<Dim>(x, 0, n, lo, hi);
  keyed.resize(n);
#pragma omp parallel for schedule(static)
  for (std::size_t i = 0; i < n; ++i) {
    std::uint64_t c[Dim];
    for (int a = 0; a < Dim; ++a) {
      const double f = (x[Dim * i + a] - lo[a]) / cell;  // >= 0; far debris is clamped into the last cell
      c[a] = f < static_cast<double>(top) ? static_cast<std::uint64_t>(f) : top;
    }
    keyed[i] = {morton_key<Dim>(c), i};
  }
  // on all threads (parallel_sort.hpp). The (key, index) pairs are distinct
  // (the indices are), so there are no ties: the sorted order is the same on
  // any thread count, and equal keys keep their index order.
  parallel_sort(keyed.begin(), keyed.end());
  order.resize(n);
  for (std::size_t k = 0; k < n; ++k) order[k] = keyed[k].second;
}

}  // namespace sph::neighbour
