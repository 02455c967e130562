// filter_candidates with 8 candidates a step: the only file of neighbour/
// compiled for AVX-512 (-mavx512f/dq/vl), called only where the CPU has it.
// The squared distance is summed over the axes in the same order, with the
// same roundings, as the scalar filter (no fused multiply-add), so the two
// keep the same partners. This file uses none of the header's inline
// functions, so no AVX-512 copy of them can stand in for the scalar one at
// link time (nm: the only weak symbols are filter_candidates_8).
#include <immintrin.h>

#include "neighbour/candidate_filter.hpp"

namespace sph::neighbour {

namespace {

/// Compress the lanes of `j` chosen by `keep` to the front, store all 8
/// (the room past the end is the caller's), and return how many were kept.
inline std::size_t store_kept(std::uint32_t* out, __mmask8 keep, __m256i j) {
  _mm256_storeu_si256(reinterpret_cast<__m256i*>(out), _mm256_maskz_compress_epi32(keep, j));
  return static_cast<std::size_t>(__builtin_popcount(keep));
}

}  // namespace

template <int Dim>
FilteredPartners filter_candidates_8(const double* xi, const double* near, const std::uint32_t* candidates,
                                     std::size_t m, std::uint32_t i, std::uint32_t block_end, double radius_sq,
                                     std::uint32_t* local, std::uint32_t* remote) {
  static_assert(Dim >= 1 && Dim <= 3);
  FilteredPartners n;
  __m512d centre[Dim];
  for (int a = 0; a < Dim; ++a) centre[a] = _mm512_set1_pd(xi[a]);
  const __m512d radius2 = _mm512_set1_pd(radius_sq);
  const __m256i row = _mm256_set1_epi32(static_cast<int>(i)), end = _mm256_set1_epi32(static_cast<int>(block_end));
  for (std::size_t k = 0; k < m; k += 8) {
    const __mmask8 lanes = m - k >= 8 ? __mmask8(0xff) : static_cast<__mmask8>((1u << (m - k)) - 1u);
    __m512d r2 = _mm512_setzero_pd();
    for (int a = 0; a < Dim; ++a) {
      const __m512d d = _mm512_sub_pd(centre[a], _mm512_maskz_loadu_pd(lanes, near + a * m + k));
      r2 = _mm512_add_pd(r2, _mm512_mul_pd(d, d));
    }
    const __m256i j = _mm256_maskz_loadu_epi32(lanes, candidates + k);
    const __mmask8 partner = _mm512_mask_cmp_pd_mask(lanes, r2, radius2, _CMP_LT_OQ) & _mm256_cmpgt_epu32_mask(j, row);
    const __mmask8 below = _mm256_cmplt_epu32_mask(j, end);
    n.local += store_kept(local + n.local, partner & below, j);
    n.remote += store_kept(remote + n.remote, partner & static_cast<__mmask8>(~below), j);
  }
  return n;
}

#define SPH_INSTANTIATE_FILTER(D)                                                                                  \
  template FilteredPartners filter_candidates_8<D>(const double*, const double*, const std::uint32_t*, std::size_t, \
                                                   std::uint32_t, std::uint32_t, double, std::uint32_t*,           \
                                                   std::uint32_t*);
SPH_INSTANTIATE_FILTER(1)
SPH_INSTANTIATE_FILTER(2)
SPH_INSTANTIATE_FILTER(3)
#undef SPH_INSTANTIATE_FILTER

}  // namespace sph::neighbour
