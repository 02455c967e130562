// The Johnson-Cook fracture model (physics/damage.hpp, (D1)-(D3)) as
// apply_yield accumulates it (physics/strength.hpp), and a failed particle's
// pressure (physics/state_update.hpp).
#include <catch2/catch.hpp>

#include <cmath>
#include <limits>
#include <vector>

#include "physics/damage.hpp"
#include "physics/eos.hpp"
#include "physics/state_update.hpp"
#include "physics/strength.hpp"

using namespace sph;

namespace {

physics::Strength library(const char* name) {
  physics::Strength s;
  s.model = physics::Strength::Model::johnson_cook;
  REQUIRE(physics::strength_library(name, s));
  s.damage.model = physics::Damage::Model::johnson_cook;
  return s;
}

/// A 1D table of one particle at rest with strength and a damage field.
struct OneParticle {
  physics::Particles<1> p;
  physics::StrengthFields<1> f;
  OneParticle() {
    p.strength = true;
    p.push_back(Eigen::Matrix<double, 1, 1>(0.0), Eigen::Matrix<double, 1, 1>(0.0), 1.0, 0.0, 8900.0, 1.0, 0);
    f = physics::add_strength_fields(p, true);
  }
};

}  // namespace

TEST_CASE("Johnson-Cook fracture strain (D1): the library's copper and aluminium", "[damage]") {
  const physics::Strength cu = library("copper"), al = library("aluminium");
  // OFHC copper, Johnson & Cook (1985): D1..D5 = 0.54, 4.89, -3.03, 0.014, 1.12
  CHECK(cu.damage.fracture_strain(1.0 / 3.0, 1.0, 0.0) == Approx(0.54 + 4.89 * std::exp(-1.01)));  // uniaxial tension
  CHECK(cu.damage.fracture_strain(0.0, 1.0, 0.0) == Approx(5.43));                                 // pure shear
  CHECK(cu.damage.fracture_strain(0.0, std::exp(2.0), 0.5) == Approx(5.43 * (1.0 + 0.028) * (1.0 + 0.56)));
  // 6061-T6 (Lesuer 2001): D1 < 0, so the fracture strain is negative above sigma* = ln(0.77/1.45)/-0.47
  CHECK(al.damage.fracture_strain(1.0 / 3.0, 1.0, 0.0) == Approx(-0.77 + 1.45 * std::exp(-0.47 / 3.0)));
  CHECK(al.damage.fracture_strain(1.3, 1.0, 0.0) > 0.0);
  CHECK(al.damage.fracture_strain(1.4, 1.0, 0.0) < 0.0);
  physics::Strength zn;
  zn.model = physics::Strength::Model::johnson_cook;
  REQUIRE(physics::strength_library("zinc", zn));
  CHECK(std::isnan(zn.damage.d1));  // none found: a zinc deck gives its own
}

TEST_CASE("damage (D2)-(D3): D grows by d eps_p / eps_f and fails the particle at D = 1", "[damage]") {
  OneParticle t;
  physics::Strength cu = library("copper");
  cu.specific_heat = std::numeric_limits<double>::infinity();  // no heating: T* = 0
  cu.hardening_modulus = 0.0;                                  // Y = A throughout
  cu.strain_rate_coefficient = 0.0;
  const double Y = cu.yield_stress, G = cu.shear_modulus;
  t.p.pressure[0] = -Y / 3.0;  // sigma* = 1/3
  const double eps_f = 0.54 + 4.89 * std::exp(-3.03 / 3.0);
  const double d_eps = 0.05;  // each step: sigma_eq = Y + 3 G d_eps before the return
  const double dt = 1e-6;     // d eps_p / dt = 5e4/s: the rate term (1 + D4 ln 5e4) is in
  const double rate_factor = 1.0 + 0.014 * std::log(d_eps / dt);
  int steps = 0;
  while (t.p.failed[0] == 0.0 && steps < 1000) {
    t.p.S[0](0, 0) = -2.0 / 3.0 * (Y + 3.0 * G * d_eps);  // 1D: sigma_eq = 3/2 |S_xx|
    physics::apply_yield(t.p, t.f, {cu}, dt);
    ++steps;
    if (t.p.failed[0] == 0.0) {
      CHECK((*t.f.damage)[0] == Approx(steps * d_eps / (eps_f * rate_factor)));
      CHECK((*t.f.flow_stress)[0] == Approx(Y));
    }
  }
  // The increment that takes the sum of d eps_p / eps_f past 1 fails it.
  CHECK(steps == static_cast<int>(std::ceil(eps_f * rate_factor / d_eps)));
  CHECK((*t.f.damage)[0] == 1.0);
  CHECK(t.p.S[0](0, 0) == 0.0);
  CHECK((*t.f.flow_stress)[0] == 0.0);
  t.p.S[0](0, 0) = -1e9;
  physics::apply_yield(t.p, t.f, {cu}, dt);  // failed for good: no shear, no more plastic strain
  CHECK(t.p.S[0](0, 0) == 0.0);
  CHECK((*t.f.plastic_strain)[0] == Approx(steps * d_eps));
}

