#pragma once
// A pack of 8 doubles in one AVX-512 register, with the arithmetic the pair
// physics uses (physics/arithmetic.hpp lists it for double): the number type T
// of the vectorised pair rows, one pair per lane. For translation units built
// with -mavx512f -mavx512dq -mavx512vl only (physics/pair_rows_avx512.cpp),
// which run after the CPU has been asked (vector_rows_supported).
#include <immintrin.h>

#if !defined(__AVX512F__) || !defined(__AVX512DQ__) || !defined(__AVX512VL__)
#error "physics/simd_avx512.hpp needs -mavx512f -mavx512dq -mavx512vl"
#endif

namespace sph::physics::simd {

/// 8 doubles; a double converts to a pack of 8 copies.
struct D8 {
  __m512d v;
  D8() = default;
  D8(double x) : v(_mm512_set1_pd(x)) {}  // NOLINT: implicit, so that 0.5 * q reads as in the scalar code
  explicit D8(__m512d x) : v(x) {}
};
/// A condition per lane.
struct M8 {
  __mmask8 m;
};

inline D8 operator+(D8 a, D8 b) { return D8(_mm512_add_pd(a.v, b.v)); }
inline D8 operator-(D8 a, D8 b) { return D8(_mm512_sub_pd(a.v, b.v)); }
inline D8 operator*(D8 a, D8 b) { return D8(_mm512_mul_pd(a.v, b.v)); }
inline D8 operator/(D8 a, D8 b) { return D8(_mm512_div_pd(a.v, b.v)); }
inline D8& operator+=(D8& a, D8 b) { return a = a + b; }
inline D8& operator-=(D8& a, D8 b) { return a = a - b; }
inline D8& operator*=(D8& a, D8 b) { return a = a * b; }
inline M8 operator<(D8 a, D8 b) { return {_mm512_cmp_pd_mask(a.v, b.v, _CMP_LT_OQ)}; }
inline M8 operator>(D8 a, D8 b) { return {_mm512_cmp_pd_mask(a.v, b.v, _CMP_GT_OQ)}; }
inline M8 operator>=(D8 a, D8 b) { return {_mm512_cmp_pd_mask(a.v, b.v, _CMP_GE_OQ)}; }

inline D8 select(M8 condition, D8 if_true, D8 if_false) {
  return D8(_mm512_mask_blend_pd(condition.m, if_false.v, if_true.v));
}
inline bool any(M8 condition) { return condition.m != 0; }
inline D8 max(D8 a, D8 b) { return D8(_mm512_max_pd(a.v, b.v)); }
inline D8 min(D8 a, D8 b) { return D8(_mm512_min_pd(a.v, b.v)); }
inline D8 sqrt(D8 a) { return D8(_mm512_sqrt_pd(a.v)); }
/// The sum of the 8 lanes, in a fixed order.
inline double sum(D8 a) { return _mm512_reduce_add_pd(a.v); }

}  // namespace sph::physics::simd
