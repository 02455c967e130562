// The expanding tube, reduced (validation/cases/tube/tube_case.hpp): the deck
// at 5 particles across the wall; bounds in validation/cases/tube/reference.toml.
#include <catch2/catch.hpp>

#include <omp.h>

#include "src/deck.hpp"
#include "validation/cases/tube/tube_case.hpp"
#include "validation/reference.hpp"

using namespace sph;

TEST_CASE(
    "expanding tube at 5 across: the wall strains as its kinematics says, then fractures by damage before "
    "the uniform-tube bound",
    "[validation][tube]") {
  const auto ref = validation::Reference::load(SPH_CASE_REFERENCE);
  omp_set_num_threads(2);
  const auto deck = validation::tube_resolution(driver::load_deck(SPH_CASE_DIR "/expanding_tube.toml"),
                                                static_cast<int>(ref.value("reduced.across", "value", "1")));
  const auto m = validation::measure_tube(deck, ref.value("reduced.end_time", "value", "s"));
  INFO("fracture at bore " << m.fracture_radius << " m, t " << m.fracture_time << " s, eps_p " << m.fracture_strain
                           << "; bound " << m.uniform_fracture_radius << " m; triaxiality " << m.triaxiality_before
                           << "; mid " << m.mid_strain_before << "; failed at the end " << m.failed_end << "; pieces "
                           << m.pieces);
  CHECK(std::abs(m.mid_strain_before - 1.0) < ref.value("reduced.mid_strain", "bound", "1"));
  REQUIRE(m.fracture_radius > 0.0);  // fractured
  CHECK(m.fracture_radius > ref.value("reduced.fracture_radius_low", "bound", "m"));
  CHECK(m.fracture_radius < m.uniform_fracture_radius);  // the bound of a uniform wall is an upper one
  CHECK(m.fracture_strain > 0.3);                        // failed by accumulated plastic strain, not at once
  CHECK(m.failed_end >= 0.01);
}
