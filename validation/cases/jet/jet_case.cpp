#include "validation/cases/jet/jet_case.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "src/run.hpp"
#include "validation/case_run.hpp"
#include "validation/particle_csv.hpp"

namespace sph::validation {

JetHistory measure_jet(const driver::Deck& deck, double sample_interval, const std::filesystem::path& pictures) {
  constexpr double pi = 3.14159265358979323846;
  const double alpha = deck.blocks.at(0).rotation;  // plate-wall angle
  const double U = std::hypot(deck.blocks[0].velocity[0], deck.blocks[0].velocity[1]);
  JetHistory h;
  h.theory = bmpt_theory(U, alpha);
  h.alpha_degrees = alpha * 180.0 / pi;
  h.U = U;
  const Vec2 along{1.0, 0.0};  // the wall y = 0 of the deck, jet along +x
  driver::with_simulation<2>(deck, [&](auto& sim) {
    for (int k = 1; k * sample_interval <= deck.end_time * (1 + 1e-12); ++k) {
      const double t = k * sample_interval;
      sim.advance_to(t);
      const auto a = arrays_of(sim.particles());
      const auto jet = jet_particles(a.x, a.y, a.vx, a.vy, along, h.theory.V_c);
      JetSample s{t, jet_velocity(a.vx, a.vy, along, jet), 0.0};
      std::vector<double> speeds;
      for (std::size_t i : jet) speeds.push_back(a.vx[i]);
      if (!speeds.empty()) {
        std::nth_element(speeds.begin(), speeds.begin() + speeds.size() / 2, speeds.end());
        s.median = speeds[speeds.size() / 2];
      }
      h.samples.push_back(s);
      for (double pic : {4e-6, 8e-6, 14e-6})
        if (!pictures.empty() && std::abs(t - pic) < 0.5 * sample_interval) {
          char name[64];
          std::snprintf(name, sizeof name, "particles_%02.0fus.csv", pic * 1e6);
          write_particles_csv(pictures / name, sim.particles());
        }
    }
    h.cycles = sim.step();
    return 0;
  });
  return h;
}

}  // namespace sph::validation
