#include "validation/jet_measure.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

namespace sph::validation {
namespace {

constexpr double kPi = 3.14159265358979323846;

Vec2 unit(Vec2 t) {
  const double len = std::hypot(t[0], t[1]);
  if (!(len > 0) || !std::isfinite(len)) throw std::invalid_argument("jet_measure: t_hat must be a non-zero vector");
  return {t[0] / len, t[1] / len};
}

}  // namespace

std::vector<std::size_t> jet_particles(const std::vector<double>& x, const std::vector<double>& y,
                                       const std::vector<double>& vx, const std::vector<double>& vy,
                                       Vec2 t_hat, double V_c) {
  const std::size_t n = x.size();
  if (y.size() != n || vx.size() != n || vy.size() != n)
    throw std::invalid_argument("jet_particles: size mismatch");
  const Vec2 t = unit(t_hat);
  std::vector<std::size_t> jet;
  for (std::size_t i = 0; i < n; ++i)
    if (vx[i] * t[0] + vy[i] * t[1] > V_c) jet.push_back(i);
  return jet;
}

JetVelocity jet_velocity(const std::vector<double>& vx, const std::vector<double>& vy, Vec2 t_hat,
                         const std::vector<std::size_t>& jet) {
  if (vx.size() != vy.size()) throw std::invalid_argument("jet_velocity: size mismatch");
  const Vec2 t = unit(t_hat);
  JetVelocity out;
  if (jet.empty()) {
    out.max = out.min = out.mean = std::numeric_limits<double>::quiet_NaN();
    return out;
  }
  out.max = -std::numeric_limits<double>::infinity();
  out.min = std::numeric_limits<double>::infinity();
  double sum = 0;
  for (std::size_t i : jet) {
    if (i >= vx.size()) throw std::out_of_range("jet_velocity: particle index out of range");
    const double v = vx[i] * t[0] + vy[i] * t[1];
    out.max = std::max(out.max, v);
    out.min = std::min(out.min, v);
    sum += v;
  }
  out.count = jet.size();
  out.mean = sum / static_cast<double>(out.count);
  return out;
}

BmptJet bmpt_theory(double U, double beta_rad) {
  if (!(beta_rad > 0 && beta_rad < kPi)) throw std::invalid_argument("bmpt_theory: beta must lie in (0, pi)");
  BmptJet b;
  b.V_c = U / std::sin(beta_rad);
  b.V1 = U * std::cos(beta_rad) / std::sin(beta_rad);
  b.V_jet = U / std::tan(0.5 * beta_rad);
  b.V_slug = U * std::tan(0.5 * beta_rad);
  const double s = std::sin(0.5 * beta_rad);
  b.jet_mass_fraction = s * s;
  return b;
}

}  // namespace sph::validation
