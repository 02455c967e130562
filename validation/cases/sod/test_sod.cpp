// The paper's 400-particle Sod tube (cases/sod.toml) against the exact solution.
#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>

#include "src/deck.hpp"
#include "validation/sod.hpp"

using namespace sph;

namespace {

double median_in(const validation::SodRun& r, const std::vector<double>& f, double a, double b) {
  std::vector<double> v;
  for (std::size_t i = 0; i < r.x.size(); ++i)
    if (r.x[i] >= a && r.x[i] <= b) v.push_back(f[i]);
  REQUIRE(v.size() > 5);
  std::nth_element(v.begin(), v.begin() + v.size() / 2, v.end());
  return v[v.size() / 2];
}

}  // namespace

TEST_CASE("Sod shock tube (cases/sod.toml) matches the exact Riemann solution", "[validation][sod]") {
  const auto deck = driver::load_deck(SPH_CASE_DIR "/sod.toml");
  driver::RunOptions options;
  options.no_output = true;
  options.quiet = true;
  options.out = std::filesystem::temp_directory_path() / "sph_test_sod";
  const auto r = validation::run_sod(deck, options);
  REQUIRE(r.time == Approx(0.23).epsilon(1e-12));
  REQUIRE(r.errors.particles == 400);

  // Bounds. Measured (2026-12-13, this deck: constant h = 2 dx, 8:1 masses,
  // alpha = 1, beta = 0.5): L1 rho 9.83e-3, u 1.91e-2, P 1.19e-2. Literature:
  // a grad-h, variable-h SPH run of 400 particles reaches rho 3.5e-3, u 5.2e-3,
  // P 4.1e-3 (validation-notes §1.3, which suggests rho <~ 5e-3 for such a
  // scheme); the paper itself calls constant h with unequal masses its worst
  // run. The bounds are the measured values plus 30 %, so a regression of
  // that size fails while the documented scheme passes.
  CHECK(r.errors.rho < 1.3e-2);
  CHECK(r.errors.u < 2.5e-2);
  CHECK(r.errors.p < 1.55e-2);

  // Star-state plateaus within 1 % (pressure, velocity between contact and
  // shock) and 2 % (post-shock density), from their medians.
  CHECK(median_in(r, r.p, 0.75, 0.85) == Approx(r.exact.p_star()).epsilon(0.01));
  CHECK(median_in(r, r.u, 0.55, 0.85) == Approx(r.exact.u_star()).epsilon(0.01));
  CHECK(median_in(r, r.rho, 0.75, 0.85) == Approx(r.exact.rho_star_right()).epsilon(0.02));

  // Shock position: the first particle from the right whose density exceeds
  // the mean of the pre- and post-shock densities is within 2h of the exact
  // shock (0.903 at t = 0.23).
  const double mid = 0.5 * (0.125 + r.exact.rho_star_right());
  double shock = 0.0;
  for (std::size_t i = 0; i < r.x.size(); ++i)
    if (r.x[i] <= 1.0 && r.rho[i] > mid) shock = std::max(shock, r.x[i]);
  const double h = deck.blocks[0].smoothing_length;
  CHECK(std::abs(shock - (0.5 + r.exact.waves().right_head * r.time)) < 2 * h);

  // Conservation: momentum to round-off, energy to 1e-5 (measured 1.6e-6).
  CHECK(std::abs(r.momentum_end - r.momentum_start) < 1e-14);
  CHECK(std::abs(r.energy_end - r.energy_start) < 1e-5 * r.energy_start);
}
