#include "validation/explosion_case.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <variant>

#include "src/run.hpp"
#include "validation/case_run.hpp"
#include "validation/particle_csv.hpp"

namespace sph::validation {

ShockRadius half_rise_radius(const std::vector<double>& x, const std::vector<double>& y,
                             const std::vector<double>& rho, int sectors, double r_max, double bin, double ambient) {
  constexpr double pi = 3.14159265358979323846;
  const int bins = static_cast<int>(std::ceil(r_max / bin));
  std::vector<double> radii;
  for (int s = 0; s < sectors; ++s) {
    std::vector<double> sum(bins, 0.0);
    std::vector<int> count(bins, 0);
    for (std::size_t i = 0; i < x.size(); ++i) {
      const double phi = std::atan2(y[i], x[i]);
      const int sector = std::min(sectors - 1, static_cast<int>((phi + pi) / (2 * pi) * sectors));
      const double r = std::hypot(x[i], y[i]);
      if (sector != s || r >= r_max) continue;
      const int b = static_cast<int>(r / bin);
      sum[b] += rho[i];
      ++count[b];
    }
    double peak = ambient;
    for (int b = 0; b < bins; ++b)
      if (count[b]) peak = std::max(peak, sum[b] / count[b]);
    const double level = ambient + 0.5 * (peak - ambient);
    double outer_r = -1, outer_rho = ambient;
    for (int b = bins - 1; b >= 0; --b) {
      if (!count[b]) continue;
      const double r = (b + 0.5) * bin, mean = sum[b] / count[b];
      if (mean >= level) {
        radii.push_back(outer_r < 0 ? r : r + (outer_r - r) * (mean - level) / (mean - outer_rho));
        break;
      }
      outer_r = r;
      outer_rho = mean;
    }
  }
  ShockRadius out{0, 1e300, 0, 0, 0, static_cast<int>(radii.size())};
  for (double r : radii) out.mean += r, out.min = std::min(out.min, r), out.max = std::max(out.max, r);
  out.mean /= std::max<std::size_t>(1, radii.size());
  double var = 0;
  for (double r : radii) var += (r - out.mean) * (r - out.mean);
  out.spread = (out.max - out.min) / out.mean;
  out.rms_spread = std::sqrt(var / std::max<std::size_t>(1, radii.size())) / out.mean;
  return out;
}

BlastHistory measure_blast(const driver::Deck& deck, const std::vector<double>& times,
                           const std::vector<double>& picture_times, const std::filesystem::path& pictures) {
  BlastHistory h;
  h.gamma = std::get<physics::IdealGas>(deck.materials.at(0).eos).gamma;
  double rho0 = 0;
  for (const auto& b : deck.blocks) rho0 = std::max(rho0, b.density);
  driver::with_simulation<2>(deck, [&](auto& sim) {
    const auto start = physics::totals(sim.particles());
    h.energy = start.energy();
    h.energy_start = start.energy();
    const SedovSolution sedov(2, h.gamma, h.energy, rho0);
    std::vector<double> all = times;
    all.insert(all.end(), picture_times.begin(), picture_times.end());
    std::sort(all.begin(), all.end());
    all.erase(std::unique(all.begin(), all.end()), all.end());
    for (double t : all) {
      sim.advance_to(t);
      const auto a = arrays_of(sim.particles());
      if (std::find(picture_times.begin(), picture_times.end(), t) != picture_times.end() && !pictures.empty()) {
        char name[64];
        std::snprintf(name, sizeof name, "particles_%.4gms.csv", t * 1e3);
        write_particles_csv(pictures / name, sim.particles());
      }
      if (std::find(times.begin(), times.end(), t) == times.end()) continue;
      BlastSample s;
      s.t = t;
      s.exact_radius = sedov.shock_radius(t);
      s.half_rise = half_rise_radius(a.x, a.y, a.rho, 32, 1.0, 0.01, rho0);
      s.peak = shock_radius_by_angle(a.x, a.y, a.rho, 32, 1.0);
      s.profile = radial_profile(a.x, a.y, a.rho, a.vx, a.vy, 1.0, 100);
      s.density_l1 = profile_l1_relative(
          s.profile, [&](double r) { return sedov.at(r, t).rho; }, 0.0, std::min(1.0, 1.2 * s.exact_radius));
      h.samples.push_back(s);
    }
    h.cycles = sim.step();
    h.energy_end = physics::totals(sim.particles()).energy();
    return 0;
  });
  return h;
}

}  // namespace sph::validation
