#pragma once
// The SPH rates of the paper, eqs. (3)–(5), over a half pair list:
//   (3) drho_i/dt = rho_i sum_j (m_j/rho_j) v_ij . grad_i W_ij
//   (4) dv_i/dt   = - sum_j m_j (P_i/rho_i^2 + P_j/rho_j^2 + Pi_ij) grad_i W_ij
//   (5) de_i/dt   = sum_j m_j (P_i/rho_i^2 + Pi_ij/2) v_ij . grad_i W_ij
// with W_ij = W(|x_ij|, h_ij), h_ij = (h_i + h_j)/2, so grad_j W_ij = -grad_i W_ij
// and the momentum exchange of every pair is exactly equal and opposite.
// The terms of one pair are physics/pair_terms.hpp; this file sums them, with
// scalar rows (one partner at a time) or, where the CPU has AVX-512, 8-lane
// rows (physics/pair_rows_avx512.cpp) that run the same pair_terms on packs.
//
// The pressure terms come in three forms (a policy, chosen by the deck;
// defined in physics/pair_terms.hpp):
//  - PaperForm: eqs. (4)-(5) as printed, P_i/rho_i^2 + P_j/rho_j^2;
//  - VolumeForm: (P_i + P_j)/(rho_i rho_j) in (4) and P_i/(rho_i rho_j) in (5);
//  - InterfaceForm: Hu & Adams' multi-phase form with a density-weighted
//    inter-particle pressure (hydrostatic rest across a density jump).
// All conserve momentum and total energy exactly. Only VolumeForm makes (5)
// the same work P_i/rho_i^2 drho_i/dt that (3) implies when neighbours differ in
// density: with the printed form, an aluminium particle next to copper (density
// ratio 3.3) gains or loses internal energy ~3x faster than its compression
// implies, which drove e < 0 and a blow-up at 0.7 us in the Cu/Al impact.
//
// Atomic-free symmetric accumulation. Each pair (i < j) is evaluated once, by
// the thread that owns i's block of the pair list (neighbour/pair_list.hpp:
// fixed blocks of consecutive particles; one thread runs a whole block, rows in
// order). Its i-side terms go into i's accumulator; its j-side terms go
// straight into j's accumulator when j is in the same block (local pair, no
// other thread touches that block), or into the pair's own slot when j is in
// a later block (remote pair). In phase 2 every particle adds its remote
// slots, in ascending slot order, from the transposed list. No two threads
// write one location, and every sum is taken in an order fixed by the pair
// list alone, so the rates are bitwise the same for any thread count.
#include <algorithm>
#include <cmath>
#include <cstddef>
#include <vector>

#include <omp.h>

#include "neighbour/pair_list.hpp"
#include "physics/artificial_stress.hpp"
#include "physics/pair_terms.hpp"
#include "physics/particles.hpp"

namespace sph::physics {

template <int Dim, class Kernel, class Viscosity, class Form = PaperForm, class Symmetrisation = MeanSmoothingLength>
class PairRates {
 public:
  using Vec = typename Particles<Dim>::Vec;

  /// Fills p.dv_dt, p.drho_dt, p.de_dt from the current state (pressure and
  /// sound speed must be up to date). The pair terms use P - background_pressure:
  /// a uniform pressure exerts no force and does no net work in a closed or
  /// periodic domain, but in SPH it multiplies the lattice error of
  /// sum_j V_j grad W_ij (zero only on a perfect lattice). Where P >> rho c^2,
  /// as in the light layer of the Rayleigh-Taylor deck, that error outgrows the
  /// restoring force and the lattice goes unstable (pairing of rows). Particles
  /// in tension get the artificial stress (physics/artificial_stress.hpp).
  void compute(Particles<Dim>& p, const neighbour::HalfPairList& pairs, const Viscosity& viscosity,
               const PressureTerms& terms = {});

  /// Whether compute() takes 8 partners per step (physics/pair_rows_avx512.cpp):
  /// by default wherever this build and CPU can; off = the scalar rows.
  bool vectorised() const { return vectorised_; }
  void set_vectorised(bool on) { vectorised_ = on && has_vector_rows<Dim, Viscosity>() && vector_rows_supported(); }
  /// The continuity form: false (default) the paper's (3), drho_i/dt = rho_i sum_j (m_j/rho_j) v_ij . grad_i W_ij;
  /// true the standard (3'), drho_i/dt = sum_j m_j v_ij . grad_i W_ij (Monaghan 1992, eq. 2.9). The pair
  /// terms sum volume_j v_ij . grad W either way: volume_j is m_j/rho_j for (3), m_j for (3').
  void set_standard_continuity(bool on) { standard_continuity_ = on; }

 private:
  using Terms = PairTerms<double, Dim>;
  using Arrays = PairArrays<Dim, Form>;
  /// Rows [first, last) of one block, one partner at a time.
  static void scalar_rows(const Arrays& arrays, std::size_t first, std::size_t last, const Viscosity& viscosity,
                          const PairStress& stress);

