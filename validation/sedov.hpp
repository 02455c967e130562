// Sedov–Taylor point blast in a uniform, pressureless ideal gas, geometry
// j = 1 (planar), 2 (cylindrical), 3 (spherical); validation-notes §2.
//
// Similarity forms (lambda = r/R, R(t) = xi0 (E t^2/rho0)^(1/(j+2))):
//   u = Rdot f(lambda), rho = rho0 psi(lambda), p = rho0 Rdot^2 phi(lambda).
// f, psi, phi solve the notes' linear ODE system (delta = 2/(j+2)), integrated
// by RK4 in ln(lambda) from the strong-shock values at lambda = 1 inward (in the
// variables f, ln psi, ln phi, so psi -> 0 at the centre is harmless). The
// energy integral gives
//   alpha = sigma_j delta^2 Int_0^1 [psi f^2/2 + phi/(gamma-1)] lambda^(j-1) dl,
// sigma_1 = 2 (both sides of the plane), sigma_2 = 2 pi, sigma_3 = 4 pi, so that
// E = alpha rho0 R^(j+2)/t^2 and xi0 = alpha^(-1/(j+2)).
#pragma once

#include <vector>

namespace sph::validation {

class SedovSolution {
 public:
  // Energy E: total energy (per unit area for j = 1, per unit length for j = 2).
  // Throws std::invalid_argument for j not in 1..3, gamma <= 1, energy <= 0,
  // rho0 <= 0 (or non-finite values); std::domain_error for the vacuum-core
  // solutions (found for j = 3, gamma > 7). Near the singular case j = 3,
  // gamma = 7 (e.g. 6.5 < gamma < 7) the profile for lambda < ~0.1 is only
  // approximate; for the usual gamma (<= 5/3 ... 3) it is accurate to ~1e-7.
  SedovSolution(int j, double gamma, double energy, double rho0);

  int geometry() const { return j_; }
  double gamma() const { return gamma_; }
  double energy() const { return energy_; }
  double rho0() const { return rho0_; }

  double alpha() const { return alpha_; }  ///< E = alpha rho0 R^(j+2) / t^2
  double xi0() const { return xi0_; }      ///< alpha^(-1/(j+2))

  // Shock radius, speed and the inverse; t <= 0 / R <= 0 throws invalid_argument.
  double shock_radius(double t) const;     ///< xi0 (E t^2/rho0)^(1/(j+2))
  double shock_speed(double t) const;      ///< 2 R / ((j+2) t)
  double time_at_radius(double R) const;

  struct State {
    double rho, u, p;  ///< density, radial velocity, pressure
  };
  // Exact state at radius r >= 0 and time t > 0; ambient (rho0, 0, 0) for
  // r > R(t). Throws std::invalid_argument for t <= 0, r < 0 or non-finite input.
  State at(double r, double t) const;

  // Dimensionless profile at lambda = r/R in [0, 1]: f = u/Rdot, psi = rho/rho0,
  // phi = p/(rho0 Rdot^2).
  struct Similarity {
    double f, psi, phi;
  };
  Similarity similarity(double lambda) const;

 private:
  int j_;
  double gamma_, energy_, rho0_;
  double alpha_ = 0, xi0_ = 0;
  // Table on a uniform grid in s = ln(lambda): s_k = -k ds, k = 0..n-1 (down to
  // lambda = 1e-4 or to where the integration stops being accurate), with the
  // variables y = (f, ln psi, ln phi) and their s-derivatives (cubic Hermite
  // interpolation in s).
  double ds_ = 0;
  double lambda_min_ = 0;  // innermost table point; central asymptotics below
  std::vector<double> f_, lpsi_, lphi_, df_, dlpsi_, dlphi_;
};

}  // namespace sph::validation
