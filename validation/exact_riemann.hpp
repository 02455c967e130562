// Exact solution of the Riemann problem for the 1D Euler equations with an
// ideal (gamma-law) gas, following Toro, "Riemann Solvers and Numerical
// Methods for Fluid Dynamics", chapter 4 ("The Riemann problem for the Euler
// equations"): the star pressure p* is the root of the pressure function
// f(p) = f_L(p) + f_R(p) + (u_R - u_L), each f_K having a shock branch
// (p > p_K) and a rarefaction branch (p <= p_K); the solution is then sampled
// at the similarity coordinate s = (x - x0)/t.
#pragma once

namespace sph::validation {

// Primitive variables of one uniform state: density, velocity, pressure.
struct PrimitiveState {
  double rho, u, p;
};

// Solution sampled at one point; e = p/((gamma-1) rho) is the specific
// internal energy.
struct ExactSample {
  double rho, u, p, e;
};

class ExactRiemann {
 public:
  // Riemann problem with `left` for x < x0 and `right` for x > x0 at t = 0.
  // Throws std::invalid_argument for gamma <= 1 or non-positive/non-finite
  // density or pressure, and std::domain_error if the data generate vacuum
  // (pressure positivity condition violated, u_R - u_L >= 2(c_L+c_R)/(gamma-1)).
  ExactRiemann(PrimitiveState left, PrimitiveState right, double gamma, double x0);

  // Solution at (x, t). t > 0 samples the self-similar solution; t == 0
  // returns the initial state (left for x < x0, right otherwise); t < 0 throws
  // std::invalid_argument.
  ExactSample sample(double x, double t) const;

  double p_star() const { return p_star_; }
  double u_star() const { return u_star_; }
  double rho_star_left() const { return rho_star_l_; }
  double rho_star_right() const { return rho_star_r_; }
  double gamma() const { return gamma_; }
  double x0() const { return x0_; }
  const PrimitiveState& left() const { return left_; }
  const PrimitiveState& right() const { return right_; }

  // Wave speeds. For a shock, head == tail == shock speed. For a rarefaction,
  // the head is the characteristic u_K -/+ c_K bounding the undisturbed state
  // and the tail u* -/+ c*_K bounds the star region.
  struct Waves {
    double left_head, left_tail, contact, right_tail, right_head;
    bool left_shock, right_shock;
  };
  Waves waves() const { return waves_; }

 private:
  PrimitiveState left_, right_;
  double gamma_, x0_;
  double c_l_, c_r_;            // sound speeds of the initial states
  double p_star_, u_star_;
  double rho_star_l_, rho_star_r_;
  Waves waves_;
};

}  // namespace sph::validation
