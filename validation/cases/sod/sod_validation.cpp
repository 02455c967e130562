// sod_validation: run a shock-tube deck, print the L1 errors against the exact
// Riemann solution over [0, 1] beside the recorded and published ones
// (reference.toml), write the profiles as CSV and plot them against the exact
// solution (the paper's Fig. 1) as a PNG.
//   sod_validation [DECK=validation/cases/sod/sod.toml, a link to cases/sod.toml] [--out DIR] [--threads N]
//                  [--set k=v ...] [--reference FILE]
#include <omp.h>

#include <cstdio>
#include <iostream>

#include <CLI/CLI.hpp>

#include "validation/case_run.hpp"
#include "validation/figures.hpp"
#include "validation/plot.hpp"
#include "validation/reference.hpp"
#include "validation/sod.hpp"
#include "validation/table.hpp"

int main(int argc, char** argv) {
  using namespace sph::validation;
  CLI::App app{"Sod shock tube validation: L1 errors against the exact solution and a PNG of Fig. 1"};
  std::string deck_file = SPH_CASE_DIR "/sod.toml", out = "reports/sod", reference = SPH_CASE_REFERENCE;
  std::vector<std::string> overrides;
  int threads = 2;
  app.add_option("deck", deck_file, "shock-tube deck (default " + deck_file + ")");
  app.add_option("--out,-o", out, "report folder (default reports/sod)");
  app.add_option("--threads,-t", threads, "OpenMP threads")->check(CLI::PositiveNumber);
  app.add_option("--set,-s", overrides, "override deck values")->take_all();
  app.add_option("--reference", reference, "the case's reference numbers (default " + reference + ")");
  CLI11_PARSE(app, argc, argv);
  try {
    namespace fs = std::filesystem;
    const auto deck = sph::driver::load_deck(deck_file, overrides);
    const auto ref = Reference::load(reference);
    Figures figures(ref, "sod.png", "Fig. 1");
    sph::driver::RunOptions options;
    options.threads = threads;
    omp_set_num_threads(threads);
    options.quiet = true;
    options.out = fs::path(out) / "run";
    const auto r = run_sod(deck, options);
    fs::create_directories(out);
    const fs::path profile = fs::path(out) / "profile.csv", exact = fs::path(out) / "exact.csv",
                   png = fs::path(out) / "sod.png";
    write_profile_csv(profile, r.x, r.rho, r.u, r.p, r.e, r.exact, r.time);
    write_exact_csv(exact, r.exact, r.time, 0.0, 1.0);
    std::printf("%s: t = %.4g after %ld cycles, %zu particles in [0, 1]\n", deck_file.c_str(), r.time, r.steps,
                r.errors.particles);
    std::printf("L1 errors against the exact solution over [0, 1]:\n");
    std::printf("  density                   %.4e\n", r.errors.rho);
    std::printf("  velocity                  %.4e\n", r.errors.u);
    std::printf("  pressure                  %.4e\n", r.errors.p);
    std::printf("  specific internal energy  %.4e\n", r.errors.e);
    std::printf("total energy change %.3e (relative), momentum %.3e\n",
                (r.energy_end - r.energy_start) / r.energy_start, r.momentum_end - r.momentum_start);
    // beside the references: this deck's recorded errors (test_sod's bounds
    // are a margin above them) and a published scheme's
    Table t({"L1", "this run", "recorded", "test bound", "grad-h SPH (literature)"});
    const double margin = ref.value("l1_error.margin", "bound", "1");
    for (const auto& [name, value] : {std::pair<std::string, double>{"density", r.errors.rho},
                                      {"velocity", r.errors.u},
                                      {"pressure", r.errors.p}}) {
      const double recorded = ref.value("l1_error." + name, "measured", "1");
      t.row({name, scientific(value, 3), scientific(recorded, 3), scientific(margin * recorded, 3),
             scientific(ref.value("l1_error." + name, "literature", "1"), 3)});
      figures.add(Figure::against("L1 " + name + " (against the exact solution)", value, "1", recorded, "recorded")
                      .at_most(margin * recorded, "the test's bound"));
    }
    std::printf("against %s:\n%s", ref.file().c_str(), t.markdown().c_str());
    run_plot("plot_sod.py", {profile.string(), png.string(), "--exact", exact.string(), "--time",
                             std::to_string(r.time), "--label", "SPH", "--title", deck.title});
    figures.write(out, {deck_file}, deck_particles(deck), threads);
    std::printf("wrote %s, %s, %s, %s/figures.json\n", profile.c_str(), exact.c_str(), png.c_str(), out.c_str());
    return 0;
  } catch (const sph::driver::DeckError& e) {
    std::cerr << "sod_validation: bad deck: " << e.what() << "\n";
    return 2;
  } catch (const std::exception& e) {
    std::cerr << "sod_validation: " << e.what() << "\n";
    return 1;
  }
}
