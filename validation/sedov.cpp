// Sedov–Taylor similarity solution (see sedov.hpp and validation-notes §2.1).
#include "validation/sedov.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <stdexcept>
#include <string>
#include <vector>

namespace sph::validation {

namespace {

constexpr double kPi = 3.14159265358979323846;
constexpr double kLambdaMin = 1e-4;  // inner end of the tabulated profile
constexpr int kSteps = 8000;          // table intervals in ln(lambda) from 1 to kLambdaMin
constexpr int kSubsteps = 8;          // RK4 steps per table interval (checked against twice as many)
// Allowed difference between the two integrations: relative in f, absolute in
// ln psi and ln phi (i.e. relative in psi, phi).
constexpr double kAgreeF = 1e-8;
constexpr double kAgreeLog = 1e-6;

using Vec3 = std::array<double, 3>;  // (f, ln psi, ln phi)

// Right-hand side d y / d s, s = ln(lambda), of the similarity system
//   (f-l) psi' + psi f' + (j-1) psi f / l = 0
//   (f-l) f' + phi'/psi + k f = 0,                 k = (delta-1)/delta = -j/2
//   (f-l) (phi'/phi - gamma psi'/psi) + 2 k = 0
// (primes: d/d lambda). Eliminating psi' and phi' gives f' directly:
//   f' = [-k f D + (phi/psi)(gamma (j-1) f/l + 2k)] / (D^2 - gamma phi/psi),
// D = f - l, written here with psi/phi (which underflows to 0 harmlessly near
// the centre, where phi/psi -> infinity).
Vec3 rhs(double s, const Vec3& y, int j, double gamma) {
  const double l = std::exp(s);
  const double f = y[0];
  const double k = -0.5 * j;
  const double D = f - l;
  const double inv_q = std::exp(y[1] - y[2]);  // psi/phi
  const double df = (-k * f * D * inv_q + gamma * (j - 1) * f / l + 2.0 * k) / (D * D * inv_q - gamma);
  const double dlpsi = -(df + (j - 1) * f / l) / D;
  const double dlphi = gamma * dlpsi - 2.0 * k / D;
  return {l * df, l * dlpsi, l * dlphi};
}

Vec3 axpy(const Vec3& y, double h, const Vec3& k) { return {y[0] + h * k[0], y[1] + h * k[1], y[2] + h * k[2]}; }

bool finite(const Vec3& v) { return std::isfinite(v[0]) && std::isfinite(v[1]) && std::isfinite(v[2]); }

struct Table {
  std::vector<Vec3> y, dy;  // (f, ln psi, ln phi) and d/ds at s_i = -i ds
  std::size_t size() const { return y.size(); }
};

// RK4 in s from the strong-shock values at s = 0 inward, `sub` steps per table
// interval ds; stops early if the solution stops being finite.
Table integrate(int j, double gamma, double ds, int steps, int sub) {
  Table t;
  t.y.reserve(steps + 1);
  t.dy.reserve(steps + 1);
  Vec3 y{2.0 / (gamma + 1.0), std::log((gamma + 1.0) / (gamma - 1.0)), std::log(2.0 / (gamma + 1.0))};
  const double h = -ds / sub;
  for (int i = 0; i <= steps; ++i) {
    const double s0 = -i * ds;
    const Vec3 d = rhs(s0, y, j, gamma);
    if (!finite(y) || !finite(d) || !(y[0] > 0.0)) break;
    t.y.push_back(y);
    t.dy.push_back(d);
    if (i == steps) break;
    for (int m = 0; m < sub; ++m) {
      const double s = s0 + m * h;
      const Vec3 k1 = rhs(s, y, j, gamma);
      const Vec3 k2 = rhs(s + 0.5 * h, axpy(y, 0.5 * h, k1), j, gamma);
      const Vec3 k3 = rhs(s + 0.5 * h, axpy(y, 0.5 * h, k2), j, gamma);
      const Vec3 k4 = rhs(s + h, axpy(y, h, k3), j, gamma);
      for (int c = 0; c < 3; ++c) y[c] += h / 6.0 * (k1[c] + 2 * k2[c] + 2 * k3[c] + k4[c]);
    }
  }
  return t;
}

bool positive_finite(double x) { return std::isfinite(x) && x > 0.0; }

// Cubic Hermite on [0,1]: values y0, y1 and slopes m0, m1 (d/dx).
double hermite(double x, double y0, double m0, double y1, double m1) {
  const double x2 = x * x, x3 = x2 * x;
  return (2 * x3 - 3 * x2 + 1) * y0 + (x3 - 2 * x2 + x) * m0 + (-2 * x3 + 3 * x2) * y1 + (x3 - x2) * m1;
}

}  // namespace

SedovSolution::SedovSolution(int j, double gamma, double energy, double rho0)
    : j_(j), gamma_(gamma), energy_(energy), rho0_(rho0) {
  if (j < 1 || j > 3) throw std::invalid_argument("SedovSolution: geometry j must be 1, 2 or 3, got " + std::to_string(j));
  if (!std::isfinite(gamma) || gamma <= 1.0) throw std::invalid_argument("SedovSolution: gamma must be > 1");
  if (!positive_finite(energy)) throw std::invalid_argument("SedovSolution: energy must be > 0");
  if (!positive_finite(rho0)) throw std::invalid_argument("SedovSolution: rho0 must be > 0");

  // Integrate twice, with kSubsteps and 2 kSubsteps RK4 steps per table
  // interval. Integrating inward, the deviation f/lambda - 1/gamma has a
  // homogeneous mode growing like lambda^(-j), so truncation errors are
  // amplified towards the centre. The table (from the finer run) is therefore
  // cut where the two runs start to disagree; below the cut the central
  // asymptotics of similarity() take over (f ~ lambda/gamma, phi ~ const,
  // psi ~ lambda^(j/(gamma-1)), all through the local slopes).
  ds_ = -std::log(kLambdaMin) / kSteps;
  const Table coarse = integrate(j, gamma, ds_, kSteps, kSubsteps);
  Table fine = integrate(j, gamma, ds_, kSteps, 2 * kSubsteps);
  std::size_t n = std::min(coarse.size(), fine.size());
  for (std::size_t i = 0; i < n; ++i) {
    const Vec3& a = coarse.y[i];
    const Vec3& b = fine.y[i];
    if (std::abs(a[0] - b[0]) > kAgreeF * std::abs(b[0]) || std::abs(a[1] - b[1]) > kAgreeLog ||
        std::abs(a[2] - b[2]) > kAgreeLog) {
      n = i;
      break;
    }
  }
  if (n < static_cast<std::size_t>(kSteps / 10))  // cut above lambda ~ 0.4: integration unusable
    throw std::runtime_error("SedovSolution: similarity integration did not converge");
  f_.resize(n);
  lpsi_.resize(n);
  lphi_.resize(n);
  df_.resize(n);
  dlpsi_.resize(n);
  dlphi_.resize(n);
  for (std::size_t i = 0; i < n; ++i) {
    f_[i] = fine.y[i][0];
    lpsi_[i] = fine.y[i][1];
    lphi_[i] = fine.y[i][2];
    df_[i] = fine.dy[i][0];
    dlpsi_[i] = fine.dy[i][1];
    dlphi_[i] = fine.dy[i][2];
  }
  lambda_min_ = std::exp(-static_cast<double>(n - 1) * ds_);
  // f -> lambda (D -> 0) at a finite radius: a vacuum core (found for j = 3,
  // gamma > 7), which the central asymptotics cannot represent.
  if (f_[n - 1] / lambda_min_ > 0.99)
    throw std::domain_error("SedovSolution: solution with a vacuum core (e.g. j = 3, gamma > 7) is not supported");

  // Energy integral: Int_0^1 g lambda^(j-1) dlambda = Int g lambda^j ds over the
  // table plus the central tail below lambda_min_, where phi is constant and the kinetic term negligible.
  auto integrand = [&](int i) {
    const double l = std::exp(-i * ds_);
    const double g = 0.5 * std::exp(lpsi_[i]) * f_[i] * f_[i] + std::exp(lphi_[i]) / (gamma - 1.0);
    return g * std::pow(l, j);
  };
  // Composite Simpson over an even number of intervals, the trapezoid rule on
  // a leftover last interval.
  const int last = static_cast<int>(n) - 1;
  const int even = last - last % 2;
  double sum = integrand(0) + integrand(even);
  for (int i = 1; i < even; ++i) sum += (i % 2 ? 4.0 : 2.0) * integrand(i);
  double integral = sum * ds_ / 3.0;
  if (even != last) integral += 0.5 * ds_ * (integrand(even) + integrand(last));
  integral += std::exp(lphi_[last]) / (gamma - 1.0) * std::pow(lambda_min_, j) / j;

  const double sigma = (j == 1) ? 2.0 : (j == 2) ? 2.0 * kPi : 4.0 * kPi;
  const double delta = 2.0 / (j + 2.0);
  alpha_ = sigma * delta * delta * integral;
  xi0_ = std::pow(alpha_, -1.0 / (j + 2.0));
}

double SedovSolution::shock_radius(double t) const {
  if (!positive_finite(t)) throw std::invalid_argument("SedovSolution::shock_radius: t must be > 0");
  return xi0_ * std::pow(energy_ * t * t / rho0_, 1.0 / (j_ + 2.0));
}

double SedovSolution::shock_speed(double t) const { return 2.0 * shock_radius(t) / ((j_ + 2.0) * t); }

double SedovSolution::time_at_radius(double R) const {
  if (!positive_finite(R)) throw std::invalid_argument("SedovSolution::time_at_radius: R must be > 0");
  // R^(j+2) = xi0^(j+2) E t^2 / rho0 = E t^2 / (alpha rho0)
  return std::sqrt(alpha_ * rho0_ * std::pow(R, j_ + 2.0) / energy_);
}

SedovSolution::Similarity SedovSolution::similarity(double lambda) const {
  if (!std::isfinite(lambda) || lambda < 0.0 || lambda > 1.0)
    throw std::invalid_argument("SedovSolution::similarity: lambda must be in [0, 1]");
  const int last = static_cast<int>(f_.size()) - 1;
  if (lambda <= lambda_min_) {
    // Central asymptotics from the innermost table point: f linear in lambda,
    // psi and phi power laws with the local logarithmic slopes.
    if (lambda == 0.0) {
      const double psi0 = dlpsi_[last] > 0 ? 0.0 : std::exp(lpsi_[last]);
      return {0.0, psi0, std::exp(lphi_[last])};
    }
    const double x = std::log(lambda / lambda_min_);
    return {f_[last] * lambda / lambda_min_, std::exp(lpsi_[last] + dlpsi_[last] * x),
            std::exp(lphi_[last] + dlphi_[last] * x)};
  }
  const double pos = -std::log(lambda) / ds_;  // table index coordinate
  int i = static_cast<int>(pos);
  if (i >= last) i = last - 1;
  if (i < 0) i = 0;
  const double x = pos - i;  // s = s_i - x ds, so d/dx = -ds d/ds
  const double m = -ds_;
  return {hermite(x, f_[i], m * df_[i], f_[i + 1], m * df_[i + 1]),
          std::exp(hermite(x, lpsi_[i], m * dlpsi_[i], lpsi_[i + 1], m * dlpsi_[i + 1])),
          std::exp(hermite(x, lphi_[i], m * dlphi_[i], lphi_[i + 1], m * dlphi_[i + 1]))};
}

SedovSolution::State SedovSolution::at(double r, double t) const {
  if (!std::isfinite(r) || r < 0.0) throw std::invalid_argument("SedovSolution::at: r must be >= 0");
  const double R = shock_radius(t);  // validates t
  if (r > R) return {rho0_, 0.0, 0.0};
  const double Rdot = shock_speed(t);
  const Similarity s = similarity(r / R);
  return {rho0_ * s.psi, Rdot * s.f, rho0_ * Rdot * Rdot * s.phi};
}

}  // namespace sph::validation
