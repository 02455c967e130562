#pragma once
// Summation density, the SPH interpolant (1)-(2) applied to rho itself:
//   rho_i = sum_j m_j W_ij   (j over all neighbours, images included, and i itself),
// with the pair kernel W_ij of the symmetrisation policy (MeanSmoothingLength:
// W(r, (h_i + h_j)/2); MeanKernel: (W(r, h_i) + W(r, h_j))/2) and the self term
// m_i W(0, h_i). An opt-in alternative to the continuity equation (3)
// (numerics.density = "summation").
//
// Why: (3) in the form drho_i/dt = rho_i sum_j (m_j/rho_j) v_ij . grad_i W_ij
// estimates div v with the volumes m_j/rho_j of the neighbours. Where the gas
// expands by a large factor (the centre of a blast wave, rho/rho0 ~ 0.03) an
// over-estimated rho_j makes the volumes, hence div v, too small, and the error
// feeds on itself: rho stays several times above the density the particle
// spacing implies and the gas does too little p dV work (measured in the
// explosion case: rho = 0.13 by (3) where the summation gives 0.03).
// The summation cannot drift from the particle distribution.
//
// Atomic-free symmetric accumulation as in PairRates (physics/equations.hpp):
// one thread runs each block of the pair list; j's term of pair (i, j) goes
// straight into j when j is in i's block, else to the pair's slot, added in
// phase 2 in ascending slot order, so the result is bitwise the same for any
// thread count. Only real particles are summed; images take their
// source's density (Boundaries::update_images).
#include <algorithm>
#include <cstddef>
#include <vector>

#include <omp.h>

#include "neighbour/pair_list.hpp"
#include "physics/choice.hpp"
#include "physics/particles.hpp"

namespace sph::physics {

template <int Dim, class Kernel, class Symmetrisation>
class SummationDensity {
 public:
  /// Sets p.rho[i] for the real particles from positions, masses and h.
  void compute(Particles<Dim>& p, const neighbour::HalfPairList& pairs) {
    const std::size_t n = p.real();
    slots_.resize(pairs.remote_pairs());
    sum_.resize(p.size());
    const auto* row_begin = pairs.row_begin.data();
    const auto* local_end = pairs.local_end.data();
    const auto* remote_begin = pairs.remote_begin.data();
    const auto* partner = pairs.partner.data();
    const std::size_t block = neighbour::HalfPairList::block;
#pragma omp parallel
    {
      // this thread's blocks, then its particles (HalfPairList::share)
      const neighbour::HalfPairList::Share share = pairs.share(omp_get_thread_num(), omp_get_num_threads(), n, n);
      for (std::size_t b = share.first_block; b < share.last_block; ++b) {
        const std::size_t first = b * block, last = std::min(first + block, n);
        std::fill(sum_.begin() + first, sum_.begin() + std::min(first + block, p.size()), 0.0);
        for (std::size_t i = first; i < last; ++i) {
          const double hi = p.h[i];
          double rho = p.m[i] * Kernel::W(0.0, hi);  // self term
          auto w_ij = [&](std::size_t j) {
            return Symmetrisation::template value<Kernel>((p.x[i] - p.x[j]).norm(), hi, p.h[j]);
          };
          for (std::size_t s = row_begin[i]; s < local_end[i]; ++s) {  // j in this block
            const std::size_t j = partner[s];
            const double w = w_ij(j);
            rho += p.m[j] * w;
            sum_[j] += p.m[i] * w;
          }
          for (std::size_t s = local_end[i], r = remote_begin[i]; s < row_begin[i + 1]; ++s, ++r) {  // a later block
            const std::size_t j = partner[s];
            const double w = w_ij(j);
            rho += p.m[j] * w;
            slots_[r] = p.m[i] * w;
          }
          sum_[i] += rho;
        }
      }
      const auto* col_begin = pairs.col_begin.data();
      const auto* col_slot = pairs.col_slot.data();
#pragma omp barrier
      for (std::size_t j = share.first; j < share.last; ++j) {
        double rho = sum_[j];
        for (std::size_t k = col_begin[j]; k < col_begin[j + 1]; ++k) rho += slots_[col_slot[k]];
        p.rho[j] = rho;
      }
    }
  }

 private:
  std::vector<double> slots_, sum_;
};

}  // namespace sph::physics

namespace sph::physics {

/// Where rho comes from (numerics.density), resolved once at set-up.
enum class DensityMode { continuity, standard_continuity, summation };
struct ContinuityDensity {
  static constexpr Choice choice{
      "continuity",
      "integrate the continuity equation (3), the paper's: drho_i/dt = rho_i sum_j (m_j/rho_j) v_ij.grad_i W_ij"};
  static constexpr DensityMode mode = DensityMode::continuity;
};
struct StandardContinuityDensity {
  static constexpr Choice choice{
      "continuity_standard",
      "integrate the standard continuity form drho_i/dt = sum_j m_j v_ij.grad_i W_ij (Monaghan 1992)"};
  static constexpr DensityMode mode = DensityMode::standard_continuity;
};
struct SummedDensity {
  static constexpr Choice choice{"summation", "rho_i = sum_j m_j W_ij each cycle (cannot drift from the particles)"};
  static constexpr DensityMode mode = DensityMode::summation;
};
/// Every density mode a deck can name; the first is the default.
using DensityModes = TypeList<ContinuityDensity, StandardContinuityDensity, SummedDensity>;

}  // namespace sph::physics
