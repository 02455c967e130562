// Unit tests for physics/eos.hpp: ideal gas, isothermal gas, Mie–Grüneisen.
#include <catch2/catch.hpp>

#include <cmath>
#include <cstdint>
#include <cstring>
#include <string>
#include <vector>

#include "physics/eos.hpp"
#include "physics/eos_rows.hpp"

using sph::physics::EosState;
using sph::physics::IdealGas;
using sph::physics::IsothermalGas;
using sph::physics::MieGruneisen;
using sph::physics::table1_material;

namespace {

// Integrate the isentrope de/drho = P(rho, e)/rho^2 from (rho, e) to rho + d
// with one classical RK4 step (local error O(d^5)), return P at the end point.
template <class Eos>
double pressure_along_isentrope(const Eos& eos, double rho, double e, double d) {
  auto f = [&](double r, double en) { return eos(r, en).pressure / (r * r); };
  const double k1 = f(rho, e);
  const double k2 = f(rho + 0.5 * d, e + 0.5 * d * k1);
  const double k3 = f(rho + 0.5 * d, e + 0.5 * d * k2);
  const double k4 = f(rho + d, e + d * k3);
  const double e1 = e + d * (k1 + 2.0 * k2 + 2.0 * k3 + k4) / 6.0;
  return eos(rho + d, e1).pressure;
}

// (dP/drho)_s by a centred difference along the isentrope through (rho, e).
template <class Eos>
double c2_isentrope_fd(const Eos& eos, double rho, double e, double rel_step = 1e-4) {
  const double d = rel_step * rho;
  return (pressure_along_isentrope(eos, rho, e, d) - pressure_along_isentrope(eos, rho, e, -d)) / (2.0 * d);
}

MieGruneisen material(const std::string& name, MieGruneisen::Form form) {
  MieGruneisen m;
  REQUIRE(table1_material(name, m));
  m.form = form;
  return m;
}

const char* form_name(MieGruneisen::Form f) { return f == MieGruneisen::Form::consistent ? "consistent" : "literal"; }

}  // namespace

// ---------------------------------------------------------------------------
TEST_CASE("IdealGas: P = (gamma-1) rho e and c^2 = gamma P / rho", "[eos]") {
  for (double gamma : {1.4, 5.0 / 3.0, 1.1}) {
    IdealGas g;
    g.gamma = gamma;
    for (double rho : {0.125, 1.0, 2.7e3}) {
      for (double e : {1e-3, 2.5, 1e7}) {
        INFO("gamma=" << gamma << " rho=" << rho << " e=" << e);
        const EosState s = g(rho, e);
        const double p = (gamma - 1.0) * rho * e;
        CHECK(s.pressure == Approx(p).epsilon(1e-14));
        CHECK(s.sound_speed * s.sound_speed == Approx(gamma * p / rho).epsilon(1e-13));
        // adiabatic sound speed from the isentrope
        CHECK(s.sound_speed * s.sound_speed == Approx(c2_isentrope_fd(g, rho, e)).epsilon(1e-5));
      }
    }
  }
  // default gamma is 1.4 (Sod state: rho = 1, P = 1 -> e = 2.5)
  const EosState sod = IdealGas{}(1.0, 2.5);
  CHECK(sod.pressure == Approx(1.0).epsilon(1e-14));
  CHECK(sod.sound_speed == Approx(std::sqrt(1.4)).epsilon(1e-14));
}

TEST_CASE("IsothermalGas: P = P0 + c^2 (rho - rho0), c constant", "[eos]") {
  IsothermalGas plain;
  plain.sound_speed = 3.0;
  for (double rho : {0.1, 1.0, 7.5}) {
    for (double e : {0.0, 1.0, 1e6}) {
      const EosState s = plain(rho, e);
      CHECK(s.pressure == Approx(9.0 * rho).epsilon(1e-14));
      CHECK(s.sound_speed == 3.0);
    }
  }
  IsothermalGas water;
  water.sound_speed = 1480.0;
  water.reference_density = 1000.0;
  water.reference_pressure = 1e5;
  for (double rho : {990.0, 1000.0, 1010.0}) {
    for (double e : {0.0, 3e5}) {
      INFO("rho=" << rho << " e=" << e);
      const EosState s = water(rho, e);
      CHECK(s.pressure == Approx(1e5 + 1480.0 * 1480.0 * (rho - 1000.0)).epsilon(1e-12));
      CHECK(s.sound_speed == 1480.0);
      CHECK(s.sound_speed * s.sound_speed == Approx(c2_isentrope_fd(water, rho, e)).epsilon(1e-5));
    }
  }
  CHECK(water(1000.0, 0.0).pressure == Approx(1e5).epsilon(1e-14));
}

