#pragma once
// The expanding tube (cases/expanding_tube.toml): a 2D "rings" block (the
// tube's cross-section in plane strain) given v_r = C / r expands against its
// hoop stress and fractures by the Johnson-Cook damage model.
//
// The uniform-tube bound. While the wall deforms uniformly, a material point
// that started at r0 and is at r has eps_thetatheta = -eps_rr = ln(r / r0),
// eps_zz = 0 (incompressible plane strain), so its equivalent strain is
//   (U1) eps_eq = (2 / sqrt 3) ln(r / r0),  eps_dot_eq = (2 / sqrt 3) v_r / r,
// and at the free bore (sigma_rr = 0, sigma_zz = sigma_thetatheta / 2) the
// stress triaxiality is
//   (U2) sigma* = sigma_m / sigma_eq = 1 / sqrt 3.
// With the plastic work as heat, dT = Y d eps_eq / (rho0 c_v) (the code's
// T = T_room + e / c_v, (S8)), and Y the Johnson-Cook flow stress (S7), the
// damage of a bore point is
//   (U3) D = int d eps_eq / eps_f(1/sqrt 3, eps_dot_eq, T*)  (JC 1985 (D1)-(D2)),
// integrated here along the run's own bore kinematics (its mean radius and
// radial velocity, sampled; past the run's end the bore coasting at its last
// velocity), written apart from physics/damage.hpp. D = 1
// gives the bore radius at which a uniformly deforming tube fractures. A real
// (or simulated) tube necks before that and fractures earlier at the neck, so
// it is an upper bound of the first-fracture radius, not its value; it is
// reached only if the wall stays uniform to the end.
//
// Measured every `every` cycles: the bore (the particles laid within one ring
// spacing of the inner radius) and its mean radial velocity; the mid wall's (the particles laid
// in 0.35-0.65 of the wall) plastic strain over (U1) of each of its particles (median); the bore's
// triaxiality -P / Y (median over intact bore particles); the failed count.
// The first fracture: the first sample with >= 1 % of the particles failed.
#include <cstddef>
#include <vector>

#include "src/deck.hpp"

namespace sph::validation {

struct TubeMeasurement {
  std::vector<double> t, bore_radius, bore_velocity;    ///< [s], [m], [m/s]
  std::vector<double> bore_triaxiality;                 ///< median -P/Y of the intact bore particles
  std::vector<double> mid_strain_ratio;                 ///< median eps_p / (U1) of the mid wall
  std::vector<double> failed_fraction, uniform_damage;  ///< the run's; (U3) along its bore
  double bore_radius0 = 0;                              ///< the bore's mean radius at the start [m]
  double fracture_radius = 0;                           ///< bore radius at the first fracture (0: none in the run) [m]
  double fracture_time = 0;                             ///< [s]
  double fracture_strain = 0;                           ///< median eps_p of the failed particles at the first fracture
  double uniform_fracture_radius = 0;                   ///< (U3) = 1 along the run's bore [m]
  double uniform_fracture_strain = 0;                   ///< (U1) at that radius
  bool uniform_extrapolated = false;  ///< (U3) reached only past the run's end, the bore coasting at its last speed
  double triaxiality_before = 0;      ///< median over the samples before the first fracture of bore_triaxiality
  double mid_strain_before = 0;       ///< median over the samples before the first fracture of mid_strain_ratio
  double failed_end = 0;              ///< failed fraction at the end
  std::size_t pieces = 0;             ///< pieces at the end (link 1.5 ring spacings)
  long cycles = 0;
};

/// Runs the deck to `end_time` (the deck's when 0). Throws std::invalid_argument
/// unless block 0 is a 2D "rings" block of a material with Johnson-Cook strength and damage.
TubeMeasurement measure_tube(const driver::Deck& deck, double end_time = 0, long every = 20);

/// The deck with `across` particle rings across the wall (ring and arc spacing, h in proportion).
driver::Deck tube_resolution(const driver::Deck& deck, int across);

}  // namespace sph::validation
