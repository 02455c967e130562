// Image-particle boundaries: walls act as symmetry planes, periodic axes as
// a continuation of the flow; images never count in the totals.
#include <catch2/catch.hpp>

#include <cmath>
#include <fstream>

#include "src/deck.hpp"
#include "src/run.hpp"
#include "src/tests/scratch.hpp"

using namespace sph;
namespace fs = std::filesystem;

namespace {

fs::path write_deck(const std::string& name, const std::string& text) {
  return test::write_deck("boundaries_" + name, name, text);
}

const char* box = R"(
[case]
dimension = 2
[numerics]
formulation = "volume"
end_time = 1.0
[[material]]
name = "gas"
eos = "ideal_gas"
[[block]]
material = "gas"
lower = [0.0, 0.0]
count = [20, 20]
spacing = 0.05
density = 1.0
specific_internal_energy = 2.5
velocity = [VX, VY]
[[boundary]]
type = "periodic"
axis = 0
lower = 0.0
upper = 1.0
[[boundary]]
type = "wall"
point = [0.0, 0.0]
normal = [0.0, 1.0]
[[boundary]]
type = "wall"
point = [0.0, 1.0]
normal = [0.0, -1.0]
)";

std::string with_velocity(double vx, double vy) {
  std::string s = box;
  s.replace(s.find("VX"), 2, std::to_string(vx));
  s.replace(s.find("VY"), 2, std::to_string(vy));
  return s;
}

}  // namespace

TEST_CASE("a uniform gas in a periodic box between walls stays at rest", "[boundaries]") {
  const auto deck = driver::load_deck(write_deck("rest.toml", with_velocity(0, 0)));
  driver::with_simulation<2>(deck, [](auto& sim) {
    REQUIRE(sim.particles().ghosts > 0);
    REQUIRE(sim.particles().real() == 400);
    for (int k = 0; k < 50; ++k) sim.advance(sim.time_step());
    double v_max = 0;
    for (std::size_t i = 0; i < sim.particles().real(); ++i) v_max = std::max(v_max, sim.particles().v[i].norm());
    // Images complete every kernel sum: no spurious force anywhere.
    CHECK(v_max < 1e-10);
    return 0;
  });
}

TEST_CASE("a uniform flow across the periodic boundary stays uniform and conserves momentum", "[boundaries]") {
  const auto deck = driver::load_deck(write_deck("flow.toml", with_velocity(3.0, 0)));
  driver::with_simulation<2>(deck, [](auto& sim) {
    const auto start = physics::totals(sim.particles());
    sim.advance_to(0.5);  // 1.5 periods
    const auto end = physics::totals(sim.particles());
    double dv = 0;
    for (std::size_t i = 0; i < sim.particles().real(); ++i)
      dv = std::max(dv, (sim.particles().v[i] - Eigen::Vector2d(3.0, 0.0)).norm());
    CHECK(dv < 1e-9);
    CHECK((end.momentum - start.momentum).norm() < 1e-12 * start.momentum.norm());
    CHECK(end.mass == start.mass);  // images add no mass
    for (std::size_t i = 0; i < sim.particles().real(); ++i) {
      // wrapped back into the period at each neighbour rebuild (within the skin)
      REQUIRE(sim.particles().x[i][0] > -0.1);
      REQUIRE(sim.particles().x[i][0] < 1.1);
    }
    return 0;
  });
}

TEST_CASE("a wall reverses the normal momentum, keeps the tangential and the energy", "[boundaries]") {
  // Gas moving at 0.5 (Mach 0.27) toward the lower wall and 1.0 along it.
  const auto deck = driver::load_deck(write_deck("wall.toml", with_velocity(1.0, -0.5)));
  driver::with_simulation<2>(deck, [](auto& sim) {
    const auto start = physics::totals(sim.particles());
    sim.advance_to(0.2);
    const auto end = physics::totals(sim.particles());
    // Tangential momentum: untouched by walls and periodic images.
    CHECK(end.momentum[0] == Approx(start.momentum[0]).epsilon(1e-12));
    // Normal momentum: the walls have pushed back (it rises from -0.5 M).
    CHECK(end.momentum[1] > start.momentum[1] + 0.1 * std::abs(start.momentum[1]));
    // Rigid free-slip walls do no work: total energy to the integration error.
    CHECK(end.energy() == Approx(start.energy()).epsilon(1e-3));
    return 0;
  });
}