// ---------------------------------------------------------------------------
TEST_CASE("table1_material: SI values, spellings, unknown names", "[eos][table1]") {
  MieGruneisen cu;
  REQUIRE(table1_material("copper", cu));
  CHECK(cu.k1 == Approx(1407e8).epsilon(1e-14));
  CHECK(cu.k2 == Approx(2871e8).epsilon(1e-14));
  CHECK(cu.k3 == Approx(2335e8).epsilon(1e-14));
  CHECK(cu.gamma0 == Approx(2.04).epsilon(1e-14));
  CHECK(cu.rho0 == Approx(8930.0).epsilon(1e-14));
  CHECK(std::sqrt(cu.c0_squared()) == Approx(3969.0).epsilon(1e-3));  // notes §7.4

  MieGruneisen al, al_us;
  REQUIRE(table1_material("aluminium", al));
  REQUIRE(table1_material("aluminum", al_us));
  CHECK(al.k1 == Approx(765e8).epsilon(1e-14));
  CHECK(al.k2 == Approx(1659e8).epsilon(1e-14));
  CHECK(al.k3 == Approx(428e8).epsilon(1e-14));
  CHECK(al.gamma0 == Approx(2.13).epsilon(1e-14));
  CHECK(al.rho0 == Approx(2710.0).epsilon(1e-14));
  CHECK(al_us.k1 == al.k1);
  CHECK(al_us.k2 == al.k2);
  CHECK(al_us.k3 == al.k3);
  CHECK(al_us.gamma0 == al.gamma0);
  CHECK(al_us.rho0 == al.rho0);
  CHECK(std::sqrt(al.c0_squared()) == Approx(5313.0).epsilon(1e-3));

  MieGruneisen zn;
  REQUIRE(table1_material("zinc", zn));
  CHECK(zn.k1 == Approx(662e8).epsilon(1e-14));
  CHECK(zn.k2 == Approx(1577e8).epsilon(1e-14));
  CHECK(zn.k3 == Approx(1242e8).epsilon(1e-14));
  CHECK(zn.gamma0 == Approx(2.38).epsilon(1e-14));
  CHECK(zn.rho0 == Approx(7140.0).epsilon(1e-14));  // not the printed 11346
  CHECK(std::sqrt(zn.c0_squared()) == Approx(3045.0).epsilon(1e-3));

  MieGruneisen unk;
  CHECK_FALSE(table1_material("unobtainium", unk));
  CHECK_FALSE(table1_material("", unk));
  CHECK_FALSE(table1_material("lead", unk));

  // the default reading is the consistent (PUFF) one
  CHECK(MieGruneisen{}.form == MieGruneisen::Form::consistent);
}

TEST_CASE("MieGruneisen: reference state mu = 0", "[eos][mg]") {
  for (const char* name : {"copper", "aluminium", "zinc"}) {
    for (auto form : {MieGruneisen::Form::consistent, MieGruneisen::Form::literal}) {
      INFO(name << " " << form_name(form));
      const MieGruneisen m = material(name, form);
      const EosState s0 = m(m.rho0, 0.0);
      CHECK(std::fabs(s0.pressure) < 1e-6 * m.k1);
      CHECK(s0.sound_speed == Approx(std::sqrt(m.k1 / m.rho0)).epsilon(1e-12));
      // thermal term alone at mu = 0: P = Gamma0 rho0 e
      const double e = 1e6;
      CHECK(m(m.rho0, e).pressure == Approx(m.gamma0 * m.rho0 * e).epsilon(1e-12));
      // P and c continuous across mu = 0 (compression / tension branches)
      const double d = 1e-9 * m.rho0;
      const EosState sl = m(m.rho0 - d, e), sr = m(m.rho0 + d, e);
      CHECK(std::fabs(sl.pressure - sr.pressure) < 1e-6 * m.k1);
      CHECK(sl.sound_speed == Approx(sr.sound_speed).epsilon(1e-7));
    }
  }
}

