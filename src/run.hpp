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
  std::size_t neighbour_builds = 0, pairs = 0;  ///< kd-tree list builds; pairs in the last list
  bool vector_rows = false;                     ///< the pair rates ran the 8-lane rows
};

RunReport run_deck(const Deck& deck, const RunOptions& options);

/// Build the Simulation<Dim, kernel, form> the deck names and hand it to
/// f(sim); returns f's result. The one place deck strings become types.
template <int Dim, class Form, class F>
decltype(auto) with_simulation_form(const Deck& deck, F&& f) {
  if constexpr (Dim >= 2) {
    if (deck.kernel == "wendland_c2") {  // with mean_h only (the deck checks)
      Simulation<Dim, physics::WendlandC2<Dim>, Form, physics::MeanSmoothingLength> sim(deck);
      return f(sim);
    }
  }
  if (deck.kernel_symmetrisation == "mean_kernel") {
    Simulation<Dim, physics::CubicSpline<Dim>, Form, physics::MeanKernel> sim(deck);
    return f(sim);
  }
  Simulation<Dim, physics::CubicSpline<Dim>, Form, physics::MeanSmoothingLength> sim(deck);
  return f(sim);
}

template <int Dim, class F>
decltype(auto) with_simulation(const Deck& deck, F&& f) {
  if (deck.formulation == "volume") return with_simulation_form<Dim, physics::VolumeForm>(deck, f);
  if (deck.formulation == "interface") return with_simulation_form<Dim, physics::InterfaceForm>(deck, f);
  return with_simulation_form<Dim, physics::PaperForm>(deck, f);
}

}  // namespace sph::driver
