#include "src/run.hpp"

#include <omp.h>

namespace sph::driver {

namespace {

template <int Dim>
RunReport run_dim(const Deck& deck, const RunOptions& options) {
  Simulation<Dim> sim(deck);
  const RunResult<Dim> r = sim.run(options);
  if (r.failure) throw *r.failure;
  return RunReport{r.steps, r.time, r.wall_seconds, sim.particles().real(), r.shares, r.neighbour_builds, r.pairs,
                   r.vector_rows};
}

}  // namespace

RunReport run_deck(const Deck& deck, const RunOptions& options) {
  if (options.threads > 0) omp_set_num_threads(options.threads);
  switch (deck.dimension) {
    case 1: return run_dim<1>(deck, options);
    case 2: return run_dim<2>(deck, options);
    default: return run_dim<3>(deck, options);
  }
}

}  // namespace sph::driver
