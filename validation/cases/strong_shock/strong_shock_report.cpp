// strong_shock_report: Toro's test 3 (cases/strong_shock.toml) under each
// scheme of validation/schemes.toml, against the exact Riemann solution: the
// exact star state beside Toro's table, the shell's density and pressure (the
// medians between the exact contact and shock, inset by a fraction of the
// shell on each side), the shock position (where rho crosses the mean of shell
// and pre-shock density) as a fraction of its travel, L1 over [0, 1], beside
// issue 15's tolerances (reference.toml). Writes DIR/report.md, DIR/<scheme>.csv,
// DIR/exact.csv, DIR/strong_shock.png (u, P, rho against the exact solution)
// and DIR/strong_shock_shell.png (the same around the shell).
//   strong_shock_report [DECK] [--out reports/strong_shock] [--threads 2]
//     [--schemes FILE] [--scheme NAME ...] [--set key=value ...] [--reference FILE]
#include <omp.h>

#include <cmath>
#include <cstdio>
#include <fstream>
#include <iostream>

#include <CLI/CLI.hpp>

#include "validation/case_run.hpp"
#include "validation/cases/strong_shock/strong_shock_case.hpp"
#include "validation/figures.hpp"
#include "validation/plot.hpp"
#include "validation/reference.hpp"
#include "validation/scheme_report_options.hpp"
#include "validation/table.hpp"

