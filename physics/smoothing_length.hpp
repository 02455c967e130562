#pragma once
// Smoothing-length rules (the paper's §1.1 compares constant h with the
// algorithms of Benz [21] and of Steinmetz & Müller [24]). Each rule acts at
// two points of a cycle: rates() after the pair rates (for a rule that
// integrates dh/dt with the other fields) and after_step() once the cycle is
// done (for a rule that resets h directly). Pair terms stay antisymmetric in i
// and j for any h (physics/pair_terms.hpp, MeanSmoothingLength/MeanKernel), so every rule
// conserves momentum exactly. No rule adds grad-h terms, so energy
// conservation with variable h is to the time-integration error plus the
// O(dh) inconsistency of the symmetrised kernel (shared/reference §8).
#include <algorithm>
#include <cmath>
#include <cstddef>
#include <variant>
#include <vector>

#include "neighbour/pair_list.hpp"
#include "physics/choice.hpp"
#include "physics/particles.hpp"

namespace sph::physics {

/// The deck's parameters of the rules, each rule taking what it uses (make()).
struct SmoothingLengthParameters {
  double target_neighbours = 0.0;  ///< steinmetz_muller: N_s (0: from the initial state)
  double max_factor = 0.0;         ///< density: h_i <= max_factor h_i(0) (0: no limit)
};

/// h stays as set up (the paper's 2D runs).
struct ConstantSmoothingLength {
  static constexpr Choice choice{"constant", "h stays as set up (the paper's 2D runs)"};
  static ConstantSmoothingLength make(const SmoothingLengthParameters&) { return {}; }
  /// The state a restart needs (none): archive.value(name, double&) / archive.values(name, vector&).
  template <class Archive>
  void persist(Archive&) {}
  template <int Dim>
  void rates(Particles<Dim>& p) const {
    std::fill(p.dh_dt.begin(), p.dh_dt.end(), 0.0);
  }
  template <int Dim>
  void after_step(Particles<Dim>&, const neighbour::HalfPairList&, double) const {}
};

/// Benz (1990, review in Buchler ed., "The numerical modelling of nonlinear
/// stellar pulsations", p. 269), as summarised in shared/reference §8:
///   dh/dt = (h/d) div v,
/// with div v_i from the continuity equation (3): div v_i = -(1/rho_i) drho_i/dt.
/// So d/dt (h rho^(1/d)) = 0: h follows the density as h ~ rho^(-1/d), and h is
/// integrated by the same leapfrog as rho.
struct BenzSmoothingLength {
  static constexpr Choice choice{"benz", "dh/dt = (h/d) div v (Benz 1990), integrated with rho"};
  static BenzSmoothingLength make(const SmoothingLengthParameters&) { return {}; }
  template <class Archive>
  void persist(Archive&) {}  // h is a field of the table
  template <int Dim>
  void rates(Particles<Dim>& p) const {
    const std::size_t n = p.real();
#pragma omp parallel for schedule(static)
    for (std::size_t i = 0; i < n; ++i) p.dh_dt[i] = -p.h[i] * p.drho_dt[i] / (Dim * p.rho[i]);
  }
  template <int Dim>
  void after_step(Particles<Dim>&, const neighbour::HalfPairList&, double) const {}
};

/// Neighbour-number control, as Steinmetz & Müller (1993, A&A 268, 391) use
/// it: each particle's h adapts so that its number of neighbours N_i (particles
/// within its own support 2 h_i) stays near a target N_s. The paper itself
/// could not be consulted (shared/reference §8 flags its exact form as
/// unverified); the update implemented is the Hernquist & Katz (1989) one that
/// the notes give for this family:
///   h_i <- h_i * 1/2 [1 + (N_s / N_i)^(1/d)],
/// applied once per cycle, with the factor limited to [1/2, 2] (N_i = 0 would
/// make it infinite). Pair terms use the kernel average
/// W_ij = [W(r, h_i) + W(r, h_j)]/2 by default (Hernquist & Katz), chosen in
/// the deck (numerics.kernel_symmetrisation).
struct SteinmetzMullerSmoothingLength {
  static constexpr Choice choice{"steinmetz_muller", "neighbour-number control towards N_s (Steinmetz & Muller 1993)"};
  double target_neighbours = 0.0;  ///< N_s; 0 = the median count of the initial state
  std::vector<int> count;          ///< scratch: N_i
  static SteinmetzMullerSmoothingLength make(const SmoothingLengthParameters& q) { return {q.target_neighbours, {}}; }
  /// N_s, measured on the initial state when the deck gives none.
  template <class Archive>
  void persist(Archive& a) {
    a.value("target_neighbours", target_neighbours);
  }

