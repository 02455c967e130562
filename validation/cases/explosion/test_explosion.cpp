// A reduced version of the explosion in a gas disk against Sedov-Taylor, with
// the bounds and recorded values of validation/cases/explosion/reference.toml;
// the full-resolution figures are in the report.
#include <catch2/catch.hpp>

#include <cmath>

#include "src/deck.hpp"
#include "validation/cases/explosion/explosion_case.hpp"
#include "validation/reference.hpp"

using namespace sph;

TEST_CASE("explosion (rings 0.02 x 0.04, 3 929 particles) against Sedov-Taylor", "[validation][explosion]") {
  const auto ref = validation::Reference::load(SPH_CASE_REFERENCE);
  const auto deck = driver::load_deck(SPH_CASE_DIR "/explosion.toml",
                                      {"block.0.ring_spacing=0.02", "block.1.ring_spacing=0.02",
                                       "block.0.arc_spacing=0.04", "block.1.arc_spacing=0.04"});
  const auto& times = ref.series("reduced_run.times", "measured", "s");
  const auto h = validation::measure_blast(deck, times, {}, {});
  REQUIRE(h.samples.size() == times.size());
  // The recorded values (reference.toml) are well inside these bounds; there
  // too why the half-rise radius runs a few per cent ahead at this h.
  for (const auto& s : h.samples) {
    INFO("t = " << s.t);
    CHECK(std::abs(s.half_rise.mean / s.exact_radius - 1.0) < ref.value("reduced_run.shock_radius", "tolerance", "1"));
    CHECK(s.half_rise.spread < ref.value("reduced_run.roundness", "bound", "1"));
    CHECK(s.density_l1 < ref.value("reduced_run.density_l1", "bound", "1"));
    CHECK(s.half_rise.sectors == 32);
  }
  CHECK(std::abs(h.energy_end - h.energy_start) < ref.value("reduced_run.energy", "bound", "1") * h.energy_start);
}
