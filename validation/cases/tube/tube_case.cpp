#include "validation/cases/tube/tube_case.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "src/run.hpp"
#include "validation/cases/plate/solid_measures.hpp"

namespace sph::validation {

namespace {

double median(std::vector<double> v) {
  if (v.empty()) return 0.0;
  const auto mid = v.begin() + static_cast<std::ptrdiff_t>(v.size() / 2);
  std::nth_element(v.begin(), mid, v.end());
  return *mid;
}

/// (U3) along a bore path, from the deck's Johnson-Cook constants (the strength and fracture
/// laws written out again here, not taken from physics/).
class UniformTube {
 public:
  UniformTube(const physics::Strength& s, double rho0) : s_(s), rho0_(rho0) {}
  /// Advances the bore from radius r to r_next over dt; returns D.
  double advance(double r, double r_next, double dt) {
    const double d_eps = 2.0 / std::sqrt(3.0) * std::log(r_next / r);  // (U1)
    if (d_eps <= 0.0 || dt <= 0.0) return D_;
    const double rate = std::max(d_eps / dt / s_.reference_strain_rate, 1.0);
    const double T_star = std::clamp((T_ - s_.room_temperature) / (s_.melting_temperature - s_.room_temperature), 0.0,
                                     1.0);
    const double Y = (s_.yield_stress + s_.hardening_modulus * std::pow(eps_, s_.hardening_exponent)) *
                     (1.0 + s_.strain_rate_coefficient * std::log(rate)) *
                     (1.0 - std::pow(T_star, s_.thermal_softening_exponent));
    const physics::Damage& d = s_.damage;
    const double eps_f = (d.d1 + d.d2 * std::exp(d.d3 / std::sqrt(3.0))) * (1.0 + d.d4 * std::log(rate)) *
                         (1.0 + d.d5 * T_star);  // (U2), (U3)
    D_ += eps_f > 0.0 ? d_eps / eps_f : 1.0;
    eps_ += d_eps;
    T_ += Y * d_eps / (rho0_ * s_.specific_heat);
    return D_;
  }
  double strain() const { return eps_; }

