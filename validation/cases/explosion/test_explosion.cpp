// A reduced version of the explosion in a gas disk with bounds from the
// measurements recorded here; the full-resolution figures are in the report.
#include <catch2/catch.hpp>

#include <cmath>

#include "src/deck.hpp"
#include "validation/cases/explosion/explosion_case.hpp"

using namespace sph;

TEST_CASE("explosion (rings 0.02 x 0.04, 3 929 particles) against Sedov-Taylor", "[validation][explosion]") {
  const auto deck = driver::load_deck(SPH_CASE_DIR "/explosion.toml",
                                      {"block.0.ring_spacing=0.02", "block.1.ring_spacing=0.02",
                                       "block.0.arc_spacing=0.04", "block.1.arc_spacing=0.04"});
  const auto h = validation::measure_blast(deck, {0.4e-3, 0.6e-3, 1.4e-3}, {}, {});
  REQUIRE(h.samples.size() == 3);
  // Measured 2026-12-13 with the deck's summation density and density-following
  // h (half-rise radius vs Sedov; roundness (max-min)/mean; density L1 / exact
  // peak): t = 0.4e-3: +2.9 %, 0.020, 0.058; 0.6e-3: +3.4 %, 0.012, 0.063;
  // 1.4e-3: +3.2 %, 0.019, 0.061. At this h (0.057) the half-rise radius of the
  // exact profile smoothed by the kernel is itself +3.6 % / +1.9 % ahead at
  // 0.6e-3 / 1.4e-3. With the continuity density the radius lagged, -5.8 % at
  // 1.4e-3: the expanding hot core kept too much of the energy.
  for (const auto& s : h.samples) {
    INFO("t = " << s.t);
    CHECK(std::abs(s.half_rise.mean / s.exact_radius - 1.0) < 0.05);
    CHECK(s.half_rise.spread < 0.06);
    CHECK(s.density_l1 < 0.15);
    CHECK(s.half_rise.sectors == 32);
  }
  CHECK(std::abs(h.energy_end - h.energy_start) < 1e-3 * h.energy_start);
}
