// The Monaghan viscosity functor (physics/viscosity.hpp) against the paper's
// eqs. (6)-(8) written out by hand (paper_viscosity.hpp), pair by pair.
#include <catch2/catch.hpp>

#include <Eigen/Core>

#include <cmath>
#include <random>
#include <string>
#include <vector>

#include "physics/tests/paper_viscosity.hpp"
#include "physics/viscosity.hpp"

using namespace sph;

namespace {

template <int Dim>
using Vec = Eigen::Matrix<double, Dim, 1>;

/// One pair and the viscosity's parameters.
template <int Dim>
struct Pair {
  std::string what;
  Vec<Dim> x_i, x_j, v_i, v_j;
  double h_i, h_j, c_i, c_j, rho_i, rho_j;
  physics::MonaghanViscosity viscosity;
};

/// Pi_ij of the production functor, fed as the pair terms feed it.
template <int Dim>
double production(const Pair<Dim>& p) {
  const Vec<Dim> x_ij = p.x_i - p.x_j, v_ij = p.v_i - p.v_j;
  return p.viscosity(v_ij.dot(x_ij), x_ij.squaredNorm(), 0.5 * (p.h_i + p.h_j), p.c_i + p.c_j, p.rho_i + p.rho_j);
}

template <int Dim>
double paper(const Pair<Dim>& p) {
  return test::paper_viscosity(p.x_i, p.x_j, p.v_i, p.v_j, p.h_i, p.h_j, p.c_i, p.c_j, p.rho_i, p.rho_j,
                               p.viscosity.alpha, p.viscosity.beta, p.viscosity.epsilon);
}

/// The functor and the formula agree to rounding (the functor shares one
/// division between (6) and (7), so not bit for bit); both ways round.
template <int Dim>
void check(const Pair<Dim>& p) {
  INFO(p.what);
  const double expected = paper(p);
  CHECK(production(p) == Approx(expected).epsilon(1e-14).margin(0.0));
  Pair<Dim> swapped = p;  // Pi_ij = Pi_ji
  std::swap(swapped.x_i, swapped.x_j), std::swap(swapped.v_i, swapped.v_j), std::swap(swapped.h_i, swapped.h_j);
  std::swap(swapped.c_i, swapped.c_j), std::swap(swapped.rho_i, swapped.rho_j);
  CHECK(production(swapped) == Approx(expected).epsilon(1e-14).margin(0.0));
}

}  // namespace

TEST_CASE("Monaghan viscosity: a pair worked by hand", "[physics][viscosity]") {
  // x_ij = (1, 0), v_ij = (-1, 0), h = 1, c = 1, rho = 1, the paper's
  // alpha = 1, beta = 0.5, epsilon = 0.01: mu = -1/1.01 by (7), and by (6)
  // Pi = (1/1.01 + 0.5/1.01^2) / 1 = 15100/10201 = 1.48024703460445...
  const Pair<2> p{"worked pair", {1.0, 0.0}, {0.0, 0.0}, {-0.5, 0.0}, {0.5, 0.0}, 1.0, 1.0, 1.0, 1.0, 1.0, 1.0,
                  physics::MonaghanViscosity{1.0, 0.5, 0.01}};
  CHECK(paper(p) == Approx(1.0 / 1.01 + 0.5 / (1.01 * 1.01)).epsilon(1e-15));
  CHECK(paper(p) == Approx(15100.0 / 10201.0).epsilon(1e-15));
  CHECK(production(p) == Approx(1.4802470346044505).epsilon(1e-14));
}

