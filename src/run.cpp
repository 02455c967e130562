#include "src/run.hpp"

#include <omp.h>

namespace sph::driver {

namespace {

template <int Dim, class Form>
RunReport run_with(const Deck& deck, const RunOptions& options) {
  // deck.kernel was validated to be "cubic_spline", the only kernel so far.
  Simulation<Dim, physics::CubicSpline<Dim>, Form> sim(deck);
  const auto r = sim.run(options);
  return RunReport{r.steps, r.time, r.wall_seconds, sim.particles().size(), r.shares};
}

template <int Dim>
RunReport run_dim(const Deck& deck, const RunOptions& options) {
  if (deck.formulation == "volume") return run_with<Dim, physics::VolumeForm>(deck, options);
  return run_with<Dim, physics::PaperForm>(deck, options);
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