 private:
  physics::Strength s_;
  double rho0_, eps_ = 0.0, D_ = 0.0;
  double T_ = s_.room_temperature;
};

}  // namespace

TubeMeasurement measure_tube(const driver::Deck& deck, double end_time, long every) {
  if (deck.dimension != 2 || deck.blocks.empty() || deck.blocks[0].shape != "rings")
    throw std::invalid_argument("tube: a 2D deck whose first block is a rings block is needed");
  const driver::BlockSpec& b = deck.blocks[0];
  const physics::Strength& strength = deck.materials.at(0).strength;
  if (strength.model != physics::Strength::Model::johnson_cook || !strength.damage.active())
    throw std::invalid_argument("tube: material 0 needs strength = damage = \"johnson_cook\"");
  TubeMeasurement out;
  const double t_end = end_time > 0 ? end_time : deck.end_time;
  const double wall = b.outer_radius - b.inner_radius;
  driver::with_simulation<2>(deck, [&](auto& sim) {
    auto& p = sim.particles();
    const std::size_t n = p.real();
    const Eigen::Vector2d centre(b.centre.at(0), b.centre.at(1));
    std::vector<double> r0(n);  // by id
    for (std::size_t i = 0; i < n; ++i) r0[static_cast<std::size_t>(p.id[i])] = (p.x[i] - centre).norm();
    const auto in_bore = [&](std::int64_t id) {
      return r0[static_cast<std::size_t>(id)] < b.inner_radius + b.ring_spacing;
    };
    const auto in_mid = [&](std::int64_t id) {
      const double q = (r0[static_cast<std::size_t>(id)] - b.inner_radius) / wall;
      return q > 0.35 && q < 0.65;  // the middle ring(s) of any lattice
    };
    const std::vector<double>& eps_p = p.template field<double>("plastic_strain");
    const std::vector<double>& Y = p.template field<double>("flow_stress");
    UniformTube uniform(strength, deck.materials[0].reference_density);
    bool fractured = false;
    std::vector<double> before, mid_before;
    const auto sample = [&] {
      double r_sum = 0.0, v_sum = 0.0;
      std::size_t count = 0, failed = 0;
      std::vector<double> triaxiality, ratio, failed_strain;
      for (std::size_t i = 0; i < n; ++i) {
        const Eigen::Vector2d d = p.x[i] - centre;
        const double r = d.norm();
        if (p.failed[i] != 0.0) {
          ++failed;
          failed_strain.push_back(eps_p[i]);
        }
        if (in_bore(p.id[i])) {
          r_sum += r;
          v_sum += p.v[i].dot(d) / r;
          ++count;
          if (p.failed[i] == 0.0 && Y[i] > 0.0) triaxiality.push_back(-p.pressure[i] / Y[i]);
        }
        const double r_start = r0[static_cast<std::size_t>(p.id[i])];
        if (in_mid(p.id[i]) && r > r_start) ratio.push_back(eps_p[i] / (2.0 / std::sqrt(3.0) * std::log(r / r_start)));
      }
      const double r_bore = r_sum / static_cast<double>(count);
      if (out.t.empty()) out.bore_radius0 = r_bore;
      const double D = out.t.empty() ? 0.0 : uniform.advance(out.bore_radius.back(), r_bore, sim.time() - out.t.back());
      if (D >= 1.0 && out.uniform_fracture_radius == 0.0) {
        out.uniform_fracture_radius = r_bore;
        out.uniform_fracture_strain = uniform.strain();
      }
      out.t.push_back(sim.time());
      out.bore_radius.push_back(r_bore);
      out.bore_velocity.push_back(v_sum / static_cast<double>(count));
      out.bore_triaxiality.push_back(median(triaxiality));
      out.mid_strain_ratio.push_back(median(ratio));
      out.failed_fraction.push_back(static_cast<double>(failed) / static_cast<double>(n));
      out.uniform_damage.push_back(D);
      if (!fractured && out.failed_fraction.back() >= 0.01) {
        fractured = true;
        out.fracture_radius = r_bore;
        out.fracture_time = sim.time();
        out.fracture_strain = median(failed_strain);
        out.triaxiality_before = median(before);
        out.mid_strain_before = median(mid_before);
      }
      if (!fractured && out.t.size() > 1) {
        before.push_back(out.bore_triaxiality.back());
        mid_before.push_back(out.mid_strain_ratio.back());
      }
    };
    sample();
    while (sim.time() < t_end * (1.0 - 1e-14)) {
      sim.advance(std::min(sim.time_step(), t_end - sim.time()));
      if (sim.step() % every == 0) sample();
    }
    if (!fractured) {
      out.triaxiality_before = median(before);
      out.mid_strain_before = median(mid_before);
    }
    if (out.uniform_fracture_radius == 0.0) {  // beyond the run: the bore coasting at its last velocity
      out.uniform_extrapolated = true;
      double r = out.bore_radius.back();
      const double v = std::max(out.bore_velocity.back(), 1e-3), dr = 1e-3 * out.bore_radius0;
      while (uniform.advance(r, r + dr, dr / v) < 1.0 && r < 100.0 * out.bore_radius0) r += dr;
      out.uniform_fracture_radius = r + dr;
      out.uniform_fracture_strain = uniform.strain();
    }
    out.cycles = sim.step();
    out.failed_end = out.failed_fraction.back();
    std::vector<Eigen::Vector2d> x(p.x.begin(), p.x.begin() + static_cast<std::ptrdiff_t>(n));
    out.pieces = piece_count(x, 1.5 * b.ring_spacing * out.bore_radius.back() / out.bore_radius0);
    return 0;
  });
  return out;
}

driver::Deck tube_resolution(const driver::Deck& deck, int across) {
  driver::Deck d = deck;
  driver::BlockSpec& b = d.blocks.at(0);
  const double old = b.ring_spacing, dp = (b.outer_radius - b.inner_radius) / across;
  b.ring_spacing = b.arc_spacing = b.spacing = dp;
  b.smoothing_length *= dp / old;
  return d;
}

}  // namespace sph::validation
