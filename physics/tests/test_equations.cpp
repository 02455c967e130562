// The pair rates (eqs. 3-5) over the half list against a plain one-sided
// double loop written from the equations (the viscosity too: eqs. 6-8 by
// hand, physics/tests/paper_viscosity.hpp), their exact conservation, and
// their thread independence.
#include <catch2/catch.hpp>

#include <omp.h>

#include <cmath>
#include <cstring>
#include <random>

#include "neighbour/brute_force.hpp"
#include "physics/equations.hpp"
#include "physics/kernel.hpp"
#include "physics/tests/paper_viscosity.hpp"
#include "physics/viscosity.hpp"

using namespace sph;
using P2 = physics::Particles<2>;
using Vec = P2::Vec;

namespace {

/// A jittered side x side lattice with random velocities, densities and
/// pressures; h varies between particles so that h_ij symmetrisation is
/// exercised. Past 512 particles the pair list has several blocks, so both
/// local and remote pairs (neighbour/pair_list.hpp) are exercised.
P2 cloud(unsigned seed, int side = 12) {
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  P2 p;
  const double dx = 0.1;
  for (int i = 0; i < side; ++i)
    for (int j = 0; j < side; ++j) {
      const Vec x(i * dx + 0.3 * dx * u(rng), j * dx + 0.3 * dx * u(rng));
      const Vec v(u(rng), u(rng));
      const double rho = 1.0 + 0.5 * u(rng);
      p.push_back(x, v, rho, 1.0, 2.0 * dx * (1.0 + 0.2 * u(rng)), rho * dx * dx, 0);
      p.pressure.back() = 1.0 + 0.5 * u(rng);
      p.sound_speed.back() = 1.0 + 0.3 * u(rng);
    }
  return p;
}

// The pressure terms of each form written from its equation, independently of
// physics/equations.hpp: the acceleration of i is -(momentum_i)(grad_i W_ij)
// (viscosity apart) and de_i/dt gets (work_i) v_ij.grad_i W_ij.
struct PaperTerms {  // eqs. (4)-(5) as printed
  static double momentum(double pi, double ri, double, double pj, double rj, double mj) {
    return mj * (pi / (ri * ri) + pj / (rj * rj));
  }
  static double work(double pi, double ri, double, double, double, double mj) { return mj * pi / (ri * ri); }
};
struct VolumeTerms {
  static double momentum(double pi, double ri, double, double pj, double rj, double mj) {
    return mj * (pi + pj) / (ri * rj);
  }
  static double work(double pi, double ri, double, double, double rj, double mj) { return mj * pi / (ri * rj); }
};
struct InterfaceTerms {  // Hu & Adams: m_i dv_i/dt = -sum (V_i^2 + V_j^2) P_ij grad W, P_ij density-weighted
  static double momentum(double pi, double ri, double mi, double pj, double rj, double mj) {
    const double vi = mi / ri, vj = mj / rj, pij = (rj * pi + ri * pj) / (ri + rj);
    return (vi * vi + vj * vj) * pij / mi;
  }
  static double work(double pi, double ri, double mi, double pj, double rj, double) {
    const double vi = mi / ri, pij = (rj * pi + ri * pj) / (ri + rj);
    return vi * vi * pij / mi;
  }
};

template <class Terms>
void one_sided(const P2& p, const physics::MonaghanViscosity& visc, const physics::PressureTerms& options,
               std::vector<Vec>& dv, std::vector<double>& drho, std::vector<double>& de) {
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
      // eqs. (6)-(8) written out by hand (paper_viscosity.hpp), not the production functor
      const double Pi = test::paper_viscosity(p.x[i], p.x[j], p.v[i], p.v[j], p.h[i], p.h[j], p.sound_speed[i],
                                              p.sound_speed[j], p.rho[i], p.rho[j], visc.alpha, visc.beta,
                                              visc.epsilon);
      const double pb = options.background_pressure;
      const double pi = p.pressure[i] - pb, ri = p.rho[i], mi = p.m[i], pj = p.pressure[j] - pb, rj = p.rho[j],
                   mj = p.m[j];
      // Monaghan (2000): R = eps |P|/rho^2 in tension, (R_i + R_j) (W(r)/W(dp))^n
      const auto& as = options.artificial_stress;
      const double Ri = pi < 0 ? as.epsilon * -pi / (ri * ri) : 0.0, Rj = pj < 0 ? as.epsilon * -pj / (rj * rj) : 0.0;
      const double fn = std::pow(K::W(r, h) / K::W(as.spacing_over_h * h, h), as.exponent);
      dv[i] -= (Terms::momentum(pi, ri, mi, pj, rj, mj) + mj * (Ri + Rj) * fn + mj * Pi) * grad;
      drho[i] += p.rho[i] * p.m[j] / p.rho[j] * v_ij.dot(grad);
      de[i] += (Terms::work(pi, ri, mi, pj, rj, mj) + mj * Ri * fn + 0.5 * mj * Pi) * v_ij.dot(grad);
    }
}

/// The pair rates' two kinds of rows: the scalar ones, and the 8-lane ones
/// where this build and CPU have them (physics/pair_rows_avx512.cpp).
std::vector<bool> row_kinds() {
  if (physics::has_vector_rows<2, physics::MonaghanViscosity>() && physics::vector_rows_supported()) return {false, true};
  WARN("the 8-lane (AVX-512) pair rows are not available here: only the scalar rows are tested");
  return {false};
}

template <class Form, class Terms>
void check_form(const physics::PressureTerms& options, int side, bool vectorised);
template <class Form, class Terms>
void check_form(const physics::PressureTerms& options = {}, int side = 12) {
  for (const bool vectorised : row_kinds()) check_form<Form, Terms>(options, side, vectorised);
}

