// explosion_report: the explosion in a gas disk (Buruchenko 2002 §1.4,
// Figs. 5-7) against the cylindrical Sedov–Taylor solution before the shock
// reaches the wall: shock radius (half-rise and peak) and roundness by angle,
// radial density L1; radial density and velocity profiles against the exact
// solution (Figs. 6-7); density pictures at the paper's times (Fig. 5,
// reference.toml).
//   explosion_report [DECK] [--out reports/explosion] [--threads 2] [--set k=v ...] [--reference FILE]
#include <cmath>
#include <cstdio>
#include <fstream>
#include <iostream>

#include "validation/case_run.hpp"
#include "validation/cases/explosion/explosion_case.hpp"
#include "validation/figures.hpp"
#include "validation/table.hpp"

int main(int argc, char** argv) {
  using namespace sph::validation;
  try {
    namespace fs = std::filesystem;
    int exit_code = 0;
    const auto setup = report_setup(argc, argv,
                                    {"Explosion in a gas disk against the cylindrical Sedov-Taylor solution",
                                     SPH_CASE_DIR "/explosion.toml", "reports/explosion", SPH_CASE_REFERENCE},
                                    exit_code);
    if (!setup) return exit_code;
    const auto& deck = setup->deck;
    const fs::path out = setup->out;
    Figures figures(setup->reference, "density_1ms.png", "Figs. 5-7");
    // Fig. 5's times; the measurements at the first of them, then every
    // 0.2e-3 until before the shock reaches the wall at r = 1
    const auto& figure_times = setup->reference.series("figure_times", "paper", "s");
    const std::vector<double> times{figure_times.at(0), 0.4e-3, 0.6e-3, 0.8e-3, 1.0e-3, 1.2e-3, 1.4e-3};
    std::vector<double> pictures;
    for (double t : figure_times)
      if (t <= deck.end_time * (1 + 1e-12)) pictures.push_back(t);
    const auto h = measure_blast(deck, times, pictures, out);
    const SedovSolution sedov(2, h.gamma, h.energy, 1.0);

    std::ofstream md(out / "report.md");
    md << "# Explosion in a gas disk (Buruchenko 2002, §1.4)\n\n"
       << format("gamma = %.3g, E = %.6g per unit depth (the particles' total energy), %ld cycles to t = %.4g; total "
                 "energy change %.2e (relative). Exact: cylindrical Sedov-Taylor, R = %.4f (E t^2/rho0)^(1/4).\n\n",
                 h.gamma, h.energy, h.cycles, deck.end_time, (h.energy_end - h.energy_start) / h.energy_start,
                 sedov.xi0())
       << "Shock radius by angle over 32 sectors: 'half-rise' = where the sector's radial density first "
          "reaches half-way from ambient to its peak, walking inward (the middle of the smeared jump); "
          "'peak' = radius of the density maximum. Roundness = (max - min)/mean and rms/mean of the 32 "
          "radii. L1 = mean |rho_bin - rho_exact| over radial bins of 0.01 in [0, 1.2 R], divided by the "
          "exact peak (gamma+1)/(gamma-1) rho0.\n\n";
    Table radii({"t", "Sedov R", "half-rise R", "error", "peak R", "error", "roundness (max-min)/mean", "rms/mean",
                 "density L1 / peak"});
    std::ofstream csv(out / "shock_radius.csv");
    csv << "t_ms,sedov,half_rise,peak,roundness\n";
    for (const auto& s : h.samples) {
      // the headline figures: at Figs. 6-7's t = 1e-3 and at the last time before the shock meets the wall
      if (std::abs(s.t - 1e-3) < 1e-9 || &s == &h.samples.back()) {
        const std::string at = format("t = %.3g", s.t);
        figures.add(Figure::against("shock radius (half-rise), " + at, s.half_rise.mean, "1", s.exact_radius, "exact"));
        figures.add(Figure::measurement("roundness (max-min)/mean, " + at, s.half_rise.spread, "1"));
      }
      radii.row({general(s.t, 4), fixed(s.exact_radius, 4), fixed(s.half_rise.mean, 4),
                 percent_change(s.half_rise.mean, s.exact_radius), fixed(s.peak.mean, 4),
                 percent_change(s.peak.mean, s.exact_radius), fixed(s.half_rise.spread, 3),
                 fixed(s.half_rise.rms_spread, 4), fixed(s.density_l1, 3)});
      std::cout << radii.markdown_row(radii.rows() - 1);
      csv << s.t * 1e3 << "," << s.exact_radius << "," << s.half_rise.mean << "," << s.peak.mean << ","
          << s.half_rise.spread << "\n";
      // radial profiles at each time, with the exact solution
      std::ofstream p(out / format("profile_%.4gms.csv", s.t * 1e3));
      p << "r,rho,u_r,rho_exact,u_exact\n";
      for (std::size_t b = 0; b < s.profile.r.size(); ++b) {
        if (!s.profile.count[b]) continue;
        const auto e = sedov.at(s.profile.r[b], s.t);
        p << s.profile.r[b] << "," << s.profile.rho[b] << "," << s.profile.u_r[b] << "," << e.rho << "," << e.u
          << "\n";
      }
    }
    csv.close();
    md << radii.markdown()
       << "\nRadial profiles at t = 1e-3 against the exact solution (the paper's Figs. 6-7):\n\n"
       << "![density](density_1ms.png) ![velocity](velocity_1ms.png)\n\nShock radius against time: "
       << "![radius](shock_radius.png)\n\nDensity at the paper's times (Fig. 5): ";
    for (double t : pictures) md << format("![t = %.4g ms](particles_%.4gms.png) ", t * 1e3, t * 1e3);
    md << "\n";
    md.close();

    const std::string prof = (out / "profile_1ms.csv").string(), sr = (out / "shock_radius.csv").string();
    run_plot("plot_curves.py", {(out / "density_1ms.png").string(), "--curve", prof + ":r:rho:SPH (azimuthal mean):o",
                                "--curve", prof + ":r:rho_exact:Sedov-Taylor:k-", "--xlabel", "r", "--ylabel",
                                "density", "--title", "t = 1e-3"});
    run_plot("plot_curves.py", {(out / "velocity_1ms.png").string(), "--curve",
                                prof + ":r:u_r:SPH (azimuthal mean):o", "--curve", prof + ":r:u_exact:Sedov-Taylor:k-",
                                "--xlabel", "r", "--ylabel", "radial velocity", "--title", "t = 1e-3"});
    run_plot("plot_curves.py", {(out / "shock_radius.png").string(), "--curve", sr + ":t_ms:sedov:Sedov-Taylor:k-",
                                "--curve", sr + ":t_ms:half_rise:SPH half-rise:o", "--curve",
                                sr + ":t_ms:peak:SPH peak:s", "--xlabel", "t [ms]", "--ylabel", "shock radius"});
    for (double t : pictures) {
      const std::string stem = format("particles_%.4gms", t * 1e3);
      plot_particles(
          {(out / (stem + ".csv")).string(), (out / (stem + ".png")).string(), "--color", "density", "--title", stem});
    }
    figures.write(out, {deck.file.string()}, deck_particles(deck), setup->threads);
    return 0;
  } catch (const std::exception& e) {
    std::cerr << "explosion_report: " << e.what() << "\n";
    return 1;
  }
}
