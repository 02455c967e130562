#pragma once
// Monaghan (1988) artificial viscosity, the paper's eqs. (6)–(8):
//   Pi_ij = (-alpha c_ij mu_ij + beta mu_ij^2) / rho_ij   if v_ij . x_ij < 0, else 0,
//   mu_ij = h v_ij . x_ij / (x_ij^2 + epsilon h^2),
//   c_ij = (c_i + c_j)/2,  rho_ij = (rho_i + rho_j)/2.
// h is the pair's symmetrised smoothing length (h_i + h_j)/2.
// Tested against eqs. (6)-(8) written out literally (physics/tests/paper_viscosity.hpp).

#include "physics/arithmetic.hpp"

namespace sph::physics {

struct MonaghanViscosity {
  double alpha = 1.0;
  double beta = 0.5;
  double epsilon = 0.01;

  /// Pi_ij from v_ij . x_ij, |x_ij|^2, h_ij, c_i + c_j and rho_i + rho_j
  /// (T: physics/arithmetic.hpp).
  template <class T>
  T operator()(T vr, T r2, T h, T c_sum, T rho_sum) const {
    // one division for both denominators (the pair loop's hot path)
    const T denominator = r2 + epsilon * h * h, rho_mean = 0.5 * rho_sum;
    const T inverse = 1.0 / (denominator * rho_mean);
    const T mu = h * vr * rho_mean * inverse;                                         // eq. (7)
    const T pi = (-alpha * 0.5 * c_sum * mu + beta * mu * mu) * denominator * inverse;  // eqs. (6), (8)
    return select(vr < 0.0, pi, 0.0);
  }
};

}  // namespace sph::physics