int main(int argc, char** argv) {
  using namespace sph::validation;
  namespace fs = std::filesystem;
  CLI::App app{
      "Toro's test 3 under each scheme: shell density, pressure and shock position against the exact solution"};
  SchemeReportOptions o;
  o.add_to(app, SPH_CASE_DIR "/strong_shock.toml", "reports/strong_shock", SPH_CASE_REFERENCE);
  CLI11_PARSE(app, argc, argv);
  try {
    const auto ref = Reference::load(o.reference);
    Figures figures(ref, "strong_shock_shell.png", "");
    figures.set_headline("shock position, summation_density");  // the preset for gas shocks
    const auto schemes = select_schemes(load_schemes(o.schemes_file), o.names);
    const double inset = ref.value("shell.inset", "bound", "1");
    const double tol_rho = ref.value("shell.density", "issue", "1"), tol_p = ref.value("shell.pressure", "issue", "1"),
                 tol_shock = ref.value("shock_position", "issue", "1");
    fs::create_directories(o.out);
    omp_set_num_threads(o.threads);
    const auto base = sph::driver::load_deck(o.deck, o.overrides);
    const auto exact = riemann_problem_of(base);
    Table star({"quantity", "this code's exact solver", "Toro (3rd ed.) §4.3.3"});
    const auto toro = ref.series("star_state", "literature", "1");
    star.row({"p*", general(exact.p_star(), 7), general(toro.at(0), 7)});
    star.row({"u*", general(exact.u_star(), 7), general(toro.at(1), 7)});
    star.row({"rho*L", general(exact.rho_star_left(), 7), general(toro.at(2), 7)});
    star.row({"rho*R (shell)", general(exact.rho_star_right(), 7), general(toro.at(3), 7)});
    Table t({"scheme", "shell rho", "error", "shell P", "error", "shell u", "error", "shock x", "exact",
             "error (of travel)", "L1 rho", "L1 u", "L1 P", "energy change", "steps"});
    std::string notes;
    std::vector<std::string> plot{(fs::path(o.out) / "strong_shock.png").string(), "--title", "Toro test 3"},
        zoom{(fs::path(o.out) / "strong_shock_shell.png").string(),
             "--title",
             "Toro test 3, the shell",
             "--xmin",
             "0.65",
             "--xmax",
             "0.85"};
    bool exact_written = false;
    for (const Scheme& scheme : schemes) {
      const auto s = run_strong_shock(o.deck, o.overrides, scheme, inset);
      if (!s.refused.empty()) {
        notes += "- " + scheme.name + ": not run, the deck reader refuses its keys in this build: `" + s.refused +
                 "`\n";
        std::printf("%-10s not run (the deck reader refuses its keys)\n", scheme.name.c_str());
        continue;
      }
      const SodRun& r = *s.run;
      const ShellMeasure& m = s.shell;
      const fs::path csv = fs::path(o.out) / (scheme.name + ".csv");
      write_profile_csv(csv, r.x, r.rho, r.u, r.p, r.e, r.exact, r.time);
      if (!exact_written) {
        write_exact_csv(fs::path(o.out) / "exact.csv", r.exact, r.time, 0.0, 1.0, 4001);
        for (auto* v : {&plot, &zoom})
          v->insert(v->end(), {"--exact", (fs::path(o.out) / "exact.csv").string(), "--time", std::to_string(r.time)});
        exact_written = true;
      }
      for (auto* v : {&plot, &zoom}) v->insert(v->end(), {"--csv", csv.string(), "--label", scheme.name});
      auto rel = [](double v, double e) { return percent_change(v, e, 1); };
      t.row({scheme.name, general(m.rho, 5), rel(m.rho, r.exact.rho_star_right()), general(m.p, 5),
             rel(m.p, r.exact.p_star()), general(m.u, 5), rel(m.u, r.exact.u_star()), fixed(m.shock, 4),
             fixed(m.shock_exact, 4), format("%+.2f %%", 100 * m.shock_error), scientific(r.errors.rho, 3),
             scientific(r.errors.u, 3), scientific(r.errors.p, 3),
             scientific((r.energy_end - r.energy_start) / r.energy_start, 1), std::to_string(r.steps)});
      figures.add(Figure::against("shell density, " + scheme.name, m.rho, "1", r.exact.rho_star_right(), "exact")
                      .within_percent(100 * tol_rho));
      figures.add(Figure::against("shell pressure, " + scheme.name, m.p, "1", r.exact.p_star(), "exact")
                      .within_percent(100 * tol_p));
      figures.add(Figure::against("shock position, " + scheme.name, m.shock, "1", m.shock_exact, "exact")
                      .error_as(100 * m.shock_error, "% of travel")
                      .within_percent(100 * tol_shock));
      const bool ok = std::abs(m.rho / r.exact.rho_star_right() - 1) <= tol_rho &&
                      std::abs(m.p / r.exact.p_star() - 1) <= tol_p && std::abs(m.shock_error) <= tol_shock;
      notes += format("- %s: %s the issue's tolerances; %zu particles in the shell window [%.4f, %.4f].\n",
                      scheme.name.c_str(), ok ? "meets" : "does not meet", m.particles, m.window_lo, m.window_hi);
      std::printf("%-10s shell rho %.4f (%+.1f %%) P %.2f (%+.1f %%) shock %.4f (%+.2f %% of travel)\n",
                  scheme.name.c_str(), m.rho, 100 * (m.rho / r.exact.rho_star_right() - 1), m.p,
                  100 * (m.p / r.exact.p_star() - 1), m.shock, 100 * m.shock_error);
    }
    std::ofstream md(fs::path(o.out) / "report.md");
    md << "# Strong shock tube (Toro's test 3) under each scheme\n\n"
       << format(
              "`%s`: rho = 1, P = 1000 | rho = 1, P = 0.01, gamma = 1.4, diaphragm at %g, t = %g. The exact "
              "solution (validation/exact_riemann.hpp) against Toro's table:\n\n",
              fs::path(o.deck).filename().string().c_str(), exact.x0(), ref.value("time", "literature", "s"))
       << star.markdown()
       << format(
              "\nShell: the medians of rho, P, u over the particles between the exact contact and shock, inset "
              "by %g of the shell's width at each side (the smeared contact and shock excluded). Shock: where rho, "
              "walked from the undisturbed right, first rises through the mean of the measured shell density and "
              "the pre-shock density (linear between particles); its error as a fraction of the exact shock's "
              "travel from the diaphragm. Issue 15's tolerances: shell density within %g %%, pressure within "
              "%g %%, shock position within %g %% of its travel. L1 over [0, 1].\n\n",
              inset, 100 * tol_rho, 100 * tol_p, 100 * tol_shock)
       << t.markdown() << "\n"
       << notes << "\n![velocity, pressure and density against the exact solution](strong_shock.png)\n\n"
       << "![the shell](strong_shock_shell.png)\n";
    md.close();
    if (exact_written) {
      run_plot("plot_sod.py", plot);
      run_plot("plot_sod.py", zoom);
    }
    figures.write(o.out, {o.deck}, deck_particles(base), o.threads);
    std::printf("wrote %s/report.md and %s/figures.json\n", o.out.c_str(), o.out.c_str());
    return 0;
  } catch (const std::exception& e) {
    std::cerr << "strong_shock_report: " << e.what() << "\n";
    return 1;
  }
}
