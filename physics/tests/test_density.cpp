// Summation density (physics/density.hpp) against a plain double loop written
// from its definition, for every kernel (in every dimension it supports) x
// symmetrisation (PairCases, physics/tests/pair_cases.hpp); on a uniform
// lattice; and its thread independence.
#include <catch2/catch.hpp>

#include <omp.h>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <random>

#include "neighbour/brute_force.hpp"
#include "physics/density.hpp"
#include "physics/equations.hpp"
#include "physics/kernel.hpp"
#include "physics/tests/pair_cases.hpp"

using namespace sph;

/// What the tests run over: every kernel x symmetrisation (extend the lists in
/// physics/tests/pair_cases.hpp).
using Cases = test::PairCases;
using test::PairKernel;

namespace {

/// side^Dim particles on a lattice of spacing dx, jittered by `jitter` dx,
/// density rho0 (masses +-30 %); h varies by +-20 % between particles when
/// `vary_h` (so both symmetrisations differ from one h).
template <int Dim>
physics::Particles<Dim> lattice(unsigned seed, int side, double jitter, bool vary_h) {
  using Vec = typename physics::Particles<Dim>::Vec;
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  physics::Particles<Dim> p;
  const double dx = 0.1, rho0 = 2.0;
  int count = 1;
  for (int a = 0; a < Dim; ++a) count *= side;
  for (int k = 0; k < count; ++k) {
    Vec x;
    for (int a = 0, rest = k; a < Dim; ++a, rest /= side) x[a] = (rest % side) * dx + jitter * dx * u(rng);
    const double h = 1.3 * dx * (vary_h ? 1.0 + 0.2 * u(rng) : 1.0);
    p.push_back(x, Vec::Zero(), 0.0, 1.0, h, rho0 * std::pow(dx, Dim) * (1.0 + 0.3 * u(rng)), 0);
  }
  return p;
}

/// rho_i = m_i W(0, h_i) + sum_{j != i} m_j W_ij over all particles.
template <class Case, int Dim = Case::dim>
std::vector<double> double_loop(const physics::Particles<Dim>& p) {
  using K = typename Case::Kernel;
  std::vector<double> rho(p.size(), 0.0);
  for (std::size_t i = 0; i < p.size(); ++i)
    for (std::size_t j = 0; j < p.size(); ++j)
      rho[i] += p.m[j] * (i == j ? K::W(0.0, p.h[i])
                                 : PairKernel<typename Case::Symmetrisation>::template W<K>((p.x[i] - p.x[j]).norm(),
                                                                                            p.h[i], p.h[j]));
  return rho;
}

/// About n particles in Dim dimensions: side = n^(1/Dim), rounded up.
template <int Dim>
int side_for(std::size_t n) {
  return static_cast<int>(std::ceil(std::pow(static_cast<double>(n), 1.0 / Dim) - 1e-9));
}

template <class Case>
void check_against_double_loop(std::size_t n) {
  constexpr int Dim = Case::dim;
  INFO(Case::name() << ", about " << n << " particles");
  physics::Particles<Dim> p = lattice<Dim>(3, side_for<Dim>(n), 0.3, true);
  const double h_max = *std::max_element(p.h.begin(), p.h.end());
  const auto pairs = neighbour::brute_force_pairs<Dim>(p.x[0].data(), p.size(), 2.0 * h_max);
  if (n > neighbour::HalfPairList::block) REQUIRE(pairs.remote_pairs() > 0);  // several blocks of the list
  physics::SummationDensity<Dim, typename Case::Kernel, typename Case::Symmetrisation> density;
  density.compute(p, pairs);
  const auto expected = double_loop<Case>(p);
  for (std::size_t i = 0; i < p.size(); ++i) {
    INFO("particle " << i);
    CHECK(p.rho[i] == Approx(expected[i]).epsilon(1e-12));
  }
}

}  // namespace

TEMPLATE_LIST_TEST_CASE("summation density equals sum_j m_j W_ij + m_i W(0, h_i)", "[physics][density]", Cases) {
  check_against_double_loop<TestType>(144);
  check_against_double_loop<TestType>(4000);  // ~4 000 particles: local and remote pairs
}

TEST_CASE("summation density of a uniform lattice interior is its density", "[physics][density]") {
  using K = physics::CubicSpline<2>;
  auto p = lattice<2>(1, 20, 0.0, false);
  for (double& m : p.m) m = 2.0 * 0.1 * 0.1;  // rho0 = 2, equal masses
  const auto pairs = neighbour::brute_force_pairs<2>(p.x[0].data(), p.size(), 2.0 * p.h[0]);
  physics::SummationDensity<2, K, physics::MeanSmoothingLength> density;
  density.compute(p, pairs);
  const Eigen::Vector2d centre(0.95, 0.95);
  for (std::size_t i = 0; i < p.size(); ++i)
    if ((p.x[i] - centre).cwiseAbs().maxCoeff() < 0.6) {  // more than 2h from the edges
      INFO("particle " << i);
      // Square lattice, h = 1.3 dx: the kernel sum is 1 to 1e-4 (measured 1.99989).
      CHECK(p.rho[i] == Approx(2.0).epsilon(1e-3));
    }
}

TEMPLATE_LIST_TEST_CASE("summation density is bitwise the same on 1 and 2 threads", "[physics][density][threads]",
                        Cases) {
  constexpr int Dim = TestType::dim;
  INFO(TestType::name());
  auto a = lattice<Dim>(9, side_for<Dim>(4000), 0.3, true), b = a;  // several blocks of the list
  const double h_max = *std::max_element(a.h.begin(), a.h.end());
  const auto pairs = neighbour::brute_force_pairs<Dim>(a.x[0].data(), a.size(), 2.0 * h_max);
  REQUIRE(pairs.remote_pairs() > 0);
  physics::SummationDensity<Dim, typename TestType::Kernel, typename TestType::Symmetrisation> density;
  const int saved = omp_get_max_threads();
  omp_set_num_threads(1);
  density.compute(a, pairs);
  omp_set_num_threads(2);
  density.compute(b, pairs);
  omp_set_num_threads(saved);
  REQUIRE(std::memcmp(a.rho.data(), b.rho.data(), a.size() * sizeof(double)) == 0);
}
