#pragma once
// The terms of one SPH pair (i, j) in eqs. (3)-(5), written once for any
// number type T (physics/arithmetic.hpp): T = double in the scalar pair loop,
// T = a pack of 8 partners j in the vectorised one (physics/simd_avx512.hpp,
// physics/pair_rows_avx512.cpp). Particle i is always one particle (double);
// j is one particle or one pack. No Eigen here, so the vectorised translation
// unit sees nothing but this physics.
#include <cstddef>
#include <cstdint>
#include <type_traits>

#include "neighbour/avx512.hpp"
#include "physics/arithmetic.hpp"
#include "physics/artificial_stress.hpp"
#include "physics/choice.hpp"
#include "physics/viscosity.hpp"

namespace sph::physics {

/// Kernel symmetrisation for unequal h (shared/reference §8); both make
/// grad_i W_ij = -grad_j W_ji, hence exact momentum conservation. grad_factor
/// is (1/r) dW_ij/dr with one division (1/h_i, 1/h_j come hoisted per particle).
/// (i) W_ij = W(r, (h_i + h_j)/2)  (Benz; used with constant h too)
struct MeanSmoothingLength {
  static constexpr Choice choice{"mean_h", "W(r, (h_i + h_j)/2) (Benz 1990)"};
  template <class Kernel, class T>
  static T grad_factor(T r, T hi, T hj, T /*inv_hi*/, T /*inv_hj*/) {
    const T h = 0.5 * (hi + hj), d = max(r, h);
    const T inverse = 1.0 / (h * d);  // 1/h = d inverse; 1/q = h/r = h h inverse wherever r >= h
    return Kernel::gradient_factor(r * d * inverse, h * h * inverse, d * inverse);
  }
  template <class Kernel>
  static double value(double r, double hi, double hj) {
    return Kernel::W(r, 0.5 * (hi + hj));
  }
};
/// (ii) W_ij = [W(r, h_i) + W(r, h_j)]/2  (Hernquist & Katz 1989)
struct MeanKernel {
  static constexpr Choice choice{"mean_kernel", "(W(r, h_i) + W(r, h_j))/2 (Hernquist & Katz 1989)"};
  template <class Kernel, class T>
  static T grad_factor(T r, T hi, T hj, T inv_hi, T inv_hj) {
    const T inv_r = 1.0 / max(r, min(hi, hj));  // exact wherever a kernel reads 1/q (r >= h)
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
/// (phase 0 of the pair loop), so the pair function has no divisions by
/// per-particle values.
template <class T>
struct PairPressure {
  T momentum, work_i, work_j;
};

/// Eqs. (4)-(5) as printed: P_i/rho_i^2 + P_j/rho_j^2.
struct PaperForm {
  static constexpr Choice choice{"paper", "eqs. (4)-(5) as printed: P_i/rho_i^2 + P_j/rho_j^2"};
  template <class T>
  struct Factors {
    T p_over_rho2;
  };
  static Factors<double> factors(double p, double rho, double /*m*/) { return {p / (rho * rho)}; }
  template <class T>
  static PairPressure<T> pair(const Factors<double>& i, const Factors<T>& j) {
    return {i.p_over_rho2 + j.p_over_rho2, i.p_over_rho2, j.p_over_rho2};
  }
};

/// (P_i + P_j)/(rho_i rho_j): work_i = P_i/(rho_i rho_j) is P_i/rho_i^2 drho_i/dt of (3).
struct VolumeForm {
  static constexpr Choice choice{
      "volume", "(P_i + P_j)/(rho_i rho_j): the p dV of eq. (3) across density jumps (shocked solids)"};
  template <class T>
  struct Factors {
    T p_over_rho, inv_rho;
  };
  static Factors<double> factors(double p, double rho, double /*m*/) { return {p / rho, 1.0 / rho}; }
  template <class T>
  static PairPressure<T> pair(const Factors<double>& i, const Factors<T>& j) {
    const T work_i = i.p_over_rho * j.inv_rho, work_j = j.p_over_rho * i.inv_rho;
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
  static constexpr Choice choice{"interface",
                                 "Hu & Adams (2006) density-weighted pair pressure: hydrostatic rest across density "
                                 "jumps (its energy term is not the p dV of eq. 3 across a jump)"};
  template <class T>
  struct Factors {
    T p, rho, v2_over_m, inv_m;  // v2_over_m = V^2/m = m/rho^2
  };
  static Factors<double> factors(double p, double rho, double m) { return {p, rho, m / (rho * rho), 1.0 / m}; }
  template <class T>
  static PairPressure<T> pair(const Factors<double>& i, const Factors<T>& j) {
    const T p_ij = (j.rho * i.p + i.rho * j.p) / (i.rho + j.rho);
    const T work_i = i.v2_over_m * j.inv_m * p_ij, work_j = j.v2_over_m * i.inv_m * p_ij;
    return {work_i + work_j, work_i, work_j};
  }
};

/// Every pressure-term form a deck can name (numerics.formulation); the first is the default.
using PressureForms = TypeList<PaperForm, VolumeForm, InterfaceForm>;
/// Every kernel symmetrisation (numerics.kernel_symmetrisation); the first is the default.
using Symmetrisations = TypeList<MeanSmoothingLength, MeanKernel>;

/// One particle as the pair terms read it: its state and the per-particle
/// factors of phase 0 (1/h, m/rho, the artificial stress R, the form's factors).
template <class T, int Dim, class Form>
struct PairPoint {
  T x[Dim], v[Dim];
  T rho, h, inv_h, sound_speed, m, volume, stress;
  typename Form::template Factors<T> factors;
};

/// The terms of one pair for one side, or their sum over a particle's pairs.
/// Laid out as Dim + 2 doubles (per lane), in this order: the 8-lane rows
/// (physics/pair_rows_avx512.cpp) read and write the records as raw doubles.
template <class T, int Dim>
struct PairTerms {
  T acceleration[Dim];      ///< dv/dt, eq. (4)
  T density_rate_over_rho;  ///< (1/rho) drho/dt, eq. (3): the pair loop multiplies by rho_i at the end
  T energy_rate;            ///< de/dt, eq. (5)
  void add(const PairTerms& t) {
    for (int k = 0; k < Dim; ++k) acceleration[k] += t.acceleration[k];
    density_rate_over_rho += t.density_rate_over_rho;
    energy_rate += t.energy_rate;
  }
};

/// The artificial stress as the pair terms use it (physics/artificial_stress.hpp).
struct PairStress {
  ArtificialStress model;
  double inverse_reference = 0.0;  ///< model.inverse_reference<Kernel>() when model.active()
};

/// Whether a pair at squared distance r2 interacts: r < support max(h_i, h_j)
/// (the list holds skin pairs beyond it).
template <class Kernel, class T>
auto within_reach(T r2, T hi, T hj) {
  const T reach = Kernel::support * max(hi, hj);
  return r2 < reach * reach;
}

/// The pair (i, j) (or i with a pack of partners): adds i's terms to `on_i`,
/// sets j's in `on_j`, and returns where the pair interacts (r < support
/// max(h_i, h_j)); elsewhere (a skin pair of the Verlet list) both get
/// nothing. With T = double, `on_j` is left alone where the pair does not
/// interact. Always inlined: in the rows it is the whole loop body.
template <class Kernel, class Symmetrisation, class Form, class Viscosity, int Dim, class T>
[[gnu::always_inline]] inline auto pair_terms(const PairPoint<double, Dim, Form>& i, const PairPoint<T, Dim, Form>& j,
                                              const Viscosity& viscosity, const PairStress& stress,
                                              PairTerms<T, Dim>& on_i, PairTerms<T, Dim>& on_j) {
  T x_ij[Dim], r2 = 0.0;
  for (int k = 0; k < Dim; ++k) {
    x_ij[k] = i.x[k] - j.x[k];
    r2 += x_ij[k] * x_ij[k];
  }
  const auto inside = within_reach<Kernel>(r2, T(i.h), j.h);
  if (!any(inside)) return inside;
  T v_ij[Dim], vr = 0.0;
  for (int k = 0; k < Dim; ++k) {
    v_ij[k] = i.v[k] - j.v[k];
    vr += v_ij[k] * x_ij[k];
  }
  const T r = sqrt(r2), h_ij = 0.5 * (i.h + j.h);
  const T grad = Symmetrisation::template grad_factor<Kernel>(r, T(i.h), j.h, T(i.inv_h), j.inv_h);
  T grad_W[Dim], vgrad = 0.0;  // grad_i W_ij; v_ij . grad_i W_ij = v_ji . grad_j W_ji
  for (int k = 0; k < Dim; ++k) {
    grad_W[k] = grad * x_ij[k];
    vgrad += v_ij[k] * grad_W[k];
  }
  PairPressure<T> pressure = Form::pair(i.factors, j.factors);  // P_i/rho_i^2 + P_j/rho_j^2 in (4)
  if (stress.model.active() &&
      any(i.stress + j.stress > 0.0)) {  // off in most decks; zero unless a partner is in tension
    const T fn = stress.model.template repulsion<Kernel>(r / h_ij, stress.inverse_reference);
    const T ri = i.stress * fn, rj = j.stress * fn;
    pressure = {pressure.momentum + ri + rj, pressure.work_i + ri, pressure.work_j + rj};
  }
  const T Pi_ij = viscosity(vr, r2, h_ij, i.sound_speed + j.sound_speed, i.rho + j.rho);
  const T sym = pressure.momentum + Pi_ij, none = 0.0;
  for (int k = 0; k < Dim; ++k) {
    on_i.acceleration[k] -= select(inside, (j.m * sym) * grad_W[k], none);  // eq. (4), i side
    on_j.acceleration[k] = select(inside, (i.m * sym) * grad_W[k], none);   // eq. (4), j side
  }
  on_i.density_rate_over_rho += select(inside, j.volume * vgrad, none);                     // eq. (3), i side
  on_i.energy_rate += select(inside, j.m * (pressure.work_i + 0.5 * Pi_ij) * vgrad, none);  // eq. (5), i side
  on_j.density_rate_over_rho = select(inside, i.volume * vgrad, none);                      // eq. (3), j side
  on_j.energy_rate = select(inside, i.m * (pressure.work_j + 0.5 * Pi_ij) * vgrad, none);   // eq. (5), j side
  return inside;
}

/// One particle's PairPoint<double> in a record of whole 64-byte rows (8
/// doubles each; the tail is padding): phase 0 of the pair loop writes them,
/// so a partner is read from two or three cache lines instead of one line per
/// field, and the 8-lane rows read 8 partners' records with 512-bit loads and
/// transpose them (physics/pair_rows_avx512.cpp: gather_points).
template <int Dim, class Form>
struct alignas(64) PackedPoint {
  PairPoint<double, Dim, Form> point;
};

/// The arrays of one pair-rate evaluation as plain pointers: what the rows of
/// a block read (the particles' records, the pair list) and write (the
/// accumulators of the block's particles, the slots of its remote pairs).
template <int Dim, class Form>
struct PairArrays {
  const PackedPoint<Dim, Form>* points;  ///< images included
  std::size_t size;                      ///< records in `points`
  PairTerms<double, Dim>* accumulated;
  PairTerms<double, Dim>* slots;
  const std::size_t *row_begin, *local_end, *remote_begin;
  const std::uint32_t* partner;

  PairPoint<double, Dim, Form> point(std::size_t j) const { return points[j].point; }
};

/// Rows [first, last) of one block with 8 partners per step (AVX-512F),
/// compiled in physics/pair_rows_avx512.cpp for the combinations that
/// `has_vector_rows` names; bitwise the same for any thread count, like the
/// scalar rows, but not bitwise the same as them (sums in another order, fused
/// multiply-adds).
template <int Dim, class Kernel, class Viscosity, class Form, class Symmetrisation>
void vector_rows(const PairArrays<Dim, Form>& arrays, std::size_t first, std::size_t last, const Viscosity& viscosity,
                 const PairStress& stress);

/// Whether vector_rows exists for these choices (2D or 3D, Monaghan viscosity)
/// in this build; the CPU is asked separately (vector_rows_supported).
template <int Dim, class Viscosity>
constexpr bool has_vector_rows() {
#ifdef SPH_AVX512
  return (Dim == 2 || Dim == 3) && std::is_same_v<Viscosity, MonaghanViscosity>;
#else
  return false;
#endif
}

/// Whether this build has the 8-lane rows and this CPU runs them.
inline bool vector_rows_supported() { return neighbour::avx512_supported(); }

}  // namespace sph::physics
