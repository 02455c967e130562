// The Monaghan viscosity functor (physics/viscosity.hpp) against the paper's
// eqs. (6)-(8) written out by hand (paper_viscosity.hpp), pair by pair.
#include <catch2/catch.hpp>

#include <Eigen/Core>

#include <cmath>
#include <random>
#include <string>
#include <type_traits>
#include <utility>
#include <vector>

#include "physics/tests/paper_viscosity.hpp"
#include "physics/viscosity.hpp"

using namespace sph;

namespace {

template <int Dim>
using Vec = Eigen::Matrix<double, Dim, 1>;

/// What the viscosity reads of one particle.
template <int Dim>
struct Particle {
  Vec<Dim> x, v;
  double h, c, rho;  ///< smoothing length, sound speed, density
};

/// One pair and the viscosity's parameters.
template <int Dim>
struct Pair {
  std::string what;
  Particle<Dim> i, j;
  physics::MonaghanViscosity viscosity;
};

/// Pi_ij of the production functor, fed as the pair terms feed it.
template <int Dim>
double production(const Pair<Dim>& p) {
  const Vec<Dim> x_ij = p.i.x - p.j.x, v_ij = p.i.v - p.j.v;
  return p.viscosity(v_ij.dot(x_ij), x_ij.squaredNorm(), 0.5 * (p.i.h + p.j.h), p.i.c + p.j.c, p.i.rho + p.j.rho);
}

/// Pi_ij of eqs. (6)-(8) as printed.
template <int Dim>
double paper(const Pair<Dim>& p) {
  return test::paper_viscosity(p.i.x, p.j.x, p.i.v, p.j.v, p.i.h, p.j.h, p.i.c, p.j.c, p.i.rho, p.j.rho,
                               p.viscosity.alpha, p.viscosity.beta, p.viscosity.epsilon);
}

/// The functor and the formula agree to rounding (the functor shares one
/// division between (6) and (7), so not bit for bit), and Pi_ij = Pi_ji.
template <int Dim>
void check(const Pair<Dim>& p) {
  INFO(p.what);
  const double expected = paper(p);
  CHECK(production(p) == Approx(expected).epsilon(1e-14));
  Pair<Dim> swapped = p;
  std::swap(swapped.i, swapped.j);
  CHECK(production(swapped) == Approx(expected).epsilon(1e-14));
}

}  // namespace

TEST_CASE("Monaghan viscosity: a pair worked by hand", "[physics][viscosity]") {
  // x_ij = (1, 0), v_ij = (-1, 0), h = 1, c = 1, rho = 1, the paper's
  // alpha = 1, beta = 0.5, epsilon = 0.01: mu = -1/1.01 by (7), and by (6)
  // Pi = (1/1.01 + 0.5/1.01^2) / 1 = 15100/10201 = 1.48024703460445...
  const Pair<2> p{"worked pair", {{1, 0}, {-0.5, 0}, 1, 1, 1}, {{0, 0}, {0.5, 0}, 1, 1, 1}, {1.0, 0.5, 0.01}};
  CHECK(paper(p) == Approx(1.0 / 1.01 + 0.5 / (1.01 * 1.01)).epsilon(1e-15));
  CHECK(paper(p) == Approx(15100.0 / 10201.0).epsilon(1e-15));
  CHECK(production(p) == Approx(1.4802470346044505).epsilon(1e-14));
}

TEST_CASE("Monaghan viscosity equals eqs. (6)-(8) for approaching and receding pairs", "[physics][viscosity]") {
  const physics::MonaghanViscosity paper_values{1.0, 0.5, 0.01};  // the paper's alpha, beta, epsilon
  const physics::MonaghanViscosity other{2.0, 1.0, 0.1}, alpha_only{1.0, 0.0, 0.01}, beta_only{0.0, 2.0, 0.01};
  // each pair: what, particle i {x, v, h, c, rho}, particle j, the parameters
  const std::vector<Pair<2>> pairs{
      {"head-on, equal", {{0, 0}, {1, 0}, 0.1, 1, 1}, {{0.1, 0}, {-1, 0}, 0.1, 1, 1}, paper_values},
      {"unequal h, c and rho",
       {{0, 0}, {0.3, -0.2}, 0.1, 4.7e3, 8.93e3},
       {{0.08, 0.05}, {-0.7, -0.4}, 0.14, 5.4e3, 2.7e3},
       paper_values},
      {"close (r << h): the epsilon h^2 term rules (7)",
       {{1, 2}, {2, 0}, 0.1, 1, 1},
       {{1.002, 1.999}, {-1, 0.5}, 0.08, 3, 2},
       paper_values},
      {"fast: the beta mu^2 term rules",
       {{0, 0}, {300, 0}, 0.1, 1, 1},
       {{0.05, 0}, {-300, 0}, 0.1, 1, 1},
       paper_values},
      {"alpha = 2, beta = 1, epsilon = 0.1", {{0, 0}, {0, 0}, 0.2, 1, 1.5}, {{0.1, 0.1}, {-1, -2}, 0.1, 2, 0.5}, other},
      {"alpha = 0: the beta term alone", {{0, 0}, {1, 0}, 0.1, 1, 1}, {{0.1, 0}, {0, 0}, 0.1, 1, 1}, beta_only},
      {"beta = 0: the alpha term alone", {{0, 0}, {1, 0}, 0.1, 1, 1}, {{0.1, 0}, {0, 0}, 0.1, 1, 1}, alpha_only},
      {"receding", {{0, 0}, {-1, 0}, 0.1, 1, 1}, {{0.1, 0}, {1, 0}, 0.1, 1, 1}, paper_values},
      {"receding at an angle, unequal h, c, rho",
       {{0, 0}, {0, -1}, 0.1, 1, 1},
       {{0.05, 0.05}, {0, 0}, 0.2, 2, 3},
       paper_values},
      {"sideways: v_ij . x_ij = 0", {{0, 0}, {0, 1}, 0.1, 1, 1}, {{0.1, 0}, {0, -1}, 0.1, 1, 1}, paper_values},
  };
  for (const auto& p : pairs) check(p);
  // the cases do what they say: the first seven approach, the last three do not
  for (std::size_t k = 0; k < 7; ++k) CHECK(paper(pairs[k]) > 0.0);
  for (std::size_t k = 7; k < pairs.size(); ++k) CHECK(production(pairs[k]) == 0.0);
  const auto mu = [](const Pair<2>& p) {  // (7)
    const Vec<2> x_ij = p.i.x - p.j.x;
    const double h = 0.5 * (p.i.h + p.j.h);
    return h * (p.i.v - p.j.v).dot(x_ij) / (x_ij.squaredNorm() + p.viscosity.epsilon * h * h);
  };
  const Pair<2>& close = pairs[2];
  const double h_close = 0.5 * (close.i.h + close.j.h);
  CHECK((close.i.x - close.j.x).squaredNorm() < 0.1 * close.viscosity.epsilon * h_close * h_close);
  const double mu_fast = mu(pairs[3]);
  CHECK(0.5 * mu_fast * mu_fast > 10.0 * std::abs(mu_fast));  // beta mu^2 >> alpha c mu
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
      for (Particle<Dim>* q : {&p.i, &p.j}) {
        for (int a = 0; a < Dim; ++a) q->x[a] = 0.1 * u(rng), q->v[a] = u(rng);
        q->h = 0.1 * positive(rng), q->c = positive(rng), q->rho = positive(rng);
      }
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
