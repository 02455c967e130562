// jet_report: the cumulative jet (Buruchenko 2002 §1.3, Figs. 3-4). Runs
// cases/jet.toml, samples the jet every 0.1 us and writes DIR/jet_velocity.csv
// (t, max, min, median, mean along-wall velocity and count of jet particles),
// DIR/jet_velocity.png (the paper's Fig. 4), particle pictures at 4, 8 and
// 14 us (Fig. 3) and DIR/report.md with the peak and late-time jet velocities
// beside the paper's 6580 m/s and the incompressible theory U cot(alpha/2).
//
// Jet particles: those moving along the wall faster than the collision point,
// v . t > V_c = U / sin(alpha) (validation/jet_measure.hpp): in the steady
// theory the jet leaves the stagnation point forward at V_c + V1 and the slug
// at V_c - V1, and the unshocked plate moves along the wall at U sin(alpha).
//   jet_report [DECK=cases/jet.toml] [--out reports/jet] [--threads 2] [--set k=v ...]
#include <omp.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <iostream>

#include "src/run.hpp"
#include "validation/case_run.hpp"
#include "validation/cases/jet/jet_case.hpp"


int main(int argc, char** argv) {
  using namespace sph::validation;
  try {
    namespace fs = std::filesystem;
    int exit_code = 0;
    const auto setup = report_setup(argc, argv, "Cumulative jet report (Buruchenko 2002 Figs. 3-4)", SPH_CASE_DIR "/jet.toml", "reports/jet", exit_code);
    if (!setup) return exit_code;
    const auto& deck = setup->deck;
    const std::string out = setup->out.string();
    const auto h = measure_jet(deck, 0.1e-6, out);
    const fs::path csv = fs::path(out) / "jet_velocity.csv";
    std::ofstream c(csv);
    c << "t_us,max,min,median,mean,count,theory\n";
    for (const auto& s : h.samples)
      c << s.t * 1e6 << "," << s.v.max << "," << s.v.min << "," << s.median << "," << s.v.mean << "," << s.v.count
        << "," << h.theory.V_jet << "\n";
    c.close();
    const auto f = summarise(h);
    std::ofstream md(fs::path(out) / "report.md");
    char buf[4096];
    std::snprintf(buf, sizeof buf,
                  "# Cumulative jet (Buruchenko 2002, §1.3)\n\n"
                  "Copper plate, U = %.0f m/s normal to itself, %.1f degrees to a rigid free-slip wall, to %.1f us "
                  "(%ld cycles; the paper took 1425).\n\n"
                  "Jet particles: moving along the wall faster than the collision point, v.t > V_c = U/sin(alpha) "
                  "= %.0f m/s.\n\n"
                  "| figure | measured | reference | difference |\n|---|---|---|---|\n"
                  "| peak jet velocity (max over jet particles and time) | %.0f m/s at %.1f us | paper 6580 m/s | %+.1f %% |\n"
                  "| peak jet velocity vs theory | %.0f m/s | U cot(alpha/2) = %.0f m/s | %+.1f %% |\n"
                  "| late-time jet tip velocity (max, t = %.1f us) | %.0f m/s | U cot(alpha/2) = %.0f m/s | %+.1f %% |\n"
                  "| late-time jet velocity (median of jet particles) | %.0f m/s | U cot(alpha/2) = %.0f m/s | %+.1f %% |\n"
                  "| jet particles at the end | %zu of %zu | | |\n\n"
                  "The paper's own difference between its peak and the theory: 6580 vs 5505 m/s, +19.5 %%.\n\n"
                  "![jet velocity](jet_velocity.png)\n\n![4 us](particles_04us.png) ![8 us](particles_08us.png) "
                  "![14 us](particles_14us.png)\n",
                  h.U, h.alpha_degrees, h.samples.back().t * 1e6, h.cycles, h.theory.V_c, f.peak, f.peak_time * 1e6,
                  100 * (f.peak / 6580.0 - 1), f.peak, h.theory.V_jet, 100 * (f.peak / h.theory.V_jet - 1),
                  h.samples.back().t * 1e6, f.late_max, h.theory.V_jet, 100 * (f.late_max / h.theory.V_jet - 1),
                  f.late_median, h.theory.V_jet, 100 * (f.late_median / h.theory.V_jet - 1), h.samples.back().v.count,
                  deck.blocks[0].count[0] * deck.blocks[0].count[1] + 0UL);
    md << buf;
    md.close();
    std::cout << buf;
    const std::string c_ = csv.string();
    run_plot("plot_curves.py", "\"" + (fs::path(out) / "jet_velocity.png").string() + "\" --curve \"" + c_ +
                                   ":t_us:max:max jet velocity:r-\" --curve \"" + c_ +
                                   ":t_us:min:min jet velocity:b-\" --curve \"" + c_ +
                                   ":t_us:median:median jet velocity:g--\" --curve \"" + c_ +
                                   ":t_us:theory:U cot(alpha/2):k:\" --xlabel \"t [us]\" --ylabel \"velocity along the "
                                   "wall [m/s]\" --title \"Jet particles: max and min velocity (Fig. 4)\"");
    for (const char* pic : {"particles_04us", "particles_08us", "particles_14us"})
      run_plot("plot_particles.py", "\"" + (fs::path(out) / (std::string(pic) + ".csv")).string() + "\" \"" +
                                        (fs::path(out) / (std::string(pic) + ".png")).string() +
                                        "\" --color vx --scale 1e3 --unit mm --size 4 --title \"" + pic + "\"");
    return 0;
  } catch (const std::exception& e) {
    std::cerr << "jet_report: " << e.what() << "\n";
    return 1;
  }
}
