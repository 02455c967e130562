#include "validation/rt_measure.hpp"

#include <algorithm>
#include <cmath>
#include <functional>
#include <stdexcept>

namespace sph::validation {

double mode_amplitude_vy(const std::vector<double>& x, const std::vector<double>& vy,
                         const std::vector<double>& m, double k) {
  if (vy.size() != x.size() || m.size() != x.size()) throw std::invalid_argument("mode_amplitude_vy: size mismatch");
  double proj = 0, mass = 0;
  for (std::size_t i = 0; i < x.size(); ++i) {
    proj += m[i] * vy[i] * std::cos(k * x[i]);
    mass += m[i];
  }
  if (mass == 0) throw std::invalid_argument("mode_amplitude_vy: total mass is zero");
  return 2 * proj / mass;
}

double vertical_kinetic_energy(const std::vector<double>& vy, const std::vector<double>& m) {
  if (vy.size() != m.size()) throw std::invalid_argument("vertical_kinetic_energy: size mismatch");
  double e = 0;
  for (std::size_t i = 0; i < vy.size(); ++i) e += 0.5 * m[i] * vy[i] * vy[i];
  return e;
}

InterfaceExtent interface_extent(const std::vector<double>& x, const std::vector<double>& y,
                                 const std::vector<int>& material, int heavy_material, ExtentMode mode,
                                 double q) {
  if (y.size() != x.size() || material.size() != x.size())
    throw std::invalid_argument("interface_extent: size mismatch");
  if (!(q >= 0 && q < 1)) throw std::invalid_argument("interface_extent: q must lie in [0, 1)");
  std::vector<double> heavy, light;
  for (std::size_t i = 0; i < y.size(); ++i) (material[i] == heavy_material ? heavy : light).push_back(y[i]);
  if (heavy.empty() || light.empty()) throw std::invalid_argument("interface_extent: a fluid has no particle");

  const auto skip = [&](std::size_t n) {
    return mode == ExtentMode::extreme ? std::size_t{0} : static_cast<std::size_t>(std::floor(q * n));
  };
  InterfaceExtent e;
  const std::size_t kh = skip(heavy.size());  // < n because q < 1
  std::nth_element(heavy.begin(), heavy.begin() + kh, heavy.end());
  e.spike = heavy[kh];
  const std::size_t kl = skip(light.size());
  std::nth_element(light.begin(), light.begin() + kl, light.end(), std::greater<double>());
  e.bubble = light[kl];
  e.amplitude = 0.5 * (e.bubble - e.spike);
  return e;
}

GrowthFit fit_exponential_growth(const std::vector<double>& t, const std::vector<double>& a, double a_lo,
                                 double a_hi) {
  if (t.size() != a.size()) throw std::invalid_argument("fit_exponential_growth: size mismatch");
  std::vector<double> ts, ys;
  for (std::size_t i = 0; i < t.size(); ++i) {
    if (!(a[i] >= a_lo && a[i] <= a_hi && a[i] > 0)) continue;
    ts.push_back(t[i]);
    ys.push_back(std::log(a[i]));
  }
  const std::size_t n = ts.size();
  if (n < 3) throw std::invalid_argument("fit_exponential_growth: fewer than 3 samples in [a_lo, a_hi]");
  double tm = 0, ym = 0;
  for (std::size_t i = 0; i < n; ++i) {
    tm += ts[i];
    ym += ys[i];
  }
  tm /= n;
  ym /= n;
  double sxx = 0, sxy = 0, syy = 0;
  for (std::size_t i = 0; i < n; ++i) {
    sxx += (ts[i] - tm) * (ts[i] - tm);
    sxy += (ts[i] - tm) * (ys[i] - ym);
    syy += (ys[i] - ym) * (ys[i] - ym);
  }
  if (!(sxx > 0)) throw std::invalid_argument("fit_exponential_growth: all samples at the same time");
  GrowthFit f;
  f.sigma = sxy / sxx;
  const double intercept = ym - f.sigma * tm;
  double ss_res = 0;
  for (std::size_t i = 0; i < n; ++i) {
    const double r = ys[i] - (intercept + f.sigma * ts[i]);
    ss_res += r * r;
  }
  f.r2 = syy > 0 ? 1 - ss_res / syy : 1.0;
  f.t_start = *std::min_element(ts.begin(), ts.end());
  f.t_end = *std::max_element(ts.begin(), ts.end());
  return f;
}

double linear_theory_sigma(double rho_heavy, double rho_light, double k, double g) {
  if (!(rho_heavy > 0 && rho_light > 0)) throw std::invalid_argument("linear_theory_sigma: densities must be > 0");
  const double A = (rho_heavy - rho_light) / (rho_heavy + rho_light);
  const double s2 = A * k * g;
  if (s2 < 0) throw std::invalid_argument("linear_theory_sigma: configuration is stable (A k g < 0)");
  return std::sqrt(s2);
}

}  // namespace sph::validation
