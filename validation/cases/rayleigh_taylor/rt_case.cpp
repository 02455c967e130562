#include "validation/cases/rayleigh_taylor/rt_case.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <stdexcept>

#include "physics/state_update.hpp"
#include "src/run.hpp"
#include "validation/case_run.hpp"
#include "validation/particle_csv.hpp"

namespace sph::validation {

RtHistory measure_rt(const driver::Deck& deck, double interval, const std::vector<double>& picture_times,
                     const std::filesystem::path& pictures) {
  constexpr double pi = 3.14159265358979323846;
  if (deck.perturbation.kind != "rayleigh_taylor") throw std::invalid_argument("measure_rt: the deck has no RT perturbation");
  if (deck.blocks.size() < 2 || deck.gravity.size() != 2) throw std::invalid_argument("measure_rt: two blocks and 2D gravity needed");
  RtHistory h;
  const double lambda = deck.perturbation.wavelength, y0 = deck.perturbation.interface;
  h.k = 2.0 * pi / lambda;
  h.g = -deck.gravity[1];
  h.rho_heavy = deck.blocks[0].density;
  h.rho_light = deck.blocks[1].density;
  h.spacing = deck.blocks[0].spacing;
  h.sigma_theory = linear_theory_sigma(h.rho_heavy, h.rho_light, h.k, h.g);
  h.a_lo = h.sigma_theory * 0.5 * h.spacing;
  h.a_hi = h.sigma_theory * 0.05 * lambda;
  driver::with_simulation<2>(deck, [&](auto& sim) {
    const auto& p = sim.particles();
    for (long n = 0; n * interval <= deck.end_time * (1 + 1e-12); ++n) {
      const double t = n * interval;
      sim.advance_to(t);
      if (const auto bad = physics::find_bad_particle(p))
        throw std::runtime_error("measure_rt: bad state at particle id " + std::to_string(p.id[bad->index]) + ", " +
                                 bad->field);
      const auto a = arrays_of(p);
      std::vector<double> bx, bvy, bm;
      for (std::size_t i = 0; i < a.x.size(); ++i)
        if (std::abs(a.y[i] - y0) < 0.5 * lambda) bx.push_back(a.x[i]), bvy.push_back(a.vy[i]), bm.push_back(a.m[i]);
      RtSample s;
      s.t = t;
      s.amplitude = mode_amplitude_vy(bx, bvy, bm, h.k);
      s.vertical_kinetic_energy = vertical_kinetic_energy(a.vy, a.m);
      std::vector<int> material(a.material.begin(), a.material.end());
      s.extent = interface_extent(a.x, a.y, material, 0);
      for (std::size_t i = 0; i < a.x.size(); ++i) s.max_speed = std::max(s.max_speed, std::hypot(a.vx[i], a.vy[i]));
      h.samples.push_back(s);
      for (double pic : picture_times)
        if (!pictures.empty() && std::abs(t - pic) < 0.5 * interval) {
          char name[64];
          std::snprintf(name, sizeof name, "particles_%.3gs.csv", pic);
          write_particles_csv(pictures / name, p);
        }
    }
    h.cycles = sim.step();
    return 0;
  });
  std::vector<double> t, amp;
  for (const auto& s : h.samples) t.push_back(s.t), amp.push_back(s.amplitude);
  try {
    h.fit = fit_exponential_growth(t, amp, h.a_lo, h.a_hi);
    h.fitted = true;
  } catch (const std::invalid_argument&) {
    h.fitted = false;  // fewer than 3 samples in the window: the report says so
  }
  return h;
}

}  // namespace sph::validation
