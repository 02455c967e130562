#pragma once
// The Rayleigh-Taylor instability (Buruchenko 2002 §1.2) measured over a run:
// the seeded mode's amplitude against time, its linear growth rate against
// sqrt(A k g), and the interface extent. Shared by rt_report and its test.
//
// Amplitude: the mass-weighted projection of v_y on cos(k x) over the band
// |y - y0| < lambda/2 (validation/rt_measure.hpp), sampled every interval.
// Linear phase, fixed before the run from the lattice and the wavelength: the
// interface displacement xi = a / sigma_theory between half a particle
// spacing (below it the SPH contact has not moved by a resolvable amount) and
// 5 % of the wavelength (beyond it the mode is non-linear); sigma is the
// least-squares slope of ln a over the samples in that window.
#include <filesystem>
#include <vector>

#include "src/deck.hpp"
#include "validation/rt_measure.hpp"

namespace sph::validation {

struct RtSample {
  double t = 0, amplitude = 0, vertical_kinetic_energy = 0;
  InterfaceExtent extent;  ///< robust spike and bubble
  double max_speed = 0;
};

struct RtHistory {
  std::vector<RtSample> samples;
  double k = 0, g = 0, rho_heavy = 0, rho_light = 0, spacing = 0;
  double sigma_theory = 0;
  double a_lo = 0, a_hi = 0;  ///< the linear-phase window in amplitude
  GrowthFit fit;              ///< valid when fitted
  bool fitted = false;
  long cycles = 0;
};

/// Run an RT deck (heavy = material 0 above the contact, light below; gravity
/// along -y) to its end, sampling every `interval`; particle CSVs at
/// `picture_times` go to `pictures`.
RtHistory measure_rt(const driver::Deck& deck, double interval, const std::vector<double>& picture_times,
                     const std::filesystem::path& pictures);

}  // namespace sph::validation
