#pragma once
// Kick–drift–kick leapfrog with a predicted velocity (the scheme of Phantom,
// Price et al. 2018, eqs. 65–68), applied to x, v, rho, e and h:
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
#pragma omp parallel for schedule(static)
    for (std::size_t i = 0; i < n; ++i) {
      p.v_half[i] = p.v[i] + half * p.dv_dt[i];
      p.rho_half[i] = p.rho[i] + half * p.drho_dt[i];
      p.e_half[i] = p.e[i] + half * p.de_dt[i];
      p.h_half[i] = p.h[i] + half * p.dh_dt[i];
      p.x[i] += dt * p.v_half[i];
      p.v[i] = p.v_half[i] + half * p.dv_dt[i];
      p.rho[i] = p.rho_half[i] + half * p.drho_dt[i];
      p.e[i] = p.e_half[i] + half * p.de_dt[i];
      p.h[i] = p.h_half[i] + half * p.dh_dt[i];
    }
    evaluate(p);
    const std::size_t m = p.real();  // as many particles as before, perhaps reordered
#pragma omp parallel for schedule(static)
    for (std::size_t i = 0; i < m; ++i) {
      p.v[i] = p.v_half[i] + half * p.dv_dt[i];
      p.rho[i] = p.rho_half[i] + half * p.drho_dt[i];
      p.e[i] = p.e_half[i] + half * p.de_dt[i];
      p.h[i] = p.h_half[i] + half * p.dh_dt[i];
    }
  }
};

}  // namespace sph::physics
