#pragma once
// The SPH rates of the paper, eqs. (3)–(5), over a half pair list:
//   (3) drho_i/dt = rho_i sum_j (m_j/rho_j) v_ij . grad_i W_ij
//   (4) dv_i/dt   = - sum_j m_j (P_i/rho_i^2 + P_j/rho_j^2 + Pi_ij) grad_i W_ij
//   (5) de_i/dt   = sum_j m_j (P_i/rho_i^2 + Pi_ij/2) v_ij . grad_i W_ij
// with W_ij = W(|x_ij|, h_ij), h_ij = (h_i + h_j)/2, so grad_j W_ij = -grad_i W_ij
// and the momentum exchange of every pair is exactly equal and opposite.
//
// The pressure terms come in three forms (a policy, chosen by the deck):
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

#include "neighbour/pair_list.hpp"
#include "physics/artificial_stress.hpp"
#include "physics/particles.hpp"

namespace sph::physics {

/// Kernel symmetrisation for unequal h (shared/reference §8); both make
/// grad_i W_ij = -grad_j W_ji, hence exact momentum conservation. grad_factor
/// is (1/r) dW_ij/dr with one division (1/h_i, 1/h_j come hoisted per particle).
/// (i) W_ij = W(r, (h_i + h_j)/2)  (Benz; used with constant h too)
struct MeanSmoothingLength {
  template <class Kernel>
  static double grad_factor(double r, double hi, double hj, double /*inv_hi*/, double /*inv_hj*/) {
    const double h = 0.5 * (hi + hj), d = std::max(r, h);
    const double inverse = 1.0 / (h * d);  // 1/h = d inverse; 1/q = h/r = h h inverse wherever r >= h
    return Kernel::gradient_factor(r * d * inverse, h * h * inverse, d * inverse);
  }
  template <class Kernel>
  static double value(double r, double hi, double hj) {
    return Kernel::W(r, 0.5 * (hi + hj));
  }
};
/// (ii) W_ij = [W(r, h_i) + W(r, h_j)]/2  (Hernquist & Katz 1989)
struct MeanKernel {
  template <class Kernel>
  static double grad_factor(double r, double hi, double hj, double inv_hi, double inv_hj) {
    const double inv_r = 1.0 / std::max(r, std::min(hi, hj));  // exact wherever a kernel reads 1/q (r >= h)
    return 0.5 * (Kernel::gradient_factor(r * inv_hi, hi * inv_r, inv_hi) +
                  Kernel::gradient_factor(r * inv_hj, hj * inv_r, inv_hj));
  }
  template <class Kernel>
  static double value(double r, double hi, double hj) {
    return 0.5 * (Kernel::W(r, hi) + Kernel::W(r, hj));
  }
};

/// Pressure terms of one pair. With the pair loop's masses they enter as
///   (4) dv_i/dt -= m_j (momentum + Pi_ij) grad_i W_ij,  dv_j/dt += m_i (...) grad_i W_ij
///   (5) de_i/dt += m_j (work_i + Pi_ij/2) v_ij.grad_i W_ij,  de_j/dt += m_i (work_j + Pi_ij/2) (...)
/// and momentum = work_i + work_j, so every form conserves momentum and total
/// energy exactly. Each form hoists what it can into per-particle factors
/// (phase 0), so the pair function has no divisions by per-particle values.
struct PairPressure {
  double momentum, work_i, work_j;
};

/// Eqs. (4)-(5) as printed: P_i/rho_i^2 + P_j/rho_j^2.
struct PaperForm {
  struct Factors {
    double p_over_rho2;
  };
  static Factors factors(double p, double rho, double /*m*/) { return {p / (rho * rho)}; }
  static PairPressure pair(const Factors& i, const Factors& j) {
    return {i.p_over_rho2 + j.p_over_rho2, i.p_over_rho2, j.p_over_rho2};
  }
};

/// (P_i + P_j)/(rho_i rho_j): work_i = P_i/(rho_i rho_j) is P_i/rho_i^2 drho_i/dt of (3).
struct VolumeForm {
  struct Factors {
    double p_over_rho, inv_rho;
  };
  static Factors factors(double p, double rho, double /*m*/) { return {p / rho, 1.0 / rho}; }
  static PairPressure pair(const Factors& i, const Factors& j) {
    const double work_i = i.p_over_rho * j.inv_rho, work_j = j.p_over_rho * i.inv_rho;
    return {work_i + work_j, work_i, work_j};
  }
};

/// Multi-phase form of Hu & Adams (JCP 213, 2006): the pair exchanges the
/// inter-particle pressure P_ij = (rho_j P_i + rho_i P_j)/(rho_i + rho_j) over
/// the "area" V_i^2 + V_j^2 (V = m/rho):
///   m_i dv_i/dt = - sum_j (V_i^2 + V_j^2) P_ij grad_i W_ij.
/// P_ij is the density-weighted interface pressure, the pressure at the
/// point between i and j where dP/rho is continuous: in hydrostatic rest it
/// sits on the linear profile P_c - rho g y even when i and j are on opposite
/// sides of a density jump, where (P_i + P_j)/2 would carry the heavy fluid's
/// 10x steeper gradient into the light one. Work split: m_i de_i = V_i^2 P_ij
/// v_ij.grad W (and V_j^2 for j), which in a uniform fluid is the usual
/// symmetric form. In the pair loop's units (times m_j, m_i):
/// momentum = (V_i^2 + V_j^2) P_ij / (m_i m_j).
struct InterfaceForm {
  struct Factors {
    double p, rho, v2_over_m, inv_m;  // v2_over_m = V^2/m = m/rho^2
  };
  static Factors factors(double p, double rho, double m) { return {p, rho, m / (rho * rho), 1.0 / m}; }
  static PairPressure pair(const Factors& i, const Factors& j) {
    const double p_ij = (j.rho * i.p + i.rho * j.p) / (i.rho + j.rho);
    const double work_i = i.v2_over_m * j.inv_m * p_ij, work_j = j.v2_over_m * i.inv_m * p_ij;
    return {work_i + work_j, work_i, work_j};
  }
};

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

