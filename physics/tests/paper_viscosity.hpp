#pragma once
// The Monaghan artificial viscosity exactly as the paper prints it,
// Buruchenko (2002) eqs. (6)-(8) (/work/shared/reference/buruchenko-2002.txt):
//   Pi_ij = (-alpha c_ij mu_ij + beta mu_ij^2) / rho_ij  if (V_i - V_j).(x_i - x_j) < 0,  else 0   (6)
//   mu_ij = h (V_i - V_j).(x_i - x_j) / ((x_i - x_j)^2 + epsilon h^2)                           (7)
//   c_ij = (c_i + c_j)/2,  rho_ij = (rho_i + rho_j)/2                                            (8)
// written out from the two particles' states, independently of
// physics/viscosity.hpp, as the tests' reference. The paper has one h; for
// unequal h, h = (h_i + h_j)/2, the pair's mean (as physics/viscosity.hpp and
// the pair terms use it).
namespace sph::test {

template <class Vec>
double paper_viscosity(const Vec& x_i, const Vec& x_j, const Vec& v_i, const Vec& v_j, double h_i, double h_j,
                       double c_i, double c_j, double rho_i, double rho_j, double alpha, double beta, double epsilon) {
  const Vec x_ij = x_i - x_j, v_ij = v_i - v_j;
  const double v_dot_x = v_ij.dot(x_ij);
  if (!(v_dot_x < 0.0)) return 0.0;  // (6), "otherwise": receding or moving apart sideways
  const double h = (h_i + h_j) / 2.0;
  const double mu = h * v_dot_x / (x_ij.dot(x_ij) + epsilon * h * h);         // (7)
  const double c_mean = (c_i + c_j) / 2.0, rho_mean = (rho_i + rho_j) / 2.0;  // (8)
  return (-alpha * c_mean * mu + beta * mu * mu) / rho_mean;                  // (6)
}

}  // namespace sph::test
