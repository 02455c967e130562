#pragma once
// Run a deck: the engine for its dimension (src/simulation.hpp; the deck's
// choices are resolved by its constructor, once).
#include "src/deck.hpp"
#include "src/simulation.hpp"

namespace sph::driver {

struct RunReport {
  long steps = 0;
  double time = 0, wall_seconds = 0;
  std::size_t particles = 0;
  TimeShares shares;
  std::size_t neighbour_builds = 0, pairs = 0;  ///< kd-tree list builds; pairs in the last list
  bool vector_rows = false;                     ///< the pair rates ran the 8-lane rows
};

/// Runs the deck; throws RunError (after writing summary.json) when the run
/// stopped on a non-physical state.
RunReport run_deck(const Deck& deck, const RunOptions& options);

/// Build the deck's Simulation<Dim> and hand it to f(sim); returns f's result.
template <int Dim, class F>
decltype(auto) with_simulation(const Deck& deck, F&& f) {
  Simulation<Dim> sim(deck);
  return f(sim);
}

}  // namespace sph::driver
