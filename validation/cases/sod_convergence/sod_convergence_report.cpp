// sod_convergence_report: the Sod tube (cases/sod.toml) at 200, 400, 800 and
// 1600 particles in [0, 1] under each scheme of validation/schemes.toml: L1
// of rho, u, P over [0, 1] against the exact Riemann solution, the observed
// order from successive pairs and a least-squares fit, beside the issue's
// targets (reference.toml). Writes DIR/report.md (a table per scheme),
// DIR/<scheme>_<n>.csv, DIR/convergence.csv and DIR/convergence.png.
//   sod_convergence_report [--out reports/sod_convergence] [--threads 2]
//     [--schemes FILE] [--scheme NAME ...] [--set key=value ...] [--reference FILE]
#include <omp.h>

#include <cmath>
#include <cstdio>
#include <fstream>
#include <iostream>

#include <CLI/CLI.hpp>

#include "validation/cases/sod_convergence/sod_convergence.hpp"
#include "validation/figures.hpp"
#include "validation/plot.hpp"
#include "validation/reference.hpp"
#include "validation/scheme_report_options.hpp"
#include "validation/table.hpp"

int main(int argc, char** argv) {
  using namespace sph::validation;
  namespace fs = std::filesystem;
  CLI::App app{"Sod tube convergence under each scheme: L1 errors and observed orders against the exact solution"};
  SchemeReportOptions o;
  o.add_to(app, SPH_CASE_DIR "/sod.toml", "reports/sod_convergence", SPH_CASE_REFERENCE);
  CLI11_PARSE(app, argc, argv);
  try {
    const auto ref = Reference::load(o.reference);
    Figures figures(ref, "convergence.png", "");
    // the gallery's figure: the order of the scheme recommended for gas shocks
    figures.set_headline("order of L1 rho (fit), summation_density");
    const auto schemes = select_schemes(load_schemes(o.schemes_file), o.names);
    std::vector<int> resolutions;
    for (double n : ref.series("resolutions", "issue", "particles")) resolutions.push_back(static_cast<int>(n));
    const double order_target = ref.value("order.rho", "issue", "1");
    const double l1_target = ref.value("l1_rho_400", "issue", "1");
    fs::create_directories(o.out);
    omp_set_num_threads(o.threads);
    std::ofstream md(fs::path(o.out) / "report.md");
    md << "# Sod shock tube: convergence under each scheme\n\n"
       << format(
              "`%s` with `--set` overrides laying n particles in [0, 1] (spacing 1/n, h = 2/n, the padding of 0.4 "
              "beyond each end kept), t = 0.23, L1 = mean |f_i - f_exact(x_i)| over the particles in [0, 1] "
              "(validation/profile_error.hpp). Orders: log(e_k/e_k+1)/log 2 for successive pairs and minus the "
              "least-squares slope of log e against log n. Issue 15's target for the recommended scheme: order "
              ">= %g and L1(rho) at 400 <= %g.\n\n",
              fs::path(o.deck).filename().string().c_str(), order_target, l1_target);
    std::ofstream csv(fs::path(o.out) / "convergence.csv");
    csv << "scheme,n,log10_n,l1_rho,l1_u,l1_p,log10_l1_rho,log10_l1_u,log10_l1_p\n";
    std::vector<std::string> plot{(fs::path(o.out) / "convergence.png").string(),
                                  "--title",
                                  "Sod tube: L1 error against resolution",
                                  "--xlabel",
                                  "log10 n",
                                  "--ylabel",
                                  "log10 L1"};
    for (const Scheme& scheme : schemes) {
      const auto s = run_convergence(o.deck, o.overrides, scheme, resolutions, o.out);
      md << "## " << scheme.name << "\n\n" << scheme.description << " (overrides: ";
      if (scheme.overrides.empty()) md << "none";
      for (std::size_t k = 0; k < scheme.overrides.size(); ++k)
        md << (k ? ", " : "") << "`" << scheme.overrides[k] << "`";
      md << ")\n\n";
      if (!s.refused.empty()) {
        md << "Not run: the deck reader refuses this scheme's keys in this build:\n\n    " << s.refused << "\n\n";
        std::printf("%-10s not run (the deck reader refuses its keys)\n", scheme.name.c_str());
        continue;
      }
      Table t({"n in [0, 1]", "L1 rho", "L1 u", "L1 P", "order rho", "order u", "order P", "steps", "run time (s)"});
      for (std::size_t k = 0; k < s.points.size(); ++k) {
        const auto& p = s.points[k];
        auto order = [&](const std::vector<double>& o) { return k == 0 ? std::string("-") : fixed(o[k - 1], 2); };
        t.row({std::to_string(p.n), scientific(p.errors.rho, 3), scientific(p.errors.u, 3), scientific(p.errors.p, 3),
               order(s.order_rho), order(s.order_u), order(s.order_p), std::to_string(p.steps), fixed(p.seconds, 1)});
        csv << scheme.name << "," << p.n << "," << std::log10(p.n) << "," << p.errors.rho << "," << p.errors.u << ","
            << p.errors.p << "," << std::log10(p.errors.rho) << "," << std::log10(p.errors.u) << ","
            << std::log10(p.errors.p) << "\n";
        std::printf("%-10s n %5d  L1 rho %.3e u %.3e P %.3e\n", scheme.name.c_str(), p.n, p.errors.rho, p.errors.u,
                    p.errors.p);
      }
      t.row({"least-squares fit", "", "", "", fixed(s.fit_rho, 2), fixed(s.fit_u, 2), fixed(s.fit_p, 2), "", ""});
      for (const auto& p : s.points) {
        auto f = Figure::measurement(format("L1 rho, %s, %d", scheme.name.c_str(), p.n), p.errors.rho, "1");
        f.reference_what = "exact";  // the error is against the exact solution
        if (p.n == 400) f.at_most(l1_target, "issue 15");
        figures.add(f);
      }
      figures.add(Figure::measurement("order of L1 rho (fit), " + scheme.name, s.fit_rho, "1")
                      .at_least(order_target, "issue 15"));
      md << t.markdown();
      double l1_400 = NAN;
      for (const auto& p : s.points)
        if (p.n == 400) l1_400 = p.errors.rho;
      md << format(
          "\nAgainst the issue's target: fitted order of rho %.2f (target >= %g: %s), L1(rho) at 400 %s "
          "(target <= %g: %s).\n\n",
          s.fit_rho, order_target, s.fit_rho >= order_target ? "met" : "not met", scientific(l1_400, 3, "-").c_str(),
          l1_target, l1_400 <= l1_target ? "met" : "not met");
      const fs::path per = fs::path(o.out) / ("convergence_" + scheme.name + ".csv");
      std::ofstream one(per);
      one << "log10_n,log10_l1_rho\n";
      for (const auto& p : s.points) one << std::log10(p.n) << "," << std::log10(p.errors.rho) << "\n";
      one.close();
      plot.insert(plot.end(), {"--curve", per.string() + ":log10_n:log10_l1_rho:L1 rho, " + scheme.name + ":o-"});
    }
    md << "![L1(rho) against n, each scheme](convergence.png)\n";
    md.close();
    csv.close();
    run_plot("plot_curves.py", plot);
    // particles: the finest resolution's, in [0, 1]
    figures.write(o.out, {o.deck}, resolutions.empty() ? 0 : static_cast<std::size_t>(resolutions.back()), o.threads);
    std::printf("wrote %s/report.md and %s/convergence.png\n", o.out.c_str(), o.out.c_str());
    return 0;
  } catch (const std::exception& e) {
    std::cerr << "sod_convergence_report: " << e.what() << "\n";
    return 1;
  }
}
