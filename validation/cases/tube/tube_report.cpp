// tube_report: the expanding copper tube (cases/expanding_tube.toml).
// Runs the deck (tensor artificial stress, the SPH velocity gradient), the
// same with the normalised gradient (S3n), and both without artificial
// stress; writes DIR/report.md (the first-fracture bore radius and strain
// beside the uniform-tube bound (U3), the bore's triaxiality before it
// against (U2)'s 1/sqrt 3, the mid wall's strain against (U1), the pieces),
// DIR/tube_<run>.csv and DIR/tube_bore.png.
//   tube_report [DECK] [--out reports/tube] [--threads 2] [--set k=v ...] [--reference FILE]
#include <cmath>
#include <fstream>
#include <iostream>

#include "validation/case_run.hpp"
#include "validation/cases/tube/tube_case.hpp"
#include "validation/figures.hpp"
#include "validation/plot.hpp"
#include "validation/table.hpp"

int main(int argc, char** argv) {
  using namespace sph::validation;
  try {
    namespace fs = std::filesystem;
    int exit_code = 0;
    const auto setup = report_setup(argc, argv,
                                    {"Expanding copper tube: Johnson-Cook fracture",
                                     SPH_CASE_DIR "/expanding_tube.toml", "reports/tube", SPH_CASE_REFERENCE},
                                    exit_code);
    if (!setup) return exit_code;
    const auto& deck = setup->deck;
    const fs::path out = setup->out;
    struct Variant {
      std::string name, file;
      sph::driver::Deck deck;
    };
    auto normalised = deck, bare = deck, bare_normalised = deck;
    normalised.velocity_gradient = bare_normalised.velocity_gradient = "normalised";
    bare.pressure_terms.artificial_stress.epsilon = bare_normalised.pressure_terms.artificial_stress.epsilon = 0.0;
    const Variant variants[] = {{"the deck (tensor artificial stress, SPH gradient)", "deck", deck},
                                {"normalised gradient (S3n)", "normalised", normalised},
                                {"no artificial stress", "bare", bare},
                                {"no artificial stress, normalised gradient", "bare_normalised", bare_normalised}};
    Table t({"run", "first fracture: bore radius [mm]", "at t [us]", "eps_p of the failed (median)",
             "uniform-tube bound (U3): bore radius [mm]", "eps (U1) there", "bore -P/Y before (median; (U2) 0.577)",
             "mid wall eps_p / (U1) before", "failed at the end", "pieces at the end", "cycles"});
    Figures figures(setup->reference, "tube_bore.png", "");
    figures.set_headline("first-fracture bore radius, " + variants[0].name);
    std::vector<std::string> args{(out / "tube_bore.png").string()};
    const char* styles[] = {"r-", "b--", "g-.", "k:"};
    int k = 0;
    for (const Variant& v : variants) {
      const TubeMeasurement m = measure_tube(v.deck);
      const auto mm = [](double x) { return x > 0 ? fixed(1e3 * x, 2) : std::string("none"); };
      t.row({v.name, mm(m.fracture_radius), m.fracture_radius > 0 ? fixed(1e6 * m.fracture_time, 2) : "-",
             m.fracture_radius > 0 ? fixed(m.fracture_strain, 3) : "-",
             mm(m.uniform_fracture_radius) + (m.uniform_extrapolated ? " (past the end)" : ""),
             m.uniform_fracture_radius > 0 ? fixed(m.uniform_fracture_strain, 3) : "-", fixed(m.triaxiality_before, 3),
             fixed(m.mid_strain_before, 3), fixed(100.0 * m.failed_end, 1) + " %", std::to_string(m.pieces),
             std::to_string(m.cycles)});
      if (k == 0)
        figures.add(Figure::measurement("uniform-tube bound (U3), bore radius", 1e3 * m.uniform_fracture_radius, "mm"));
      if (m.fracture_radius > 0)  // a run that never fractures has no such figure
        figures.add(Figure::measurement("first-fracture bore radius, " + v.name, 1e3 * m.fracture_radius, "mm"));
      figures.add(Figure::measurement("bore triaxiality before fracture, " + v.name, m.triaxiality_before, "1"));
      const fs::path csv = out / ("tube_" + v.file + ".csv");
      std::ofstream c(csv);
      c << "t_us,bore_mm,bore_velocity,bore_triaxiality,mid_strain_ratio,failed_percent,uniform_damage\n";
      for (std::size_t s = 0; s < m.t.size(); ++s)
        c << 1e6 * m.t[s] << "," << 1e3 * m.bore_radius[s] << "," << m.bore_velocity[s] << "," << m.bore_triaxiality[s]
          << "," << m.mid_strain_ratio[s] << "," << 100.0 * m.failed_fraction[s] << "," << m.uniform_damage[s] << "\n";
      args.push_back("--curve");
      args.push_back(csv.string() + ":t_us:failed_percent:failed %, " + v.file + ":" + styles[k++]);
    }
    const std::string text =
        "# Expanding copper tube\n\n" + deck.title +
        "\n\nThe first fracture: the first sample (every 20 cycles) with >= 1 % of the particles failed; the bore: "
        "the particles laid in the innermost ring, their mean radius. The uniform-tube bound (tube_case.hpp "
        "(U1)-(U3)): the bore radius at which Johnson & Cook's (1985) damage of a uniformly deforming wall reaches "
        "1, integrated along the run's own bore; a tube that necks fractures before it, so it bounds the first "
        "fracture from above. Before the fracture, the bore's triaxiality -P/Y should be (U2)'s 1/sqrt 3 = 0.577 and "
        "the mid wall's plastic strain the kinematic (U1) (ratio 1; the impulsive start's ringing adds plastic "
        "strain beyond it).\n\n" +
        t.markdown() + "\n![failed fraction](tube_bore.png)\n";
    std::ofstream md(out / "report.md");
    md << text;
    md.close();
    std::cout << text;
    for (const char* a : {"--xlabel", "t [us]", "--ylabel", "failed particles [%]", "--title", "Expanding tube"})
      args.push_back(a);
    run_plot("plot_curves.py", args);
    figures.write(out, {deck.file.string()}, deck_particles(deck), setup->threads);
    return 0;
  } catch (const std::exception& e) {
    std::cerr << "tube_report: " << e.what() << "\n";
    return 1;
  }
}