TEST_CASE("Monaghan viscosity equals eqs. (6)-(8) for approaching and receding pairs", "[physics][viscosity]") {
  const physics::MonaghanViscosity paper_values{1.0, 0.5, 0.01};  // the paper's alpha, beta, epsilon
  std::vector<Pair<2>> pairs{
      {"approaching head-on, equal particles", {0.0, 0.0}, {0.1, 0.0}, {1.0, 0.0}, {-1.0, 0.0}, 0.1, 0.1, 1.0, 1.0,
       1.0, 1.0, paper_values},
      {"approaching at an angle, unequal h, c, rho", {0.0, 0.0}, {0.08, 0.05}, {0.3, -0.2}, {-0.7, -0.4}, 0.1, 0.14,
       4.7e3, 5.4e3, 8.93e3, 2.7e3, paper_values},
      {"close pair (r << h): the epsilon h^2 term dominates (7)", {0.0, 0.0}, {0.002, -0.001}, {2.0, 0.0},
       {-1.0, 0.5}, 0.1, 0.08, 1.0, 3.0, 1.0, 2.0, paper_values},
      {"fast approach: the beta mu^2 term outweighs the alpha term", {0.0, 0.0}, {0.05, 0.0}, {300.0, 0.0},
       {-300.0, 0.0}, 0.1, 0.1, 1.0, 1.0, 1.0, 1.0, paper_values},
      {"alpha = 2, beta = 1, epsilon = 0.1", {0.0, 0.0}, {0.1, 0.1}, {0.0, 0.0}, {-1.0, -2.0}, 0.2, 0.1, 1.0, 2.0,
       1.5, 0.5, physics::MonaghanViscosity{2.0, 1.0, 0.1}},
      {"alpha = 0 (beta term alone)", {0.0, 0.0}, {0.1, 0.0}, {1.0, 0.0}, {0.0, 0.0}, 0.1, 0.1, 1.0, 1.0, 1.0, 1.0,
       physics::MonaghanViscosity{0.0, 2.0, 0.01}},
      {"beta = 0 (alpha term alone)", {0.0, 0.0}, {0.1, 0.0}, {1.0, 0.0}, {0.0, 0.0}, 0.1, 0.1, 1.0, 1.0, 1.0, 1.0,
       physics::MonaghanViscosity{1.0, 0.0, 0.01}},
      {"receding", {0.0, 0.0}, {0.1, 0.0}, {-1.0, 0.0}, {1.0, 0.0}, 0.1, 0.1, 1.0, 1.0, 1.0, 1.0, paper_values},
      {"receding at an angle, unequal h", {0.0, 0.0}, {0.05, 0.05}, {0.0, -1.0}, {0.0, 0.0}, 0.1, 0.2, 1.0, 2.0, 1.0,
       3.0, paper_values},
      {"sideways (v_ij . x_ij = 0)", {0.0, 0.0}, {0.1, 0.0}, {0.0, 1.0}, {0.0, -1.0}, 0.1, 0.1, 1.0, 1.0, 1.0, 1.0,
       paper_values},
  };
  for (const auto& p : pairs) check(p);
  // the cases above do what they say
  CHECK(paper(pairs[0]) > 0.0);
  for (std::size_t k = 7; k < pairs.size(); ++k) CHECK(production(pairs[k]) == 0.0);
  {
    const Pair<2>& fast = pairs[3];
    const Vec<2> x_ij = fast.x_i - fast.x_j;
    const double h = fast.h_i, mu = h * (fast.v_i - fast.v_j).dot(x_ij) / (x_ij.squaredNorm() + 0.01 * h * h);
    CHECK(0.5 * mu * mu > 1.0 * 1.0 * std::abs(mu));
  }
}

TEST_CASE("Monaghan viscosity equals eqs. (6)-(8) for random pairs in 1D, 2D, 3D", "[physics][viscosity]") {
  std::mt19937_64 rng(17);
  std::uniform_real_distribution<double> u(-1.0, 1.0), positive(0.5, 2.0);
  auto random_pairs = [&](auto dim) {
    constexpr int Dim = decltype(dim)::value;
    int approaching = 0;
    for (int k = 0; k < 200; ++k) {
      Pair<Dim> p;
      p.what = "random pair " + std::to_string(k) + " in " + std::to_string(Dim) + "D";
      for (int a = 0; a < Dim; ++a) p.x_i[a] = 0.1 * u(rng), p.x_j[a] = 0.1 * u(rng), p.v_i[a] = u(rng), p.v_j[a] = u(rng);
      p.h_i = 0.1 * positive(rng), p.h_j = 0.1 * positive(rng);
      p.c_i = positive(rng), p.c_j = positive(rng), p.rho_i = positive(rng), p.rho_j = positive(rng);
      p.viscosity = physics::MonaghanViscosity{positive(rng), positive(rng), 0.01 * positive(rng)};
      check(p);
      approaching += paper(p) > 0.0;
    }
    CHECK(approaching > 50);  // both branches of (6) are exercised
    CHECK(approaching < 150);
  };
  random_pairs(std::integral_constant<int, 1>{});
  random_pairs(std::integral_constant<int, 2>{});
  random_pairs(std::integral_constant<int, 3>{});
}
