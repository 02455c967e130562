// Reduced Rayleigh-Taylor runs (25 x 100 particles, spacing 0.04, h = 0.1):
// hydrostatic rest without the perturbation, and the seeded mode's linear
// growth against sqrt(A k g). Full resolution: rt_report.
#include <catch2/catch.hpp>

#include <cmath>

#include "src/deck.hpp"
#include "validation/cases/rayleigh_taylor/rt_case.hpp"

using namespace sph;

namespace {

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
  // Measured 2026-12-13: max |v| 0.013 m/s to 0.2 s (the seeded run's mode
  // reaches ~1 m/s by 0.2 s). With the cubic spline this run goes unstable (pairing
  // in the light layer, 0.1 m/s by 0.04 s at full resolution).
  CHECK(v_max < 0.05);
  // the contact has not moved
  CHECK(std::abs(h.samples.back().extent.spike - h.samples.front().extent.spike) < 0.5 * h.spacing);
  CHECK(std::abs(h.samples.back().extent.bubble - h.samples.front().extent.bubble) < 0.5 * h.spacing);
}

TEST_CASE("Rayleigh-Taylor, reduced: linear growth rate against sqrt(A k g)", "[validation][rt]") {
  const auto deck = driver::load_deck(SPH_CASE_DIR "/rayleigh_taylor.toml", reduced({"numerics.end_time=0.3"}));
  const auto h = validation::measure_rt(deck, 0.01, {}, {});
  CHECK(h.sigma_theory == Approx(std::sqrt(9.0 / 11.0 * 2.0 * M_PI * 100.0)));
  REQUIRE(h.fitted);
  INFO("sigma " << h.fit.sigma << " over t " << h.fit.t_start << " - " << h.fit.t_end << ", r2 " << h.fit.r2);
  // Measured 2026-12-13 at this resolution: 18.53 /s (-18.3 %) over 0.19-0.22 s;
  // full resolution (rt_report) 19.47 /s (-14.1 %). Bound: within 25 % here.
  CHECK(std::abs(h.fit.sigma / h.sigma_theory - 1.0) < 0.25);
  CHECK(h.fit.r2 > 0.99);
  // the heavy fluid falls and the light rises by the end
  CHECK(h.samples.back().extent.spike < -0.05);
  CHECK(h.samples.back().extent.bubble > 0.05);
}
