// Initial conditions as fields (src/initial_fields.hpp): block keys as muParser
// expressions of the position with the deck's [constants], their errors, blocks
// read from a CSV table and from a .vtu snapshot of a run, and the resolved
// record of such decks repeating the run bitwise.
#include <catch2/catch.hpp>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "output/vtu_writer.hpp"
#include "src/deck.hpp"
#include "src/run.hpp"
#include "src/setup.hpp"
#include "src/simulation.hpp"
#include "src/snapshot.hpp"
#include "src/tests/scratch.hpp"

using namespace sph;
namespace fs = std::filesystem;
using driver::DeckError;

namespace {

/// A 2D ideal-gas deck: a 10 x 10 lattice of spacing 0.1 about the origin (no
/// particle at r = 0), `block` lines added to its [[block]], `extra` after it.
std::string gas_deck(const std::string& block, const std::string& extra = "",
                     const std::string& constants = "v0 = 2.0\nrho0 = 1.5\n") {
  return "[case]\ndimension = 2\n[numerics]\nend_time = 0.01\n[output]\ninterval = 0.005\n[constants]\n" + constants +
         "[[material]]\nname = \"gas\"\neos = \"ideal_gas\"\n"
         "[[block]]\nmaterial = \"gas\"\nlower = [-0.5, -0.5]\ncount = [10, 10]\nspacing = 0.1\n" +
         block +
         (block.rfind("density =", 0) == 0 || block.find("\ndensity =") != std::string::npos ? "" : "density = 1.0\n") +
         extra;
}

driver::Deck load(const std::string& folder, const std::string& text) {
  return driver::load_deck(test::write_deck(folder, "deck.toml", text));
}

std::string message_of(const std::string& folder, const std::string& text, bool lay = false) {
  try {
    const driver::Deck d = load(folder, text);
    if (lay) driver::particles_from_deck<2>(d);
  } catch (const DeckError& e) {
    return e.what();
  }
  return "(no error)";
}

std::string bytes_of(const fs::path& file) {
  std::ifstream in(file, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

}  // namespace

TEST_CASE("initial fields: velocity = [\"-x/r\", \"-y/r\"] gives unit inward velocities", "[fields]") {
  const auto d = load("fields_inward", gas_deck("velocity = [\"-x/r\", \"-y/r\"]\n"));
  REQUIRE(d.blocks[0].velocity_expression == std::vector<std::string>{"-x/r", "-y/r"});
  const auto p = driver::particles_from_deck<2>(d);
  REQUIRE(p.size() == 100);
  for (std::size_t i = 0; i < p.size(); ++i) {
    const double x = p.x[i][0], y = p.x[i][1], r = std::sqrt(x * x + y * y);
    CHECK(p.v[i][0] == -x / r);  // as muParser evaluates it: bitwise
    CHECK(p.v[i][1] == -y / r);
    CHECK(p.v[i].norm() == Approx(1.0).epsilon(1e-15));
  }
}

TEST_CASE("initial fields: density, energy and h expressions with constants, and mass = density(x) x cell volume",
          "[fields]") {
  const auto d = load("fields_scalars", gas_deck("density = \"rho0*(1 + x*x)\"\n"
                                                 "specific_internal_energy = \"v0*r\"\n"
                                                 "smoothing_length = \"0.2 + 0.01*y\"\n"
                                                 "velocity = [\"v0*y\", \"5 km/s\"]\n"));
  REQUIRE(d.constants.size() == 2);
  const auto p = driver::particles_from_deck<2>(d);
  const double cell = 1.0 * 0.1 * 0.1;  // as the lattice multiplies it
  for (std::size_t i = 0; i < p.size(); ++i) {
    const double x = p.x[i][0], y = p.x[i][1], r = std::sqrt(x * x + y * y);
    CHECK(p.rho[i] == Approx(1.5 * (1 + x * x)).epsilon(1e-15));
    CHECK(p.m[i] == p.rho[i] * cell);
    CHECK(p.e[i] == Approx(2.0 * r).epsilon(1e-15));
    CHECK(p.h[i] == Approx(0.2 + 0.01 * y).epsilon(1e-15));
    CHECK(p.v[i][0] == Approx(2.0 * y).epsilon(1e-15));
    CHECK(p.v[i][1] == 5000.0);  // a string that is a number with a unit stays a number
  }
  // rings: mass = density(x) x the particle's share of the ring's area, as for a uniform density
  const std::string rings =
      "[case]\ndimension = 2\n[numerics]\nend_time = 0.01\n[constants]\nrho0 = 2.0\n"
      "[[material]]\nname = \"gas\"\neos = \"ideal_gas\"\n"
      "[[block]]\nmaterial = \"gas\"\nshape = \"rings\"\ncentre = [0.0, 0.0]\nouter_radius = 0.5\n"
      "ring_spacing = 0.1\narc_spacing = 0.1\ndensity = \"rho0 + r\"\n";
  const auto q = driver::particles_from_deck<2>(load("fields_rings", rings));
  const auto uniform = driver::particles_from_deck<2>(
      load("fields_rings_uniform", rings.substr(0, rings.find("density")) + "density = 1.0\n"));
  REQUIRE(q.size() == uniform.size());
  for (std::size_t i = 0; i < q.size(); ++i) {
    const double r = q.x[i].norm();
    CHECK(q.rho[i] == Approx(2.0 + r).epsilon(1e-15));
    CHECK(q.m[i] == Approx(q.rho[i] * uniform.m[i]).epsilon(1e-14));
  }
}

TEST_CASE("initial fields: a bad expression names file, line, key path and character", "[fields]") {
  SECTION("an expression cut short") {
    const std::string m = message_of("fields_bad_eof", gas_deck("velocity = [\"-x/\", 0.0]\n"));
    CHECK_THAT(m, Catch::Contains("deck.toml:18: block.0.velocity[0]: "));
    CHECK_THAT(m, Catch::Contains("Unexpected end of expression at character 4"));
    CHECK_THAT(m, Catch::Contains("\n    -x/\n       ^"));
  }
  SECTION("an unknown variable") {
    const std::string m = message_of("fields_bad_name", gas_deck("density = \"rho0*q\"\n"));
    CHECK_THAT(m, Catch::Contains("deck.toml:18: block.0.density: "));
    CHECK_THAT(m, Catch::Contains("\"q\" found at character 6"));
    CHECK_THAT(m, Catch::Contains("\n    rho0*q\n         ^"));
    CHECK_THAT(m, Catch::Contains("nor a density with a unit"));
  }
  SECTION("a list of values, a wrong unit") {
    CHECK_THAT(message_of("fields_bad_list", gas_deck("smoothing_length = \"x, y\"\n")),
               Catch::Contains("block.0.smoothing_length: ") && Catch::Contains("gives 2 values"));
    CHECK_THAT(message_of("fields_bad_unit", gas_deck("velocity = [\"5 km\", 0.0]\n")),
               Catch::Contains("block.0.velocity[0]") && Catch::Contains("unit 'km' is not a velocity unit"));
  }
  SECTION("constants that clash, or are not numbers") {
    CHECK_THAT(message_of("fields_clash_r", gas_deck("", "", "r = 1.0\n")),
               Catch::Contains("deck.toml:8: constants.r: a variable of the position"));
    CHECK_THAT(message_of("fields_clash_sin", gas_deck("", "", "sin = 1.0\n")),
               Catch::Contains("constants.sin: a muParser built-in"));
    CHECK_THAT(message_of("fields_clash_pi", gas_deck("", "", "_pi = 1.0\n")), Catch::Contains("constants._pi"));
    CHECK_THAT(message_of("fields_constant_text", gas_deck("", "", "v0 = \"fast\"\n")),
               Catch::Contains("constants.v0"));
  }
  SECTION("a hydrostatic block's density must be a number") {
    std::string deck = gas_deck("density = \"1 + y\"\nhydrostatic = true\n", "[body_force]\ngravity = [0.0, -1.0]\n");
    deck.replace(deck.find("eos = \"ideal_gas\""), 17, "eos = \"isothermal\"\nsound_speed = 1.0");
    const std::string m = message_of("fields_hydrostatic", deck);
    CHECK_THAT(m, Catch::Contains("block.0.density: must be a number with hydrostatic = true"));
  }
  SECTION("at set-up, a value outside the key's range or not finite names block, key and particle") {
    const std::string negative = message_of("fields_negative", gas_deck("density = \"x\"\n"), true);
    CHECK_THAT(negative, Catch::Contains("deck.toml:18: block.0.density: \"x\" is -0.45 at the particle at "
                                         "(-0.45, -0.45) m; it must be > 0"));
    const std::string infinite = message_of("fields_infinite", gas_deck("velocity = [0.0, \"1/(r - r)\"]\n"), true);
    CHECK_THAT(infinite,
               Catch::Contains("deck.toml:18: block.0.velocity[1]: \"1/(r - r)\" is inf at the particle at") &&
                   Catch::Contains("a finite number"));
  }
}

TEST_CASE("initial fields: a block from a CSV table", "[fields]") {
  const fs::path dir = test::scratch("fields_csv");
  std::ofstream(dir / "particles.csv") << "# three particles\n"
                                          "x, y, vx, vy, rho, e, h, m\n"
                                          "0.1, 0.2, 1.5, -2.5, 1.25, 3.0, 0.30000000000000004, 1e-3\n"
                                          "0.3, 0.2, 0, 0, 1.0, 2.0, 0.3, 2e-3\n"
                                          "\n"
                                          "+0.5, 0.2, -0.1, 0.7, 0.9, 1.0, 0.3, 3e-3\n";
  const std::string head =
      "[case]\ndimension = 2\n[numerics]\nend_time = 0.01\n[[material]]\nname = \"gas\"\neos = \"ideal_gas\"\n"
      "[[block]]\nmaterial = \"gas\"\nshape = \"file\"\n";
  const auto write = [&](const std::string& text) {
    std::ofstream(dir / "deck.toml") << text;
    return dir / "deck.toml";
  };
  const auto d = driver::load_deck(write(head + "file = \"particles.csv\"\n"));
  CHECK(d.blocks[0].format == "csv");
  CHECK(d.blocks[0].file == dir / "particles.csv");  // absolute, from the deck's folder
  const auto p = driver::particles_from_deck<2>(d);
  REQUIRE(p.size() == 3);
  CHECK(p.x[0][0] == 0.1);
  CHECK(p.x[2][0] == 0.5);
  CHECK(p.v[0][1] == -2.5);
  CHECK(p.rho[0] == 1.25);
  CHECK(p.e[1] == 2.0);
  CHECK(p.h[0] == 0.30000000000000004);
  CHECK(p.m[2] == 3e-3);

  // missing columns from the block's keys (an expression of the file's positions), mass = density x volume
  std::ofstream(dir / "positions.csv") << "x,y,volume\n0.1,0.2,0.01\n0.3,0.4,0.02\n";
  const auto q = driver::particles_from_deck<2>(driver::load_deck(write(
      head + "file = \"positions.csv\"\ndensity = \"1 + x\"\nsmoothing_length = 0.2\nvelocity = [\"y\", 0.0]\n")));
  REQUIRE(q.size() == 2);
  CHECK(q.rho[1] == 1.3);
  CHECK(q.m[1] == 1.3 * 0.02);
  CHECK(q.v[1][0] == 0.4);
  CHECK(q.h[0] == 0.2);

  const auto refused = [&](const std::string& csv, const std::string& keys = "") {
    std::ofstream(dir / "bad.csv") << csv;
    try {
      driver::particles_from_deck<2>(driver::load_deck(write(head + "file = \"bad.csv\"\n" + keys)));
    } catch (const DeckError& e) {
      return std::string(e.what());
    }
    return std::string("(no error)");
  };
  CHECK_THAT(refused("x,y,h,rho\n0.1,0.2,0.1,1\n"),
             Catch::Contains("deck.toml:11: block.0.file: ") && Catch::Contains("gives no mass"));
  CHECK_THAT(refused("x,y,h,m\n0.1,0.2,0.1,1\n0.1,abc,0.1,1\n"),
             Catch::Contains("bad.csv:3: column 'y': 'abc' is not a finite number"));
  CHECK_THAT(refused("x,y,h,m,temperature\n0.1,0.2,0.1,1,3\n"), Catch::Contains("unknown column 'temperature'"));
  CHECK_THAT(refused("x,h,m\n0.1,0.1,1\n"), Catch::Contains("no column 'y'"));
  CHECK_THAT(refused("x,y,h,m\n0.1,0.2,0.1\n"), Catch::Contains("bad.csv:2: 3 values, the header has 4 columns"));
  CHECK_THAT(refused("x,y,h,m,rho\n0.1,0.2,0.1,1,1\n", "density = 2.0\n"),
             Catch::Contains("deck.toml:12: block.0.density: given both here and by the file"));
  CHECK_THAT(refused("x,y,m,rho\n0.1,0.2,1,1\n"), Catch::Contains("gives no smoothing length"));
}

TEST_CASE("initial fields: a block from a .vtu snapshot of a run holds its positions and fields bitwise", "[fields]") {
  const fs::path dir = test::scratch("fields_vtu");
  std::ofstream(dir / "run.toml") << gas_deck(
      "density = \"rho0*(1 + x*x)\"\nvelocity = [\"-v0*x/r\", \"-v0*y/r\"]\n"
      "specific_internal_energy = \"1 + r\"\n");
  const auto deck = driver::load_deck(dir / "run.toml");
  driver::Simulation<2> sim(deck);
  sim.advance_to(2e-3);  // a few cycles: no longer a lattice, every field changed
  const auto& s = sim.particles();
  output::write_vtu(dir / "snapshot.vtu", driver::frame_of(s, 2e-3, 1));

  std::ofstream(dir / "again.toml") << "[case]\ndimension = 2\n[numerics]\nend_time = 0.01\n"
                                       "[[material]]\nname = \"gas\"\neos = \"ideal_gas\"\n"
                                       "[[block]]\nmaterial = \"gas\"\nshape = \"file\"\nfile = \"snapshot.vtu\"\n";
  const auto again = driver::load_deck(dir / "again.toml");
  CHECK(again.blocks[0].format == "vtu");
  const auto p = driver::particles_from_deck<2>(again);
  REQUIRE(p.size() == s.real());
  std::size_t moved = 0;
  for (std::size_t i = 0; i < p.size(); ++i) {
    CHECK(p.x[i] == s.x[i]);
    CHECK(p.v[i] == s.v[i]);
    CHECK(p.rho[i] == s.rho[i]);
    CHECK(p.e[i] == s.e[i]);
    CHECK(p.h[i] == s.h[i]);
    CHECK(p.m[i] == s.m[i]);
    moved += p.rho[i] != 1.5 * (1 + p.x[i][0] * p.x[i][0]);
  }
  CHECK(moved > 0);
  // a snapshot is no CSV, and a missing file is named
  std::ofstream(dir / "missing.toml") << "[case]\ndimension = 2\n[numerics]\nend_time = 0.01\n"
                                         "[[material]]\nname = \"gas\"\neos = \"ideal_gas\"\n"
                                         "[[block]]\nmaterial = \"gas\"\nshape = \"file\"\nfile = \"none.vtu\"\n";
  CHECK_THROWS_WITH(driver::particles_from_deck<2>(driver::load_deck(dir / "missing.toml")),
                    Catch::Contains("missing.toml:11: block.0.file: cannot read '" + (dir / "none.vtu").string()));
}

TEST_CASE("initial fields: the resolved record of expressions, constants and a file block repeats the run bitwise",
          "[fields][resolved]") {
  const fs::path dir = test::scratch("fields_resolved");
  std::ofstream(dir / "extra.csv") << "x,y,h,m,rho\n2.0,0.0,0.2,0.01,1.0\n2.1,0.0,0.2,0.01,1.0\n";
  std::ofstream(dir / "deck.toml") << gas_deck(
      "velocity = [\"-v0*x/r\", 0.0]\ndensity = \"rho0 + 0.1*y\"\n"
      "specific_internal_energy = \"1 + r*r\"\n",
      "[[block]]\nmaterial = \"gas\"\nshape = \"file\"\n"
      "file = \"extra.csv\"\nspecific_internal_energy = \"1 + x\"\n");
  const auto first_deck = driver::load_deck(dir / "deck.toml");
  const std::string record = driver::resolved_toml(first_deck);
  CHECK_THAT(record, Catch::Contains("velocity = [\"-v0*x/r\", 0.0]") &&
                         Catch::Contains("density = \"rho0 + 0.1*y\"") && Catch::Contains("[constants]") &&
                         Catch::Contains("rho0 = 1.5") &&
                         Catch::Contains("file = \"" + (dir / "extra.csv").string() + "\""));

  driver::RunOptions options;
  options.quiet = true;
  options.max_steps = 20;
  options.out = test::scratch("fields_resolved_first");
  driver::run_deck(first_deck, options);
  const fs::path first = *options.out;
  REQUIRE(bytes_of(first / "resolved.toml") == record);

  const auto again = driver::load_deck(first / "resolved.toml");
  CHECK(driver::resolved_toml(again) == record);
  CHECK(again.blocks[0].velocity_expression == first_deck.blocks[0].velocity_expression);
  CHECK(again.constants.size() == 2);
  options.out = test::scratch("fields_resolved_second");
  driver::run_deck(again, options);
  const fs::path second = *options.out;
  std::size_t compared = 0;
  for (const auto& entry : fs::directory_iterator(first)) {
    if (entry.path().extension() != ".vtu") continue;
    const std::string name = entry.path().filename().string();
    const fs::path twin = second / ("resolved" + name.substr(name.rfind('_')));
    INFO(name);
    REQUIRE(fs::exists(twin));
    CHECK(!test::snapshot_state(twin).empty());
    CHECK(test::snapshot_state(entry.path()) == test::snapshot_state(twin));
    ++compared;
  }
  CHECK(compared >= 2);
}

TEST_CASE("initial fields: sph keys describes expressions, [constants] and file blocks", "[fields]") {
  const std::string keys = driver::describe_deck_keys();
  CHECK_THAT(keys, Catch::Contains("[constants]") && Catch::Contains("or an expression of the position"));
  CHECK_THAT(keys, Catch::Contains("  file required; only with shape = \"file\"") &&
                       Catch::Contains("  format = derived: from the file's extension"));
}