 private:
  /// The terms of one pair to add to dv/dt, (1/rho) drho/dt and de/dt.
  struct Terms {
    Vec a;
    double b, c;
    void add(const Terms& t) {
      a += t.a;
      b += t.b;
      c += t.c;
    }
  };
  std::vector<Terms> slots_;        ///< j-side terms of the remote pairs
  std::vector<Terms> accumulated_;  ///< per particle: own rows and local pairs (images included)
  // per-particle factors hoisted out of the pair loop (images included)
  std::vector<typename Form::Factors> factors_;
  std::vector<double> volume_, stress_, inv_h_;
};

template <int Dim, class Kernel, class Viscosity, class Form, class Symmetrisation>
void PairRates<Dim, Kernel, Viscosity, Form, Symmetrisation>::compute(Particles<Dim>& p, const neighbour::HalfPairList& pairs,
                                                const Viscosity& viscosity, const PressureTerms& terms) {
  const std::size_t n = p.real();  // rows and sums of real particles only; ghosts are partners
  const std::size_t all = p.size();
  slots_.resize(pairs.remote_pairs());
  accumulated_.resize(all);
  factors_.resize(all);
  volume_.resize(all);
  stress_.resize(all);
  inv_h_.resize(all);
  const auto* row_begin = pairs.row_begin.data();
  const auto* local_end = pairs.local_end.data();
  const auto* remote_begin = pairs.remote_begin.data();
  const auto* partner = pairs.partner.data();
  const ArtificialStress& artificial_stress = terms.artificial_stress;
  const bool stressed = artificial_stress.active();
  const double stress_reference = stressed ? artificial_stress.template inverse_reference<Kernel>() : 0.0;
  const std::size_t block = neighbour::HalfPairList::block;
#pragma omp parallel
  {
    // Phase 0: per-particle factors, so the pair loop has no divisions by them.
#pragma omp for schedule(static)
    for (std::size_t k = 0; k < all; ++k) {
      const double pressure = p.pressure[k] - terms.background_pressure;
      factors_[k] = Form::factors(pressure, p.rho[k], p.m[k]);
      stress_[k] = artificial_stress.stress(pressure, p.rho[k]);
      volume_[k] = p.m[k] / p.rho[k];
      inv_h_[k] = 1.0 / p.h[k];
    }
    // The block scheme is written out here and in physics/density.hpp: as a
    // shared helper taking the row as a lambda it cost 6 % more instructions
    // in this loop (callgrind, Cu/Al deck).
    {  // Phase 1: blocks of rows (restrict pointers scoped to it).
      // the state as plain arrays, so the pair loop does not reload their
      // addresses after every store to an accumulator
      const Vec* const __restrict x = p.x.data();
      const Vec* const __restrict v = p.v.data();
      const double* const __restrict rho = p.rho.data();
      const double* const __restrict h = p.h.data();
      const double* const __restrict c = p.sound_speed.data();
      const double* const __restrict m = p.m.data();
      const double* const __restrict volume = volume_.data();
      const double* const __restrict stress = stress_.data();
      const double* const __restrict inv_h = inv_h_.data();
      const typename Form::Factors* const __restrict factors = factors_.data();
      Terms* const __restrict accumulated = accumulated_.data();
      Terms* const __restrict slots = slots_.data();
#pragma omp for schedule(dynamic, 1)
      for (std::size_t first = 0; first < n; first += block) {
        const std::size_t last = std::min(first + block, n);
        std::fill(accumulated + first, accumulated + std::min(first + block, all), Terms{Vec::Zero(), 0.0, 0.0});
        for (std::size_t i = first; i < last; ++i) {
          const Vec xi = x[i], vi = v[i];
          const double rho_i = rho[i], hi = h[i], ci = c[i], mi = m[i], inv_hi = inv_h[i];
          const auto factors_i = factors[i];
          const double stress_i = stress[i];
          const double mi_over_rho_i = volume[i];
          Terms own{Vec::Zero(), 0.0, 0.0};
          // The pair (i, j): adds i's terms to `own` and returns j's; false for a
          // skin pair of the Verlet list (no interaction).
          auto interact = [&](std::size_t j, Terms& other) {
            const Vec x_ij = xi - x[j];
            const double r2 = x_ij.squaredNorm();
            const double hj = h[j];
            const double reach = Kernel::support * std::max(hi, hj);
            if (r2 >= reach * reach) return false;
            const Vec v_ij = vi - v[j];
            const double r = std::sqrt(r2);
            const double h_ij = 0.5 * (hi + hj);
            const Vec grad_W = Symmetrisation::template grad_factor<Kernel>(r, hi, hj, inv_hi, inv_h[j]) * x_ij;  // grad_i W_ij
            const double rho_j = rho[j], mj = m[j];
            PairPressure pressure = Form::pair(factors_i, factors[j]);  // P_i/rho_i^2 + P_j/rho_j^2 in (4)
            if (stressed && stress_i + stress[j] > 0.0) {  // off in most decks; zero unless a partner is in tension
              const double fn = artificial_stress.template repulsion<Kernel>(r / h_ij, stress_reference);
              const double ri = stress_i * fn, rj = stress[j] * fn;
              pressure = {pressure.momentum + ri + rj, pressure.work_i + ri, pressure.work_j + rj};
            }
            const double Pi_ij = viscosity(v_ij.dot(x_ij), r2, h_ij, ci + c[j], rho_i + rho_j);
            const double sym = pressure.momentum + Pi_ij;
            const double vgrad = v_ij.dot(grad_W);  // v_ij . grad_i W_ij = v_ji . grad_j W_ji
            own.a -= (mj * sym) * grad_W;                          // eq. (4), i side
            own.b += volume[j] * vgrad;                           // eq. (3), i side
            own.c += mj * (pressure.work_i + 0.5 * Pi_ij) * vgrad;   // eq. (5), i side
            other.a = (mi * sym) * grad_W;                         // eq. (4), j side
            other.b = mi_over_rho_i * vgrad;                       // eq. (3), j side
            other.c = mi * (pressure.work_j + 0.5 * Pi_ij) * vgrad;  // eq. (5), j side
            return true;
          };
          Terms other;
          for (std::size_t s = row_begin[i]; s < local_end[i]; ++s)  // j in this block
            if (interact(partner[s], other)) accumulated[partner[s]].add(other);
          for (std::size_t s = local_end[i], r = remote_begin[i]; s < row_begin[i + 1]; ++s, ++r)  // j in a later block
            if (!interact(partner[s], slots[r])) slots[r] = Terms{Vec::Zero(), 0.0, 0.0};
          accumulated[i].add(own);
        }
      }
    }
    // Phase 2: remote slots by column (implicit barrier above).
    const auto* col_begin = pairs.col_begin.data();
    const auto* col_slot = pairs.col_slot.data();
#pragma omp for schedule(static)
    for (std::size_t j = 0; j < n; ++j) {
      Terms sum = accumulated_[j];
      for (std::size_t k = col_begin[j]; k < col_begin[j + 1]; ++k) sum.add(slots_[col_slot[k]]);
      p.dv_dt[j] = sum.a;
      p.drho_dt[j] = p.rho[j] * sum.b;
      p.de_dt[j] = sum.c;
    }
  }
}

}  // namespace sph::physics
