// noh_report: Noh's 2D implosion (cases/noh.toml) under each scheme of
// validation/schemes.toml, against the exact solution (validation/noh.hpp):
// post-shock density (mean over a ring inside the shock, away from the
// centre), shock radius (where the azimuthally averaged density crosses the
// mean of plateau and pre-shock density), the centre's density and energy
// (wall heating) and L1 of rho(r) over r < 0.4, beside issue 15's tolerances
// (reference.toml). Writes DIR/report.md, DIR/<scheme>.csv (r, rho, e),
// DIR/exact.csv and DIR/noh.png (rho(r) of every particle against the exact
// solution).
//   noh_report [DECK] [--out reports/noh] [--threads 2] [--schemes FILE]
//     [--scheme NAME ...] [--set key=value ...] [--reference FILE]
#include <omp.h>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <iostream>

#include <CLI/CLI.hpp>

#include "validation/case_run.hpp"
#include "validation/cases/noh/noh_case.hpp"
#include "validation/figures.hpp"
#include "validation/plot.hpp"
#include "validation/reference.hpp"
#include "validation/scheme_report_options.hpp"
#include "validation/table.hpp"

int main(int argc, char** argv) {
  using namespace sph::validation;
  namespace fs = std::filesystem;
  CLI::App app{"Noh's 2D implosion under each scheme: post-shock density, shock radius, the centre"};
  SchemeReportOptions o;
  o.add_to(app, SPH_CASE_DIR "/noh.toml", "reports/noh", SPH_CASE_REFERENCE);
  CLI11_PARSE(app, argc, argv);
  try {
    const auto ref = Reference::load(o.reference);
    Figures figures(ref, "noh.png", "");
    figures.set_headline("post-shock density, summation_density");  // the preset for gas shocks
    const auto schemes = select_schemes(load_schemes(o.schemes_file), o.names);
    const auto& wv = ref.series("windows.report", "bound", "1");
    const NohWindows windows{wv.at(0), wv.at(1), wv.at(2), wv.at(3), wv.at(4)};
    const double tol_rho = ref.value("post_shock_density", "issue", "1"),
                 tol_r = ref.value("shock_radius", "issue", "1");
    fs::create_directories(o.out);
    omp_set_num_threads(o.threads);
    Table t({"scheme", "post-shock rho", "exact", "error", "shock radius", "exact", "error", "centre rho", "centre e",
             "exact e", "L1 rho (r < " + general(windows.l1_radius, 3) + ")", "energy change", "steps",
             "run time (s)"});
    std::string notes;
    std::vector<std::string> plot{(fs::path(o.out) / "noh.png").string(),
                                  "--title",
                                  "Noh implosion, t = 0.6",
                                  "--xlabel",
                                  "r",
                                  "--ylabel",
                                  "density"};
    bool exact_written = false;
    for (const Scheme& scheme : schemes) {
      const auto start = std::chrono::steady_clock::now();
      const NohRun n = run_noh(o.deck, o.overrides, scheme, windows);
      const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
      if (!n.refused.empty()) {
        notes += "- " + scheme.name + ": not run, the deck reader refuses its keys in this build: `" + n.refused +
                 "`\n";
        std::printf("%-10s not run: %s\n", scheme.name.c_str(), n.refused.c_str());
        continue;
      }
      const NohMeasure& m = n.measure;
      const double rho_s = n.problem.post_shock_density(), r_s = n.problem.shock_radius(n.time);
      const fs::path csv = fs::path(o.out) / (scheme.name + ".csv"), exact = fs::path(o.out) / "exact.csv";
      write_noh_csv(csv, exact, n, 1.5 * windows.l1_radius);
      if (!exact_written) exact_written = true;
      plot.insert(plot.end(), {"--curve", csv.string() + ":r:rho:" + scheme.name + ":."});
      t.row({scheme.name, general(m.plateau, 4), general(rho_s, 4), percent_change(m.plateau, rho_s),
             fixed(m.shock_radius, 4), fixed(r_s, 4), percent_change(m.shock_radius, r_s), general(m.centre_rho, 4),
             general(m.centre_e, 4), general(n.problem.post_shock_energy(), 3), scientific(m.l1_rho, 3),
             scientific((n.energy_end - n.energy_start) / n.energy_start, 1), std::to_string(n.steps),
             fixed(seconds, 1)});
      figures.add(Figure::against("post-shock density, " + scheme.name, m.plateau, "1", rho_s, "exact")
                      .within_percent(100 * tol_rho));
      figures.add(Figure::against("shock radius, " + scheme.name, m.shock_radius, "1", r_s, "exact")
                      .within_percent(100 * tol_r));
      const bool ok = std::abs(m.plateau / rho_s - 1) <= tol_rho && std::abs(m.shock_radius / r_s - 1) <= tol_r;
      notes += format(
          "- %s: %s the issue's tolerances; %zu particles in the plateau ring, %zu at the centre; "
          "centre density %.3g of the plateau's, centre energy %.3g of e = 1/2.\n",
          scheme.name.c_str(), ok ? "meets" : "does not meet", m.plateau_particles, m.centre_particles,
          m.centre_rho / m.plateau, m.centre_e / n.problem.post_shock_energy());
      std::printf("%-10s post-shock rho %.3f (%+.1f %%), shock radius %.4f (%+.1f %%), centre rho %.3f e %.3f\n",
                  scheme.name.c_str(), m.plateau, 100 * (m.plateau / rho_s - 1), m.shock_radius,
                  100 * (m.shock_radius / r_s - 1), m.centre_rho, m.centre_e);
    }
    if (exact_written)
      plot.insert(plot.end(), {"--curve", (fs::path(o.out) / "exact.csv").string() + ":r:rho:exact (Noh 1987):k-"});
    std::ofstream md(fs::path(o.out) / "report.md");
    md << "# Noh's implosion (2D) under each scheme\n\n"
       << format(
              "`%s`: a cold ideal gas (gamma = 5/3, rho0 = 1, e0 = 1e-6) streaming in at unit speed; at t = 0.6 "
              "the exact solution has rho = 16, e = 1/2 inside the shock at r = 0.2 and rho = 1 + t/r outside "
              "(Noh 1987). Post-shock density: the mean over %g <= r <= %g (the centre excluded: wall heating "
              "there is a known error of every scheme without conduction, measured on its own; the ring's outer "
              "edge keeps clear of the smeared shock). Shock radius: where the mean density in bins of %g in r, "
              "walked inwards, crosses the mean of the measured plateau and the exact pre-shock density 4. "
              "Centre: the means over r < %g. L1: mean |rho_i - rho_exact(r_i)| over r < %g. Issue 15's "
              "tolerances: post-shock density within %g %% of 16, shock radius within %g %% of 0.2.\n\n",
              fs::path(o.deck).filename().string().c_str(), windows.plateau_lo, windows.plateau_hi, windows.bin,
              windows.centre_radius, windows.l1_radius, 100 * tol_rho, 100 * tol_r)
       << t.markdown() << "\n"
       << notes << "\n![rho(r) of every particle against the exact solution](noh.png)\n";
    md.close();
    if (exact_written) run_plot("plot_curves.py", plot);
    figures.write(o.out, {o.deck}, deck_particles(sph::driver::load_deck(o.deck, o.overrides)), o.threads);
    std::printf("wrote %s/report.md and %s/figures.json\n", o.out.c_str(), o.out.c_str());
    return 0;
  } catch (const std::exception& e) {
    std::cerr << "noh_report: " << e.what() << "\n";
    return 1;
  }
}
