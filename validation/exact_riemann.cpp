// Exact Riemann solver for the ideal-gas Euler equations; see the header and
// Toro, chapter 4, for the notation (W_K = (rho_K, u_K, p_K), K = L, R;
// g = gamma; c_K = sqrt(g p_K / rho_K)).
#include "validation/exact_riemann.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <sstream>
#include <stdexcept>

namespace sph::validation {
namespace {

// One branch f_K(p) of the pressure function and its derivative (Toro ch. 4,
// "The pressure function"):
//   shock       (p > p_K):  f_K = (p - p_K) sqrt(A_K / (p + B_K)),
//                           A_K = 2/((g+1) rho_K), B_K = (g-1)/(g+1) p_K;
//   rarefaction (p <= p_K): f_K = 2 c_K/(g-1) [ (p/p_K)^((g-1)/(2g)) - 1 ].
struct Branch {
  double f, df;
};

Branch pressure_branch(double p, const PrimitiveState& w, double c, double g) {
  if (p > w.p) {
    const double a = 2.0 / ((g + 1.0) * w.rho);
    const double b = (g - 1.0) / (g + 1.0) * w.p;
    const double q = std::sqrt(a / (p + b));
    return {(p - w.p) * q, q * (1.0 - 0.5 * (p - w.p) / (p + b))};
  }
  const double ratio = p / w.p;
  const double z = (g - 1.0) / (2.0 * g);
  // df/dp = (1/(rho_K c_K)) (p/p_K)^(-(g+1)/(2g))
  return {2.0 * c / (g - 1.0) * (std::pow(ratio, z) - 1.0),
          std::pow(ratio, -(g + 1.0) / (2.0 * g)) / (w.rho * c)};
}

void require_physical(const PrimitiveState& w, const char* side) {
  if (!(w.rho > 0.0) || !(w.p > 0.0) || !std::isfinite(w.rho) || !std::isfinite(w.p) ||
      !std::isfinite(w.u)) {
    std::ostringstream msg;
    msg << "ExactRiemann: " << side << " state must have finite rho > 0, p > 0 and u (got rho="
        << w.rho << ", u=" << w.u << ", p=" << w.p << ")";
    throw std::invalid_argument(msg.str());
  }
}

ExactSample with_energy(double rho, double u, double p, double g) {
  return {rho, u, p, p / ((g - 1.0) * rho)};
}

}  // namespace

ExactRiemann::ExactRiemann(PrimitiveState left, PrimitiveState right, double gamma, double x0)
    : left_(left), right_(right), gamma_(gamma), x0_(x0) {
  if (!(gamma > 1.0) || !std::isfinite(gamma) || !std::isfinite(x0))
    throw std::invalid_argument("ExactRiemann: need finite gamma > 1 and finite x0");
  require_physical(left_, "left");
  require_physical(right_, "right");

  const double g = gamma_;
  c_l_ = std::sqrt(g * left_.p / left_.rho);
  c_r_ = std::sqrt(g * right_.p / right_.rho);
  const double du = right_.u - left_.u;

  // Pressure positivity condition (Toro ch. 4, "The pressure positivity
  // condition"): a star region with p* > 0 exists iff
  //   (du)_crit = 2 (c_L + c_R)/(g - 1) > u_R - u_L,
  // otherwise the two rarefactions separate and a vacuum region is generated.
  const double du_crit = 2.0 * (c_l_ + c_r_) / (g - 1.0);
  if (!(du < du_crit)) {
    std::ostringstream msg;
    msg << "ExactRiemann: initial data generate vacuum (u_R - u_L = " << du
        << " >= 2(c_L + c_R)/(gamma - 1) = " << du_crit
        << "); the vacuum Riemann problem is not supported";
    throw std::domain_error(msg.str());
  }

  auto f = [&](double p) {
    const Branch l = pressure_branch(p, left_, c_l_, g);
    const Branch r = pressure_branch(p, right_, c_r_, g);
    return Branch{l.f + r.f + du, l.df + r.df};
  };

  // f is monotone increasing and concave in p, with f(0) = du - du_crit < 0
  // and f -> +inf as p -> inf, so there is exactly one root. Bracket it in
  // [lo, hi] with f(lo) < 0 <= f(hi).
  double lo = 0.0;
  double hi = std::max(left_.p, right_.p);
  while (f(hi).f < 0.0) {
    lo = hi;
    hi *= 2.0;
  }

  // Initial guess: the two-rarefaction approximation (Toro ch. 4, "Choice of
  // initial guess value"), exact when both non-linear waves are rarefactions:
  //   p_TR = [ (c_L + c_R - (g-1)/2 du) / (c_L/p_L^z + c_R/p_R^z) ]^(1/z),
  //   z = (g-1)/(2g).
  const double z = (g - 1.0) / (2.0 * g);
  const double p_tr = std::pow((c_l_ + c_r_ - 0.5 * (g - 1.0) * du) /
                                   (c_l_ / std::pow(left_.p, z) + c_r_ / std::pow(right_.p, z)),
                               1.0 / z);
  double p = (p_tr > lo && p_tr < hi) ? p_tr : 0.5 * (lo + hi);

  // Newton-Raphson on f, safeguarded by the bracket: any step leaving
  // (lo, hi) is replaced by bisection. Iterate to machine precision.
  const double eps = std::numeric_limits<double>::epsilon();
  for (int iter = 0; iter < 4000; ++iter) {
    const Branch fp = f(p);
    if (fp.f == 0.0) break;
    (fp.f < 0.0 ? lo : hi) = p;
    double next = p - fp.f / fp.df;
    if (!(next > lo && next < hi)) next = 0.5 * (lo + hi);
    const bool converged = std::abs(next - p) <= 2.0 * eps * next || hi - lo <= 2.0 * eps * hi;
    p = next;
    if (converged) break;
  }
  p_star_ = p;

  // Star velocity (Toro ch. 4, "The solution for pressure and velocity"):
  //   u* = (u_L + u_R)/2 + (f_R(p*) - f_L(p*))/2.
  const double fl = pressure_branch(p_star_, left_, c_l_, g).f;
  const double fr = pressure_branch(p_star_, right_, c_r_, g).f;
  u_star_ = 0.5 * (left_.u + right_.u) + 0.5 * (fr - fl);

  // Star densities and wave speeds (Toro ch. 4, "Complete solution structure"):
  //   shock:       rho*_K = rho_K [ (p*/p_K + G) / (G p*/p_K + 1) ],  G = (g-1)/(g+1),
  //                S_K = u_K -/+ c_K sqrt( (g+1)/(2g) p*/p_K + (g-1)/(2g) );
  //   rarefaction: rho*_K = rho_K (p*/p_K)^(1/g),
  //                head u_K -/+ c_K, tail u* -/+ c*_K, c*_K = c_K (p*/p_K)^((g-1)/(2g)).
  const double G = (g - 1.0) / (g + 1.0);
  auto shock_density = [&](const PrimitiveState& w) {
    const double r = p_star_ / w.p;
    return w.rho * (r + G) / (G * r + 1.0);
  };
  auto shock_factor = [&](const PrimitiveState& w) {
    return std::sqrt((g + 1.0) / (2.0 * g) * p_star_ / w.p + (g - 1.0) / (2.0 * g));
  };

  waves_.contact = u_star_;
  waves_.left_shock = p_star_ > left_.p;
  if (waves_.left_shock) {
    rho_star_l_ = shock_density(left_);
    waves_.left_head = waves_.left_tail = left_.u - c_l_ * shock_factor(left_);
  } else {
    rho_star_l_ = left_.rho * std::pow(p_star_ / left_.p, 1.0 / g);
    waves_.left_head = left_.u - c_l_;
    waves_.left_tail = u_star_ - c_l_ * std::pow(p_star_ / left_.p, z);
  }
  waves_.right_shock = p_star_ > right_.p;
  if (waves_.right_shock) {
    rho_star_r_ = shock_density(right_);
    waves_.right_head = waves_.right_tail = right_.u + c_r_ * shock_factor(right_);
  } else {
    rho_star_r_ = right_.rho * std::pow(p_star_ / right_.p, 1.0 / g);
    waves_.right_head = right_.u + c_r_;
    waves_.right_tail = u_star_ + c_r_ * std::pow(p_star_ / right_.p, z);
  }
}

ExactSample ExactRiemann::sample(double x, double t) const {
  const double g = gamma_;
  if (!(t >= 0.0)) throw std::invalid_argument("ExactRiemann::sample: need t >= 0");
  if (t == 0.0) {
    const PrimitiveState& w = x < x0_ ? left_ : right_;
    return with_energy(w.rho, w.u, w.p, g);
  }

  // Sampling procedure (Toro ch. 4, "Sampling the solution") at s = (x - x0)/t.
  const double s = (x - x0_) / t;
  const Waves& wv = waves_;
  if (s <= u_star_) {  // left of the contact discontinuity
    if (s <= wv.left_head) return with_energy(left_.rho, left_.u, left_.p, g);
    if (s >= wv.left_tail) return with_energy(rho_star_l_, u_star_, p_star_, g);
    // Inside the left rarefaction fan:
    //   rho = rho_L [ 2/(g+1) + (g-1)/((g+1) c_L) (u_L - s) ]^(2/(g-1)),
    //   u   = 2/(g+1) [ c_L + (g-1)/2 u_L + s ],
    //   p   = p_L   [ same bracket ]^(2g/(g-1)).
    const double b = 2.0 / (g + 1.0) + (g - 1.0) / ((g + 1.0) * c_l_) * (left_.u - s);
    return with_energy(left_.rho * std::pow(b, 2.0 / (g - 1.0)),
                       2.0 / (g + 1.0) * (c_l_ + 0.5 * (g - 1.0) * left_.u + s),
                       left_.p * std::pow(b, 2.0 * g / (g - 1.0)), g);
  }
  // Right of the contact discontinuity.
  if (s >= wv.right_head) return with_energy(right_.rho, right_.u, right_.p, g);
  if (s <= wv.right_tail) return with_energy(rho_star_r_, u_star_, p_star_, g);
  // Inside the right rarefaction fan (mirror image of the left one):
  //   rho = rho_R [ 2/(g+1) - (g-1)/((g+1) c_R) (u_R - s) ]^(2/(g-1)),
  //   u   = 2/(g+1) [ -c_R + (g-1)/2 u_R + s ],
  //   p   = p_R   [ same bracket ]^(2g/(g-1)).
  const double b = 2.0 / (g + 1.0) - (g - 1.0) / ((g + 1.0) * c_r_) * (right_.u - s);
  return with_energy(right_.rho * std::pow(b, 2.0 / (g - 1.0)),
                     2.0 / (g + 1.0) * (-c_r_ + 0.5 * (g - 1.0) * right_.u + s),
                     right_.p * std::pow(b, 2.0 * g / (g - 1.0)), g);
}

}  // namespace sph::validation
