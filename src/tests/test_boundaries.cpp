// Image-particle boundaries: walls act as symmetry planes, periodic axes as
// a continuation of the flow; images never count in the totals. Each wall
// type owns its distance and reflection; images come in a fixed order.
#include <catch2/catch.hpp>

#include <cmath>
#include <fstream>
#include <iterator>
#include <string>
#include <variant>

#include "physics/boundaries.hpp"
#include "src/deck.hpp"
#include "src/registry.hpp"
#include "src/run.hpp"
#include "src/setup.hpp"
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

namespace {

using Vec2 = Eigen::Vector2d;

bool same(const Vec2& a, const Vec2& b) { return a == b; }
bool near(const Vec2& a, const Vec2& b) { return (a - b).norm() < 1e-14; }

}  // namespace

TEST_CASE("each wall type owns its signed distance and its reflection, and names itself", "[boundaries][walls]") {
  const double c = std::sqrt(0.5);
  const physics::PlaneWall<2> plane{Vec2(1.0, 0.0), Vec2(c, c)};  // the fluid above x + y = 1
  CHECK(plane.distance(Vec2(1.0, 1.0)) == Approx(c));
  CHECK(plane.distance(Vec2(0.0, 0.0)) == Approx(-c));
  Vec2 x(1.0, 1.0), v(1.0, 2.0);
  plane.reflect(x, v);
  CHECK(x[0] == Approx(0.0).margin(1e-15));
  CHECK(x[1] == Approx(0.0).margin(1e-15));
  CHECK(v[0] == Approx(-2.0));  // normal component (3 c) reversed, tangential (-c) kept
  CHECK(v[1] == Approx(-1.0));

  const physics::CircleWall<2> circle{Vec2(1.0, 1.0), 2.0};
  CHECK(circle.distance(Vec2(1.0, 2.5)) == Approx(0.5));
  CHECK(circle.distance(Vec2(1.0, 3.5)) == Approx(-0.5));
  x = Vec2(1.0, 2.5);
  v = Vec2(3.0, 4.0);
  circle.reflect(x, v);
  CHECK(same(x, Vec2(1.0, 3.5)));  // r = 1.5 -> 2 R - r = 2.5 along the same ray
  CHECK(same(v, Vec2(3.0, -4.0)));

  // What a registry of boundary types lists.
  CHECK(physics::PlaneWall<2>::choice.name == "wall");
  CHECK(physics::CircleWall<2>::choice.name == "circle_wall");
  CHECK(physics::Periodic::choice.name == "periodic");
  CHECK(physics::PlaneWall<3>::choice.description.size() > 10);
  CHECK(physics::PlaneWall<1>::choice.dims == physics::all_dimensions);
  CHECK(physics::CircleWall<2>::choice.supports(2));
  CHECK(!physics::CircleWall<2>::choice.supports(3));
  // and the registry's family lists every wall alternative and periodic, in that order
  const auto& family = driver::boundary_types();
  REQUIRE(family.entries.size() == std::variant_size_v<physics::Boundaries<2>::Wall> + 1);
  CHECK(family.entries.front().name == "wall");
  CHECK(family.entries.back().name == "periodic");
}

TEST_CASE("boundaries_from_deck keeps the deck's walls in its order, the periodic axes and gravity", "[boundaries][walls]") {
  const auto deck = driver::load_deck(write_deck("from_deck.toml", R"(
[case]
dimension = 2
[numerics]
end_time = 1.0
[[material]]
name = "gas"
eos = "ideal_gas"
[[block]]
material = "gas"
lower = [0.0, 0.0]
count = [4, 4]
spacing = 0.25
density = 1.0
specific_internal_energy = 2.5
[body_force]
gravity = [0.0, -2.0]
[[boundary]]
type = "circle_wall"
centre = [0.5, 0.5]
radius = 3.0
[[boundary]]
type = "periodic"
axis = 0
lower = 0.0
upper = 1.0
[[boundary]]
type = "wall"
point = [0.0, 0.0]
normal = [0.0, 2.0]
)"));
  const auto b = driver::boundaries_from_deck<2>(deck);
  REQUIRE(b.walls.size() == 2);
  REQUIRE(std::holds_alternative<physics::CircleWall<2>>(b.walls[0]));
  REQUIRE(std::holds_alternative<physics::PlaneWall<2>>(b.walls[1]));
  CHECK(std::get<physics::CircleWall<2>>(b.walls[0]).radius == 3.0);
  CHECK(same(std::get<physics::PlaneWall<2>>(b.walls[1]).normal, Vec2(0.0, 1.0)));  // normalised by the deck
  REQUIRE(b.periodic.size() == 1);
  CHECK(b.periodic[0].upper == 1.0);
  CHECK(same(b.gravity, Vec2(0.0, -2.0)));
  CHECK(b.has_images());
}

TEST_CASE("images come candidate by candidate: the particle, its periodic copies, then each one's walls in order", "[boundaries][walls]") {
  // One particle near the lower-left corner of a box with a periodic x axis.
  physics::Particles<2> p;
  p.push_back(Vec2(0.1, 0.2), Vec2(1.0, -1.0), 1.0, 1.0, 0.1, 1.0, 0);
  physics::Boundaries<2> b;
  b.periodic.push_back({0, 0.0, 1.0});
  b.walls.push_back(physics::PlaneWall<2>{Vec2(0.0, 0.0), Vec2(0.0, 1.0)});  // lower
  b.walls.push_back(physics::CircleWall<2>{Vec2(0.0, 0.0), 0.5});             // around the corner
  b.make_images(p, 0.35);
  // candidates: the particle (0.1, 0.2) and its copy (1.1, 0.2); the copy is
  // outside the circle, so: copy, particle's lower image, particle's circle
  // image, copy's lower image.
  REQUIRE(p.ghosts == 4);
  CHECK(near(p.x[1], Vec2(1.1, 0.2)));
  CHECK(near(p.x[2], Vec2(0.1, -0.2)));
  const double r = std::sqrt(0.05);
  CHECK(p.x[3].norm() == Approx(1.0 - r));
  CHECK(near(p.x[4], Vec2(1.1, -0.2)));
  for (std::size_t g = 1; g < 5; ++g) CHECK(p.id[g] == -1);
  CHECK(same(p.v[1], Vec2(1.0, -1.0)));
  CHECK(same(p.v[2], Vec2(1.0, 1.0)));
  CHECK(same(p.v[4], Vec2(1.0, 1.0)));
}

TEST_CASE("enforce_walls puts back particles that crossed, each wall in turn", "[boundaries][walls]") {
  physics::Particles<2> p;
  p.push_back(Vec2(-0.1, -0.2), Vec2(-1.0, -2.0), 1.0, 1.0, 0.1, 1.0, 0);  // beyond both walls
  p.push_back(Vec2(0.5, 0.5), Vec2(1.0, 1.0), 1.0, 1.0, 0.1, 1.0, 0);      // inside
  physics::Boundaries<2> b;
  b.walls.push_back(physics::PlaneWall<2>{Vec2(0.0, 0.0), Vec2(1.0, 0.0)});
  b.walls.push_back(physics::PlaneWall<2>{Vec2(0.0, 0.0), Vec2(0.0, 1.0)});
  CHECK(b.enforce_walls(p) == 2);
  CHECK(near(p.x[0], Vec2(0.1, 0.2)));
  CHECK(same(p.v[0], Vec2(1.0, 2.0)));
  CHECK(same(p.x[1], Vec2(0.5, 0.5)));
  CHECK(b.enforce_walls(p) == 0);
}
