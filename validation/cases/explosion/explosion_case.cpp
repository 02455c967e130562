#include "validation/cases/explosion/explosion_case.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <variant>

#include "src/run.hpp"
#include "validation/case_run.hpp"
#include "validation/particle_csv.hpp"

namespace sph::validation {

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
      s.half_rise = radius_statistics(half_rise_radii_per_sector(a.x, a.y, a.rho, 32, 1.0, 0.01, rho0));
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
