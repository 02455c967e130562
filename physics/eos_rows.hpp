#pragma once
// The equations of state 8 particles at a time (AVX-512), for the state
// update (physics/state_update.hpp: update_eos): each EOS's own state<T>
// (physics/eos.hpp) with T = a pack of 8 doubles, in
// physics/eos_rows_avx512.cpp, which is built without fused multiply-adds:
// the packs give bitwise the scalar eos(rho, e).
#include <cstddef>
#include <cstdint>

#include "neighbour/avx512.hpp"

namespace sph::physics {

/// For each i in [first, last) with material[i] == k: pressure[i] and
/// sound_speed[i] from eos.state(rho[i], e[i]); the other entries untouched.
template <class Eos>
void eos_vector_rows(const Eos& eos, const double* rho, const double* e, const std::int64_t* material, std::int64_t k,
                     std::size_t first, std::size_t last, double* pressure, double* sound_speed);

/// Whether this build has eos_vector_rows (call it only under if constexpr of this).
constexpr bool has_eos_vector_rows() {
#ifdef SPH_AVX512
  return true;
#else
  return false;
#endif
}

/// Whether this build has eos_vector_rows and this CPU runs them.
inline bool eos_vector_rows_supported() { return has_eos_vector_rows() && neighbour::avx512_supported(); }

}  // namespace sph::physics
