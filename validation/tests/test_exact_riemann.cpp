// Tests of the exact Riemann solver and of the L1 profile errors.
// Reference values: /work/shared/reference/validation-notes.md, section 1.1.
#include <catch2/catch.hpp>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

#include "validation/exact_riemann.hpp"
#include "validation/profile_error.hpp"

using sph::validation::ExactRiemann;
using sph::validation::ExactSample;
using sph::validation::PrimitiveState;

namespace {

constexpr double kGamma = 1.4;
const PrimitiveState kSodLeft{1.0, 0.0, 1.0};
const PrimitiveState kSodRight{0.125, 0.0, 0.1};

double sound_speed(double rho, double p, double g) { return std::sqrt(g * p / rho); }

// Independent evaluation of one branch of Toro's pressure function f_K(p)
// (shock branch for p > p_K, rarefaction branch otherwise).
double f_branch(double p, const PrimitiveState& w, double g) {
  const double c = sound_speed(w.rho, w.p, g);
  if (p > w.p) {
    const double a = 2.0 / ((g + 1.0) * w.rho), b = (g - 1.0) / (g + 1.0) * w.p;
    return (p - w.p) * std::sqrt(a / (p + b));
  }
  return 2.0 * c / (g - 1.0) * (std::pow(p / w.p, (g - 1.0) / (2.0 * g)) - 1.0);
}

// Shock-frame fluxes of mass, momentum and energy (per unit mass flux the
// last is h + w^2/2, w = u - S, h = g/(g-1) p/rho) for the Rankine-Hugoniot test.
struct ShockFluxes {
  double mass, momentum, enthalpy;
};
ShockFluxes shock_fluxes(double rho, double u, double p, double S, double g) {
  const double w = u - S;
  return {rho * w, rho * w * w + p, g / (g - 1.0) * p / rho + 0.5 * w * w};
}

bool rel_close(double a, double b, double tol) {
  return std::abs(a - b) <= tol * std::max(std::abs(a), std::abs(b));
}

}  // namespace

TEST_CASE("Sod: star state and wave speeds match the reference table", "[riemann][sod]") {
  const ExactRiemann sod(kSodLeft, kSodRight, kGamma, 0.5);
  CHECK(sod.p_star() == Approx(0.303130).margin(1e-6));
  CHECK(sod.u_star() == Approx(0.927453).margin(1e-6));
  CHECK(sod.rho_star_left() == Approx(0.426319).margin(1e-6));
  CHECK(sod.rho_star_right() == Approx(0.265574).margin(1e-6));

  const auto w = sod.waves();
  CHECK_FALSE(w.left_shock);
  CHECK(w.right_shock);
  CHECK(w.left_head == Approx(-1.183216).margin(1e-6));
  CHECK(w.left_tail == Approx(-0.070273).margin(1e-6));
  CHECK(w.contact == Approx(0.927453).margin(1e-6));
  CHECK(w.right_head == Approx(1.752156).margin(1e-6));
  CHECK(w.right_tail == w.right_head);

  // Star-region specific internal energies e*L, e*R and the RH density ratio.
  CHECK(sod.sample(0.6, 0.2).e == Approx(1.77760).margin(1e-5));
  CHECK(sod.sample(0.8, 0.2).e == Approx(2.85354).margin(1e-5));
  CHECK(sod.rho_star_right() / kSodRight.rho == Approx(2.1246).margin(1e-4));
}