TEST_CASE(
    "damage: compression raises the fracture strain, a negative one fails at once, and the spall "
    "cut-off's failure shows as D = 1",
    "[damage]") {
  physics::Strength cu = library("copper");
  cu.hardening_modulus = 0.0;
  cu.strain_rate_coefficient = 0.0;
  cu.specific_heat = std::numeric_limits<double>::infinity();
  const double Y = cu.yield_stress, G = cu.shear_modulus;
  auto one_step = [&](const physics::Strength& m, double pressure, double& damage) {
    OneParticle t;
    t.p.pressure[0] = pressure;
    t.p.S[0](0, 0) = -2.0 / 3.0 * (Y + 3.0 * G * 0.01);
    physics::apply_yield(t.p, t.f, {m}, 1.0);  // a slow step: the rate term is 1
    damage = (*t.f.damage)[0];
    return t.p.failed[0];
  };
  double D_tension = 0.0, D_compression = 0.0, D_aluminium = 0.0;
  one_step(cu, -Y, D_tension);            // sigma* = 1
  one_step(cu, 10.0 * Y, D_compression);  // sigma* = -10
  CHECK(D_tension == Approx(0.01 / (0.54 + 4.89 * std::exp(-3.03))));
  CHECK(D_compression == Approx(0.01 / (0.54 + 4.89 * std::exp(30.3))));
  CHECK(D_compression < 1e-12);
  physics::Strength al = library("aluminium");
  al.hardening_modulus = 0.0;
  al.strain_rate_coefficient = 0.0;
  al.specific_heat = std::numeric_limits<double>::infinity();
  CHECK(one_step(al, -3.0 * al.yield_stress, D_aluminium) == 1.0);  // sigma* = 3: eps_f < 0
  CHECK(D_aluminium == 1.0);
  // Without a damage model the field still shows the cut-off's failures; no D grows.
  physics::Strength plain = cu;
  plain.damage.model = physics::Damage::Model::none;
  OneParticle t;
  t.p.pressure[0] = -Y;
  t.p.S[0](0, 0) = -2.0 / 3.0 * (Y + 3.0 * G * 0.01);
  physics::apply_yield(t.p, t.f, {plain}, 1.0);
  CHECK((*t.f.damage)[0] == 0.0);
  CHECK((*t.f.plastic_strain)[0] == Approx(0.01));
  t.p.failed[0] = 1.0;  // as the spall cut-off sets it
  physics::apply_yield(t.p, t.f, {plain}, 1.0);
  CHECK((*t.f.damage)[0] == 1.0);
  CHECK((*t.f.plastic_strain)[0] == Approx(0.01));
}

TEST_CASE("a particle failed by damage takes no tension from the EOS, an intact one does", "[damage]") {
  physics::Particles<1> p;
  for (int k = 0; k < 2; ++k)
    p.push_back(Eigen::Matrix<double, 1, 1>(k), Eigen::Matrix<double, 1, 1>(0.0), 1.0, 0.0, 7000.0, 1.0, 0);
  physics::MieGruneisen mg;
  REQUIRE(physics::table1_material("copper", mg));
  p.failed[1] = 1.0;  // failed, by damage: its material has no spall cut-off
  physics::update_eos<1>(p, {physics::EquationOfState{mg}});
  CHECK(p.pressure[0] < 0.0);  // expanded below rho0: tension
  CHECK(p.pressure[1] == 0.0);
  CHECK(p.sound_speed[1] == p.sound_speed[0]);
}
