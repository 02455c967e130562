#pragma once
// Whether this build has the files compiled for AVX-512 (SPH_AVX512: the
// list filter, neighbour/candidate_filter_avx512.cpp, and the pair rows,
// physics/pair_rows_avx512.cpp) and this CPU runs them (AVX-512 F, DQ, VL).
// Asked once; the lowest layer, so both users can include it.

namespace sph::neighbour {

inline bool avx512_supported() {
#ifdef SPH_AVX512
  static const bool yes = __builtin_cpu_supports("avx512f") && __builtin_cpu_supports("avx512dq") &&
                          __builtin_cpu_supports("avx512vl");
  return yes;
#else
  return false;
#endif
}

}  // namespace sph::neighbour
