#pragma once
// Figures of merit for the cumulative jet from an oblique plate collision with a
// rigid wall (notes §4). The wall is a straight line; t_hat is its direction,
// pointing the way the jet runs (it need not be normalised - it is normalised
// here; a zero vector throws std::invalid_argument).
//
// Pure functions on plain per-particle arrays; no dependency on the engine.
#include <array>
#include <cstddef>
#include <vector>

namespace sph::validation {

using Vec2 = std::array<double, 2>;

/// Indices of the jet particles: those whose velocity component along the wall,
/// v . t_hat, is strictly greater than the collision-point speed V_c.
///
/// Rationale: in the steady BMPT picture the plate material leaves the
/// stagnation point either as the jet, at V_c + V1 along the wall, or as the
/// slug, at V_c - V1; the unshocked plate moves along the wall at U sin(beta) <
/// V_c. So "moving along the wall faster than the collision point" selects
/// exactly the jet. x, y are only size-checked (the criterion is kinematic, not
/// spatial). Throws std::invalid_argument for mismatched sizes or a zero t_hat.
std::vector<std::size_t> jet_particles(const std::vector<double>& x, const std::vector<double>& y,
                                       const std::vector<double>& vx, const std::vector<double>& vy,
                                       Vec2 t_hat, double V_c);

/// Along-wall speed v . t_hat statistics over the particles listed in `jet`.
/// With an empty list count = 0 and max = min = mean = NaN. An index out of
/// range throws std::out_of_range.
struct JetVelocity {
  double max = 0, min = 0, mean = 0;
  std::size_t count = 0;
};
JetVelocity jet_velocity(const std::vector<double>& vx, const std::vector<double>& vy, Vec2 t_hat,
                         const std::vector<std::size_t>& jet);

/// Steady Birkhoff-MacDougall-Pugh-Taylor (1948) values for a plate moving at
/// speed U normal to itself and meeting the wall at angle beta (radians, in
/// (0, pi), otherwise std::invalid_argument):
///   V_c   = U / sin(beta)      collision-point speed along the wall
///   V1    = U cot(beta)        inflow speed in the collision-point frame
///   V_jet = V_c + V1 = U cot(beta/2)
///   V_slug= V_c - V1 = U tan(beta/2)
///   jet_mass_fraction = (1 - cos beta)/2 = sin^2(beta/2)
struct BmptJet {
  double V_c = 0, V1 = 0, V_jet = 0, V_slug = 0, jet_mass_fraction = 0;
};
BmptJet bmpt_theory(double U, double beta_rad);

}  // namespace sph::validation
