#pragma once
// Run a deck: the engine for its dimension (src/simulation.hpp; the deck's
// choices are resolved by its constructor, once).
#include "src/deck.hpp"
#include "src/simulation.hpp"

namespace sph::driver {

struct RunReport {
  long first_step = 0;  ///< where the run began (a restart: its checkpoint's cycle)
  long steps = 0;
  double time = 0, wall_seconds = 0;
  std::size_t particles = 0;
  TimeShares shares;
  std::size_t neighbour_builds = 0, pairs = 0;  ///< kd-tree list builds; pairs in the last list
  bool vector_rows = false;                     ///< the pair rates ran the 8-lane rows
  int interrupted_by = 0;                       ///< the signal that stopped the run, or 0
  std::filesystem::path directory;              ///< where the run wrote
  std::filesystem::path checkpoint;             ///< the last checkpoint written, if any
};

/// Runs the deck; throws RunError (after writing summary.json) when the run
/// stopped on a non-physical state.
RunReport run_deck(const Deck& deck, const RunOptions& options);

/// Continue the run whose checkpoint is `from`: a checkpoint file, or a run
/// folder (its newest checkpoint). Output goes to the checkpoint's folder,
/// the same .pvd series continued. Throws output::CheckpointError for a
/// file that is missing, truncated or corrupted; DeckError if the deck it
/// holds no longer loads.
RunReport restart_run(const std::filesystem::path& from, RunOptions options);

/// Build the deck's Simulation<Dim> and hand it to f(sim); returns f's result.
template <int Dim, class F>
decltype(auto) with_simulation(const Deck& deck, F&& f) {
  Simulation<Dim> sim(deck);
  return f(sim);
}

}  // namespace sph::driver
