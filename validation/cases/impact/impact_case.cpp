#include "validation/cases/impact/impact_case.hpp"

#include <omp.h>

#include <algorithm>
#include <cstdio>
#include <stdexcept>

#include "physics/state_update.hpp"
#include "src/run.hpp"
#include "validation/case_run.hpp"

namespace sph::validation {

ImpactHistory measure_impact(const driver::Deck& deck, const std::vector<double>& times,
                             const std::filesystem::path& pictures, const ImpactOptions& options) {
  ImpactHistory h;
  h.geometry = impact_geometry(deck);
  const ImpactAxis axis(h.geometry.axis_direction);
  driver::with_simulation<2>(deck, [&](auto& sim) {
    const auto& p = sim.particles();
    auto axial_momentum = [&](const physics::Totals<2>& tot) {
      return tot.momentum[0] * axis.a[0] + tot.momentum[1] * axis.a[1];
    };
    const auto start = physics::totals(p);
    h.energy_start = start.energy();
    h.momentum_start = axial_momentum(start);
    const double wall0 = omp_get_wtime();
    for (double t : times) {
      if (t > deck.end_time * (1 + 1e-12)) throw std::invalid_argument("measure_impact: a time beyond the deck's end");
      sim.advance_to(t);
      if (const auto bad = physics::find_bad_particle(p))
        throw std::runtime_error("measure_impact: bad state before t = " + std::to_string(t) + ": particle id " +
                                 std::to_string(p.id[bad->index]) + ", " + bad->field + " = " + std::to_string(bad->value));
      const Arrays2D a = arrays_of(p);
      ImpactSample s = measure_snapshot(h.geometry, t, a.x, a.y, a.vx, a.vy, a.m, a.id, options);
      s.failed = static_cast<std::size_t>(std::count_if(p.failed.begin(), p.failed.begin() + p.real(), [](double f) { return f != 0.0; }));
      s.two_materials = h.geometry.projectile_material != h.geometry.plate_material;
      if (s.two_materials)
        s.interface = interface_quality(a.x, a.y, a.material, h.geometry.projectile_material,
                                        h.geometry.plate_material, 2.0 * h.geometry.h);
      h.samples.push_back(s);
      if (!pictures.empty()) {
        char name[64];
        std::snprintf(name, sizeof name, "particles_%.4gus.csv", t * 1e6);
        std::FILE* f = std::fopen((pictures / name).c_str(), "w");
        if (!f) throw std::runtime_error("cannot write " + (pictures / name).string());
        std::fprintf(f, "x,y,vx,vy,density,pressure,material,body,failed\n");
        for (std::size_t i = 0; i < p.real(); ++i) {
          const int body = a.id[i] >= h.geometry.plate_id_begin && a.id[i] < h.geometry.plate_id_end ? 1 : 0;
          std::fprintf(f, "%.7g,%.7g,%.6g,%.6g,%.6g,%.6g,%lld,%d,%g\n", a.x[i], a.y[i], a.vx[i], a.vy[i], p.rho[i],
                       p.pressure[i], static_cast<long long>(p.material[i]), body, p.failed[i]);
        }
        if (std::fclose(f) != 0) throw std::runtime_error("cannot write " + (pictures / name).string());
      }
    }
    h.wall_seconds = omp_get_wtime() - wall0;
    h.cycles = sim.step();
    const auto end = physics::totals(p);
    h.energy_end = end.energy();
    h.momentum_end = axial_momentum(end);
    return 0;
  });
  return h;
}

}  // namespace sph::validation
