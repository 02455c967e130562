// Summation density (physics/density.hpp) against a plain double loop, on a
// uniform lattice, and its thread independence.
#include <catch2/catch.hpp>

#include <omp.h>

#include <cstring>
#include <random>

#include "neighbour/brute_force.hpp"
#include "physics/density.hpp"
#include "physics/equations.hpp"
#include "physics/kernel.hpp"

using namespace sph;
using P2 = physics::Particles<2>;
using Vec = P2::Vec;
using K = physics::CubicSpline<2>;

namespace {

/// A jittered n x n lattice of spacing dx, density rho0; h varies by +-20 %
/// between particles when `vary_h` (so both symmetrisations are exercised).
P2 lattice(unsigned seed, int n, double jitter, bool vary_h) {
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  P2 p;
  const double dx = 0.1, rho0 = 2.0;
  for (int i = 0; i < n; ++i)
    for (int j = 0; j < n; ++j) {
      const Vec x(i * dx + jitter * dx * u(rng), j * dx + jitter * dx * u(rng));
      const double h = 1.3 * dx * (vary_h ? 1.0 + 0.2 * u(rng) : 1.0);
      p.push_back(x, Vec::Zero(), 0.0, 1.0, h, rho0 * dx * dx * (1.0 + 0.3 * u(rng)), 0);
    }
  return p;
}

template <class Symmetrisation>
std::vector<double> double_loop(const P2& p) {
  std::vector<double> rho(p.size(), 0.0);
  for (std::size_t i = 0; i < p.size(); ++i)
    for (std::size_t j = 0; j < p.size(); ++j)
      rho[i] += p.m[j] * (i == j ? K::W(0.0, p.h[i])
                                 : Symmetrisation::template value<K>((p.x[i] - p.x[j]).norm(), p.h[i], p.h[j]));
  return rho;
}

template <class Symmetrisation>
void check_against_double_loop(int side) {
  P2 p = lattice(3, side, 0.3, true);
  double h_max = 0;
  for (double h : p.h) h_max = std::max(h_max, h);
  const auto pairs = neighbour::brute_force_pairs<2>(p.x[0].data(), p.size(), 2.0 * h_max);
  if (side > 30) REQUIRE(pairs.remote_pairs() > 0);  // several blocks of the list
  physics::SummationDensity<2, K, Symmetrisation> density;
  density.compute(p, pairs);
  const auto expected = double_loop<Symmetrisation>(p);
  for (std::size_t i = 0; i < p.size(); ++i) {
    INFO("particle " << i);
    CHECK(p.rho[i] == Approx(expected[i]).epsilon(1e-12));
  }
}

}  // namespace

TEST_CASE("summation density equals sum_j m_j W_ij + m_i W(0, h_i) (mean h)", "[physics][density]") {
  check_against_double_loop<physics::MeanSmoothingLength>(12);
  check_against_double_loop<physics::MeanSmoothingLength>(64);  // 4 096 particles: local and remote pairs
}

TEST_CASE("summation density equals sum_j m_j W_ij + m_i W(0, h_i) (mean kernel)", "[physics][density]") {
  check_against_double_loop<physics::MeanKernel>(12);
  check_against_double_loop<physics::MeanKernel>(64);
}

TEST_CASE("summation density of a uniform lattice interior is its density", "[physics][density]") {
  P2 p = lattice(1, 20, 0.0, false);
  for (double& m : p.m) m = 2.0 * 0.1 * 0.1;  // rho0 = 2, equal masses
  const auto pairs = neighbour::brute_force_pairs<2>(p.x[0].data(), p.size(), 2.0 * p.h[0]);
  physics::SummationDensity<2, K, physics::MeanSmoothingLength> density;
  density.compute(p, pairs);
  const Vec centre(0.95, 0.95);
  for (std::size_t i = 0; i < p.size(); ++i)
    if ((p.x[i] - centre).cwiseAbs().maxCoeff() < 0.6) {  // more than 2h from the edges
      INFO("particle " << i);
      // Square lattice, h = 1.3 dx: the kernel sum is 1 to 1e-4 (measured 1.99989).
      CHECK(p.rho[i] == Approx(2.0).epsilon(1e-3));
    }
}

TEST_CASE("summation density is bitwise the same on 1 and 2 threads", "[physics][density][threads]") {
  P2 a = lattice(9, 64, 0.3, true), b = lattice(9, 64, 0.3, true);  // several blocks of the list
  const auto pairs = neighbour::brute_force_pairs<2>(a.x[0].data(), a.size(), 0.35);
  REQUIRE(pairs.remote_pairs() > 0);
  physics::SummationDensity<2, K, physics::MeanSmoothingLength> density;
  const int saved = omp_get_max_threads();
  omp_set_num_threads(1);
  density.compute(a, pairs);
  omp_set_num_threads(2);
  density.compute(b, pairs);
  omp_set_num_threads(saved);
  REQUIRE(std::memcmp(a.rho.data(), b.rho.data(), a.size() * sizeof(double)) == 0);
}
