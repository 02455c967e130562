// The output schedule of a run (src/output_schedule.hpp): steps meet the
// output times without being stretched past their Courant limit however long
// the run, an interval far below the step costs nothing per step, and the
// snapshots of a long-named deck keep their names.
#include <catch2/catch.hpp>

#include <cmath>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "src/deck.hpp"
#include "src/output_schedule.hpp"
#include "src/run.hpp"
#include "src/tests/scratch.hpp"

using namespace sph;
namespace fs = std::filesystem;

TEST_CASE("a long run's steps meet every output time and are never stretched past the Courant step",
          "[run][schedule]") {
  // end_time 1e12 s, snapshots every 1 s, Courant step 0.3 s: a tolerance of
  // 1e-12 end_time (= 1 s) would stretch most steps to the next output time.
  const double courant_dt = 0.3;
  driver::OutputSchedule schedule(1e12, 1.0, {2.5, 7.25});
  double time = 0.0, largest = 0.0;
  long outputs = 0;
  for (int k = 0; k < 10000; ++k) {
    const double dt = schedule.step(time, courant_dt);
    REQUIRE(dt > 0.0);
    largest = std::max(largest, dt / courant_dt);
    time += dt;
    if (schedule.due(time, dt)) {
      ++outputs;
      const double nearest = std::round(time * 4.0) / 4.0;  // outputs are at whole seconds and at 2.5, 7.25
      CHECK(std::abs(time - nearest) < 1e-9);
      schedule.passed(time, dt);
    }
  }
  CHECK(largest <= 1.0 + 1e-9);
  // every whole second up to the last one reached, plus the two extra times
  CHECK(outputs == static_cast<long>(std::floor(time + 1e-9)) + 2);
  CHECK(!schedule.finished(time));
}

TEST_CASE("an output interval far below the step jumps to the next output at once", "[run][schedule]") {
  driver::OutputSchedule schedule(1.0, 1e-12, {});
  schedule.passed(0.5, 1e-3);  // a counter stepping by one (in an int) would need 5e11 steps, past INT_MAX
  CHECK(schedule.next() > 0.5);
  CHECK(schedule.next() - 0.5 <= 1.0001e-12);
  schedule.passed(0.75, 1e-3);
  CHECK(schedule.next() > 0.75);
  // past 2^53 intervals the counts are not whole numbers: the interval's outputs end at end_time
  for (double interval : {1e-300, 3e-300, 7e-301, 1e-200, 1e-17}) {
    INFO("interval " << interval);
    for (double at : {0.5, 0.7, 1.5 - 1e-9}) {
      driver::OutputSchedule tiny(2.0, interval, {});
      tiny.passed(at, 1e-3);  // finishes (k - 1 == k past 2^53 must not loop)
      CHECK(tiny.next() == 2.0);
    }
  }
}

TEST_CASE("a deck whose interval would write more snapshots than output.max_snapshots is refused", "[deck][schedule]") {
  const fs::path deck = SPH_SOURCE_DIR "/cases/sod.toml";
  try {
    driver::load_deck(deck, {"output.interval=1e-30"});
    FAIL("accepted");
  } catch (const driver::DeckError& e) {
    const std::string what = e.what();
    CHECK_THAT(what, Catch::Contains("--set output.interval"));
    CHECK_THAT(what, Catch::Contains("max_snapshots"));
  }
  CHECK_NOTHROW(driver::load_deck(deck, {"output.interval=1e-6", "output.max_snapshots=300000"}));
}

TEST_CASE("the snapshots of a deck with a long file name keep distinct full names", "[run][output]") {
  const std::string stem(90, 'd');
  const fs::path dir = test::scratch("long_name");
  std::ifstream in(SPH_SOURCE_DIR "/cases/sod.toml");
  std::stringstream text;
  text << in.rdbuf();
  const fs::path file = dir / (stem + ".toml");
  std::ofstream(file) << text.str();
  const auto deck = driver::load_deck(file, {"output.interval=1e-5"});  // below the step: every step ends at an output
  driver::RunOptions options;
  options.quiet = true;
  options.max_steps = 4;
  options.out = dir / "out";
  driver::run_deck(deck, options);
  std::size_t vtu = 0;
  for (const auto& entry : fs::directory_iterator(*options.out))
    if (entry.path().extension() == ".vtu") {
      ++vtu;
      CHECK(entry.path().filename().string().rfind(stem + "_", 0) == 0);
    }
  CHECK(vtu == 5);  // the initial state and one per (clipped) step
  CHECK(fs::exists(*options.out / (stem + "_000004.vtu")));
}

TEST_CASE("decks that cannot mean what they say are refused before any step", "[deck][guards]") {
  const fs::path sod = SPH_SOURCE_DIR "/cases/sod.toml";
  const fs::path impact = SPH_SOURCE_DIR "/cases/cu_al_impact.toml";
  auto refusal = [](const fs::path& deck, const std::vector<std::string>& overrides) {
    try {
      driver::load_deck(deck, overrides);
    } catch (const driver::DeckError& e) {
      return std::string(e.what());
    }
    return std::string("accepted");
  };
  // a negative initial internal energy (it ran to absurd densities)
  CHECK_THAT(refusal(sod, {"block.0.specific_internal_energy=-1"}),
             Catch::Contains("--set block.0.specific_internal_energy: must be >= 0"));
  // counts whose product overflows a long (it gave a silently empty block) or exceeds the memory
  CHECK_THAT(refusal(impact, {"block.0.count=[3000000000, 3000000000]"}),
             Catch::Contains("block.0.count: must be a lattice this machine's memory can hold (got 9e+18 particles"));
  CHECK_THAT(refusal(impact, {"block.1.count=[100000, 100000]"}), Catch::Contains("GB"));
  CHECK(refusal(impact, {"block.1.count=[600, 30]"}) == "accepted");
  // a folder given as the deck
  CHECK_THAT(refusal(SPH_SOURCE_DIR "/cases", {}), Catch::Contains("not a regular file"));
}
