// The pair rates (eqs. 3-5) over the half list against a plain one-sided
// double loop, their exact conservation, and their thread independence.
#include <catch2/catch.hpp>

#include <omp.h>

#include <cstring>
#include <random>

#include "neighbour/brute_force.hpp"
#include "physics/equations.hpp"
#include "physics/kernel.hpp"
#include "physics/viscosity.hpp"

using namespace sph;
using P2 = physics::Particles<2>;
using Vec = P2::Vec;

namespace {

/// A jittered 12 x 12 lattice with random velocities, densities and pressures;
/// h varies between particles so that h_ij symmetrisation is exercised.
P2 cloud(unsigned seed) {
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  P2 p;
  const double dx = 0.1;
  for (int i = 0; i < 12; ++i)
    for (int j = 0; j < 12; ++j) {
      const Vec x(i * dx + 0.3 * dx * u(rng), j * dx + 0.3 * dx * u(rng));
      const Vec v(u(rng), u(rng));
      const double rho = 1.0 + 0.5 * u(rng);
      p.push_back(x, v, rho, 1.0, 2.0 * dx * (1.0 + 0.2 * u(rng)), rho * dx * dx, 0);
      p.pressure.back() = 1.0 + 0.5 * u(rng);
      p.sound_speed.back() = 1.0 + 0.3 * u(rng);
    }
  return p;
}

template <class Form>
void one_sided(const P2& p, const physics::MonaghanViscosity& visc, std::vector<Vec>& dv, std::vector<double>& drho,
               std::vector<double>& de) {
  using K = physics::CubicSpline<2>;
  const std::size_t n = p.size();
  dv.assign(n, Vec::Zero());
  drho.assign(n, 0.0);
  de.assign(n, 0.0);
  for (std::size_t i = 0; i < n; ++i)
    for (std::size_t j = 0; j < n; ++j) {
      if (i == j) continue;
      const Vec x_ij = p.x[i] - p.x[j], v_ij = p.v[i] - p.v[j];
      const double r = x_ij.norm(), h = 0.5 * (p.h[i] + p.h[j]);
      const Vec grad = K::dW_dr(r, h) / r * x_ij;
      const double Pi = visc(v_ij.dot(x_ij), r * r, h, p.sound_speed[i] + p.sound_speed[j], p.rho[i] + p.rho[j]);
      const double term_i = Form::own(p.pressure[i], p.rho[i]) * Form::partner(p.rho[j]);
      const double term_j = Form::own(p.pressure[j], p.rho[j]) * Form::partner(p.rho[i]);
      dv[i] -= p.m[j] * (term_i + term_j + Pi) * grad;
      drho[i] += p.rho[i] * p.m[j] / p.rho[j] * v_ij.dot(grad);
      de[i] += p.m[j] * (term_i + 0.5 * Pi) * v_ij.dot(grad);
    }
}

template <class Form>
void check_form() {
  P2 p = cloud(5);
  double h_max = 0;
  for (double h : p.h) h_max = std::max(h_max, h);
  const auto pairs = neighbour::brute_force_pairs<2>(p.x[0].data(), p.size(), 2.0 * h_max);
  const physics::MonaghanViscosity visc{1.0, 0.5, 0.01};
  physics::PairRates<2, physics::CubicSpline<2>, physics::MonaghanViscosity, Form> rates;
  rates.compute(p, pairs, visc);

  std::vector<Vec> dv;
  std::vector<double> drho, de;
  one_sided<Form>(p, visc, dv, drho, de);
  double scale_v = 0, scale_rho = 0, scale_e = 0;
  for (std::size_t i = 0; i < p.size(); ++i) {
    scale_v = std::max(scale_v, dv[i].norm());
    scale_rho = std::max(scale_rho, std::abs(drho[i]));
    scale_e = std::max(scale_e, std::abs(de[i]));
  }
  REQUIRE(scale_v > 0.1);
  REQUIRE(scale_e > 0.01);
  for (std::size_t i = 0; i < p.size(); ++i) {
    REQUIRE((p.dv_dt[i] - dv[i]).norm() < 1e-12 * scale_v);
    REQUIRE(std::abs(p.drho_dt[i] - drho[i]) < 1e-12 * scale_rho);
    REQUIRE(std::abs(p.de_dt[i] - de[i]) < 1e-12 * scale_e);
  }

  // Exact conservation: sum m dv/dt = 0 and d/dt sum m (e + v^2/2) = 0.
  Vec momentum_rate = Vec::Zero();
  double energy_rate = 0, energy_scale = 0;
  for (std::size_t i = 0; i < p.size(); ++i) {
    momentum_rate += p.m[i] * p.dv_dt[i];
    energy_rate += p.m[i] * (p.v[i].dot(p.dv_dt[i]) + p.de_dt[i]);
    energy_scale += p.m[i] * std::abs(p.de_dt[i]);
  }
  CHECK(momentum_rate.norm() < 1e-14 * scale_v);
  CHECK(std::abs(energy_rate) < 1e-13 * energy_scale);
}

}  // namespace

TEST_CASE("pair rates equal a one-sided double loop and conserve momentum and energy", "[physics][equations]") {
  SECTION("paper form, eqs. (4)-(5) as printed") { check_form<physics::PaperForm>(); }
  SECTION("volume form") { check_form<physics::VolumeForm>(); }
}

TEST_CASE("pair rates are bitwise the same on 1 and 2 threads", "[physics][equations][threads]") {
  P2 a = cloud(9), b = cloud(9);
  const auto pairs = neighbour::brute_force_pairs<2>(a.x[0].data(), a.size(), 0.3);
  physics::PairRates<2, physics::CubicSpline<2>, physics::MonaghanViscosity> rates;
  const int saved = omp_get_max_threads();
  omp_set_num_threads(1);
  rates.compute(a, pairs, physics::MonaghanViscosity{});
  omp_set_num_threads(2);
  rates.compute(b, pairs, physics::MonaghanViscosity{});
  omp_set_num_threads(saved);
  REQUIRE(std::memcmp(a.dv_dt.data(), b.dv_dt.data(), a.size() * sizeof(Vec)) == 0);
  REQUIRE(std::memcmp(a.drho_dt.data(), b.drho_dt.data(), a.size() * sizeof(double)) == 0);
  REQUIRE(std::memcmp(a.de_dt.data(), b.de_dt.data(), a.size() * sizeof(double)) == 0);
}