TEST_CASE("MieGruneisen: pressure matches eq. (9) for each form", "[eos][mg]") {
  const MieGruneisen cb = material("copper", MieGruneisen::Form::consistent);
  const MieGruneisen ca = material("copper", MieGruneisen::Form::literal);
  const double g = cb.gamma0, r0 = cb.rho0;
  for (double mu : {0.1, 0.5}) {
    const double e = 3e6;
    const double f = cb.k1 * mu + cb.k2 * mu * mu + cb.k3 * mu * mu * mu;
    CHECK(cb(r0 * (1 + mu), e).pressure == Approx(f * (1 - g * mu / (2 * (1 + mu))) + g * r0 * e).epsilon(1e-12));
    CHECK(ca(r0 * (1 + mu), e).pressure == Approx(f * (1 - g * mu / 2) + g * r0 * e).epsilon(1e-12));
  }
  // tension: cold term is k1 mu alone
  const double mu = -0.03;
  CHECK(cb(r0 * (1 + mu), 0.0).pressure == Approx(cb.k1 * mu * (1 - g * mu / (2 * (1 + mu)))).epsilon(1e-12));
  CHECK(ca(r0 * (1 + mu), 0.0).pressure == Approx(ca.k1 * mu * (1 - g * mu / 2)).epsilon(1e-12));
}

TEST_CASE("MieGruneisen: sound speed is the isentropic dP/drho", "[eos][mg]") {
  const std::vector<double> mus = {-0.05, -0.02, 0.01, 0.05, 0.2, 0.4, 0.55, 0.7};
  const std::vector<double> es = {0.0, 1e4, 1e6, 3e6, 1e7};
  int tested = 0, skipped = 0;
  for (const char* name : {"copper", "aluminium", "zinc"}) {
    for (auto form : {MieGruneisen::Form::consistent, MieGruneisen::Form::literal}) {
      const MieGruneisen m = material(name, form);
      const double floor2 = 0.01 * m.c0_squared();
      for (double mu : mus) {
        for (double e : es) {
          const double rho = m.rho0 * (1.0 + mu);
          const double c2fd = c2_isentrope_fd(m, rho, e);
          if (c2fd < 1.05 * floor2) {  // floor active (or nearly): tested separately
            ++skipped;
            // only the literal form loses stiffness, at strong compression
            // (its cold factor 1 - Gamma0 mu / 2 vanishes at mu = 2 / Gamma0)
            CHECK(form == MieGruneisen::Form::literal);
            CHECK(mu >= 0.5);
            continue;
          }
          ++tested;
          INFO(name << " " << form_name(form) << " mu=" << mu << " e=" << e << " c2fd=" << c2fd);
          const double c = m(rho, e).sound_speed;
          CHECK(c * c == Approx(c2fd).epsilon(1e-5));
        }
      }
    }
  }
  // make sure the loop actually exercised the states: all 120 consistent-form
  // states and all but the 10 strongly compressed, cold literal-form ones
  // (Cu mu=0.7, e<=1e4; Al and Zn mu=0.7, e<=3e6)
  CHECK(tested + skipped == 3 * 2 * 8 * 5);
  CHECK(skipped <= 10);
}

TEST_CASE("MieGruneisen: c^2 floor in strong expansion", "[eos][mg]") {
  for (const char* name : {"copper", "aluminium", "zinc"}) {
    for (auto form : {MieGruneisen::Form::consistent, MieGruneisen::Form::literal}) {
      INFO(name << " " << form_name(form));
      const MieGruneisen m = material(name, form);
      const double c0 = std::sqrt(m.c0_squared());
      // sweep of expanded states: c never below 0.1 c0, always finite
      for (double mu = -0.9; mu < 0.0; mu += 0.05) {
        for (double e : {0.0, 1e5, 1e6}) {
          const double c = m(m.rho0 * (1.0 + mu), e).sound_speed;
          INFO("mu=" << mu << " e=" << e);
          CHECK(std::isfinite(c));
          CHECK(c >= 0.1 * c0 * (1.0 - 1e-12));
        }
      }
      // at mu = -0.5, e = 0 the true isentropic c^2 is negative, so the floor
      // must be what is returned
      const double rho = 0.5 * m.rho0;
      REQUIRE(c2_isentrope_fd(m, rho, 0.0) < 0.0);
      CHECK(m(rho, 0.0).sound_speed == Approx(0.1 * c0).epsilon(1e-12));
    }
  }
}

