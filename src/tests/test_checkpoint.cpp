// Checkpoint and restart at the engine: the state a checkpoint holds is the
// whole state, so restore_state() and k more cycles give bitwise the table
// of a run that never stopped; on any thread count; for every kind of
// boundary image (walls, periodic axes, a circular wall, symmetry planes), every
// smoothing-length rule with a state of its own, and solids (strength, damage, RZ). And the file refuses
// damage.
#include <catch2/catch.hpp>

#include <omp.h>

#include <cstring>
#include <string>
#include <vector>

#include "output/checkpoint_file.hpp"
#include "src/deck.hpp"
#include "src/run.hpp"
#include "src/simulation.hpp"

using namespace sph;

namespace {

/// Every field of two tables, bitwise (images included).
template <int Dim>
void require_same_table(const physics::Particles<Dim>& a, const physics::Particles<Dim>& b) {
  REQUIRE(a.size() == b.size());
  REQUIRE(a.ghosts == b.ghosts);
  std::vector<std::pair<std::string, std::string>> columns_a, columns_b;
  auto bytes = [](auto& out) {
    return [&out](const physics::FieldInfo& info, const auto& field) {
      using T = typename std::decay_t<decltype(field)>::value_type;
      out.emplace_back(info.name, std::string(reinterpret_cast<const char*>(field.data()), field.size() * sizeof(T)));
    };
  };
  a.for_each_field(bytes(columns_a));
  b.for_each_field(bytes(columns_b));
  REQUIRE(columns_a.size() == columns_b.size());
  for (std::size_t k = 0; k < columns_a.size(); ++k) {
    INFO("field " << columns_a[k].first);
    CHECK(columns_a[k] == columns_b[k]);
  }
}

/// Straight: 2k cycles on `threads_straight`. Split: k cycles on
/// `threads_first`, save, a new engine from the deck restores the bytes, k
/// more on `threads_second`. The tables must be equal bit for bit.
template <int Dim>
void check_restart(const driver::Deck& deck, int k, int threads_straight, int threads_first, int threads_second) {
  omp_set_num_threads(threads_straight);
  driver::Simulation<Dim> straight(deck);
  for (int s = 0; s < 2 * k; ++s) straight.advance(straight.time_step());

  omp_set_num_threads(threads_first);
  driver::Simulation<Dim> first(deck);
  for (int s = 0; s < k; ++s) first.advance(first.time_step());
  output::CheckpointRecords saved;
  first.save_state(saved);
  const output::CheckpointRecords read = output::CheckpointRecords::parse(saved.serialise(), "test");

  omp_set_num_threads(threads_second);
  driver::Simulation<Dim> second(deck);
  second.restore_state(read);
  CHECK(second.step() == k);
  for (int s = 0; s < k; ++s) second.advance(second.time_step());
  omp_set_num_threads(2);

  CHECK(second.time() == straight.time());
  CHECK(second.step() == straight.step());
  CHECK(second.neighbours().builds() == straight.neighbours().builds());
  CHECK(second.wall_reflections() == straight.wall_reflections());
  require_same_table(straight.particles(), second.particles());
}

driver::Deck deck(const std::string& name, const std::vector<std::string>& overrides = {}) {
  return driver::load_deck(std::string(SPH_SOURCE_DIR) + "/cases/" + name, overrides);
}

}  // namespace

