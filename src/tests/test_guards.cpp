// Decks that cannot mean what they say are refused before any step (issue 14,
// item 4) with a DeckError, the exit-2 class of `sph` (src/main.cpp), whose
// message begins "file:line: key:" (or "file: --set key:") and says what is
// wrong and how to fix it: integers a key cannot hold, --set paths that name
// no entry, particles outside a boundary, coincident particles, and states
// (density, mass) the set-up cannot make.
#include <catch2/catch.hpp>

#include <string>
#include <vector>

#include "src/deck.hpp"
#include "src/tests/scratch.hpp"

using namespace sph;
namespace fs = std::filesystem;

namespace {

/// The DeckError message of loading `deck` with `overrides`, or "accepted".
std::string load_refusal(const fs::path& deck, const std::vector<std::string>& overrides = {}) {
  try {
    driver::load_deck(deck, overrides);
  } catch (const driver::DeckError& e) {
    return e.what();
  }
  return "accepted";
}

/// 1-based number of the first line of `text` containing `marker` (0: none).
int line_with(const std::string& text, const std::string& marker) {
  std::size_t line = 1, at = 0;
  const std::size_t hit = text.find(marker);
  if (hit == std::string::npos) return 0;
  while ((at = text.find('\n', at)) != std::string::npos && at < hit) ++line, ++at;
  return static_cast<int>(line);
}

// A 2D box of gas: a 10 x 10 lattice in [0, 1]^2, a floor wall at y = 0 and a
// periodic x axis over [0, 1]: every particle strictly inside.
const std::string kBox = R"([case]
dimension = 2
[numerics]
end_time = 1e-4
[output]
enabled = false
[[material]]
name = "gas"
eos = "ideal_gas"
[[block]]
material = "gas"
lower = [0.0, 0.0]
count = [10, 10]
spacing = 0.1
density = 1.0
specific_internal_energy = 1.0
[[boundary]]
type = "wall"
point = [0.0, 0.0]
normal = [0.0, 1.0]
[[boundary]]
type = "periodic"
axis = 0
lower = 0.0
upper = 1.0
)";

const fs::path kSod = SPH_SOURCE_DIR "/cases/sod.toml";

}  // namespace

// ---------------------------------------------------------------------------
// 1. Integers out of range for their key

TEST_CASE("guards: an integer a double does not hold exactly is refused in a number key", "[deck][guards]") {
  const std::string text = kBox;
  const fs::path deck = test::write_deck("guards_int", "box.toml", text);
  REQUIRE(load_refusal(deck) == "accepted");
  // 2^53 + 1 was read as 2^53 (toml++ refused to convert it: a bare "bad optional access", exit 1)
  for (const char* value : {"9007199254740993", "-9007199254740993", "9223372036854775807", "18014398509481984"}) {
    const std::string msg = load_refusal(deck, {std::string("numerics.end_time=") + value});
    CHECK_THAT(msg, Catch::StartsWith(deck.string() + ": --set numerics.end_time: an integer must be at most 2^53"));
    CHECK_THAT(msg, Catch::Contains(std::string("(got ") + value));
  }
  CHECK_THAT(load_refusal(deck, {"numerics.end_time=9007199254740993"}), Catch::Contains("held as 9007199254740992"));
  // 2^53 itself, and a float beyond it, mean what they say
  CHECK(load_refusal(deck, {"numerics.end_time=9007199254740992"}) == "accepted");
  CHECK(load_refusal(deck, {"numerics.end_time=9007199254740993.0"}) == "accepted");
  // in a vector and a list, in a string with a unit, and beyond 64 bits (--set passes it on as text)
  CHECK_THAT(load_refusal(deck, {"block.0.lower=[9007199254740993, 0]"}),
             Catch::Contains("--set block.0.lower: an integer must be at most 2^53"));
  CHECK_THAT(load_refusal(deck, {"output.times=[9007199254740993]"}),
             Catch::Contains("--set output.times: an integer must be at most 2^53"));
  CHECK_THAT(load_refusal(deck, {"numerics.end_time='9007199254740993 s'"}), Catch::Contains("at most 2^53"));
  CHECK_THAT(load_refusal(deck, {"numerics.end_time=99999999999999999999"}), Catch::Contains("at most 2^53"));

  // in the file: file:line
  std::string in_file = text;
  in_file.replace(in_file.find("end_time = 1e-4"), 15, "end_time = 9007199254740993");
  const fs::path big = test::write_deck("guards_int", "big.toml", in_file);
  CHECK_THAT(load_refusal(big), Catch::StartsWith(big.string() + ":" + std::to_string(line_with(in_file, "end_time")) +
                                                  ": numerics.end_time: an integer must be at most 2^53"));
}

