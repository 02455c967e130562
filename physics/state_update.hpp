#pragma once
// Per-particle updates that are not pair terms: the EOS over the particle
// table, the time step, conservation totals and the finiteness check.
#include <algorithm>
#include <cmath>
#include <cstddef>
#include <limits>
#include <optional>
#include <string>
#include <variant>
#include <vector>

#include "physics/eos.hpp"
#include "physics/particles.hpp"
#include "physics/spall.hpp"

namespace sph::physics {

/// Pressure and sound speed of every particle from its material's EOS, then
/// the material's spall cut-off (physics/spall.hpp) if it has one. The
/// variant is visited once per material, so the per-particle loop is a direct
/// call the compiler can inline.
template <int Dim>
void update_eos(Particles<Dim>& p, const std::vector<EquationOfState>& eos_of_material,
                const std::vector<SpallCutoff>& spall_of_material = {}) {
  const std::size_t n = p.real();
  // One parallel region; each material's loop is split statically and the
  // threads go on to the next material without waiting (nowait), so a
  // thread's share is its half of the table whichever materials fill it.
#pragma omp parallel
  for (std::size_t k = 0; k < eos_of_material.size(); ++k) {
    const SpallCutoff spall = k < spall_of_material.size() ? spall_of_material[k] : SpallCutoff{};
    const bool cut = spall.active();
    std::visit(
        [&](const auto& eos) {
#pragma omp for schedule(static) nowait
          for (std::size_t i = 0; i < n; ++i) {
            if (p.material[i] != static_cast<std::int64_t>(k)) continue;
            const EosState s = eos(p.rho[i], p.e[i]);
            p.pressure[i] = cut ? spall.apply(s.pressure, p.failed[i]) : s.pressure;
            p.sound_speed[i] = s.sound_speed;
          }
        },
        eos_of_material[k]);
  }
}

/// The paper's time step dt = C min_i h_i / (c_i + v_max), v_max = max_i |v_i|.
template <int Dim>
double courant_time_step(const Particles<Dim>& p, double courant) {
  const std::size_t n = p.real();
  double v2_max = 0.0;
#pragma omp parallel for reduction(max : v2_max) schedule(static)
  for (std::size_t i = 0; i < n; ++i) v2_max = std::max(v2_max, p.v[i].squaredNorm());
  const double v_max = std::sqrt(v2_max);
  double dt = std::numeric_limits<double>::infinity();
#pragma omp parallel for reduction(min : dt) schedule(static)
  for (std::size_t i = 0; i < n; ++i) dt = std::min(dt, p.h[i] / (p.sound_speed[i] + v_max));
  return courant * dt;
}

template <int Dim>
struct Totals {
  double mass = 0.0;
  Eigen::Matrix<double, Dim, 1> momentum = Eigen::Matrix<double, Dim, 1>::Zero();
  double kinetic_energy = 0.0;
  double internal_energy = 0.0;
  double energy() const { return kinetic_energy + internal_energy; }
};

/// Conserved totals, summed serially in the table's order (reproducible for
/// any thread count; the order changes when the table is reordered).
template <int Dim>
Totals<Dim> totals(const Particles<Dim>& p) {
  Totals<Dim> t;
  for (std::size_t i = 0; i < p.real(); ++i) {
    t.mass += p.m[i];
    t.momentum += p.m[i] * p.v[i];
    t.kinetic_energy += 0.5 * p.m[i] * p.v[i].squaredNorm();
    t.internal_energy += p.m[i] * p.e[i];
  }
  return t;
}

/// A particle whose state is not finite (or whose density is not positive),
/// with the offending field.
struct BadParticle {
  std::size_t index;
  std::string field;
  double value;
};

/// Particle i's first bad field, if any.
template <int Dim>
std::optional<BadParticle> bad_field(const Particles<Dim>& p, std::size_t i) {
  for (int a = 0; a < Dim; ++a) {
    if (!std::isfinite(p.x[i][a])) return BadParticle{i, "position", p.x[i][a]};
    if (!std::isfinite(p.v[i][a])) return BadParticle{i, "velocity", p.v[i][a]};
  }
  if (!(p.rho[i] > 0.0) || !std::isfinite(p.rho[i])) return BadParticle{i, "density", p.rho[i]};
  if (!std::isfinite(p.e[i])) return BadParticle{i, "specific_internal_energy", p.e[i]};
  if (!(p.h[i] > 0.0) || !std::isfinite(p.h[i])) return BadParticle{i, "smoothing_length", p.h[i]};
  if (!std::isfinite(p.pressure[i])) return BadParticle{i, "pressure", p.pressure[i]};
  if (!std::isfinite(p.sound_speed[i])) return BadParticle{i, "sound_speed", p.sound_speed[i]};
  return std::nullopt;
}

template <int Dim>
std::optional<BadParticle> find_bad_particle(const Particles<Dim>& p) {
  // The bad particle with the smallest id, found on all threads (min:
  // thread-independent; by id, so the report does not depend on where the
  // reordering of the table has put the particle).
  const std::size_t n = p.real();
  std::int64_t first = std::numeric_limits<std::int64_t>::max();
#pragma omp parallel for schedule(static) reduction(min : first)
  for (std::size_t i = 0; i < n; ++i)
    if (p.id[i] < first && bad_field(p, i)) first = p.id[i];
  for (std::size_t i = 0; i < n; ++i)
    if (p.id[i] == first) return bad_field(p, i);
  return std::nullopt;
}

}  // namespace sph::physics
