// sph_pair_benchmark: the pair rates alone (eqs. 3-5, physics/equations.hpp)
// on the Cu/Al impact state after a number of cycles (default 300: the disk in
// the plate), scalar rows against the 8-lane rows, interleaved; prints ms per
// evaluation. The state and list are frozen, so the figure is free of the
// run's other phases and of the list builds.
//   sph_pair_benchmark [--cycles 300] [--repeat 200] [--threads 2] [--set k=v ...]
#include <omp.h>

#include <algorithm>
#include <cstdio>
#include <iostream>
#include <vector>

#include <CLI/CLI.hpp>

#include "src/deck.hpp"
#include "physics/pair_terms.hpp"
#include "src/simulation.hpp"

int main(int argc, char** argv) {
  CLI::App app{"SPH pair-loop benchmark on the Cu/Al impact state"};
  std::string deck_file = SPH_SOURCE_DIR "/cases/cu_al_impact.toml";
  long cycles = 300;
  int repeat = 200, threads = 2;
  app.add_option("--cycles,-n", cycles, "cycles to run before timing")->check(CLI::NonNegativeNumber);
  app.add_option("--repeat,-r", repeat, "evaluations per timing")->check(CLI::PositiveNumber);
  app.add_option("--threads,-t", threads, "OpenMP threads")->check(CLI::PositiveNumber);
  std::vector<std::string> overrides;
  app.add_option("--set,-s", overrides, "override deck values")->take_all();
  CLI11_PARSE(app, argc, argv);
  try {
    namespace ph = sph::physics;
    const auto deck = sph::driver::load_deck(deck_file, overrides);
    omp_set_num_threads(threads);
    sph::driver::Simulation<2> sim(deck);
    for (long c = 0; c < cycles; ++c) sim.advance(sim.time_step());
    auto& p = sim.particles();
    const auto& pairs = sim.neighbours().pairs();
    ph::RateEvaluator<2>& rates = sim.rates();  // the deck's kernel, form and symmetrisation
    auto time = [&](bool vectorised) {
      rates.set_vectorised(vectorised);
      rates.pair_rates(p, pairs, deck.viscosity, deck.pressure_terms);  // warm
      const double t0 = omp_get_wtime();
      for (int k = 0; k < repeat; ++k) rates.pair_rates(p, pairs, deck.viscosity, deck.pressure_terms);
      return 1e3 * (omp_get_wtime() - t0) / repeat;
    };
    std::printf("particles %zu, list pairs %zu (remote %zu), threads %d, vector rows %s\n", p.size(), pairs.pairs(),
                pairs.remote_pairs(), threads, ph::vector_rows_supported() ? "available" : "not available");
    for (int round = 0; round < 3; ++round) {
      const double scalar = time(false), vector = time(true);
      std::printf("scalar %.3f ms   vector %.3f ms   (x%.2f)\n", scalar, vector, scalar / vector);
    }
    return 0;
  } catch (const std::exception& e) {
    std::cerr << "sph_pair_benchmark: " << e.what() << "\n";
    return 1;
  }
}
