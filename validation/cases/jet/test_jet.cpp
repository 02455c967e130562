// The cumulative jet (cases/jet.toml) against the paper and the BMPT theory,
// with bounds from the measurements recorded here; the figures are in the report.
#include <catch2/catch.hpp>

#include <cmath>

#include "src/deck.hpp"
#include "validation/cases/jet/jet_case.hpp"

using namespace sph;

TEST_CASE("cumulative jet (cases/jet.toml, 1 520 particles) against the paper and BMPT theory", "[validation][jet]") {
  const auto deck = driver::load_deck(SPH_CASE_DIR "/jet.toml");
  const auto h = validation::measure_jet(deck, 0.1e-6, {});
  const auto f = validation::summarise(h);
  CHECK(h.theory.V_jet == Approx(5505.5).epsilon(1e-4));
  // Measured 2026-12-13: peak 6788 m/s at 0.9 us (paper 6580, +3.2 %); at
  // 14 us the jet tip 5943 m/s (+7.9 % vs theory 5505) and the median jet
  // particle 5317 m/s (-3.4 %). Bounds: peak within 8 % of the paper's SPH;
  // late-time median and tip within 10 % of the incompressible theory.
  CHECK(std::abs(f.peak / 6580.0 - 1.0) < 0.08);
  CHECK(std::abs(f.late_median / h.theory.V_jet - 1.0) < 0.10);
  CHECK(std::abs(f.late_max / h.theory.V_jet - 1.0) < 0.10);
  // A jet formed: jet particles present from the first microsecond on.
  CHECK(h.samples.at(9).v.count > 10);
}
