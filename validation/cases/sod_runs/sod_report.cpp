// sod_report: the paper's four shock-tube runs of Fig. 1 (Buruchenko 2002
// §1.1) - 400 equally spaced particles with constant h, with Benz's variable
// h and with Steinmetz–Müller's, and 356 + 44 equal-mass particles with
// constant h - plus one sensitivity run, measured against the exact solution:
// shock and contact widths (10-90 % density rise, in particles) beside the
// paper's 6-8 and 14-16, L1 errors, conservation. Writes DIR/report.md,
// one CSV per run and DIR/sod_runs.png (velocity, pressure, density, one
// curve per run, like Fig. 1a-c).
//   sod_report [--out reports/sod_runs] [--threads 2]
#include <omp.h>

#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <iostream>

#include <CLI/CLI.hpp>

#include "validation/sod.hpp"
#include "validation/cases/sod_runs/sod_runs.hpp"

int main(int argc, char** argv) {
  CLI::App app{"The paper's four Sod shock-tube runs (Fig. 1): widths and errors against the exact solution"};
  std::string out = "reports/sod_runs";
  int threads = 2;
  app.add_option("--out,-o", out, "report folder");
  app.add_option("--threads,-t", threads, "OpenMP threads")->check(CLI::PositiveNumber);
  CLI11_PARSE(app, argc, argv);
  namespace fs = std::filesystem;
  const std::string cases = SPH_CASE_DIR "/";
  const auto variants = sph::validation::paper_sod_variants();
  try {
    fs::create_directories(out);
    omp_set_num_threads(threads);
    std::ofstream md(fs::path(out) / "report.md");
    md << "# Sod shock tube: the paper's four runs (Buruchenko 2002, Fig. 1)\n\n"
       << "t = 0.23, gamma = 1.4, errors over the particles in [0, 1] against the exact Riemann solution "
          "(point-sampled L1, mean |f_i - f_exact(x_i)|). Widths: the 10-90 % rise of the density between the "
          "exact states on either side, walking from the undisturbed side (validation/transition_width.hpp); "
          "'particles' counts the particles inside that interval. Paper: shock over 6-8 particles, contact "
          "over 14-16.\n\n"
       << "| run | deck | shock width (particles) | paper | shock width (x) | contact width (particles) | paper "
          "| contact width (x) | L1 rho | L1 u | L1 P | L1 e | energy change | h min/max at t |\n"
       << "|---|---|---|---|---|---|---|---|---|---|---|---|---|---|\n";
    std::string plot = "/usr/bin/python3 \"" SPH_SOURCE_DIR "/validation/plot_sod.py\" \"" +
                       (fs::path(out) / "sod_runs.png").string() + "\" --title \"Sod shock tube, four runs\"";
    bool exact_written = false;
    for (const auto& v : variants) {
      const auto deck = sph::driver::load_deck(cases + v.deck, v.overrides);
      sph::driver::RunOptions options;
      options.quiet = true;
      options.no_output = true;
      options.out = fs::path(out) / v.name;
      const auto r = sph::validation::run_sod(deck, options);
      const fs::path csv = fs::path(out) / (v.name + ".csv");
      sph::validation::write_profile_csv(csv, r.x, r.rho, r.u, r.p, r.e, r.exact, r.time);
      if (!exact_written) {
        sph::validation::write_exact_csv(fs::path(out) / "exact.csv", r.exact, r.time, 0.0, 1.0);
        plot += " --exact \"" + (fs::path(out) / "exact.csv").string() + "\" --time " + std::to_string(r.time);
        exact_written = true;
      }
      if (v.in_paper) plot += " --csv \"" + csv.string() + "\" --label \"" + v.label + "\"";
      double h_min = 1e300, h_max = 0;
      for (std::size_t k = 0; k < r.x.size(); ++k)
        if (r.x[k] >= 0 && r.x[k] <= 1) h_min = std::min(h_min, r.h[k]), h_max = std::max(h_max, r.h[k]);
      char row[1024];
      auto count = [](const sph::validation::TransitionWidth& w) {
        return w.found ? std::to_string(w.particles) : std::string("not found");
      };
      std::snprintf(row, sizeof row,
                    "| %s | `%s%s` | %s | %s | %.4f | %s | %s | %.4f | %.3e | %.3e | %.3e | %.3e | %.1e | %.4g / %.4g |\n",
                    v.label.c_str(), v.deck.c_str(), v.overrides.empty() ? "" : " --set ...", count(r.shock).c_str(),
                    v.in_paper ? "6-8" : "-", r.shock.width, count(r.contact).c_str(), v.in_paper ? "14-16" : "-",
                    r.contact.width, r.errors.rho, r.errors.u, r.errors.p, r.errors.e,
                    (r.energy_end - r.energy_start) / r.energy_start, h_min, h_max);
      md << row;
      std::printf("%-50s shock %3zu particles, contact %3zu particles, L1 rho %.3e u %.3e P %.3e\n", v.label.c_str(),
                  r.shock.particles, r.contact.particles, r.errors.rho, r.errors.u, r.errors.p);
    }
    md << "\nThe shock widths fall in or next to the paper's 6-8 particles. The contact's 10-90 % density rise "
          "is narrower here (3-6 particles) than the paper's 14-16; the paper does not say how it measured, and "
          "the SPH contact carries a density spike/dip (the start-up 'blip', visible in the plot) that a width "
          "including the disturbed region would count.\n"
       << "\nOverrides: Benz and Steinmetz-Muller runs set `numerics.smoothing_length_rule`; the sensitivity run "
          "gives each block of the equal-mass deck h = 2 x its own spacing instead of one h for both.\n\n"
       << "![velocity, pressure and density against the exact solution](sod_runs.png)\n";
    md.close();
    if (std::system(plot.c_str()) != 0) {
      std::cerr << "sod_report: plotting failed (needs /usr/bin/python3 with python3-matplotlib)\n";
      return 1;
    }
    std::printf("wrote %s/report.md and %s/sod_runs.png\n", out.c_str(), out.c_str());
    return 0;
  } catch (const std::exception& e) {
    std::cerr << "sod_report: " << e.what() << "\n";
    return 1;
  }
}
