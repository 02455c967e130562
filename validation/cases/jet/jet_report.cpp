// jet_report: the cumulative jet (Buruchenko 2002 §1.3, Figs. 3-4). Runs
// cases/jet.toml, samples the jet every 0.1 us and writes DIR/jet_velocity.csv
// (t, max, min, median, mean along-wall velocity and count of jet particles),
// DIR/jet_velocity.png (the paper's Fig. 4), particle pictures at 4, 8 and
// 14 us (Fig. 3) and DIR/report.md with the peak and late-time jet velocities
// beside the paper's (reference.toml) and the incompressible theory U cot(alpha/2).
//
// Jet particles: those moving along the wall faster than the collision point,
// v . t > V_c = U / sin(alpha) (validation/jet_measure.hpp): in the steady
// theory the jet leaves the stagnation point forward at V_c + V1 and the slug
// at V_c - V1, and the unshocked plate moves along the wall at U sin(alpha).
//   jet_report [DECK] [--out reports/jet] [--threads 2] [--set k=v ...] [--reference FILE]
#include <fstream>
#include <iostream>

#include "validation/case_run.hpp"
#include "validation/cases/jet/jet_case.hpp"
#include "validation/figures.hpp"
#include "validation/table.hpp"

int main(int argc, char** argv) {
  using namespace sph::validation;
  try {
    namespace fs = std::filesystem;
    int exit_code = 0;
    const auto setup = report_setup(argc, argv,
                                    {"Cumulative jet report (Buruchenko 2002 Figs. 3-4)", SPH_CASE_DIR "/jet.toml",
                                     "reports/jet", SPH_CASE_REFERENCE},
                                    exit_code);
    if (!setup) return exit_code;
    const auto& deck = setup->deck;
    const auto& ref = setup->reference;
    const fs::path out = setup->out;
    Figures figures(ref, "jet_velocity.png", "Fig. 4");
    const double paper_peak = ref.value("jet_velocity.peak", "paper", "m/s");
    const double paper_theory = ref.value("jet_velocity.theory", "paper", "m/s");

    const auto h = measure_jet(deck, 0.1e-6, out);
    const fs::path csv = out / "jet_velocity.csv";
    std::ofstream c(csv);
    c << "t_us,max,min,median,mean,count,theory\n";
    for (const auto& s : h.samples)
      c << s.t * 1e6 << "," << s.v.max << "," << s.v.min << "," << s.median << "," << s.v.mean << "," << s.v.count
        << "," << h.theory.V_jet << "\n";
    c.close();
    const auto f = summarise(h);
    const auto& last = h.samples.back();
    const double V = h.theory.V_jet;
    const std::string theory = format("U cot(alpha/2) = %.0f m/s", V);

    figures.add(Figure::against("peak jet velocity", f.peak, "m/s", paper_peak, "paper"));
    figures.add(Figure::against("late-time jet tip velocity", f.late_max, "m/s", V, "theory"));
    figures.add(Figure::against("late-time jet velocity (median)", f.late_median, "m/s", V, "theory"));
    Table t({"figure", "measured", "reference", "difference"});
    t.row({"peak jet velocity (max over jet particles and time)",
           format("%.0f m/s at %.1f us", f.peak, f.peak_time * 1e6), format("paper %g m/s", paper_peak),
           percent_change(f.peak, paper_peak)});
    t.row({"peak jet velocity vs theory", format("%.0f m/s", f.peak), theory, percent_change(f.peak, V)});
    t.row({format("late-time jet tip velocity (max, t = %.1f us)", last.t * 1e6), format("%.0f m/s", f.late_max),
           theory, percent_change(f.late_max, V)});
    t.row({"late-time jet velocity (median of jet particles)", format("%.0f m/s", f.late_median), theory,
           percent_change(f.late_median, V)});
    t.row({"jet particles at the end",
           format("%zu of %zu", last.v.count, static_cast<std::size_t>(deck.blocks[0].count[0] * deck.blocks[0].count[1])),
           "", ""});

    const std::string text =
        "# Cumulative jet (Buruchenko 2002, §1.3)\n\n" +
        format("Copper plate, U = %.0f m/s normal to itself, %.1f degrees to a rigid free-slip wall, to %.1f us "
               "(%ld cycles; the paper took %g).\n\n",
               h.U, h.alpha_degrees, last.t * 1e6, h.cycles, ref.value("cycles", "paper", "cycles")) +
        format("Jet particles: moving along the wall faster than the collision point, v.t > V_c = U/sin(alpha) "
               "= %.0f m/s.\n\n",
               h.theory.V_c) +
        t.markdown() +
        format("\nThe paper's own difference between its peak and the theory: %g vs %g m/s, %+.1f %%.\n\n", paper_peak,
               paper_theory, ref.value("jet_velocity.paper_difference", "paper", "%")) +
        "![jet velocity](jet_velocity.png)\n\n![4 us](particles_04us.png) ![8 us](particles_08us.png) "
        "![14 us](particles_14us.png)\n";
    std::ofstream md(out / "report.md");
    md << text;
    md.close();
    std::cout << text;

    const std::string c_ = csv.string();
    run_plot("plot_curves.py", {(out / "jet_velocity.png").string(),                          //
                                "--curve", c_ + ":t_us:max:max jet velocity:r-",              //
                                "--curve", c_ + ":t_us:min:min jet velocity:b-",              //
                                "--curve", c_ + ":t_us:median:median jet velocity:g--",       //
                                "--curve", c_ + ":t_us:theory:U cot(alpha/2):k:",             //
                                "--xlabel", "t [us]", "--ylabel", "velocity along the wall [m/s]",
                                "--title", "Jet particles: max and min velocity (Fig. 4)"});
    for (const std::string pic : {"particles_04us", "particles_08us", "particles_14us"})
      plot_particles({(out / (pic + ".csv")).string(), (out / (pic + ".png")).string(), "--color", "vx", "--color-unit",
                      "m/s", "--scale", "1e3", "--unit", "mm", "--size", "4", "--title", pic});
    figures.write(out, {deck.file.string()}, deck_particles(deck), setup->threads);
    return 0;
  } catch (const std::exception& e) {
    std::cerr << "jet_report: " << e.what() << "\n";
    return 1;
  }
}
