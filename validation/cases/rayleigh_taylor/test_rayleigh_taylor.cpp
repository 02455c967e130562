// Reduced Rayleigh-Taylor runs (25 x 100 particles, spacing 0.04, h = 0.1):
// hydrostatic rest without the perturbation, and the seeded mode's linear
// growth against sqrt(A k g), with the numbers of
// validation/cases/rayleigh_taylor/reference.toml. Full resolution: rt_report.
#include <catch2/catch.hpp>

#include <cmath>

#include "src/deck.hpp"
#include "validation/cases/rayleigh_taylor/rt_case.hpp"
#include "validation/reference.hpp"

using namespace sph;

namespace {

const validation::Reference& reference() {
  static const auto ref = validation::Reference::load(SPH_CASE_REFERENCE);
  return ref;
}

std::vector<std::string> reduced(std::vector<std::string> extra) {
  std::vector<std::string> o{"block.0.count=[25,50]", "block.1.count=[25,50]",     "block.0.spacing=0.04",
                             "block.1.spacing=0.04",  "block.0.smoothing_length=0.1", "block.1.smoothing_length=0.1"};
  o.insert(o.end(), extra.begin(), extra.end());
  return o;
}

}  // namespace

TEST_CASE("Rayleigh-Taylor, reduced: the unperturbed layers stay in hydrostatic rest", "[validation][rt]") {
  const auto deck = driver::load_deck(SPH_CASE_DIR "/rayleigh_taylor.toml",
                                      reduced({"perturbation.u0=0", "perturbation.v0=0", "numerics.end_time=0.2"}));
  const auto h = validation::measure_rt(deck, 0.05, {}, {});
  REQUIRE(h.samples.size() == 5);
  double v_max = 0;
  for (const auto& s : h.samples) v_max = std::max(v_max, s.max_speed);
  INFO("max |v| " << v_max);
  // (with the cubic spline this run goes unstable: reference.toml)
  CHECK(v_max < reference().value("reduced_run.rest_speed", "bound", "m/s"));
  // the contact has not moved
  const double drift = reference().value("reduced_run.contact_drift", "bound", "spacing") * h.spacing;
  CHECK(std::abs(h.samples.back().extent.spike - h.samples.front().extent.spike) < drift);
  CHECK(std::abs(h.samples.back().extent.bubble - h.samples.front().extent.bubble) < drift);
}

TEST_CASE("Rayleigh-Taylor, reduced: linear growth rate against sqrt(A k g)", "[validation][rt]") {
  const auto deck = driver::load_deck(SPH_CASE_DIR "/rayleigh_taylor.toml", reduced({"numerics.end_time=0.3"}));
  const auto h = validation::measure_rt(deck, 0.01, {}, {});
  CHECK(h.sigma_theory == Approx(reference().value("growth_rate", "theory", "1/s")));
  REQUIRE(h.fitted);
  INFO("sigma " << h.fit.sigma << " over t " << h.fit.t_start << " - " << h.fit.t_end << ", r2 " << h.fit.r2);
  // (recorded at this resolution and at full resolution: reference.toml)
  CHECK(std::abs(h.fit.sigma / h.sigma_theory - 1.0) < reference().value("reduced_run.growth_rate", "tolerance", "1"));
  CHECK(h.fit.r2 > reference().value("reduced_run.growth_rate", "fit_quality", "1"));
  // the heavy fluid falls and the light rises by the end
  const double penetration = reference().value("reduced_run.penetration", "bound", "m");
  CHECK(h.samples.back().extent.spike < -penetration);
  CHECK(h.samples.back().extent.bubble > penetration);
}