TEST_CASE("a restart continues bitwise, on any thread count", "[checkpoint]") {
  SECTION("Cu/Al impact (no images), 1 then 2 threads against 2") {
    check_restart<2>(deck("cu_al_impact.toml"), 60, 2, 1, 2);
  }
  SECTION("Cu/Al impact, 2 then 1 against 1") { check_restart<2>(deck("cu_al_impact.toml"), 60, 1, 2, 1); }
  SECTION("Rayleigh-Taylor: walls, a periodic axis and gravity") {
    check_restart<2>(deck("rayleigh_taylor.toml"), 60, 2, 1, 2);
  }
  SECTION("Sod with summation density and the density h rule (its h0, h rho^(1/d) by id)") {
    check_restart<1>(deck("sod.toml", {"numerics.density=summation", "numerics.smoothing_length_rule=density"}), 80, 2,
                     1, 2);
  }
  SECTION("Sod with Steinmetz-Muller (N_s measured at set-up)") {
    check_restart<1>(deck("sod.toml", {"numerics.smoothing_length_rule=steinmetz_muller"}), 80, 2, 2, 1);
  }
  SECTION("Sod with the grad-h scheme (its added fields: h rho^(1/d), Omega, the switch's alpha)") {
    check_restart<1>(deck("sod.toml", {"numerics.scheme=gradh"}), 80, 2, 1, 2);
  }
  SECTION("Sod with the preset summation_density (the density rule it sets)") {
    check_restart<1>(deck("sod.toml", {"numerics.scheme=summation_density"}), 80, 2, 2, 1);
  }
  SECTION("the explosion: a circular wall") { check_restart<2>(deck("explosion.toml"), 40, 2, 1, 2); }
  SECTION("Cu/Al with strength and damage (S, plastic strain and its rate, D: history fields)") {
    check_restart<2>(deck("cu_al_impact_damage.toml"), 60, 2, 1, 2);
  }
  SECTION("the expanding tube: the tensor artificial stress and the normalised velocity gradient") {
    check_restart<2>(deck("expanding_tube.toml", {"numerics.velocity_gradient=normalised"}), 40, 1, 2, 1);
  }
  SECTION("the Taylor bar in RZ: strength's hoop terms, the wall, the axis mirror") {
    check_restart<2>(deck("taylor_bar_rz.toml"), 40, 2, 1, 2);
  }
  SECTION("the 3D blast: two symmetry planes (their corner images), walls and a periodic axis") {
    check_restart<3>(deck("symmetry_blast_3d.toml"), 10, 2, 1, 2);
  }
}

TEST_CASE("a restore refuses a checkpoint that does not fit the deck", "[checkpoint]") {
  const driver::Deck cu_al = deck("cu_al_impact.toml");
  driver::Simulation<2> sim(cu_al);
  output::CheckpointRecords saved;
  sim.save_state(saved);
  SECTION("another dimension") {
    const driver::Deck sod = deck("sod.toml");
    driver::Simulation<1> other(sod);
    output::CheckpointRecords one_d;
    other.save_state(one_d);
    driver::Simulation<2> again(cu_al);
    CHECK_THROWS_WITH(again.restore_state(one_d), Catch::Contains("1D checkpoint for a 2D deck"));
  }
  SECTION("a field of another shape") {
    output::CheckpointRecords all = output::CheckpointRecords::parse(saved.serialise(), "x.checkpoint");
    all.put("field/velocity", output::CheckpointRecords::Kind::f64, 3, 1, std::vector<double>{0, 0, 0}.data());
    driver::Simulation<2> again(cu_al);
    CHECK_THROWS_WITH(again.restore_state(all), Catch::Contains("record 'field/velocity' holds 3"));
  }
}

TEST_CASE("a checkpoint file refuses truncation and damage", "[checkpoint]") {
  output::CheckpointRecords c;
  c.put_f64("time", 1.5);
  c.put_i64s("ids", {1, 2, 3});
  c.put_text("deck", "[case]\ndimension = 2\n");
  const std::string bytes = c.serialise();
  const output::CheckpointRecords back = output::CheckpointRecords::parse(bytes, "c");
  CHECK(back.f64("time") == 1.5);
  CHECK(back.i64s("ids") == std::vector<std::int64_t>{1, 2, 3});
  CHECK(back.text("deck") == "[case]\ndimension = 2\n");
  CHECK_THROWS_WITH(back.f64("ids"), Catch::Contains("record 'ids' holds 1 64-bit integers"));
  CHECK_THROWS_WITH(back.f64("nothing"), Catch::Contains("has no record 'nothing'"));
  for (std::size_t cut : {std::size_t{0}, std::size_t{5}, bytes.size() / 2, bytes.size() - 1})
    CHECK_THROWS_AS(output::CheckpointRecords::parse(bytes.substr(0, cut), "cut"), output::CheckpointError);
  CHECK_THROWS_WITH(output::CheckpointRecords::parse(bytes.substr(0, bytes.size() - 3), "cut"),
                    Catch::Contains("truncated"));
  // every single flipped bit of the body is seen by the checksum
  for (std::size_t at = 0; at + 12 < bytes.size(); ++at) {
    std::string flipped = bytes;
    flipped[at] ^= 0x01;
    INFO("byte " << at);
    CHECK_THROWS_AS(output::CheckpointRecords::parse(flipped, "flipped"), output::CheckpointError);
  }
}
