#include "validation/blast_measure.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>

namespace sph::validation {
namespace {

constexpr double kPi = 3.14159265358979323846;

void require_same_size(std::size_t n, const std::vector<double>& v, const char* name) {
  if (v.size() != n) throw std::invalid_argument(std::string("blast_measure: size mismatch for ") + name);
}

// The bins used by profile_l1: count > 0 and centre inside [r_lo, r_hi].
template <class F>
std::size_t for_each_used_bin(const RadialProfile& p, double r_lo, double r_hi, F&& f) {
  if (p.rho.size() != p.r.size() || p.count.size() != p.r.size())
    throw std::invalid_argument("profile_l1: inconsistent RadialProfile");
  std::size_t used = 0;
  for (std::size_t b = 0; b < p.r.size(); ++b) {
    if (p.count[b] == 0 || p.r[b] < r_lo || p.r[b] > r_hi) continue;
    f(b);
    ++used;
  }
  if (used == 0) throw std::invalid_argument("profile_l1: no populated bin in [r_lo, r_hi]");
  return used;
}

}  // namespace

RadialProfile radial_profile(const std::vector<double>& x, const std::vector<double>& y,
                             const std::vector<double>& rho, const std::vector<double>& vx,
                             const std::vector<double>& vy, double r_max, int bins) {
  if (bins < 1) throw std::invalid_argument("radial_profile: bins must be >= 1");
  if (!(r_max > 0)) throw std::invalid_argument("radial_profile: r_max must be > 0");
  const std::size_t n = x.size();
  require_same_size(n, y, "y");
  require_same_size(n, rho, "rho");
  require_same_size(n, vx, "vx");
  require_same_size(n, vy, "vy");

  const std::size_t nb = static_cast<std::size_t>(bins);
  const double dr = r_max / bins;
  RadialProfile p;
  p.r.resize(nb);
  p.rho.assign(nb, 0.0);
  p.u_r.assign(nb, 0.0);
  p.count.assign(nb, 0);
  for (std::size_t b = 0; b < nb; ++b) p.r[b] = (static_cast<double>(b) + 0.5) * dr;

  for (std::size_t i = 0; i < n; ++i) {
    const double r = std::hypot(x[i], y[i]);
    if (!(r < r_max)) continue;
    const std::size_t b = std::min(nb - 1, static_cast<std::size_t>(r / dr));
    p.rho[b] += rho[i];
    p.u_r[b] += r > 0 ? (x[i] * vx[i] + y[i] * vy[i]) / r : 0.0;
    ++p.count[b];
  }
  for (std::size_t b = 0; b < nb; ++b) {
    if (p.count[b] == 0) continue;
    p.rho[b] /= static_cast<double>(p.count[b]);
    p.u_r[b] /= static_cast<double>(p.count[b]);
  }
  return p;
}

std::vector<double> shock_radii_per_sector(const std::vector<double>& x, const std::vector<double>& y,
                                           const std::vector<double>& rho, int sectors, double r_max) {
  if (sectors < 1) throw std::invalid_argument("shock_radii_per_sector: sectors must be >= 1");
  if (!(r_max > 0)) throw std::invalid_argument("shock_radii_per_sector: r_max must be > 0");
  const std::size_t n = x.size();
  require_same_size(n, y, "y");
  require_same_size(n, rho, "rho");

  const std::size_t ns = static_cast<std::size_t>(sectors);
  const double dtheta = 2 * kPi / sectors;
  std::vector<std::size_t> sector(n, ns);  // ns = not used
  std::vector<double> rho_max(ns, -std::numeric_limits<double>::infinity());
  for (std::size_t i = 0; i < n; ++i) {
    const double r = std::hypot(x[i], y[i]);
    if (!(r < r_max)) continue;
    const double theta = std::atan2(y[i], x[i]);  // [-pi, pi]
    const std::size_t s = std::min(ns - 1, static_cast<std::size_t>((theta + kPi) / dtheta));
    sector[i] = s;
    rho_max[s] = std::max(rho_max[s], rho[i]);
  }
  std::vector<double> num(ns, 0.0), den(ns, 0.0);
  std::vector<bool> populated(ns, false);
  for (std::size_t i = 0; i < n; ++i) {
    const std::size_t s = sector[i];
    if (s == ns) continue;
    populated[s] = true;
    if (rho[i] < 0.9 * rho_max[s]) continue;
    num[s] += rho[i] * std::hypot(x[i], y[i]);
    den[s] += rho[i];
  }
  std::vector<double> radius(ns, std::numeric_limits<double>::quiet_NaN());
  for (std::size_t s = 0; s < ns; ++s) {
    if (!populated[s]) continue;
    // den == 0 only if every density in the sector is zero: then no maximum.
    radius[s] = den[s] != 0 ? num[s] / den[s] : std::numeric_limits<double>::quiet_NaN();
  }
  return radius;
}

ShockRadius radius_statistics(const std::vector<double>& radius) {
  ShockRadius out;
  double sum = 0;
  out.min = std::numeric_limits<double>::infinity();
  out.max = -std::numeric_limits<double>::infinity();
  for (double r : radius) {
    if (std::isnan(r)) continue;
    ++out.sectors;
    sum += r;
    out.min = std::min(out.min, r);
    out.max = std::max(out.max, r);
  }
  if (out.sectors == 0) throw std::invalid_argument("radius_statistics: no sector has a radius");
  out.mean = sum / out.sectors;
  double sq = 0;
  for (double r : radius)
    if (!std::isnan(r)) sq += (r - out.mean) * (r - out.mean);
  out.spread = (out.max - out.min) / out.mean;
  out.rms_spread = std::sqrt(sq / out.sectors) / out.mean;
  return out;
}

ShockRadius shock_radius_by_angle(const std::vector<double>& x, const std::vector<double>& y,
                                  const std::vector<double>& rho, int sectors, double r_max) {
  return radius_statistics(shock_radii_per_sector(x, y, rho, sectors, r_max));
}

std::vector<double> half_rise_radii_per_sector(const std::vector<double>& x, const std::vector<double>& y,
                                               const std::vector<double>& rho, int sectors, double r_max,
                                               double bin, double ambient) {
  if (sectors < 1) throw std::invalid_argument("half_rise_radii_per_sector: sectors must be >= 1");
  if (!(r_max > 0) || !(bin > 0)) throw std::invalid_argument("half_rise_radii_per_sector: r_max, bin must be > 0");
  const std::size_t n = x.size();
  require_same_size(n, y, "y");
  require_same_size(n, rho, "rho");
  const std::size_t ns = static_cast<std::size_t>(sectors);
  const std::size_t nb = static_cast<std::size_t>(std::ceil(r_max / bin));
  const double dtheta = 2 * kPi / sectors;
  std::vector<double> sum(ns * nb, 0.0);
  std::vector<std::size_t> count(ns * nb, 0);
  for (std::size_t i = 0; i < n; ++i) {
    const double r = std::hypot(x[i], y[i]);
    if (!(r < r_max)) continue;
    const std::size_t s = std::min(ns - 1, static_cast<std::size_t>((std::atan2(y[i], x[i]) + kPi) / dtheta));
    const std::size_t b = std::min(nb - 1, static_cast<std::size_t>(r / bin));
    sum[s * nb + b] += rho[i];
    ++count[s * nb + b];
  }
  std::vector<double> radius(ns, std::numeric_limits<double>::quiet_NaN());
  for (std::size_t s = 0; s < ns; ++s) {
    const double* sb = &sum[s * nb];
    const std::size_t* cb = &count[s * nb];
    double peak = ambient;
    for (std::size_t b = 0; b < nb; ++b)
      if (cb[b]) peak = std::max(peak, sb[b] / cb[b]);
    const double level = ambient + 0.5 * (peak - ambient);
    double outer_r = -1, outer_rho = ambient;
    for (std::size_t b = nb; b-- > 0;) {
      if (!cb[b]) continue;
      const double r = (b + 0.5) * bin, mean = sb[b] / cb[b];
      if (mean >= level) {
        radius[s] = outer_r < 0 ? r : r + (outer_r - r) * (mean - level) / (mean - outer_rho);
        break;
      }
      outer_r = r;
      outer_rho = mean;
    }
  }
  return radius;
}

double profile_l1(const RadialProfile& p, std::function<double(double)> exact, double r_lo, double r_hi) {
  double sum = 0;
  const std::size_t used =
      for_each_used_bin(p, r_lo, r_hi, [&](std::size_t b) { sum += std::abs(p.rho[b] - exact(p.r[b])); });
  return sum / static_cast<double>(used);
}

double profile_l1_relative(const RadialProfile& p, std::function<double(double)> exact, double r_lo,
                           double r_hi) {
  double peak = 0;
  for_each_used_bin(p, r_lo, r_hi, [&](std::size_t b) { peak = std::max(peak, std::abs(exact(p.r[b]))); });
  if (peak == 0) throw std::invalid_argument("profile_l1_relative: exact profile is zero on the bins used");
  return profile_l1(p, std::move(exact), r_lo, r_hi) / peak;
}

}  // namespace sph::validation