TEST_CASE("guards: integer keys refuse what their range or a 64-bit integer does not hold", "[deck][guards]") {
  const fs::path deck = test::write_deck("guards_int_keys", "box.toml", kBox);
  // a periodic axis of 2^32 (truncated to an int it would be axis 0)
  CHECK_THAT(load_refusal(deck, {"boundary.1.axis=4294967296"}),
             Catch::Contains("--set boundary.1.axis: must be 0 .. dimension - 1 (got 4294967296)"));
  CHECK_THAT(load_refusal(deck, {"boundary.1.axis=-4294967296"}), Catch::Contains("(got -4294967296)"));
  CHECK_THAT(load_refusal(deck, {"artificial_stress.exponent=4294967300"}),
             Catch::Contains("--set artificial_stress.exponent: must be in [1, 8]"));
  CHECK_THAT(load_refusal(deck, {"case.dimension=4294967298"}), Catch::Contains("--set case.dimension"));
  CHECK_THAT(load_refusal(deck, {"block.0.count=[-4294967295, 1]"}), Catch::Contains("must be >= 1"));
  // beyond 64 bits: TOML cannot read it, --set passes it on as text
  CHECK_THAT(load_refusal(deck, {"numerics.max_steps=9223372036854775808"}),
             Catch::Contains("--set numerics.max_steps: must be an integer in [-9223372036854775808, "
                             "9223372036854775807], what a 64-bit integer holds (got 9223372036854775808)"));
  CHECK_THAT(load_refusal(deck, {"numerics.max_steps=-9223372036854775809"}), Catch::Contains("64-bit"));
  // the largest 64-bit integer is a long's, and max_steps is a long: it means what it says
  const driver::Deck d = driver::load_deck(deck, {"numerics.max_steps=9223372036854775807"});
  CHECK(d.max_steps == 9223372036854775807L);
}

TEST_CASE("guards: --set paths that name no entry are refused naming the --set argument", "[deck][guards]") {
  const fs::path deck = test::write_deck("guards_set", "box.toml", kBox);
  const std::string at = deck.string() + ": --set ";
  struct Case {
    const char* set;
    const char* says;
  };
  for (const Case& c : std::vector<Case>{
           {"block.99999999999999999999.density=1", "index 99999999999999999999 is past the end of block (its entries are 0 .. 0)"},
           {"block.4294967296.x=1", "index 4294967296 is past the end of block"},
           {"block.18446744073709551616.density=1", "past the end of block"},
           {"block.1.density=1", "index 1 is past the end of block (its entries are 0 .. 0)"},
           {"boundary.2.type=wall", "index 2 is past the end of boundary (its entries are 0 .. 1)"},
           {"block.-1.density=1", "'-1' is not an index into block"},
           {"block.x.density=1", "'x' is not an index into block"},
           {"block.0x1.density=1", "'0x1' is not an index"},
           {"block.+0.density=1", "'+0' is not an index"},
           {"block..density=1", "'' is not an index"},
           {"block.0=1", "cannot replace a whole block entry"},
           {"block.0.lower.0=1", "cannot set one element of block.0.lower; give the whole array"},
           {"block.0.lower.99999999999=1", "cannot set one element of block.0.lower"},
       }) {
    const std::string path(c.set, std::string(c.set).find('='));
    CHECK_THAT(load_refusal(deck, {c.set}), Catch::StartsWith(at + path + ": ") && Catch::Contains(c.says));
  }
  // a --set that makes a table below a key names the --set argument, not a line of the file
  CHECK_THAT(load_refusal(deck, {"body_force.gravity.0=1"}), Catch::StartsWith(at + "body_force.gravity.0: "));
  CHECK_THAT(load_refusal(deck, {"perturbation.0.kind=x"}),
             Catch::StartsWith(at + "perturbation.0.kind: unknown key"));
}

// ---------------------------------------------------------------------------
// Rings that no memory holds

TEST_CASE("guards: rings whose particles no memory holds are refused before they are laid", "[deck][guards]") {
  const fs::path explosion = SPH_SOURCE_DIR "/cases/explosion.toml";
  CHECK(load_refusal(explosion) == "accepted");
  // 9e6 rings of ~300 particles: bad_alloc (exit 1) or the OOM killer
  CHECK_THAT(load_refusal(explosion, {"block.1.ring_spacing=1e-7"}),
             Catch::Contains("block.1.arc_spacing: must be wide enough") && Catch::Contains("GB"));
  CHECK_THAT(load_refusal(explosion, {"block.1.arc_spacing=1e-12"}),
             Catch::Contains("block.1.arc_spacing: must be wide enough for this machine's memory to hold the rings") &&
                 Catch::Contains("GB"));
}