  bool vectorised_ = has_vector_rows<Dim, Viscosity>() && vector_rows_supported();
  bool standard_continuity_ = false;
  std::vector<Terms> slots_;        ///< j-side terms of the remote pairs
  std::vector<Terms> accumulated_;  ///< per particle: own rows and local pairs (images included)
  /// per particle (images included): the state the pair terms read, with
  /// the factors hoisted out of the pair loop
  std::vector<PackedPoint<Dim, Form>> points_;
};

template <int Dim, class Kernel, class Viscosity, class Form, class Symmetrisation>
void PairRates<Dim, Kernel, Viscosity, Form, Symmetrisation>::scalar_rows(const Arrays& shared, std::size_t first,
                                                                          std::size_t last, const Viscosity& viscosity,
                                                                          const PairStress& stress) {
  // a local copy and plain restrict pointers, so the loop does not reload the
  // array addresses after every store to an accumulator
  const Arrays arrays = shared;
  Terms* const __restrict accumulated = arrays.accumulated;
  Terms* const __restrict slots = arrays.slots;
  const std::uint32_t* const __restrict partner = arrays.partner;
  for (std::size_t i = first; i < last; ++i) {
    const PairPoint<double, Dim, Form> point_i = arrays.point(i);
    Terms own{}, other;
    for (std::size_t s = arrays.row_begin[i]; s < arrays.local_end[i]; ++s)  // j in this block
      if (pair_terms<Kernel, Symmetrisation>(point_i, arrays.point(partner[s]), viscosity, stress, own, other))
        accumulated[partner[s]].add(other);
    for (std::size_t s = arrays.local_end[i], r = arrays.remote_begin[i]; s < arrays.row_begin[i + 1]; ++s, ++r)
      if (!pair_terms<Kernel, Symmetrisation>(point_i, arrays.point(partner[s]), viscosity, stress, own, slots[r]))
        slots[r] = Terms{};  // j in a later block
    accumulated[i].add(own);
  }
}

template <int Dim, class Kernel, class Viscosity, class Form, class Symmetrisation>
void PairRates<Dim, Kernel, Viscosity, Form, Symmetrisation>::compute(Particles<Dim>& p,
                                                                      const neighbour::HalfPairList& pairs,
                                                                      const Viscosity& viscosity,
                                                                      const PressureTerms& terms) {
  const std::size_t n = p.real();  // rows and sums of real particles only; ghosts are partners
  const std::size_t all = p.size();
  slots_.resize(pairs.remote_pairs());
  accumulated_.resize(all);
  points_.resize(all);
  const auto* row_begin = pairs.row_begin.data();
  const auto* local_end = pairs.local_end.data();
  const auto* remote_begin = pairs.remote_begin.data();
  const auto* partner = pairs.partner.data();
  const ArtificialStress& artificial_stress = terms.artificial_stress;
  PairStress stress{artificial_stress, 0.0};
  if (artificial_stress.active()) stress.inverse_reference = artificial_stress.template inverse_reference<Kernel>();
  const std::size_t block = neighbour::HalfPairList::block;
  const Arrays arrays{points_.data(), all,       accumulated_.data(), slots_.data(),
                      row_begin,      local_end, remote_begin,        partner};
#pragma omp parallel
  {
    // This thread's blocks and particles, the same in every phase (HalfPairList::share).
    const neighbour::HalfPairList::Share share = pairs.share(omp_get_thread_num(), omp_get_num_threads(), n, all);
    // Phase 0: each particle's record, with the per-particle factors, so the
    // pair loop has no divisions by them.
    for (std::size_t k = share.first; k < share.last; ++k) {
      const double pressure = p.pressure[k] - terms.background_pressure;
      PairPoint<double, Dim, Form>& point = points_[k].point;
      for (int a = 0; a < Dim; ++a) {
        point.x[a] = p.x[k][a];
        point.v[a] = p.v[k][a];
      }
      point.rho = p.rho[k], point.h = p.h[k], point.inv_h = 1.0 / p.h[k], point.sound_speed = p.sound_speed[k];
      point.m = p.m[k];
      point.volume = standard_continuity_ ? p.m[k] : p.m[k] / p.rho[k];  // (3') or (3)
      point.stress = artificial_stress.stress(pressure, p.rho[k]);
      point.factors = Form::factors(pressure, p.rho[k], p.m[k]);
    }
#pragma omp barrier
    // The block scheme is written out here and in physics/density.hpp: a
    // shared helper taking the row as a lambda was slower (perf/README.md).
    // Phase 1: this thread's blocks of rows, in order (any order and any
    // thread gives the same sums).
    for (std::size_t b = share.first_block; b < share.last_block; ++b) {
      const std::size_t first = b * block, last = std::min(first + block, n);
      std::fill(accumulated_.begin() + first, accumulated_.begin() + std::min(first + block, all), Terms{});
      if constexpr (has_vector_rows<Dim, Viscosity>())
        if (vectorised_) {
          vector_rows<Dim, Kernel, Viscosity, Form, Symmetrisation>(arrays, first, last, viscosity, stress);
          continue;
        }
      scalar_rows(arrays, first, last, viscosity, stress);
    }
#pragma omp barrier
    // Phase 2: remote slots by column.
    const auto* col_begin = pairs.col_begin.data();
    const auto* col_slot = pairs.col_slot.data();
    for (std::size_t j = share.first; j < std::min(share.last, n); ++j) {
      Terms sum = accumulated_[j];
      for (std::size_t k = col_begin[j]; k < col_begin[j + 1]; ++k) sum.add(slots_[col_slot[k]]);
      p.dv_dt[j] = Eigen::Map<const Vec>(sum.acceleration);
      p.drho_dt[j] = standard_continuity_ ? sum.density_rate_over_rho
                                          : p.rho[j] * sum.density_rate_over_rho;  // (3'), (3)
      p.de_dt[j] = sum.energy_rate;
    }
  }
}

}  // namespace sph::physics
