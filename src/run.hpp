#pragma once
// Dispatch a deck to the compiled engine for its dimension and kernel: the
// deck's strings are resolved here, once, into template parameters.
#include "src/deck.hpp"
#include "src/simulation.hpp"

namespace sph::driver {

struct RunReport {
  long steps = 0;
  double time = 0, wall_seconds = 0;
  std::size_t particles = 0;
  TimeShares shares;
};

RunReport run_deck(const Deck& deck, const RunOptions& options);

}  // namespace sph::driver
