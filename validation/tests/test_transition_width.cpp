// The 10-90 % width measurement on synthetic profiles with known answers.
#include <catch2/catch.hpp>

#include <cmath>

#include "validation/transition_width.hpp"

using sph::validation::transition_width;

TEST_CASE("a linear ramp has the 10-90 % width of 0.8 of its length", "[validation][width]") {
  std::vector<double> x, f;
  for (int k = 0; k <= 100; ++k) {
    x.push_back(0.01 * k);
    f.push_back(x.back() < 0.4 ? 1.0 : x.back() > 0.6 ? 0.0 : 1.0 - (x.back() - 0.4) / 0.2);
  }
  // walking leftwards from the low side (0 at x = 1) to the high side (1 at x = 0)
  const auto w = transition_width(x, f, 1.0, 0.0, 0.0, 1.0);
  REQUIRE(w.found);
  CHECK(w.x10 == Approx(0.58));
  CHECK(w.x90 == Approx(0.42));
  CHECK(w.width == Approx(0.16));
  CHECK(w.particles == 17);  // x = 0.42 ... 0.58
  // the same ramp walked rightwards from the high side
  const auto back = transition_width(x, f, 0.0, 1.0, 1.0, 0.0);
  CHECK(back.width == Approx(0.16));
}

TEST_CASE("a sharp step between two particles has no particle inside", "[validation][width]") {
  const std::vector<double> x{0, 1, 2, 3, 4, 5}, f{2, 2, 2, 1, 1, 1};
  const auto w = transition_width(x, f, 5, 0, 1, 2);
  REQUIRE(w.found);
  CHECK(w.x10 == Approx(2.9));
  CHECK(w.x90 == Approx(2.1));
  CHECK(w.particles == 0);
}

TEST_CASE("an overshoot past the far state does not break the measurement", "[validation][width]") {
  const std::vector<double> x{0, 1, 2, 3, 4, 5, 6}, f{1, 1, 1.3, 0.5, 0, 0, 0};
  const auto w = transition_width(x, f, 6, 0, 0, 1);
  REQUIRE(w.found);
  CHECK(w.x10 == Approx(3.0 + 0.8));  // between f(3) = 0.5 and f(4) = 0
  CHECK(w.x90 == Approx(2.0 + 0.5));  // between f(2) = 1.3 and f(3) = 0.5
}

TEST_CASE("a profile that never reaches the far state is not found", "[validation][width]") {
  const std::vector<double> x{0, 1, 2, 3}, f{0.5, 0.5, 0, 0};
  CHECK_FALSE(transition_width(x, f, 3, 0, 0, 1).found);
}