TEST_CASE("Sod: wave positions at t = 0.20, 0.23, 0.25", "[riemann][sod]") {
  const ExactRiemann sod(kSodLeft, kSodRight, kGamma, 0.5);
  const auto w = sod.waves();
  struct Row {
    double t, head, tail, contact, shock;
  };
  const Row table[] = {{0.20, 0.26336, 0.48595, 0.68549, 0.85043},
                       {0.23, 0.22786, 0.48384, 0.71331, 0.90300},
                       {0.25, 0.20420, 0.48243, 0.73186, 0.93804}};
  for (const Row& r : table) {
    INFO("t = " << r.t);
    CHECK(0.5 + w.left_head * r.t == Approx(r.head).margin(1e-5));
    CHECK(0.5 + w.left_tail * r.t == Approx(r.tail).margin(1e-5));
    CHECK(0.5 + w.contact * r.t == Approx(r.contact).margin(1e-5));
    CHECK(0.5 + w.right_head * r.t == Approx(r.shock).margin(1e-5));

    // The sampled solution jumps exactly at those positions.
    const double d = 1e-9;
    const double xs = 0.5 + w.right_head * r.t, xc = 0.5 + w.contact * r.t;
    CHECK(sod.sample(xs - d, r.t).rho == Approx(sod.rho_star_right()).epsilon(1e-12));
    CHECK(sod.sample(xs + d, r.t).rho == Approx(kSodRight.rho).epsilon(1e-12));
    CHECK(sod.sample(xc - d, r.t).rho == Approx(sod.rho_star_left()).epsilon(1e-12));
    CHECK(sod.sample(xc + d, r.t).rho == Approx(sod.rho_star_right()).epsilon(1e-12));
    CHECK(sod.sample(0.5 + w.left_head * r.t - d, r.t).rho == Approx(kSodLeft.rho).epsilon(1e-12));
    CHECK(sod.sample(0.5 + w.left_tail * r.t + d, r.t).rho ==
          Approx(sod.rho_star_left()).epsilon(1e-12));
  }
}

TEST_CASE("Star pressure is a root of the pressure function", "[riemann]") {
  const double g = kGamma;
  const std::pair<PrimitiveState, PrimitiveState> problems[] = {
      {kSodLeft, kSodRight},                      // rarefaction + shock
      {{1.0, -2.0, 0.4}, {1.0, 2.0, 0.4}},        // two rarefactions
      {{1.0, 0.0, 1000.0}, {1.0, 0.0, 0.01}},     // strong shock
      {{5.99924, 19.5975, 460.894}, {5.99242, -6.19633, 46.095}},  // two shocks
      {{1.0, -19.59745, 1000.0}, {1.0, -19.59745, 0.01}},          // moving frame
  };
  for (const auto& [l, r] : problems) {
    const ExactRiemann rp(l, r, g, 0.0);
    const double ps = rp.p_star();
    const double scale = std::abs(l.u) + std::abs(r.u) + sound_speed(l.rho, l.p, g) +
                         sound_speed(r.rho, r.p, g);
    INFO("left p = " << l.p << ", right p = " << r.p << ", p* = " << ps);
    CHECK(ps > 0.0);
    CHECK(std::abs(f_branch(ps, l, g) + f_branch(ps, r, g) + r.u - l.u) <= 1e-13 * scale);
    // u* from either side of the contact: u* = u_L - f_L(p*) = u_R + f_R(p*).
    CHECK(rp.u_star() == Approx(l.u - f_branch(ps, l, g)).margin(1e-12 * scale));
    CHECK(rp.u_star() == Approx(r.u + f_branch(ps, r, g)).margin(1e-12 * scale));
    CHECK(rp.waves().left_shock == (ps > l.p));
    CHECK(rp.waves().right_shock == (ps > r.p));
  }
}

