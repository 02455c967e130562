// The paper's four shock-tube runs (Fig. 1): variable-h rules behave as their
// sources say, conserve momentum, and the errors stay within bounds set from
// the measurements recorded in validation/cases/sod_runs/reference.toml.
#include <catch2/catch.hpp>

#include <omp.h>

#include <algorithm>
#include <cmath>
#include <map>

#include "src/deck.hpp"
#include "validation/reference.hpp"
#include "validation/sod.hpp"
#include "validation/cases/sod_runs/sod_runs.hpp"

using namespace sph;

namespace {

const validation::Reference& reference() {
  static const auto ref = validation::Reference::load(SPH_CASE_REFERENCE);
  return ref;
}

struct Measured {
  validation::SodRun run;
  driver::Deck deck;
};

/// One run, made the first time a test asks for it (each test case is its own
/// process under ctest, so a test pays only for the runs it looks at).
const Measured& run(const std::string& name) {
  static std::map<std::string, Measured> done;
  if (const auto it = done.find(name); it != done.end()) return it->second;
  for (const auto& v : validation::paper_sod_variants()) {
    if (v.name != name) continue;
    const auto deck = driver::load_deck(SPH_CASE_DIR "/" + v.deck, v.overrides);
    // 400 particles in 1D: one thread is faster (and gives the same bits on
    // any thread count); ctest runs two tests at once
    omp_set_num_threads(1);
    driver::RunOptions options;
    options.quiet = true;
    options.no_output = true;
    options.out = std::filesystem::temp_directory_path() / ("sph_test_sod_runs_" + v.name);
    return done.emplace(v.name, Measured{validation::run_sod(deck, options), deck}).first->second;
  }
  throw std::invalid_argument("no Sod run " + name);
}

/// Every run, by name.
std::map<std::string, const Measured*> runs() {
  std::map<std::string, const Measured*> all;
  for (const auto& v : validation::paper_sod_variants()) all[v.name] = &run(v.name);
  return all;
}

/// Initial h and rho of a particle, from the block it was laid in.
std::pair<double, double> initial_h_rho(const driver::Deck& deck, std::int64_t id) {
  const auto& left = deck.blocks[0];
  const auto& b = id < left.count[0] ? left : deck.blocks[1];
  return {b.smoothing_length, b.density};
}

}  // namespace

// The checks every run takes, in one test case (its own process under ctest):
// the five runs are made once for the three sections.
TEST_CASE("every run keeps h within bounds, conserves momentum and energy, and has a shock width",
          "[validation][sod][smoothing_length]") {
  SECTION("every rule keeps h within sane bounds on the shock tube") {
    const auto [lo, hi] = reference().range("smoothing_length.range", "bound", "h0");
    for (const auto& [name, p] : runs()) {
      const Measured& m = *p;
      INFO(name);
      for (std::size_t k = 0; k < m.run.x.size(); ++k) {
        if (m.run.x[k] < 0.0 || m.run.x[k] > 1.0) continue;
        const double h0 = initial_h_rho(m.deck, m.run.id[k]).first;
        REQUIRE(m.run.h[k] > lo * h0);
        REQUIRE(m.run.h[k] < hi * h0);
      }
    }
  }
  SECTION("momentum is conserved to round-off with variable h") {
    const double momentum = reference().value("conservation.momentum", "bound", "kg/(m s)");
    const double energy = reference().value("conservation.energy", "bound", "1");
    for (const auto& [name, p] : runs()) {
      const Measured& m = *p;
      INFO(name);
      CHECK(std::abs(m.run.momentum_end - m.run.momentum_start) < momentum);
      CHECK(std::abs(m.run.energy_end - m.run.energy_start) < energy * m.run.energy_start);
    }
  }
  SECTION("shock and contact widths are measured for every run") {
    const auto [lo, hi] = reference().range("shock_width", "bound", "particles");
    for (const auto& [name, p] : runs()) {
      const Measured& m = *p;
      INFO(name);
      CHECK(m.run.shock.found);
      CHECK(m.run.shock.particles >= lo);
      CHECK(m.run.shock.particles <= hi);
    }
  }
}

TEST_CASE("Benz h keeps h rho constant in 1D and Steinmetz-Muller tracks it to the count granularity",
          "[validation][sod][smoothing_length]") {
  auto spread = [](const Measured& m) {
    double worst = 0;
    for (std::size_t k = 0; k < m.run.x.size(); ++k) {
      if (m.run.x[k] < 0.0 || m.run.x[k] > 1.0) continue;
      const auto [h0, rho0] = initial_h_rho(m.deck, m.run.id[k]);
      worst = std::max(worst, std::abs(m.run.h[k] * m.run.rho[k] / (h0 * rho0) - 1.0));
    }
    return worst;
  };
  // Benz: d(h rho)/dt = 0 exactly in the semi-discrete equations; the leapfrog
  // keeps it to O(dt^2), worst through the shock.
  CHECK(spread(run("benz")) < reference().value("smoothing_length.benz_h_rho", "bound", "1"));

  // Steinmetz-Muller: the rule holds the neighbour count N_i (|x_ij| < 2 h_i)
  // near N_s, the initial median in 1D at h = 2 dx.
  const int target = static_cast<int>(reference().value("smoothing_length.steinmetz_muller_count", "theory", "neighbours"));
  const auto& bound = reference().series("smoothing_length.steinmetz_muller_count", "bound", "neighbours");
  const auto& sm = run("steinmetz_muller").run;
  std::vector<int> off;
  for (std::size_t i = 0; i < sm.x.size(); ++i) {
    if (sm.x[i] < 0.0 || sm.x[i] > 1.0) continue;
    int n = 0;
    for (std::size_t j = 0; j < sm.x.size(); ++j) n += j != i && std::abs(sm.x[i] - sm.x[j]) < 2.0 * sm.h[i];
    off.push_back(std::abs(n - target));
  }
  std::sort(off.begin(), off.end());
  const int median = off[off.size() / 2], worst = off.back();
  INFO("median |N - N_s| " << median << ", worst " << worst);
  CHECK(median <= bound.at(0));
  CHECK(worst <= bound.at(1));
}

TEST_CASE("the four runs' L1 errors stay within bounds", "[validation][sod]") {
  // Each run's L1 rho, u, P over [0, 1] at the end time below its recorded values
  // plus a margin; the constant-h run is cases/sod.toml as it is, whose bounds
  // test_sod checks (validation/cases/sod/reference.toml).
  const double margin = reference().value("l1_error.margin", "bound", "1");
  for (const char* name : {"benz", "steinmetz_muller", "equal_mass"}) {
    INFO(name);
    const auto& recorded = reference().series(std::string("l1_error.") + name, "measured", "1");
    const auto& e = run(name).run.errors;
    CHECK(e.rho < margin * recorded.at(0));
    CHECK(e.u < margin * recorded.at(1));
    CHECK(e.p < margin * recorded.at(2));
  }
  // The paper: constant h was worst with unequal masses; both variable-h rules
  // beat it in every norm here.
  for (const char* rule : {"benz", "steinmetz_muller"}) {
    INFO(rule);
    CHECK(run(rule).run.errors.rho < run("constant_h").run.errors.rho);
    CHECK(run(rule).run.errors.u < run("constant_h").run.errors.u);
  }
}

TEST_CASE("constant h with equal masses beats constant h with unequal masses in density", "[validation][sod]") {
  // The paper's finding, by a small margin with one h for both sides; with
  // h = 2 dx per block it reverses (reference.toml, the report).
  CHECK(run("equal_mass").run.errors.rho < run("constant_h").run.errors.rho);
}

