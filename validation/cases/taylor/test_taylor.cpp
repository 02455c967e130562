// A reduced Taylor bar (3D quarter, spacing 0.635 mm: 6 particles across the
// radius) with the bounds and recorded values of
// validation/cases/taylor/reference.toml; the full-resolution figures are in
// the report.
#include <catch2/catch.hpp>

#include <cmath>

#include "src/deck.hpp"
#include "validation/cases/taylor/taylor_case.hpp"
#include "validation/reference.hpp"

using namespace sph;

namespace {

/// The reduced shot `deck` to 5 us against the recorded shape of reference.toml's table
/// `recorded` (reduced_run: the 3D quarter; reduced_rz: RZ) and the experiment's bound.
void check_reduced_taylor(const driver::Deck& deck, const std::string& recorded, std::size_t particles = 0) {
  const auto ref = validation::Reference::load(SPH_CASE_REFERENCE);
  const auto g = validation::taylor_geometry(deck);
  CHECK(g.L0 == Approx(25.4e-3));
  CHECK(g.D0 == Approx(7.62e-3));
  CHECK(g.speed == Approx(190.0));
  const auto r = validation::run_taylor(deck, 5e-6);
  const auto f = validation::final_shape(r, ref.value("report", "final_fraction", "1"));
  INFO("L_f " << f.length * 1e3 << " mm, D_f " << f.foot_diameter * 1e3 << " mm, energy change " << r.energy_change
              << ", " << r.particles << " particles");
  if (particles) CHECK(r.particles == particles);
  CHECK(r.samples.front().length == Approx(g.L0));
  CHECK(r.samples.front().foot_diameter == Approx(g.D0));
  const double tol = ref.value(recorded + ".final_length", "tolerance", "1");
  CHECK(std::abs(f.length * 1e3 / ref.value(recorded + ".final_length", "measured", "mm") - 1) < tol);
  CHECK(std::abs(f.foot_diameter * 1e3 / ref.value(recorded + ".foot_diameter", "measured", "mm") - 1) < tol);
  const double bound = ref.value(recorded + ".final_length", "experiment_bound", "1");
  CHECK(std::abs(f.length * 1e3 / ref.value("final_length", "experiment", "mm") - 1) < bound);
  CHECK(std::abs(f.foot_diameter * 1e3 / ref.value("foot_diameter", "experiment", "mm") - 1) < bound);
  CHECK(r.samples.back().kinetic_energy <
        ref.value("reduced_run.kinetic_energy", "bound", "1") * r.samples.front().kinetic_energy);
  CHECK(std::abs(r.energy_change) < ref.value("reduced_run.energy", "bound", "1"));
  CHECK(f.max_plastic_strain > 0.5);  // the foot flows plastically
}

}  // namespace

TEST_CASE("Taylor bar (reduced): the rod shortens and mushrooms to the recorded shape, and comes to rest",
          "[validation][taylor][strength]") {
  check_reduced_taylor(driver::load_deck(SPH_CASE_DIR "/taylor_bar_3d.toml",
                                         {"block.0.spacing=0.635 mm", "block.0.smoothing_length=0.8255 mm"}),
                       "reduced_run");
}

// The same shot in RZ (cases/taylor_bar_rz.toml at spacing 0.3175 mm: 12 rings across the radius, 80
// along the rod, 960 particles; strength with the hoop terms (A9)-(A12) of physics/axisymmetric.hpp).
TEST_CASE("Taylor bar in RZ (reduced): the rod shortens and mushrooms to the recorded shape, and comes to rest",
          "[validation][taylor][strength][axisymmetric]") {
  check_reduced_taylor(driver::load_deck(SPH_CASE_DIR "/taylor_bar_rz.toml",
                                         {"block.0.count=[12, 80]", "block.0.smoothing_length=0.41275 mm"}),
                       "reduced_rz", 960);
}