TEST_CASE("Rankine-Hugoniot conditions hold across computed shocks", "[riemann]") {
  const double g = kGamma;
  SECTION("Sod right-moving shock") {
    const ExactRiemann sod(kSodLeft, kSodRight, g, 0.5);
    const double S = sod.waves().right_head;
    const auto pre = shock_fluxes(kSodRight.rho, kSodRight.u, kSodRight.p, S, g);
    const auto post = shock_fluxes(sod.rho_star_right(), sod.u_star(), sod.p_star(), S, g);
    CHECK(rel_close(pre.mass, post.mass, 1e-10));
    CHECK(rel_close(pre.momentum, post.momentum, 1e-10));
    CHECK(rel_close(pre.enthalpy, post.enthalpy, 1e-10));
  }
  SECTION("left-moving shock of a mirrored Sod problem, in a moving frame") {
    const PrimitiveState l{0.125, 0.3, 0.1}, r{1.0, 0.3, 1.0};
    const ExactRiemann rp(l, r, g, 0.0);
    REQUIRE(rp.waves().left_shock);
    const double S = rp.waves().left_head;
    CHECK(S == Approx(0.3 - 1.752156).margin(1e-6));
    const auto pre = shock_fluxes(l.rho, l.u, l.p, S, g);
    const auto post = shock_fluxes(rp.rho_star_left(), rp.u_star(), rp.p_star(), S, g);
    CHECK(rel_close(pre.mass, post.mass, 1e-10));
    CHECK(rel_close(pre.momentum, post.momentum, 1e-10));
    CHECK(rel_close(pre.enthalpy, post.enthalpy, 1e-10));
  }
  SECTION("strong shock, p_L/p_R = 1e5") {
    const PrimitiveState l{1.0, 0.0, 1000.0}, r{1.0, 0.0, 0.01};
    const ExactRiemann rp(l, r, g, 0.0);
    REQUIRE(rp.waves().right_shock);
    const double S = rp.waves().right_head;
    const auto pre = shock_fluxes(r.rho, r.u, r.p, S, g);
    const auto post = shock_fluxes(rp.rho_star_right(), rp.u_star(), rp.p_star(), S, g);
    CHECK(rel_close(pre.mass, post.mass, 1e-10));
    CHECK(rel_close(pre.momentum, post.momentum, 1e-10));
    CHECK(rel_close(pre.enthalpy, post.enthalpy, 1e-10));
  }
}

TEST_CASE("Rarefaction fan is isentropic and a simple wave", "[riemann][sod]") {
  const double g = kGamma, t = 0.2, x0 = 0.5;
  const ExactRiemann sod(kSodLeft, kSodRight, g, x0);
  const auto w = sod.waves();
  const double entropy = kSodLeft.p / std::pow(kSodLeft.rho, g);
  const double invariant = kSodLeft.u + 2.0 * sound_speed(kSodLeft.rho, kSodLeft.p, g) / (g - 1.0);
  const int n = 50;
  for (int k = 0; k <= n; ++k) {
    const double s = w.left_head + (w.left_tail - w.left_head) * k / n;
    const ExactSample q = sod.sample(x0 + s * t, t);
    const double c = sound_speed(q.rho, q.p, g);
    INFO("s = " << s);
    CHECK(q.p / std::pow(q.rho, g) == Approx(entropy).epsilon(1e-12));
    CHECK(q.u + 2.0 * c / (g - 1.0) == Approx(invariant).epsilon(1e-12));
    CHECK(q.u - c == Approx(s).margin(1e-12));  // centred fan: C- characteristics x/t = u - c
  }
  // The fan joins the star state continuously at its tail.
  const ExactSample tail = sod.sample(x0 + (w.left_tail - 1e-12) * t, t);
  CHECK(tail.p == Approx(sod.p_star()).epsilon(1e-9));
  CHECK(tail.u == Approx(sod.u_star()).epsilon(1e-9));
  CHECK(tail.rho == Approx(sod.rho_star_left()).epsilon(1e-9));

  // Same checks in a right-facing fan (mirror of Sod): u - 2c/(g-1) constant.
  const ExactRiemann mirror(kSodRight, kSodLeft, g, x0);
  const auto wm = mirror.waves();
  REQUIRE_FALSE(wm.right_shock);
  const double inv_r = kSodLeft.u - 2.0 * sound_speed(kSodLeft.rho, kSodLeft.p, g) / (g - 1.0);
  for (int k = 0; k <= n; ++k) {
    const double s = wm.right_tail + (wm.right_head - wm.right_tail) * k / n;
    const ExactSample q = mirror.sample(x0 + s * t, t);
    const double c = sound_speed(q.rho, q.p, g);
    CHECK(q.p / std::pow(q.rho, g) == Approx(entropy).epsilon(1e-12));
    CHECK(q.u - 2.0 * c / (g - 1.0) == Approx(inv_r).epsilon(1e-12));
    CHECK(q.u + c == Approx(s).margin(1e-12));
  }
}

