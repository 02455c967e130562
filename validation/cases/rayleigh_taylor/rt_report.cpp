// rt_report: the Rayleigh-Taylor instability (Buruchenko 2002 §1.2, Fig. 2):
// the seeded mode's amplitude against time (linear and non-linear phases),
// its linear growth rate against sqrt(A k g), spike and bubble, and pictures
// of the heavy/light interface.
//   rt_report [DECK] [--out reports/rayleigh_taylor] [--threads 2] [--set k=v ...] [--reference FILE]
#include <cmath>
#include <fstream>
#include <iostream>

#include "validation/case_run.hpp"
#include "validation/cases/rayleigh_taylor/rt_case.hpp"
#include "validation/figures.hpp"
#include "validation/table.hpp"

int main(int argc, char** argv) {
  using namespace sph::validation;
  try {
    namespace fs = std::filesystem;
    int exit_code = 0;
    const auto setup = report_setup(argc, argv,
                                    {"Rayleigh-Taylor instability against linear theory",
                                     SPH_CASE_DIR "/rayleigh_taylor.toml", "reports/rayleigh_taylor",
                                     SPH_CASE_REFERENCE},
                                    exit_code);
    if (!setup) return exit_code;
    const auto& deck = setup->deck;
    const auto& ref = setup->reference;
    const fs::path out = setup->out;
    std::vector<double> pictures;
    for (double t : {0.0, 0.2, 0.3, 0.4})
      if (t <= deck.end_time * (1 + 1e-12)) pictures.push_back(t);
    // the gallery shows the last picture (the paper's Fig. 2 is the interface's development)
    Figures figures(ref, format("particles_%.3gs.png", pictures.empty() ? 0.0 : pictures.back()), "Fig. 2");
    const auto h = measure_rt(deck, 0.01, pictures, out);
    figures.add(
        Figure::against("linear growth rate", h.fitted ? h.fit.sigma : Figure::none, "1/s", h.sigma_theory, "theory"));

    std::ofstream md(out / "report.md");
    const double A = (h.rho_heavy - h.rho_light) / (h.rho_heavy + h.rho_light);
    // the deck's own eigenproblem against the incompressible formula
    const double setup_difference =
        100.0 * (ref.value("growth_rate", "eigenproblem", "1/s") / ref.value("growth_rate", "theory", "1/s") - 1.0);
    md << format("# Rayleigh-Taylor instability, density ratio %.3g:1 (Buruchenko 2002, §1.2)\n\n",
                 h.rho_heavy / h.rho_light)
       << format("%s: %ld cycles to t = %.3g; kernel %s, formulation %s, alpha = %g, beta = %g.\n\n",
                 deck.title.c_str(), h.cycles, deck.end_time, deck.kernel.c_str(), deck.formulation.c_str(),
                 deck.viscosity.alpha, deck.viscosity.beta)
       << format("Linear theory sigma = sqrt(A k g) = %.3f /s (A = %.4f, k = %.4f, g = %.4g): incompressible, "
                 "inviscid, sharp interface (the shipped deck's compressible, stratified set-up differs from it "
                 "by %.1f %%: cases/rayleigh_taylor.toml).\n\n",
                 h.sigma_theory, A, h.k, h.g, setup_difference)
       << format("Amplitude a = 2 sum(m v_y cos kx)/sum(m) over |y - y0| < lambda/2. Linear phase (fixed from the "
                 "lattice and the wavelength, not from the result): interface displacement a/sigma between half a "
                 "particle spacing and 5 %% of the wavelength, i.e. %.3g <= a <= %.3g.\n\n",
                 h.a_lo, h.a_hi);
    std::string fit;
    if (h.fitted) {
      Table t({"measured sigma [/s]", "theory [/s]", "difference", "fit window t [s]", "r^2 of ln a"});
      t.row({fixed(h.fit.sigma, 2), fixed(h.sigma_theory, 2), percent_change(h.fit.sigma, h.sigma_theory),
             format("%.3g - %.3g", h.fit.t_start, h.fit.t_end), fixed(h.fit.r2, 4)});
      fit = t.markdown() + "\n";
    } else {
      fit = "**No fit**: fewer than 3 samples fell in the linear window.\n\n";
    }
    md << fit;
    std::cout << fit;

    Table samples({"t [s]", "a", "spike y", "bubble y", "max |v|"});
    std::ofstream csv(out / "amplitude.csv");
    csv << "t,amplitude,ln_amplitude,theory_ln,spike,bubble\n";
    const double t_ref = h.fitted ? h.fit.t_start : 0.0;
    double a_ref = h.samples.front().amplitude;
    for (const auto& s : h.samples)
      if (std::abs(s.t - t_ref) < 1e-9) a_ref = s.amplitude;
    for (const auto& s : h.samples) {
      if (std::lround(s.t * 100) % 4 == 0)
        samples.row({fixed(s.t, 2), general(s.amplitude, 4), fixed(s.extent.spike, 4), fixed(s.extent.bubble, 4),
                     general(s.max_speed, 3)});
      csv << s.t << "," << s.amplitude << "," << std::log(std::abs(s.amplitude)) << ","
          << std::log(std::abs(a_ref)) + h.sigma_theory * (s.t - t_ref) << "," << s.extent.spike << ","
          << s.extent.bubble << "\n";
    }
    csv.close();
    md << samples.markdown()
       << "\n![amplitude](amplitude.png) ![spike and bubble](extent.png)\n\nHeavy (material 0) and light fluid:\n\n";

    const std::string a = (out / "amplitude.csv").string();
    run_plot("plot_curves.py", {(out / "amplitude.png").string(), "--curve", a + ":t:ln_amplitude:SPH ln a:o",
                                "--curve", a + ":t:theory_ln:slope sqrt(A k g):k-", "--xlabel", "t [s]", "--ylabel",
                                "ln a"});
    run_plot("plot_curves.py", {(out / "extent.png").string(), "--curve", a + ":t:spike:spike:o", "--curve",
                                a + ":t:bubble:bubble:s", "--xlabel", "t [s]", "--ylabel", "y"});
    for (double t : pictures) {
      const std::string stem = format("particles_%.3gs", t);
      std::vector<std::string> args{(out / (stem + ".csv")).string(),
                                    (out / (stem + ".png")).string(),
                                    "--color",
                                    "material",
                                    "--categorical",
                                    "--title",
                                    "t = " + std::to_string(t).substr(0, 4) + " s",
                                    "--names"};
      const std::vector<std::string> names = material_names(deck);
      args.insert(args.end(), names.begin(), names.end());
      plot_particles(args);
      md << "![" << stem << "](" << stem << ".png) ";
    }
    md << "\n";
    figures.write(out, {deck.file.string()}, deck_particles(deck), setup->threads);
    return 0;
  } catch (const std::exception& e) {
    std::cerr << "rt_report: " << e.what() << "\n";
    return 1;
  }
}
