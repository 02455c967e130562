#pragma once
// The Sod shock tube validation (Buruchenko 2002 §1.1, Fig. 1): run a 1D deck
// of two gas blocks, compare the particles at the end time with the exact
// Riemann solution over [xmin, xmax] (point-sampled L1, validation-notes §1.3).
#include <filesystem>
#include <vector>

#include "src/deck.hpp"
#include "src/simulation.hpp"
#include "validation/exact_riemann.hpp"
#include "validation/profile_error.hpp"

namespace sph::validation {

struct SodRun {
  double time = 0;
  long steps = 0;
  std::vector<double> x, rho, u, p, e;
  ExactRiemann exact;
  ProfileErrors errors;       ///< L1 over [xmin, xmax]
  double momentum_start = 0, momentum_end = 0, energy_start = 0, energy_end = 0;
};

/// The exact problem a two-block ideal-gas deck poses: left and right states
/// from the blocks, the diaphragm at the right block's lower edge.
ExactRiemann riemann_problem_of(const driver::Deck& deck);

/// Run the deck (1D, two ideal-gas blocks) and measure it.
SodRun run_sod(const driver::Deck& deck, const driver::RunOptions& options, double xmin = 0.0, double xmax = 1.0);

}  // namespace sph::validation
