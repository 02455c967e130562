// The cumulative jet (cases/jet.toml): the steady BMPT theory it is measured
// against, and the run against the paper and the theory, with the numbers of
// validation/cases/jet/reference.toml; the figures are in the report.
#include <catch2/catch.hpp>

#include <cmath>

#include "src/deck.hpp"
#include "validation/cases/jet/jet_case.hpp"
#include "validation/reference.hpp"

using namespace sph;

namespace {

const validation::Reference& reference() {
  static const auto ref = validation::Reference::load(SPH_CASE_REFERENCE);
  return ref;
}

constexpr double kPi = 3.14159265358979323846;

}  // namespace

TEST_CASE("BMPT steady jet for the paper's U = 4 km/s, beta = 72 degrees", "[validation][jet]") {
  const auto& ref = reference();
  const validation::BmptJet b = validation::bmpt_theory(ref.value("plate.speed", "paper", "m/s"),
                                                        ref.value("plate.angle", "paper", "deg") * kPi / 180.0);
  CHECK(b.V_jet == Approx(ref.value("jet_velocity.theory", "theory", "m/s"))
                       .epsilon(ref.value("jet_velocity.theory", "tolerance", "1")));
  // the paper's rounded value agrees with the theory to the same tolerance
  CHECK(ref.value("jet_velocity.theory", "paper", "m/s") ==
        Approx(b.V_jet).epsilon(ref.value("jet_velocity.theory", "tolerance", "1")));
  const double eps = ref.value("bmpt.rounding", "tolerance", "1");
  CHECK(b.V_slug == Approx(ref.value("bmpt.slug_velocity", "theory", "m/s")).epsilon(eps));
  CHECK(b.V_c == Approx(ref.value("bmpt.collision_point_speed", "theory", "m/s")).epsilon(eps));
  CHECK(b.V1 == Approx(ref.value("bmpt.inflow_speed", "theory", "m/s")).epsilon(eps));
  CHECK(b.jet_mass_fraction == Approx(ref.value("bmpt.jet_mass_fraction", "theory", "1")).epsilon(eps));
  // identities of the steady theory
  CHECK(b.V_jet - b.V_c == Approx(b.V1));
  CHECK(b.V_c - b.V_slug == Approx(b.V1));
  // a right-angle collision: no inflow along the wall, an even split
  const validation::BmptJet r = validation::bmpt_theory(1.0, kPi / 2);
  CHECK(r.V_c == Approx(1.0));
  CHECK(r.V1 == Approx(0.0).margin(1e-15));
  CHECK(r.V_jet == Approx(1.0));
  CHECK(r.V_slug == Approx(1.0));
  CHECK(r.jet_mass_fraction == Approx(0.5));
  CHECK_THROWS_AS(validation::bmpt_theory(1.0, 0.0), std::invalid_argument);
  CHECK_THROWS_AS(validation::bmpt_theory(1.0, kPi), std::invalid_argument);
}

TEST_CASE("cumulative jet (cases/jet.toml, 1 520 particles) against the paper and BMPT theory", "[validation][jet]") {
  const auto& ref = reference();
  const auto deck = driver::load_deck(SPH_CASE_DIR "/jet.toml");
  const auto h = validation::measure_jet(deck, 0.1e-6, {});
  const auto f = validation::summarise(h);
  CHECK(h.theory.V_jet == Approx(ref.value("jet_velocity.theory", "theory", "m/s"))
                              .epsilon(ref.value("jet_velocity.theory", "tolerance", "1")));
  // peak within a tolerance of the paper's SPH; late-time median and tip
  // within a tolerance of the incompressible theory (recorded values beside
  // them in the reference file)
  CHECK(std::abs(f.peak / ref.value("jet_velocity.peak", "paper", "m/s") - 1.0) <
        ref.value("jet_velocity.peak", "tolerance", "1"));
  CHECK(std::abs(f.late_median / h.theory.V_jet - 1.0) < ref.value("jet_velocity.late_median", "tolerance", "1"));
  CHECK(std::abs(f.late_max / h.theory.V_jet - 1.0) < ref.value("jet_velocity.late_tip", "tolerance", "1"));
  // A jet formed: jet particles present from the first microsecond on.
  CHECK(h.samples.at(9).v.count > ref.value("jet_particles.formed", "bound", "particles"));
}
