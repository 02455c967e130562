// sod_validation: run a shock-tube deck, print the L1 errors against the exact
// Riemann solution over [0, 1], write the profiles as CSV and plot them
// against the exact solution (the paper's Fig. 1) as a PNG.
//   sod_validation [DECK=validation/cases/sod/sod.toml, a link to cases/sod.toml] [--out DIR] [--threads N] [--set k=v ...]
#include <cstdio>
#include <cstdlib>
#include <iostream>

#include <CLI/CLI.hpp>

#include "validation/sod.hpp"

int main(int argc, char** argv) {
  CLI::App app{"Sod shock tube validation: L1 errors against the exact solution and a PNG of Fig. 1"};
  std::string deck_file = SPH_CASE_DIR "/sod.toml", out = "reports/sod";
  std::vector<std::string> overrides;
  int threads = 2;
  app.add_option("deck", deck_file, "shock-tube deck (default " + deck_file + ")");
  app.add_option("--out,-o", out, "report folder (default reports/sod)");
  app.add_option("--threads,-t", threads, "OpenMP threads")->check(CLI::PositiveNumber);
  app.add_option("--set,-s", overrides, "override deck values")->take_all();
  CLI11_PARSE(app, argc, argv);
  try {
    namespace fs = std::filesystem;
    const auto deck = sph::driver::load_deck(deck_file, overrides);
    sph::driver::RunOptions options;
    options.threads = threads;
    omp_set_num_threads(threads);
    options.quiet = true;
    options.out = fs::path(out) / "run";
    const auto r = sph::validation::run_sod(deck, options);
    fs::create_directories(out);
    const fs::path profile = fs::path(out) / "profile.csv", exact = fs::path(out) / "exact.csv",
                   png = fs::path(out) / "sod.png";
    sph::validation::write_profile_csv(profile, r.x, r.rho, r.u, r.p, r.e, r.exact, r.time);
    sph::validation::write_exact_csv(exact, r.exact, r.time, 0.0, 1.0);
    std::printf("%s: t = %.4g after %ld cycles, %zu particles in [0, 1]\n", deck_file.c_str(), r.time, r.steps,
                r.errors.particles);
    std::printf("L1 errors against the exact solution over [0, 1]:\n");
    std::printf("  density                   %.4e\n", r.errors.rho);
    std::printf("  velocity                  %.4e\n", r.errors.u);
    std::printf("  pressure                  %.4e\n", r.errors.p);
    std::printf("  specific internal energy  %.4e\n", r.errors.e);
    std::printf("total energy change %.3e (relative), momentum %.3e\n",
                (r.energy_end - r.energy_start) / r.energy_start, r.momentum_end - r.momentum_start);
    const std::string plot = "/usr/bin/python3 \"" SPH_SOURCE_DIR "/validation/plot_sod.py\" \"" + profile.string() +
                             "\" \"" + png.string() + "\" --exact \"" + exact.string() + "\" --time " +
                             std::to_string(r.time) + " --label SPH --title \"" + deck.title + "\"";
    if (std::system(plot.c_str()) != 0) {
      std::cerr << "sod_validation: plotting failed (needs /usr/bin/python3 with python3-matplotlib)\n";
      return 1;
    }
    std::printf("wrote %s, %s, %s\n", profile.c_str(), exact.c_str(), png.c_str());
    return 0;
  } catch (const sph::driver::DeckError& e) {
    std::cerr << "sod_validation: bad deck: " << e.what() << "\n";
    return 2;
  } catch (const std::exception& e) {
    std::cerr << "sod_validation: " << e.what() << "\n";
    return 1;
  }
}
