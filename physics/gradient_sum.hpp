#pragma once
// A kernel-gradient sum over the pair list with per-particle weights:
//   G_i = sum_j w_j grad_i W_ij     (j over the neighbours, images included)
// with the pair kernel W_ij of the symmetrisation policy, the same gradient
// the pair rates (physics/equations.hpp) use. With w_j = V_j f_j it is the
// SPH estimate of grad <f> (the kernel-smoothed f) at x_i; the axisymmetric
// mode (physics/axisymmetric.hpp, (A3)) takes w_j = V_j |r_j| to find the
// factor that makes its hoop terms match its pressure sums, in the difference
// form
//   D_i = sum_j w_j (f_j - f_i) grad_i W_ij
// (zero for a constant f whatever the neighbourhood: a free surface's missing
// neighbours do not enter, as in the SPH gradient of Monaghan 1992, ARAA 30,
// 543, eq. 2.9's (A_j - A_i) form).
// Summed atomic-free (physics/symmetric_pairs.hpp), so bitwise independent
// of the thread count; grad_j W_ij = -grad_i W_ij gives j's term of a pair.
#include <cstddef>
#include <utility>
#include <vector>

#include "neighbour/pair_list.hpp"
#include "physics/particles.hpp"
#include "physics/symmetric_pairs.hpp"

namespace sph::physics {

template <int Dim, class Kernel, class Symmetrisation>
class KernelGradientSum {
 public:
  using Vec = typename Particles<Dim>::Vec;

  /// out[i] = sum_j weight[j] grad_i W_ij for the real particles; `weight`
  /// has a value for every row (real and image).
  void compute(const Particles<Dim>& p, const neighbour::HalfPairList& pairs, const std::vector<double>& weight,
               std::vector<Vec>& out) {
    sum(p, pairs, out, [&](std::size_t i, std::size_t j) { return std::pair{weight[j], -weight[i]}; });
  }

  /// out[i] = sum_j weight[j] (field[j] - field[i]) grad_i W_ij for the real
  /// particles; `weight` and `field` have a value for every row.
  void compute_difference(const Particles<Dim>& p, const neighbour::HalfPairList& pairs,
                          const std::vector<double>& weight, const std::vector<double>& field, std::vector<Vec>& out) {
    sum(p, pairs, out, [&](std::size_t i, std::size_t j) {
      const double df = field[j] - field[i];
      // w_j (f_j - f_i) grad_i W_ij on i; w_i (f_i - f_j) grad_j W_ji on j, grad_j W_ji = -grad_i W_ij
      return std::pair{weight[j] * df, weight[i] * df};
    });
  }

 private:
  /// out[i] = sum_j c_ij grad_i W_ij, with (c on i, c on j along grad_i W_ij) = coefficients(i, j).
  template <class Coefficients>
  void sum(const Particles<Dim>& p, const neighbour::HalfPairList& pairs, std::vector<Vec>& out,
           Coefficients coefficients) {
    const std::size_t n = p.real();
    out.resize(n);
    accumulate_symmetric(
        pairs, n, p.size(), own_, slots_, [](std::size_t, Terms&) {},
        [&](std::size_t i, std::size_t j, Terms& on_i, Terms& on_j) {
          const Vec x_ij = p.x[i] - p.x[j];
          const double r = x_ij.norm();
          const double grad = Symmetrisation::template grad_factor<Kernel>(r, p.h[i], p.h[j], 1.0 / p.h[i],
                                                                           1.0 / p.h[j]);
          const Vec grad_W = grad * x_ij;  // grad_i W_ij
          const auto [c_i, c_j] = coefficients(i, j);
          on_i.g += c_i * grad_W;
          on_j.g += c_j * grad_W;
        },
        [&](std::size_t j, const Terms& sum) { out[j] = sum.g; });
  }

 private:
  struct Terms {
    Vec g = Vec::Zero();
    void add(const Terms& o) { g += o.g; }
  };
  std::vector<Terms> own_, slots_;
};

}  // namespace sph::physics
