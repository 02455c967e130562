// physics/eos_rows.hpp's eos_vector_rows: each EOS's state<T> with T = a pack
// of 8 doubles (physics/simd_avx512.hpp). Built with -mavx512f -mavx512dq
// -mavx512vl and -ffp-contract=off (physics/CMakeLists.txt): the scalar build
// has no fused multiply-adds either, and every operation of state<T> (+, -,
// *, /, sqrt, a comparison and a blend) is then the same IEEE operation lane
// by lane, so the results are bitwise the scalar ones. Run only where
// eos_vector_rows_supported() says the CPU has AVX-512. As in
// physics/pair_rows_avx512.cpp, nothing compiled here may also be compiled in
// another file: state<T> is instantiated here only with D8, and it calls no
// inline function that takes doubles.
#include <cstddef>
#include <cstdint>

#include "physics/eos.hpp"
#include "physics/eos_rows.hpp"
#include "physics/simd_avx512.hpp"

namespace sph::physics {

template <class Eos>
void eos_vector_rows(const Eos& eos, const double* rho, const double* e, const std::int64_t* material, std::int64_t k,
                     std::size_t first, std::size_t last, double* pressure, double* sound_speed) {
  using simd::D8;
  const __m512i of_material = _mm512_set1_epi64(k);
  for (std::size_t i = first; i < last; i += 8) {
    const int lanes = last - i >= 8 ? 8 : static_cast<int>(last - i);
    const __mmask8 live = static_cast<__mmask8>((1u << lanes) - 1);
    const __mmask8 mine = _mm512_mask_cmpeq_epi64_mask(live, _mm512_maskz_loadu_epi64(live, material + i), of_material);
    if (!mine) continue;
    // the other lanes get a harmless state (rho = 1, e = 0) and are not stored
    const D8 rho_i(_mm512_mask_loadu_pd(_mm512_set1_pd(1.0), mine, rho + i)), e_i(_mm512_maskz_loadu_pd(mine, e + i));
    const EosStateOf<D8> s = eos.state(rho_i, e_i);
    _mm512_mask_storeu_pd(pressure + i, mine, s.pressure.v);
    _mm512_mask_storeu_pd(sound_speed + i, mine, s.sound_speed.v);
  }
}

// One instantiation per EOS of the variant (physics/eos.hpp: EquationOfState).
#define SPH_EOS_ROWS(Eos)                                                                                         \
  template void eos_vector_rows<Eos>(const Eos&, const double*, const double*, const std::int64_t*, std::int64_t, \
                                     std::size_t, std::size_t, double*, double*);
SPH_EOS_ROWS(IdealGas)
SPH_EOS_ROWS(IsothermalGas)
SPH_EOS_ROWS(MieGruneisen)
#undef SPH_EOS_ROWS

}  // namespace sph::physics
