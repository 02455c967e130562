#pragma once
// Per-particle updates that are not pair terms: the EOS over the particle
// table, the time step, conservation totals and the finiteness check.
#include <algorithm>
#include <cmath>
#include <cstddef>
#include <limits>
#include <optional>
#include <string>
#include <type_traits>
#include <variant>
#include <vector>

#include "physics/eos.hpp"
#include "physics/eos_rows.hpp"
#include "physics/particles.hpp"
#include "physics/spall.hpp"

namespace sph::physics {

/// Pressure and sound speed of every particle from its material's EOS, then
/// the material's spall cut-off (physics/spall.hpp) if it has one (a failed
/// particle of a material without one, failed by damage, gets max(P, 0)); `dt` is
/// the step this evaluation ends (0 for one inside a step), which advances
/// the cut-off's clock of a particle in tension by dt c / h. The variant is
/// visited once per material, so the per-particle loop is a direct call the
/// compiler can inline.
template <int Dim>
void update_eos(Particles<Dim>& p, const std::vector<EquationOfState>& eos_of_material,
                const std::vector<SpallCutoff>& spall_of_material = {}, double dt = 0.0) {
  const std::size_t n = p.real();
  // One parallel region; each material's loop is split statically and the
  // threads go on to the next material without waiting (nowait), so a
  // thread's share is its half of the table whichever materials fill it.
  // Where the CPU can, the EOS takes a chunk 8 particles at a time
  // (physics/eos_rows.hpp: bitwise the scalar EOS) before the cut-off takes
  // its particles one by one; elsewhere both go particle by particle.
  constexpr std::size_t chunk = 512;
  const std::size_t chunks = (n + chunk - 1) / chunk;
  const bool vectorised = eos_vector_rows_supported();
#pragma omp parallel
  for (std::size_t k = 0; k < eos_of_material.size(); ++k) {
    const SpallCutoff spall = k < spall_of_material.size() ? spall_of_material[k] : SpallCutoff{};
    const bool cut = spall.active();
    const auto mine = static_cast<std::int64_t>(k);
    std::visit(
        [&](const auto& eos) {
#pragma omp for schedule(static) nowait
          for (std::size_t c = 0; c < chunks; ++c) {
            const std::size_t first = c * chunk, last = std::min(n, first + chunk);
            bool packed = false;  // the chunk's EOS done by the 8-lane rows
            if constexpr (has_eos_vector_rows())
              if (vectorised) {
                eos_vector_rows(eos, p.rho.data(), p.e.data(), p.material.data(), mine, first, last, p.pressure.data(),
                                p.sound_speed.data());
                packed = true;
              }
            for (std::size_t i = first; i < last; ++i) {
              if (p.material[i] != mine) continue;
              if (!packed) {
                const EosState s = eos(p.rho[i], p.e[i]);
                p.pressure[i] = s.pressure, p.sound_speed[i] = s.sound_speed;
              }
              // A failed particle (by the cut-off or the damage model, physics/damage.hpp) takes no tension.
              p.pressure[i] = spall.apply(p.pressure[i], p.failed[i], p.spall_clock[i],
                                          cut ? dt * p.sound_speed[i] / p.h[i] : 0.0);
            }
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

/// A particle whose state is not finite (or whose density or smoothing
/// length is not positive), with the offending field.
/// Floors a deck may set per material (material.energy_floor,
/// material.density_floor): after each step a specific internal energy or a
/// density below its floor is raised to it, where without one the run stops
/// (find_bad_particle: e < 0, rho <= 0). Raising e adds energy the equations
/// did not make; the run counts the values raised.
struct StateFloor {
  double energy = -std::numeric_limits<double>::infinity();   ///< [J/kg]; -inf: none
  double density = -std::numeric_limits<double>::infinity();  ///< [kg/m^3]; -inf: none
  bool any() const {
    return energy > -std::numeric_limits<double>::infinity() || density > -std::numeric_limits<double>::infinity();
  }
};

/// Raise the real particles' e and rho to their material's floors; returns
/// how many values were raised.
template <int Dim>
std::size_t apply_floors(Particles<Dim>& p, const std::vector<StateFloor>& floor_of_material) {
  const std::size_t n = p.real();
  std::size_t raised = 0;
#pragma omp parallel for schedule(static) reduction(+ : raised)
  for (std::size_t i = 0; i < n; ++i) {
    const StateFloor& f = floor_of_material[static_cast<std::size_t>(p.material[i])];
    if (p.e[i] < f.energy) p.e[i] = f.energy, ++raised;
    if (p.rho[i] < f.density) p.rho[i] = f.density, ++raised;
  }
  return raised;
}

struct BadParticle {
  std::size_t index;
  std::string field;
  double value;
};

/// The fields the finiteness check walks: every field written to snapshots
/// and every integrated, derived or history field (not the rates, the
/// half-step values or the labels that are not written).
constexpr bool checked_for_finiteness(const FieldInfo& f) {
  return f.output || f.role == Role::integrated || f.role == Role::derived || f.role == Role::history;
}

/// Whether one value of a field is bad: a real number (each component of a
/// vector or tensor) not finite, or not > 0 in a field declared positive.
/// Integer labels are never bad. The bad component goes to `bad`.
inline bool bad_value(double x, bool positive, double& bad) {
  if (std::isfinite(x) && (!positive || x > 0.0)) return false;
  bad = x;
  return true;
}
template <class T>
bool bad_value(const T& value, bool positive, double& bad) {
  if constexpr (std::is_same_v<T, std::int64_t>) {
    return false;
  } else {
    for (int k = 0; k < static_cast<int>(value.size()); ++k)
      if (bad_value(value.data()[k], positive, bad)) return true;
    return false;
  }
}

/// Particle i's first bad field in the table's order, if any.
template <int Dim>
std::optional<BadParticle> bad_field(const Particles<Dim>& p, std::size_t i) {
  std::optional<BadParticle> found;
  p.for_each_field([&](const FieldInfo& info, const auto& field) {
    double value = 0.0;
    if (!found && checked_for_finiteness(info) && bad_value(field[i], info.positive, value))
      found = BadParticle{i, info.name, value};
  });
  return found;
}

template <int Dim>
std::optional<BadParticle> find_bad_particle(const Particles<Dim>& p) {
  // The bad particle with the smallest id, found on all threads (min:
  // thread-independent; by id, so the report does not depend on where the
  // reordering of the table has put the particle). One parallel region; each
  // checked field is one loop split statically, the threads going on to the
  // next field without waiting.
  const std::size_t n = p.real();
  std::int64_t first = std::numeric_limits<std::int64_t>::max();
#pragma omp parallel reduction(min : first)
  {
    p.for_each_field([&](const FieldInfo& info, const auto& field) {
      if (!checked_for_finiteness(info)) return;
      const bool positive = info.positive;
#pragma omp for schedule(static) nowait
      for (std::size_t i = 0; i < n; ++i) {
        double value = 0.0;
        if (bad_value(field[i], positive, value) && p.id[i] < first) first = p.id[i];
      }
    });
  }
  if (first == std::numeric_limits<std::int64_t>::max()) return std::nullopt;
  for (std::size_t i = 0; i < n; ++i)
    if (p.id[i] == first) return bad_field(p, i);
  return std::nullopt;
}

/// The real particle with the smallest id whose specific internal energy is
/// below 0 in a material where e counts from absolute zero
/// (EquationOfState's energy_from_zero: an ideal gas, whose pressure
/// (gamma - 1) rho e would be a tension), if any. Where e counts from a
/// reference state (Mie-Gruneisen: cooling below it on expansion; the
/// isothermal fluids, whose pressure ignores it) e < 0 is a state, not a fault.
template <int Dim>
std::optional<BadParticle> find_negative_energy(const Particles<Dim>& p, const std::vector<char>& energy_from_zero) {
  const std::size_t n = p.real();
  std::int64_t first = std::numeric_limits<std::int64_t>::max();
#pragma omp parallel for schedule(static) reduction(min : first)
  for (std::size_t i = 0; i < n; ++i)
    if (p.e[i] < 0.0 && energy_from_zero[static_cast<std::size_t>(p.material[i])] && p.id[i] < first) first = p.id[i];
  if (first == std::numeric_limits<std::int64_t>::max()) return std::nullopt;
  for (std::size_t i = 0; i < n; ++i)
    if (p.id[i] == first) return BadParticle{i, "specific_internal_energy", p.e[i]};
  return std::nullopt;
}

}  // namespace sph::physics