template <class Form, class Terms>
void check_form(const physics::PressureTerms& options, int side, bool vectorised) {
  INFO((vectorised ? "8-lane rows" : "scalar rows"));
  P2 p = cloud(5, side);
  double h_max = 0;
  for (double h : p.h) h_max = std::max(h_max, h);
  // radius 2 h_max: the pairs beyond 2 max(h_i, h_j) are skin pairs
  const auto pairs = neighbour::brute_force_pairs<2>(p.x[0].data(), p.size(), 2.0 * h_max);
  if (side > 30) REQUIRE(pairs.remote_pairs() > 0);
  const physics::MonaghanViscosity visc{1.0, 0.5, 0.01};
  physics::PairRates<2, physics::CubicSpline<2>, physics::MonaghanViscosity, Form> rates;
  rates.set_vectorised(vectorised);
  REQUIRE(rates.vectorised() == vectorised);
  rates.compute(p, pairs, visc, options);

  std::vector<Vec> dv;
  std::vector<double> drho, de;
  one_sided<Terms>(p, visc, options, dv, drho, de);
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
  SECTION("paper form, eqs. (4)-(5) as printed") { check_form<physics::PaperForm, PaperTerms>(); }
  SECTION("volume form") { check_form<physics::VolumeForm, VolumeTerms>(); }
  SECTION("interface form (Hu & Adams)") { check_form<physics::InterfaceForm, InterfaceTerms>(); }
  // Pressures in the cloud are 0.5..1.5: a background of 1.1 puts part of it in
  // tension, where the artificial stress acts.
  physics::PressureTerms tension;
  tension.background_pressure = 1.1;
  tension.artificial_stress.epsilon = 0.3;
  tension.artificial_stress.exponent = 3;
  SECTION("paper form with background pressure and artificial stress") {
    check_form<physics::PaperForm, PaperTerms>(tension);
  }
  SECTION("volume form with background pressure and artificial stress") {
    check_form<physics::VolumeForm, VolumeTerms>(tension);
  }
  SECTION("interface form with background pressure and artificial stress") {
    check_form<physics::InterfaceForm, InterfaceTerms>(tension);
  }
  SECTION("volume form with artificial stress over 1 600 particles (four blocks: local and remote pairs)") {
    check_form<physics::VolumeForm, VolumeTerms>(tension, 64);
  }
}

TEST_CASE("pair rates are bitwise the same on 1 and 2 threads", "[physics][equations][threads]") {
  for (const bool vectorised : row_kinds()) {
    INFO((vectorised ? "8-lane rows" : "scalar rows"));
    P2 a = cloud(9, 64), b = cloud(9, 64);  // several blocks of the list
    const auto pairs = neighbour::brute_force_pairs<2>(a.x[0].data(), a.size(), 0.3);
    REQUIRE(pairs.remote_pairs() > 0);
    physics::PairRates<2, physics::CubicSpline<2>, physics::MonaghanViscosity> rates;
    rates.set_vectorised(vectorised);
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
}

namespace {

/// The 8-lane rows against the scalar rows for one choice of kernel and
/// symmetrisation, on a cloud with unequal h, tension and skin pairs.
template <class Kernel, class Symmetrisation>
void check_rows_agree() {
  P2 scalar = cloud(13, 64), vector = cloud(13, 64);
  const auto pairs = neighbour::brute_force_pairs<2>(scalar.x[0].data(), scalar.size(), 0.3);
  physics::PressureTerms tension;
  tension.background_pressure = 1.1;
  tension.artificial_stress.epsilon = 0.3;
  physics::PairRates<2, Kernel, physics::MonaghanViscosity, physics::VolumeForm, Symmetrisation> rates;
  rates.set_vectorised(false);
  rates.compute(scalar, pairs, physics::MonaghanViscosity{}, tension);
  rates.set_vectorised(true);
  REQUIRE(rates.vectorised());
  rates.compute(vector, pairs, physics::MonaghanViscosity{}, tension);
  double scale_v = 0, scale_rho = 0, scale_e = 0;
  for (std::size_t i = 0; i < scalar.size(); ++i) {
    scale_v = std::max(scale_v, scalar.dv_dt[i].norm());
    scale_rho = std::max(scale_rho, std::abs(scalar.drho_dt[i]));
    scale_e = std::max(scale_e, std::abs(scalar.de_dt[i]));
  }
  REQUIRE(scale_v > 0.1);
  for (std::size_t i = 0; i < scalar.size(); ++i) {
    REQUIRE((vector.dv_dt[i] - scalar.dv_dt[i]).norm() < 1e-13 * scale_v);
    REQUIRE(std::abs(vector.drho_dt[i] - scalar.drho_dt[i]) < 1e-13 * scale_rho);
    REQUIRE(std::abs(vector.de_dt[i] - scalar.de_dt[i]) < 1e-13 * scale_e);
  }
}

}  // namespace

TEST_CASE("8-lane pair rows agree with the scalar rows for every 2D kernel and symmetrisation", "[physics][equations]") {
  if (row_kinds().size() < 2) return;  // warned: not available here
  SECTION("cubic spline, mean h") { check_rows_agree<physics::CubicSpline<2>, physics::MeanSmoothingLength>(); }
  SECTION("cubic spline, mean kernel") { check_rows_agree<physics::CubicSpline<2>, physics::MeanKernel>(); }
  SECTION("Wendland C2, mean h") { check_rows_agree<physics::WendlandC2<2>, physics::MeanSmoothingLength>(); }
  SECTION("Wendland C2, mean kernel") { check_rows_agree<physics::WendlandC2<2>, physics::MeanKernel>(); }
}
