// The impact observables (see impact_observables.hpp), moved here from
// validation/cases/impact/impact_case.cpp so the run's history measures with them.
#include "src/impact_observables.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>

namespace sph::driver {

namespace {

double norm2(const std::vector<double>& v) { return std::hypot(v.at(0), v.at(1)); }

long block_particles(const BlockSpec& b) {
  long n = 1;
  for (long c : b.count) n *= c;
  return n;
}

}  // namespace

ImpactGeometry impact_geometry(const Deck& deck) {
  if (deck.dimension != 2) throw std::invalid_argument("impact_geometry: a 2D deck is needed");
  ImpactGeometry g;
  bool have_projectile = false, have_plate = false;
  for (std::size_t k = 0; k < deck.blocks.size(); ++k) {
    const auto& b = deck.blocks[k];
    if (b.shape != "lattice")
      throw std::invalid_argument("impact_geometry: block " + std::to_string(k) + " is not a lattice");
    const bool moving = !b.velocity.empty() && norm2(b.velocity) > 0.0;
    if (moving && !have_projectile) g.projectile_block = k, have_projectile = true;
    if (!moving && !have_plate) g.plate_block = k, have_plate = true;
  }
  if (!have_projectile || !have_plate)
    throw std::invalid_argument(
        "impact_geometry: the deck needs a moving block (projectile) and a block at rest (plate)");
  const auto& projectile = deck.blocks[g.projectile_block];
  g.speed = norm2(projectile.velocity);
  g.axis_direction = {projectile.velocity[0] / g.speed, projectile.velocity[1] / g.speed};
  const validation::ImpactAxis axis(g.axis_direction);

  const auto& plate = deck.blocks[g.plate_block];
  if (plate.rotation != 0.0) throw std::invalid_argument("impact_geometry: a rotated plate is not supported");
  const double x0 = plate.lower[0], y0 = plate.lower[1];
  const double x1 = x0 + plate.cell[0] * plate.count[0], y1 = y0 + plate.cell[1] * plate.count[1];
  double s_min = std::numeric_limits<double>::infinity(), s_max = -s_min, l_min = s_min, l_max = -s_min;
  for (double x : {x0, x1})
    for (double y : {y0, y1}) {
      s_min = std::min(s_min, axis.axial(x, y));
      s_max = std::max(s_max, axis.axial(x, y));
      l_min = std::min(l_min, axis.lateral(x, y));
      l_max = std::max(l_max, axis.lateral(x, y));
    }
  g.front_face = s_min;
  g.rear_face = s_max;
  g.plate_thickness = s_max - s_min;
  g.lateral_min = l_min;
  g.lateral_max = l_max;
  // the projectile's centre line
  const double px = projectile.lower[0] + 0.5 * projectile.cell[0] * projectile.count[0];
  const double py = projectile.lower[1] + 0.5 * projectile.cell[1] * projectile.count[1];
  g.axis_lateral = axis.lateral(px, py);
  g.plate_spacing = std::max(plate.cell[0], plate.cell[1]);
  g.h = plate.smoothing_length;
  for (std::size_t k = 0; k < g.plate_block; ++k) g.plate_id_begin += block_particles(deck.blocks[k]);
  g.plate_id_end = g.plate_id_begin + block_particles(plate);
  g.projectile_material = static_cast<std::int64_t>(projectile.material);
  g.plate_material = static_cast<std::int64_t>(plate.material);
  return g;
}

ImpactSample measure_snapshot(const ImpactGeometry& g, double t, const std::vector<double>& x,
                              const std::vector<double>& y, const std::vector<double>& vx,
                              const std::vector<double>& vy, const std::vector<double>& m,
                              const std::vector<std::int64_t>& id, const ImpactOptions& options) {
  const validation::ImpactAxis axis(g.axis_direction);
  ImpactSample s;
  s.t = t;
  validation::CloudOptions cloud;
  cloud.slab = 2.0 * g.h;
  s.cloud = validation::measure_debris_cloud(x, y, vx, vy, m, axis, g.rear_face, cloud);
  const auto debris = validation::debris_particles(x, y, axis, g.rear_face);
  s.front_vertex = validation::front_dense(x, y, axis, debris, options.front_radius_h * g.h, options.front_neighbours);
  s.length_vertex = s.front_vertex - g.rear_face;
  s.velocity_vertex = std::isfinite(s.front_vertex)
                          ? validation::front_velocity_slab(x, y, vx, vy, m, axis, debris, s.front_vertex, 2.0 * g.h)
                          : validation::SlabVelocity{std::numeric_limits<double>::quiet_NaN(), 0.0, 0};
  std::vector<std::size_t> plate;
  for (std::size_t i = 0; i < id.size(); ++i)
    if (id[i] >= g.plate_id_begin && id[i] < g.plate_id_end) plate.push_back(i);
  validation::HoleOptions hole;
  hole.bin = 2.0 * g.plate_spacing;
  hole.tolerance = g.plate_thickness;
  hole.axis_lateral = g.axis_lateral;
  s.hole = validation::plate_hole(x, y, axis, plate, g.front_face, g.rear_face, g.lateral_min, g.lateral_max, hole);
  return s;
}

}  // namespace sph::driver