TEST_CASE("Mirror-symmetric problems have u* = 0 and a symmetric solution", "[riemann]") {
  const double g = kGamma, x0 = 0.3, t = 0.1;
  for (double u : {0.5, -0.5}) {  // colliding streams (two shocks), receding (two rarefactions)
    const PrimitiveState l{2.0, u, 3.0}, r{2.0, -u, 3.0};
    const ExactRiemann rp(l, r, g, x0);
    INFO("u_L = " << u);
    CHECK(std::abs(rp.u_star()) <= 1e-14);
    CHECK(rp.rho_star_left() == Approx(rp.rho_star_right()).epsilon(1e-14));
    CHECK(rp.waves().left_shock == (u > 0.0));
    CHECK(rp.waves().right_shock == (u > 0.0));
    CHECK(rp.waves().left_head == Approx(-rp.waves().right_head).epsilon(1e-14));
    for (double d : {0.01, 0.05, 0.1, 0.2, 0.4}) {
      const ExactSample a = rp.sample(x0 - d, t), b = rp.sample(x0 + d, t);
      CHECK(a.rho == Approx(b.rho).epsilon(1e-13));
      CHECK(a.p == Approx(b.p).epsilon(1e-13));
      CHECK(a.u == Approx(-b.u).margin(1e-13));
    }
  }
}

TEST_CASE("Two-rarefaction problem (Toro's test 2 data)", "[riemann]") {
  const double g = kGamma;
  const PrimitiveState l{1.0, -2.0, 0.4}, r{1.0, 2.0, 0.4};
  const ExactRiemann rp(l, r, g, 0.5);
  const auto w = rp.waves();
  CHECK_FALSE(w.left_shock);
  CHECK_FALSE(w.right_shock);
  CHECK(std::abs(rp.u_star()) <= 1e-14);  // symmetry
  CHECK(rp.p_star() < l.p);
  // f(p*) = 2 f_rarefaction(p*) + (u_R - u_L) = 0.
  CHECK(std::abs(2.0 * f_branch(rp.p_star(), l, g) + 4.0) <= 1e-13);
  // For two rarefactions the root is known in closed form (z = (g-1)/(2g)):
  //   p* = p_K [ 1 - (g-1)(u_R - u_L)/(4 c_K) ]^(1/z).
  const double c = sound_speed(l.rho, l.p, g), z = (g - 1.0) / (2.0 * g);
  CHECK(rp.p_star() == Approx(l.p * std::pow(1.0 - (g - 1.0) * 4.0 / (4.0 * c), 1.0 / z)).epsilon(1e-12));
  CHECK(rp.p_star() == Approx(0.00189).margin(1e-5));  // rough literature value, lead only
  // Isentropic star region: rho* = rho_K (p*/p_K)^(1/g) on both sides.
  CHECK(rp.rho_star_left() == Approx(std::pow(rp.p_star() / l.p, 1.0 / g)).epsilon(1e-13));
  CHECK(rp.rho_star_right() == Approx(rp.rho_star_left()).epsilon(1e-14));
  CHECK(rp.sample(0.5, 0.15).p == Approx(rp.p_star()).epsilon(1e-13));
}

