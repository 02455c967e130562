// The impact cases (issue 5): the geometry read from the shipped decks, and
// coarse, short runs of both impacts that check conservation and that every
// cloud measurement runs and is sane. The full-resolution figures are in the
// reports (impact_report) and the closing note.
#include <catch2/catch.hpp>

#include <cmath>

#include "src/deck.hpp"
#include "validation/cases/impact/impact_case.hpp"

using namespace sph;

TEST_CASE("impact geometry from the zinc deck: rod, plate faces, lateral extent and plate ids", "[validation][impact]") {
  const auto deck = driver::load_deck(SPH_CASE_DIR "/zn_rod_plate.toml");
  const auto g = validation::impact_geometry(deck);
  CHECK(g.projectile_block == 0);
  CHECK(g.plate_block == 1);
  CHECK(g.speed == Approx(4970.0));
  CHECK(g.axis_direction[0] == Approx(0.0).margin(1e-15));
  CHECK(g.axis_direction[1] == Approx(-1.0));
  CHECK(g.front_face == Approx(0.0).margin(1e-15));  // axial s = -y: the plate spans y in [-0.965, 0] mm
  CHECK(g.rear_face == Approx(0.965e-3));
  CHECK(g.plate_thickness == Approx(0.965e-3));
  CHECK(g.lateral_min == Approx(-20e-3));
  CHECK(g.lateral_max == Approx(20e-3));
  CHECK(g.axis_lateral == Approx(0.0).margin(1e-15));
  CHECK(g.plate_id_begin == 40 * 146);
  CHECK(g.plate_id_end == 40 * 146 + 414 * 10);
  CHECK(g.plate_spacing == Approx(40e-3 / 414));

  const auto fine = validation::impact_geometry(driver::load_deck(SPH_CASE_DIR "/zn_rod_plate_fine.toml"));
  CHECK(fine.plate_id_end == 56 * 204 + 580 * 14);  // 19 544 (the paper's text says 19 554)
}

namespace {

void check_coarse_impact(const driver::Deck& deck, double t_end, double projectile_width) {
  const auto h = validation::measure_impact(deck, {0.5 * t_end, t_end}, {});
  const auto& g = h.geometry;
  REQUIRE(h.samples.size() == 2);
  INFO("cycles " << h.cycles);
  CHECK(h.cycles > 100);
  CHECK(std::abs(h.energy_end / h.energy_start - 1.0) < 2e-3);
  CHECK(std::abs(h.momentum_end / h.momentum_start - 1.0) < 1e-12);
  for (const auto& s : h.samples) {
    INFO("t = " << s.t);
    // debris behind the plate, its front not faster than a few times the impact
    REQUIRE(s.cloud.count > 0);
    CHECK(s.cloud.length_extreme > 0.0);
    CHECK(s.length_vertex > 0.0);
    // the extreme front leads speed x t (SPH breakout overshoot, closing note);
    // measured 2026-12-13 in these coarse runs, length / (speed t): zinc 1.09
    // (1.5 us), 1.18 (3 us); Cu/Al 1.14 (1 us), 1.39 (2 us)
    CHECK(s.cloud.length_extreme > 0.8 * g.speed * s.t - g.plate_thickness);
    CHECK(s.cloud.length_extreme < 1.6 * g.speed * s.t);
    CHECK(s.velocity_vertex.velocity > 0.5 * g.speed);
    CHECK(s.velocity_vertex.velocity < 2.5 * g.speed);
    CHECK(s.cloud.lateral.width > 0.0);
    CHECK(s.hole.width < g.lateral_max - g.lateral_min);
    CHECK_FALSE(s.hole.open_low);
    CHECK_FALSE(s.hole.open_high);
  }
  // the cloud grows; by the end a hole is punched (at mid-time the Cu/Al plate
  // is still bulging within one thickness of its faces)
  CHECK(h.samples[1].length_vertex > h.samples[0].length_vertex);
  // measured: zinc 10.0 mm for a 3.98 mm rod, Cu/Al 16.1 mm for an 11.04 mm disk
  CHECK(h.samples[1].hole.width > projectile_width);
  CHECK(h.samples[1].hole.width < 3.0 * projectile_width);
  CHECK(h.samples[1].failed > 0);  // the spall cut-off acted
}

}  // namespace

TEST_CASE("coarse zinc rod on zinc plate (2 495 particles, 3 us): conservation and the cloud measurements",
          "[validation][impact]") {
  const auto deck = driver::load_deck(SPH_CASE_DIR "/zn_rod_plate.toml",
                                      {"block.0.count=[20,73]", "block.1.count=[207,5]", "numerics.end_time=3us"});
  check_coarse_impact(deck, 3e-6, 3.98e-3);
}

TEST_CASE("coarse copper disk on aluminium plate (4 068 particles, 2 us): conservation and the cloud measurements",
          "[validation][impact]") {
  const auto deck = driver::load_deck(
      SPH_CASE_DIR "/cu_al_impact.toml",
      {"block.0.count=[48,15]", "block.0.spacing=0.23mm", "block.0.smoothing_length=0.46mm", "block.1.count=[279,12]",
       "block.1.spacing=0.23mm", "block.1.smoothing_length=0.46mm", "numerics.end_time=2us"});
  check_coarse_impact(deck, 2e-6, 48 * 0.23e-3);
}
