#pragma once
// Kick–drift–kick leapfrog with a predicted velocity (the scheme of Phantom,
// Price et al. 2018, eqs. 65–68), applied to the particle table's integrated
// fields (Particles::declare: v, rho, e, h with their rates and half steps;
// x drifted with v_half):
//   y_half = y_n + dt/2 dy_n                    (kick, all integrated fields)
//   x_{n+1} = x_n + dt v_half                   (drift)
//   y*      = y_half + dt/2 dy_n                (prediction of v, rho, e, h)
//   dy_{n+1} = rates(x_{n+1}, y*)               (the cycle's one evaluation)
//   y_{n+1} = y_half + dt/2 dy_{n+1}            (kick)
// Why: second order, time-reversible for the conservative part, and only one
// force evaluation per cycle (the rates of the final kick are those of the
// next cycle's first kick), which halves the cost of a predictor–corrector.
#include <cstddef>

#include "physics/particles.hpp"

namespace sph::physics {

template <int Dim>
class Leapfrog {
 public:
  using Vec = typename Particles<Dim>::Vec;

  /// Advance p by dt. `evaluate(p)` must refresh the derived fields and all
  /// rates at the state it is given (called exactly once); it may reorder the
  /// particles (Particles::permute), which carries the half-step values along.
  template <class Evaluate>
  void step(Particles<Dim>& p, double dt, Evaluate&& evaluate) {
    const std::size_t n = p.real();
    const double half = 0.5 * dt;
    // One fused loop per kick over the table's integrated fields
    // (Particles::declare); the walks are unrolled at compile time, so each
    // particle sees the statements written out by hand, in this order:
    // every half step, the drift, every prediction.
#pragma omp parallel for schedule(static)
    for (std::size_t i = 0; i < n; ++i) {
      p.for_each_integrated([&](auto& y, const auto& dy, auto& y_half) { y_half[i] = y[i] + half * dy[i]; });
      p.for_each_drifted([&](auto& y, const auto& rate) { y[i] += dt * rate[i]; });
      p.for_each_integrated([&](auto& y, const auto& dy, const auto& y_half) { y[i] = y_half[i] + half * dy[i]; });
    }
    evaluate(p);
    const std::size_t m = p.real();  // as many particles as before, perhaps reordered
#pragma omp parallel for schedule(static)
    for (std::size_t i = 0; i < m; ++i)
      p.for_each_integrated([&](auto& y, const auto& dy, const auto& y_half) { y[i] = y_half[i] + half * dy[i]; });
  }
};

}  // namespace sph::physics
