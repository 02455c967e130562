// The paper's 400-particle Sod tube (cases/sod.toml) against the exact
// solution, with the bounds of validation/cases/sod/reference.toml.
#include <catch2/catch.hpp>

#include <omp.h>

#include <algorithm>
#include <cmath>

#include "src/deck.hpp"
#include "validation/reference.hpp"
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
  const auto ref = validation::Reference::load(SPH_CASE_REFERENCE);
  const auto deck = driver::load_deck(SPH_CASE_DIR "/sod.toml");
  omp_set_num_threads(1);  // 400 particles in 1D: one thread is faster, the same bits
  driver::RunOptions options;
  options.no_output = true;
  options.quiet = true;
  options.out = std::filesystem::temp_directory_path() / "sph_test_sod";
  const auto r = validation::run_sod(deck, options);
  REQUIRE(r.time == Approx(ref.value("time", "paper", "s")).epsilon(1e-12));
  REQUIRE(r.errors.particles == ref.value("particles", "paper", "particles"));

  // L1 errors: below the recorded values plus a margin, so a regression of
  // that size fails while the documented scheme passes (the reference file
  // has the literature's numbers for a better scheme beside them).
  const double margin = ref.value("l1_error.margin", "bound", "1");
  CHECK(r.errors.rho < margin * ref.value("l1_error.density", "measured", "1"));
  CHECK(r.errors.u < margin * ref.value("l1_error.velocity", "measured", "1"));
  CHECK(r.errors.p < margin * ref.value("l1_error.pressure", "measured", "1"));

  // Star-state plateaus: pressure and velocity between contact and shock,
  // post-shock density, from their medians.
  CHECK(median_in(r, r.p, 0.75, 0.85) ==
        Approx(r.exact.p_star()).epsilon(ref.value("star_state.pressure", "tolerance", "1")));
  CHECK(median_in(r, r.u, 0.55, 0.85) ==
        Approx(r.exact.u_star()).epsilon(ref.value("star_state.velocity", "tolerance", "1")));
  CHECK(median_in(r, r.rho, 0.75, 0.85) ==
        Approx(r.exact.rho_star_right()).epsilon(ref.value("star_state.density", "tolerance", "1")));

  // Shock position: the first particle from the right whose density exceeds
  // the mean of the pre- and post-shock densities, against the exact shock.
  const double mid = 0.5 * (r.exact.right().rho + r.exact.rho_star_right());
  double shock = 0.0;
  for (std::size_t i = 0; i < r.x.size(); ++i)
    if (r.x[i] <= 1.0 && r.rho[i] > mid) shock = std::max(shock, r.x[i]);
  const double h = deck.blocks[0].smoothing_length;
  CHECK(std::abs(shock - (r.exact.x0() + r.exact.waves().right_head * r.time)) <
        ref.value("shock_position", "tolerance", "h") * h);

  // Conservation: momentum to round-off, energy to the bound.
  CHECK(std::abs(r.momentum_end - r.momentum_start) < ref.value("conservation.momentum", "bound", "kg/(m s)"));
  CHECK(std::abs(r.energy_end - r.energy_start) < ref.value("conservation.energy", "bound", "1") * r.energy_start);
}