TEST_CASE("Vacuum generation and invalid input are rejected", "[riemann]") {
  const double g = kGamma;
  // 2(c_L + c_R)/(g-1) = 7.48 < u_R - u_L = 10: the rarefactions separate.
  CHECK_THROWS_AS(ExactRiemann({1.0, -5.0, 0.4}, {1.0, 5.0, 0.4}, g, 0.0), std::domain_error);
  CHECK_THROWS_WITH(ExactRiemann({1.0, -5.0, 0.4}, {1.0, 5.0, 0.4}, g, 0.0),
                    Catch::Contains("vacuum"));
  CHECK_NOTHROW(ExactRiemann({1.0, -3.0, 0.4}, {1.0, 3.0, 0.4}, g, 0.0));
  CHECK_THROWS_AS(ExactRiemann({0.0, 0.0, 1.0}, kSodRight, g, 0.0), std::invalid_argument);
  CHECK_THROWS_AS(ExactRiemann(kSodLeft, {0.1, 0.0, -1.0}, g, 0.0), std::invalid_argument);
  CHECK_THROWS_AS(ExactRiemann(kSodLeft, kSodRight, 1.0, 0.0), std::invalid_argument);
  const ExactRiemann sod(kSodLeft, kSodRight, g, 0.5);
  CHECK_THROWS_AS(sod.sample(0.5, -1.0), std::invalid_argument);
}

TEST_CASE("t = 0 returns the initial state", "[riemann]") {
  const ExactRiemann sod(kSodLeft, kSodRight, kGamma, 0.5);
  const ExactSample a = sod.sample(0.4999, 0.0), b = sod.sample(0.5001, 0.0);
  CHECK(a.rho == 1.0);
  CHECK(a.p == 1.0);
  CHECK(a.e == Approx(2.5).epsilon(1e-15));
  CHECK(b.rho == 0.125);
  CHECK(b.p == 0.1);
  CHECK(b.e == Approx(2.0).epsilon(1e-15));
}

// ------------------------------------------------------------------ profile_error

namespace {
struct Profile {
  std::vector<double> x, rho, u, p, e;
};
// Profile sampled from the exact solution, plus constant offsets.
Profile sampled_profile(const ExactRiemann& ex, double t, double x_lo, double x_hi, int n,
                        double d_rho = 0, double d_u = 0, double d_p = 0, double d_e = 0) {
  Profile pr;
  for (int i = 0; i < n; ++i) {
    const double x = x_lo + (x_hi - x_lo) * (i + 0.5) / n;
    const ExactSample s = ex.sample(x, t);
    pr.x.push_back(x);
    pr.rho.push_back(s.rho + d_rho);
    pr.u.push_back(s.u + d_u);
    pr.p.push_back(s.p + d_p);
    pr.e.push_back(s.e + d_e);
  }
  return pr;
}
}  // namespace

TEST_CASE("l1_errors: zero for the exact profile, the offset for a shifted one", "[profile]") {
  using sph::validation::l1_errors;
  const ExactRiemann sod(kSodLeft, kSodRight, kGamma, 0.5);
  const double t = 0.2;

  const Profile exact = sampled_profile(sod, t, -0.3, 1.3, 800);
  const auto e0 = l1_errors(exact.x, exact.rho, exact.u, exact.p, exact.e, sod, t, 0.0, 1.0);
  CHECK(e0.particles == 500);  // cell centres -0.3 + (i + 1/2)/500 inside [0, 1]
  CHECK(e0.rho == 0.0);
  CHECK(e0.u == 0.0);
  CHECK(e0.p == 0.0);
  CHECK(e0.e == 0.0);

  Profile off = sampled_profile(sod, t, -0.3, 1.3, 800, 0.01, -0.02, 0.03, -0.04);
  // Particles outside the window are ignored even if badly wrong.
  off.rho.front() += 100.0;
  off.u.back() -= 100.0;
  const auto e1 = l1_errors(off.x, off.rho, off.u, off.p, off.e, sod, t, 0.0, 1.0);
  CHECK(e1.particles == 500);
  CHECK(e1.rho == Approx(0.01).epsilon(1e-10));
  CHECK(e1.u == Approx(0.02).epsilon(1e-10));
  CHECK(e1.p == Approx(0.03).epsilon(1e-10));
  CHECK(e1.e == Approx(0.04).epsilon(1e-10));

  // Mixed offsets: half the window +0.1, half -0.3 in density -> mean |.| = 0.2.
  Profile mixed = sampled_profile(sod, t, 0.0, 1.0, 100);
  for (int i = 0; i < 100; ++i) mixed.rho[i] += i < 50 ? 0.1 : -0.3;
  const auto e2 = l1_errors(mixed.x, mixed.rho, mixed.u, mixed.p, mixed.e, sod, t, 0.0, 1.0);
  CHECK(e2.rho == Approx(0.2).epsilon(1e-10));
  CHECK(e2.u == 0.0);

  CHECK_THROWS_AS(l1_errors(exact.x, exact.rho, exact.u, exact.p, exact.e, sod, t, 2.0, 3.0),
                  std::domain_error);
  std::vector<double> short_rho(exact.rho.begin(), exact.rho.end() - 1);
  CHECK_THROWS_AS(l1_errors(exact.x, short_rho, exact.u, exact.p, exact.e, sod, t, 0.0, 1.0),
                  std::invalid_argument);
}

