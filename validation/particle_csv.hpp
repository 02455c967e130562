#pragma once
// The real particles of a run as CSV (x, y, vx, vy, density, pressure, e, h,
// material, id), for the validation reports' plots.
#include <cstdio>
#include <filesystem>
#include <stdexcept>

#include "physics/particles.hpp"

namespace sph::validation {

template <int Dim>
void write_particles_csv(const std::filesystem::path& file, const physics::Particles<Dim>& p) {
  static_assert(Dim == 2, "2D reports");
  std::FILE* f = std::fopen(file.c_str(), "w");
  if (!f) throw std::runtime_error("cannot write " + file.string());
  std::fprintf(f, "x,y,vx,vy,density,pressure,specific_internal_energy,smoothing_length,material,id\n");
  for (std::size_t i = 0; i < p.real(); ++i)
    std::fprintf(f, "%.9g,%.9g,%.9g,%.9g,%.9g,%.9g,%.9g,%.9g,%lld,%lld\n", p.x[i][0], p.x[i][1], p.v[i][0], p.v[i][1],
                 p.rho[i], p.pressure[i], p.e[i], p.h[i], static_cast<long long>(p.material[i]),
                 static_cast<long long>(p.id[i]));
  if (std::fclose(f) != 0) throw std::runtime_error("cannot write " + file.string());
}

}  // namespace sph::validation