TEST_CASE("MieGruneisen literal form: negative stiffness at mu = 0.7 is floored", "[eos][mg]") {
  // Characterisation: with Gamma constant the cold factor 1 - Gamma0 mu / 2 makes
  // (dP/drho)_s negative for cold zinc at mu = 0.7; the EOS then reports the
  // floor 0.1 c0 although the state is strongly compressed.  The consistent form
  // stays stiff there.
  const MieGruneisen a = material("zinc", MieGruneisen::Form::literal);
  const MieGruneisen b = material("zinc", MieGruneisen::Form::consistent);
  const double rho = 1.7 * a.rho0;
  REQUIRE(c2_isentrope_fd(a, rho, 0.0) < 0.0);
  CHECK(a(rho, 0.0).sound_speed == Approx(0.1 * std::sqrt(a.c0_squared())).epsilon(1e-12));
  CHECK(b(rho, 0.0).sound_speed > 1.5 * std::sqrt(b.c0_squared()));
}

TEST_CASE("MieGruneisen: worked copper example (notes §7.2)", "[eos][mg]") {
  // Hugoniot state of a 4 km/s Cu impact on a rigid wall: mu = 0.678, E = 8e6 J/kg.
  const double mu = 0.678, E = 8e6;
  const MieGruneisen b = material("copper", MieGruneisen::Form::consistent);
  const MieGruneisen a = material("copper", MieGruneisen::Form::literal);
  const EosState sb = b(b.rho0 * (1.0 + mu), E);
  const EosState sa = a(a.rho0 * (1.0 + mu), E);
  CHECK(sb.pressure == Approx(322e9).epsilon(0.01));
  CHECK(sb.sound_speed == Approx(8370.0).epsilon(0.01));
  CHECK(sa.pressure == Approx(238e9).epsilon(0.01));
  CHECK(sa.sound_speed == Approx(3800.0).epsilon(0.01));
  // and neither is the sqrt(k1/rho) shortcut (3.06 km/s)
  CHECK(sb.sound_speed > 1.2 * std::sqrt(b.k1 / (b.rho0 * (1.0 + mu))));
}

// The 8-lane EOS rows (physics/eos_rows.hpp) against the scalar EOS, bit for
// bit: compressed and expanded states, floors, negative and NaN energies,
// two materials interleaved, and chunk ends that are not a multiple of 8.
TEST_CASE("eos_vector_rows: bitwise the scalar EOS, only the material's particles written", "[eos][simd]") {
  if (!sph::physics::eos_vector_rows_supported()) {
    WARN("no AVX-512 in this build or CPU: the scalar EOS alone runs");
    return;
  }
  MieGruneisen copper, literal;
  REQUIRE(table1_material("copper", copper));
  literal = copper;
  literal.form = MieGruneisen::Form::literal;
  IdealGas gas;
  gas.gamma = 5.0 / 3.0;
  IsothermalGas water;
  water.sound_speed = 1480.0, water.reference_density = 1000.0, water.reference_pressure = 1e5;
  const std::size_t n = 203;  // 25 packs and a tail of 3
  std::vector<double> rho(n), e(n);
  std::vector<std::int64_t> material(n);
  for (std::size_t i = 0; i < n; ++i) {
    const double s = static_cast<double>(i) / n;
    rho[i] = copper.rho0 * (0.3 + 1.6 * s);  // mu from -0.7 to +0.9
    e[i] = (i % 7 == 0 ? -1.0 : 1.0) * 1e5 * (1.0 + 37.0 * s * s);
    material[i] = static_cast<std::int64_t>((i * 5) % 3 == 0);  // materials 0 and 1, interleaved
  }
  e[17] = std::nan(""), rho[40] = std::nan("");
  const auto check = [&](const auto& eos, const char* name) {
    INFO(name);
    for (const std::size_t first : {std::size_t{0}, std::size_t{5}}) {
      std::vector<double> p(n, -7.0), c(n, -7.0);
      sph::physics::eos_vector_rows(eos, rho.data(), e.data(), material.data(), 1, first, n, p.data(), c.data());
      for (std::size_t i = 0; i < n; ++i) {
        INFO("particle " << i << ", rows from " << first);
        if (i < first || material[i] != 1) {
          CHECK(p[i] == -7.0);  // untouched
          CHECK(c[i] == -7.0);
          continue;
        }
        const EosState s = eos(rho[i], e[i]);
        CHECK(std::memcmp(&p[i], &s.pressure, sizeof(double)) == 0);
        CHECK(std::memcmp(&c[i], &s.sound_speed, sizeof(double)) == 0);
      }
    }
  };
  check(copper, "Mie-Gruneisen, consistent");
  check(literal, "Mie-Gruneisen, literal");
  check(gas, "ideal gas");
  check(water, "isothermal");
}