  template <int Dim>
  void rates(Particles<Dim>& p) const {
    std::fill(p.dh_dt.begin(), p.dh_dt.end(), 0.0);
  }

  /// N_i: neighbours j != i with |x_ij| < 2 h_i, from the half pair list.
  template <int Dim>
  const std::vector<int>& neighbour_counts(const Particles<Dim>& p, const neighbour::HalfPairList& pairs,
                                           double support) {
    const std::size_t n = p.real();
    count.assign(p.size(), 0);
    for (std::size_t i = 0; i < n; ++i)
      for (std::size_t s = pairs.row_begin[i]; s < pairs.row_begin[i + 1]; ++s) {
        const std::size_t j = pairs.partner[s];
        const double r2 = (p.x[i] - p.x[j]).squaredNorm();
        const double ri = support * p.h[i], rj = support * p.h[j];
        if (r2 < ri * ri) ++count[i];
        if (r2 < rj * rj) ++count[j];
      }
    return count;
  }

  template <int Dim>
  void after_step(Particles<Dim>& p, const neighbour::HalfPairList& pairs, double support) {
    neighbour_counts(p, pairs, support);
    if (target_neighbours <= 0.0) {  // first call: the initial state sets N_s
      std::vector<int> sorted(count.begin(), count.begin() + p.real());
      std::nth_element(sorted.begin(), sorted.begin() + sorted.size() / 2, sorted.end());
      target_neighbours = sorted.empty() ? 1.0 : std::max(1, sorted[sorted.size() / 2]);
      return;
    }
    for (std::size_t i = 0; i < p.real(); ++i) {
      const double ratio = count[i] > 0 ? target_neighbours / count[i] : 1e30;
      const double factor = 0.5 * (1.0 + std::pow(ratio, 1.0 / Dim));
      p.h[i] *= std::clamp(factor, 0.5, 2.0);
    }
  }
};

/// h follows the density directly (numerics.smoothing_length_rule = "density"):
///   h_i = h_i(0) min(k, (rho_i(0)/rho_i)^(1/d)),
/// i.e. h_i rho_i^(1/d) keeps its initial value (the relation Benz integrates
/// as dh/dt = (h/d) div v), but h is set from the current density once per
/// cycle, after the step (the next cycle's pair terms use it). With the
/// summation density (physics/density.hpp) h then spans the same number of
/// particle spacings however far the gas expands, up to the growth limit k
/// (numerics.max_smoothing_length_factor; 0 = none), which bounds the cost:
/// the neighbour lists use the cutoff 2 max_i h_i for every particle.
/// The constants are taken from the state of the first call (set-up).
struct DensitySmoothingLength {
  static constexpr Choice choice{"density", "h rho^(1/d) kept at its initial value, set each cycle"};
  double max_factor = 0.0;      ///< k; 0 = no limit
  std::vector<double> h0, h_rho;  ///< h_i(0) and h_i(0) rho_i(0)^(1/d), by particle id
  static DensitySmoothingLength make(const SmoothingLengthParameters& q) { return {q.max_factor, {}, {}}; }
  /// The constants taken from the initial state.
  template <class Archive>
  void persist(Archive& a) {
    a.values("h0", h0);
    a.values("h_rho", h_rho);
  }

  template <int Dim>
  void rates(Particles<Dim>& p) const {
    std::fill(p.dh_dt.begin(), p.dh_dt.end(), 0.0);
  }

  template <int Dim>
  void after_step(Particles<Dim>& p, const neighbour::HalfPairList&, double) {
    const std::size_t n = p.real();
    if (h_rho.empty()) {  // first call: the initial state sets the constants
      h0.resize(n);
      h_rho.resize(n);
      for (std::size_t i = 0; i < n; ++i) {
        const auto k = static_cast<std::size_t>(p.id[i]);
        h0[k] = p.h[i];
        h_rho[k] = p.h[i] * std::pow(p.rho[i], 1.0 / Dim);
      }
      return;
    }
#pragma omp parallel for schedule(static)
    for (std::size_t i = 0; i < n; ++i) {
      const auto k = static_cast<std::size_t>(p.id[i]);
      const double h = h_rho[k] / std::pow(p.rho[i], 1.0 / Dim);
      p.h[i] = max_factor > 0.0 ? std::min(h, max_factor * h0[k]) : h;
    }
  }
};

using SmoothingLengthRule =
    std::variant<ConstantSmoothingLength, BenzSmoothingLength, SteinmetzMullerSmoothingLength,
                 DensitySmoothingLength>;

}  // namespace sph::physics
