// sph_benchmark: the Cu/Al impact (cases/cu_al_impact.toml, 16 272 particles)
// for a fixed number of cycles without snapshot output; prints cycles per
// second, particle-cycles per second and the time shares of the cycle.
//   sph_benchmark [DECK] [--cycles 300] [--threads 2] [--set k=v ...]
#include <omp.h>

#include <cstdio>
#include <iostream>

#include <CLI/CLI.hpp>

#include "src/run.hpp"

int main(int argc, char** argv) {
  CLI::App app{"SPH benchmark: cycles per second on the Cu/Al impact deck"};
  std::string deck_file = SPH_SOURCE_DIR "/cases/cu_al_impact.toml";
  long cycles = 300;
  int threads = 2;
  std::vector<std::string> overrides;
  app.add_option("deck", deck_file, "deck (default cases/cu_al_impact.toml)");
  app.add_option("--cycles,-n", cycles, "cycles to run")->check(CLI::PositiveNumber);
  app.add_option("--threads,-t", threads, "OpenMP threads")->check(CLI::PositiveNumber);
  app.add_option("--set,-s", overrides, "override deck values")->take_all();
  CLI11_PARSE(app, argc, argv);
  try {
    const auto deck = sph::driver::load_deck(deck_file, overrides);
    sph::driver::RunOptions options;
    options.threads = threads;
    options.max_steps = cycles;
    options.no_output = true;
    options.quiet = true;
    options.out = std::filesystem::temp_directory_path() / "sph_benchmark";
    const auto r = sph::driver::run_deck(deck, options);
    const double wall = r.wall_seconds, cps = r.steps / wall;
    std::printf("deck              %s\n", deck_file.c_str());
    std::printf("particles         %zu\n", r.particles);
    std::printf("threads           %d\n", omp_get_max_threads());
    std::printf("pair rows         %s\n", r.vector_rows ? "8-lane (AVX-512)" : "scalar");
    std::printf("cycles            %ld (to t = %.4g s)\n", r.steps, r.time);
    std::printf("wall              %.3f s\n", wall);
    std::printf("cycles/s          %.2f\n", cps);
    std::printf("particle-cycles/s %.4g\n", cps * static_cast<double>(r.particles));
    std::printf("list builds       %zu (one every %.2f cycles), %zu pairs in the last list\n", r.neighbour_builds,
                r.neighbour_builds ? static_cast<double>(r.steps + 1) / r.neighbour_builds : 0.0, r.pairs);
    std::printf("time shares       neighbour search %.1f %%, pair loop %.1f %%, integration+EOS %.1f %%, other %.1f %%\n",
                100 * r.shares.neighbour / wall, 100 * r.shares.pair / wall, 100 * r.shares.integrate / wall,
                100 * (wall - r.shares.neighbour - r.shares.pair - r.shares.integrate) / wall);
    return 0;
  } catch (const std::exception& e) {
    std::cerr << "sph_benchmark: " << e.what() << "\n";
    return 1;
  }
}
