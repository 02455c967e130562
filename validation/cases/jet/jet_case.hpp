#pragma once
// The cumulative-jet measurement (Buruchenko 2002 §1.3) shared by jet_report and its test.
#include <filesystem>
#include <vector>

#include "src/deck.hpp"
#include "validation/jet_measure.hpp"

namespace sph::validation {

struct JetSample {
  double t;
  JetVelocity v;  ///< along-wall velocity of the jet particles
  double median;
};

struct JetHistory {
  std::vector<JetSample> samples;
  BmptJet theory;
  double alpha_degrees = 0, U = 0;
  long cycles = 0;
};

/// Run a jet deck (block 0 the plate, rotated by the plate-wall angle, wall
/// y = 0), sampling every `sample_interval`; particle CSVs at 4, 8, 14 us go
/// to `pictures` unless it is empty.
JetHistory measure_jet(const driver::Deck& deck, double sample_interval, const std::filesystem::path& pictures);

struct JetFigures {
  double peak = 0, peak_time = 0;  ///< max jet velocity over the run
  double late_max = 0, late_median = 0;  ///< at the last sample
};

inline JetFigures summarise(const JetHistory& h) {
  JetFigures f;
  for (const auto& s : h.samples)
    if (s.v.count && s.v.max > f.peak) f.peak = s.v.max, f.peak_time = s.t;
  f.late_max = h.samples.back().v.max;
  f.late_median = h.samples.back().median;
  return f;
}

}  // namespace sph::validation