TEST_CASE("CSV writers: header, sorting, round-trip precision", "[profile]") {
  namespace fs = std::filesystem;
  const ExactRiemann sod(kSodLeft, kSodRight, kGamma, 0.5);
  const double t = 0.2;
  const fs::path dir = fs::temp_directory_path() / "sph_test_validation_csv";
  fs::create_directories(dir);

  // Unsorted particles with a known offset in rho.
  Profile pr = sampled_profile(sod, t, 0.0, 1.0, 7, 0.5);
  std::swap(pr.x[0], pr.x[6]);
  std::swap(pr.rho[0], pr.rho[6]);
  std::swap(pr.u[0], pr.u[6]);
  std::swap(pr.p[0], pr.p[6]);
  std::swap(pr.e[0], pr.e[6]);
  const fs::path prof = dir / "profile.csv";
  sph::validation::write_profile_csv(prof, pr.x, pr.rho, pr.u, pr.p, pr.e, sod, t);

  std::ifstream in(prof);
  std::string line;
  REQUIRE(std::getline(in, line));
  CHECK(line == "x,rho,u,p,e,rho_exact,u_exact,p_exact,e_exact");
  double last_x = -1e300;
  int rows = 0;
  while (std::getline(in, line)) {
    std::vector<double> v;
    std::stringstream ss(line);
    for (std::string cell; std::getline(ss, cell, ',');) v.push_back(std::stod(cell));
    REQUIRE(v.size() == 9);
    CHECK(v[0] > last_x);
    last_x = v[0];
    const ExactSample s = sod.sample(v[0], t);
    CHECK(v[5] == s.rho);  // %.17g round-trips exactly
    CHECK(v[7] == s.p);
    CHECK(v[1] - v[5] == Approx(0.5).epsilon(1e-12));
    ++rows;
  }
  CHECK(rows == 7);

  const fs::path exact = dir / "exact.csv";
  sph::validation::write_exact_csv(exact, sod, t, 0.0, 1.0, 11);
  std::ifstream ein(exact);
  REQUIRE(std::getline(ein, line));
  CHECK(line == "x,rho,u,p,e");
  rows = 0;
  double x_first = 0, x_last = 0;
  while (std::getline(ein, line)) {
    const double x = std::stod(line.substr(0, line.find(',')));
    (rows == 0 ? x_first : x_last) = x;
    ++rows;
  }
  CHECK(rows == 11);
  CHECK(x_first == 0.0);
  CHECK(x_last == 1.0);
  CHECK_THROWS_AS(sph::validation::write_exact_csv(exact, sod, t, 0.0, 1.0, 1),
                  std::invalid_argument);
  CHECK_THROWS_AS(sph::validation::write_exact_csv(dir / "no_such_dir" / "x.csv", sod, t, 0, 1),
                  std::runtime_error);
  fs::remove_all(dir);
}
