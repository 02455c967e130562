#pragma once
// The explosion in a gas disk (Buruchenko 2002 §1.4) against the cylindrical
// Sedov–Taylor solution, shared by explosion_report and its test.
//
// Shock radius over 32 sectors: the half-rise radius (the middle of the
// SPH-smeared jump) and the peak radius, both from validation/blast_measure.hpp.
// Roundness: (max - min)/mean and rms/mean of the per-sector radii.
#include <filesystem>
#include <vector>

#include "src/deck.hpp"
#include "validation/blast_measure.hpp"
#include "validation/sedov.hpp"

namespace sph::validation {

struct BlastSample {
  double t = 0;
  double exact_radius = 0;      ///< Sedov R(t)
  ShockRadius half_rise;        ///< per-sector half-rise radii, statistics
  ShockRadius peak;             ///< per-sector peak radii, statistics
  double density_l1 = 0;        ///< mean |rho_bin - rho_exact| over r in [0, 1.2 R], / exact peak
  RadialProfile profile;        ///< azimuthal means
};

struct BlastHistory {
  std::vector<BlastSample> samples;
  double energy = 0, gamma = 1.4;
  long cycles = 0;
  double energy_start = 0, energy_end = 0;
};

/// Run an explosion deck (ideal gas, centre at the origin) to each of `times`
/// and measure; particle CSVs at `picture_times` go to `pictures`.
BlastHistory measure_blast(const driver::Deck& deck, const std::vector<double>& times,
                           const std::vector<double>& picture_times, const std::filesystem::path& pictures);

}  // namespace sph::validation
