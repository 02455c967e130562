// sod_report: the paper's four shock-tube runs of Fig. 1 (Buruchenko 2002
// §1.1) - 400 equally spaced particles with constant h, with Benz's variable
// h and with Steinmetz–Müller's, and 356 + 44 equal-mass particles with
// constant h - plus one sensitivity run, measured against the exact solution:
// shock and contact widths (10-90 % density rise, in particles) beside the
// paper's (reference.toml), L1 errors, conservation. Writes DIR/report.md,
// one CSV per run and DIR/sod_runs.png (velocity, pressure, density, one
// curve per run, like Fig. 1a-c).
//   sod_report [--out reports/sod_runs] [--threads 2] [--reference FILE]
#include <omp.h>

#include <algorithm>
#include <cstdio>
#include <fstream>
#include <iostream>

#include <CLI/CLI.hpp>

#include "validation/case_run.hpp"
#include "validation/cases/sod_runs/sod_runs.hpp"
#include "validation/figures.hpp"
#include "validation/plot.hpp"
#include "validation/reference.hpp"
#include "validation/sod.hpp"
#include "validation/table.hpp"

int main(int argc, char** argv) {
  using namespace sph::validation;
  CLI::App app{"The paper's four Sod shock-tube runs (Fig. 1): widths and errors against the exact solution"};
  std::string out = "reports/sod_runs", reference = SPH_CASE_REFERENCE;
  int threads = 2;
  app.add_option("--out,-o", out, "report folder");
  app.add_option("--threads,-t", threads, "OpenMP threads")->check(CLI::PositiveNumber);
  app.add_option("--reference", reference, "the case's reference numbers (default " + reference + ")");
  CLI11_PARSE(app, argc, argv);
  namespace fs = std::filesystem;
  const std::string cases = SPH_CASE_DIR "/";
  const auto variants = paper_sod_variants();
  try {
    const auto ref = Reference::load(reference);
    Figures figures(ref, "sod_runs.png", "Fig. 1");
    std::vector<std::string> decks;
    std::size_t particles = 0;
    const auto shock_paper = ref.range("shock_width", "paper", "particles");
    const auto contact_paper = ref.range("contact_width", "paper", "particles");
    const std::string shock_text = range_text(shock_paper.first, shock_paper.second),
                      contact_text = range_text(contact_paper.first, contact_paper.second);
    fs::create_directories(out);
    omp_set_num_threads(threads);
    Table table({"run", "deck", "shock width (particles)", "paper", "shock width (x)", "contact width (particles)",
                 "paper", "contact width (x)", "L1 rho", "L1 u", "L1 P", "L1 e", "energy change", "h min/max at t"});
    std::vector<std::string> plot{(fs::path(out) / "sod_runs.png").string(), "--title", "Sod shock tube, four runs"};
    double time = 0, gamma = 0;
    std::size_t contact_min = SIZE_MAX, contact_max = 0;  // over the paper's runs
    for (const auto& v : variants) {
      const auto deck = sph::driver::load_deck(cases + v.deck, v.overrides);
      sph::driver::RunOptions options;
      options.quiet = true;
      options.no_output = true;
      options.out = fs::path(out) / v.name;
      const auto r = run_sod(deck, options);
      if (std::find(decks.begin(), decks.end(), v.deck) == decks.end()) decks.push_back(v.deck);
      particles = std::max(particles, deck_particles(deck));
      if (v.in_paper) {
        auto width = [](const TransitionWidth& w) { return w.found ? static_cast<double>(w.particles) : Figure::none; };
        // beside the paper's ranges, not a target: the paper does not say how it measured (report.md)
        figures.add(Figure::in_range("shock width, " + v.label, width(r.shock), "particles", shock_paper.first,
                                     shock_paper.second, "paper"));
        figures.add(Figure::in_range("contact width, " + v.label, width(r.contact), "particles", contact_paper.first,
                                     contact_paper.second, "paper"));
      }
      const fs::path csv = fs::path(out) / (v.name + ".csv");
      write_profile_csv(csv, r.x, r.rho, r.u, r.p, r.e, r.exact, r.time);
      if (table.rows() == 0) {
        write_exact_csv(fs::path(out) / "exact.csv", r.exact, r.time, 0.0, 1.0);
        plot.insert(plot.end(), {"--exact", (fs::path(out) / "exact.csv").string(), "--time", std::to_string(r.time)});
        time = r.time;
        gamma = r.exact.gamma();
      }
      if (v.in_paper) {
        plot.insert(plot.end(), {"--csv", csv.string(), "--label", v.label});
        contact_min = std::min(contact_min, r.contact.particles);
        contact_max = std::max(contact_max, r.contact.particles);
      }
      double h_min = 1e300, h_max = 0;
      for (std::size_t k = 0; k < r.x.size(); ++k)
        if (r.x[k] >= 0 && r.x[k] <= 1) h_min = std::min(h_min, r.h[k]), h_max = std::max(h_max, r.h[k]);
      auto count = [](const TransitionWidth& w) {
        return w.found ? std::to_string(w.particles) : std::string("not found");
      };
      table.row({v.label, "`" + v.deck + (v.overrides.empty() ? "" : " --set ...") + "`", count(r.shock),
                 v.in_paper ? shock_text : "-", fixed(r.shock.width, 4), count(r.contact),
                 v.in_paper ? contact_text : "-", fixed(r.contact.width, 4), scientific(r.errors.rho, 3),
                 scientific(r.errors.u, 3), scientific(r.errors.p, 3), scientific(r.errors.e, 3),
                 scientific((r.energy_end - r.energy_start) / r.energy_start, 1),
                 general(h_min, 4) + " / " + general(h_max, 4)});
      std::printf("%-50s shock %3zu particles, contact %3zu particles, L1 rho %.3e u %.3e P %.3e\n", v.label.c_str(),
                  r.shock.particles, r.contact.particles, r.errors.rho, r.errors.u, r.errors.p);
    }
    std::ofstream md(fs::path(out) / "report.md");
    md << "# Sod shock tube: the paper's four runs (Buruchenko 2002, Fig. 1)\n\n"
       << format("t = %g, gamma = %g, errors over the particles in [0, 1] against the exact Riemann solution "
                 "(point-sampled L1, mean |f_i - f_exact(x_i)|). Widths: the 10-90 %% rise of the density between the "
                 "exact states on either side, walking from the undisturbed side (validation/transition_width.hpp); "
                 "'particles' counts the particles inside that interval. Paper: shock over %s particles, contact "
                 "over %s.\n\n",
                 time, gamma, shock_text.c_str(), contact_text.c_str())
       << table.markdown()
       << format("\nThe shock widths fall in or next to the paper's %s particles. The contact's 10-90 %% density rise "
                 "is narrower here (%zu-%zu particles) than the paper's %s; the paper does not say how it measured, "
                 "and the SPH contact carries a density spike/dip (the start-up 'blip', visible in the plot) that a "
                 "width including the disturbed region would count.\n",
                 shock_text.c_str(), contact_min, contact_max, contact_text.c_str())
       << "\nOverrides: Benz and Steinmetz-Muller runs set `numerics.smoothing_length_rule`; the sensitivity run "
          "gives each block of the equal-mass deck h = 2 x its own spacing instead of one h for both.\n\n"
       << "![velocity, pressure and density against the exact solution](sod_runs.png)\n";
    md.close();
    run_plot("plot_sod.py", plot);
    figures.write(out, decks, particles, threads);
    std::printf("wrote %s/report.md, %s/sod_runs.png and %s/figures.json\n", out.c_str(), out.c_str(), out.c_str());
    return 0;
  } catch (const std::exception& e) {
    std::cerr << "sod_report: " << e.what() << "\n";
    return 1;
  }
}
