#pragma once
// The exact step of a list build: of the candidates a kd-tree query returned
// for a run of points, keep point i's partners (j > i, closer than the list
// radius), split by block (pair_list.hpp): local partners (j < block_end, in
// i's block) and remote ones (j >= block_end). Both keep the candidates'
// order. Geometry only.
#include <cstddef>
#include <cstdint>

#include "neighbour/avx512.hpp"

namespace sph::neighbour {

struct FilteredPartners {
  std::size_t local = 0, remote = 0;
};

/// Candidates' coordinates `near` by axis (near[a * m + k]). `local` and
/// `remote` have room for m + 8 entries each (the 8-lane filter stores whole
/// vectors past the end of what it keeps).
template <int Dim>
inline FilteredPartners filter_candidates(const double* xi, const double* near, const std::uint32_t* candidates,
                                          std::size_t m, std::uint32_t i, std::uint32_t block_end, double radius_sq,
                                          std::uint32_t* local, std::uint32_t* remote) {
  // Branch-free: every candidate is written to both, and each end moves past
  // it only when it belongs there.
  FilteredPartners n;
  for (std::size_t k = 0; k < m; ++k) {
    double r2 = 0.0;
    for (int a = 0; a < Dim; ++a) {
      const double d = xi[a] - near[a * m + k];
      r2 += d * d;
    }
    const std::uint32_t j = candidates[k];
    const bool partner = (j > i) & (r2 < radius_sq);
    local[n.local] = remote[n.remote] = j;
    n.local += partner & (j < block_end);
    n.remote += partner & (j >= block_end);
  }
  return n;
}

/// The same with 8 candidates a step (AVX-512), bitwise the same result:
/// defined for Dim 1-3 in candidate_filter_avx512.cpp where the build has it
/// (SPH_AVX512); call only where avx512_supported().
template <int Dim>
FilteredPartners filter_candidates_8(const double* xi, const double* near, const std::uint32_t* candidates,
                                     std::size_t m, std::uint32_t i, std::uint32_t block_end, double radius_sq,
                                     std::uint32_t* local, std::uint32_t* remote);

/// The 8-lane filter when `vector` (which needs avx512_supported()),
/// else the scalar one.
template <int Dim>
inline FilteredPartners filter_candidates(bool vector, const double* xi, const double* near,
                                          const std::uint32_t* candidates, std::size_t m, std::uint32_t i,
                                          std::uint32_t block_end, double radius_sq, std::uint32_t* local,
                                          std::uint32_t* remote) {
#ifdef SPH_AVX512
  if (vector) return filter_candidates_8<Dim>(xi, near, candidates, m, i, block_end, radius_sq, local, remote);
#endif
  return filter_candidates<Dim>(xi, near, candidates, m, i, block_end, radius_sq, local, remote);
}

}  // namespace sph::neighbour
