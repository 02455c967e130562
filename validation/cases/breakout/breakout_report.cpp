// breakout_report: planar shock breakout (cases/breakout.toml). Runs the deck
// and two variants (its spall cut-off with the instant model, the one before
// issue 15; hydro-only: no spall cut-off) and writes DIR/report.md:
// the exact Hugoniot and release (validation/breakout.hpp) and, per run, the
// rear particle's and the last rows' velocity over the window against the
// exact free-surface velocity; DIR/trace_<run>.csv (every cycle: t, rear
// particle velocity, last rows' velocity, rear pressure, density, failed) and
// DIR/breakout.png. --profile also writes DIR/profile.csv (every particle every
// 10 cycles, the deck's run).
//   breakout_report [DECK] [--out reports/breakout] [--threads 2] [--set k=v ...] [--reference FILE] [--profile]
#include <fstream>
#include <iostream>

#include "validation/case_run.hpp"
#include "validation/cases/breakout/breakout_case.hpp"
#include "validation/figures.hpp"
#include "validation/table.hpp"

int main(int argc, char** argv) {
  using namespace sph::validation;
  try {
    namespace fs = std::filesystem;
    int exit_code = 0;
    bool profile = false;
    const auto setup = report_setup(argc, argv,
                                    {"Planar shock breakout: free-surface velocity against the exact release",
                                     SPH_CASE_DIR "/breakout.toml",
                                     "reports/breakout",
                                     SPH_CASE_REFERENCE,
                                     {{"profile", "write every particle every 10 cycles (profile.csv)", &profile}}},
                                    exit_code);
    if (!setup) return exit_code;
    const auto& deck = setup->deck;
    const auto& ref = setup->reference;
    const fs::path out = setup->out;
    const double tolerance = ref.value("tolerance.free_surface_velocity", "bound", "1");
    Figures figures(ref, "breakout.png", "");

    enum class Spall { deck, instant, none };
    struct Variant {
      std::string name, file;
      Spall spall;
    };
    const Variant variants[] = {
        {"the deck", "deck", Spall::deck},
        {"the deck's P_min, spall_model = instant (before issue 15)", "instant", Spall::instant},
        {"hydro-only (no spall cut-off)", "hydro", Spall::none}};
    Table t({"run", "rear particle [m/s]", "vs exact", "last rows [m/s]", "vs exact", "shocked P [GPa]",
             "shocked u [m/s]", "failed (target)", "cycles"});
    BreakoutMeasurement first;
    for (const Variant& v : variants) {
      auto d = deck;
      for (auto& m : d.materials) {
        if (v.spall == Spall::none) m.spall = {};
        if (v.spall == Spall::instant) m.spall.model = sph::physics::SpallCutoff::Model::instant;
      }
      const auto r = measure_breakout(d, {}, profile ? out / ("profile_" + v.file + ".csv") : fs::path{}, 2);
      if (v.spall == Spall::deck) first = r;
      const double u = r.exact.free_surface_velocity;
      auto rear = Figure::against("free-surface velocity (rear particle), " + v.file, r.rear_velocity, "m/s", u,
                                  "exact");
      // the requirement is the deck's; the instant and hydro-only runs show what it guards against
      if (v.spall == Spall::deck) rear.within_percent(100 * tolerance);
      figures.add(rear);
      figures.add(Figure::against("free-surface velocity (last rows), " + v.file, r.rows_velocity, "m/s", u, "exact"));
      t.row({v.name, fixed(r.rear_velocity, 1), percent_change(r.rear_velocity, u, 2), fixed(r.rows_velocity, 1),
             percent_change(r.rows_velocity, u, 2),
             format("%.2f (%s)", r.shocked_pressure * 1e-9,
                    percent_change(r.shocked_pressure, r.exact.target.p, 2).c_str()),
             format("%.0f (%s)", r.shocked_velocity,
                    percent_change(r.shocked_velocity, r.exact.interface_velocity, 2).c_str()),
             format("%zu (%zu)", r.failed, r.failed_target), std::to_string(r.cycles)});
      std::ofstream c(out / ("trace_" + v.file + ".csv"));
      c << "t_us,rear_velocity,rows_velocity,rear_pressure_gpa,rear_density,rear_failed,exact\n";
      for (std::size_t k = 0; k < r.trace.t.size(); ++k)
        c << r.trace.t[k] * 1e6 << "," << r.trace.rear_velocity[k] << "," << r.trace.rows_velocity[k] << ","
          << r.trace.rear_pressure[k] * 1e-9 << "," << r.trace.rear_density[k] << "," << r.trace.rear_failed[k] << ","
          << u << "\n";
    }
    const auto& x = first.exact;
    Table e({"quantity", "value"});
    e.row({"interface (particle) velocity u_p", format("%.2f m/s", x.interface_velocity)});
    e.row({"shock pressure", format("%.3f GPa", x.target.p * 1e-9)});
    e.row({"shock speed in the target", format("%.1f m/s", x.target.shock_speed)});
    e.row({"shocked density", format("%.1f kg/m^3", x.target.rho)});
    e.row({"release gain Int dP/(rho c)", format("%.2f m/s", x.release.velocity_gain)});
    e.row({"free-surface velocity u_fs", format("%.2f m/s", x.free_surface_velocity)});
    e.row({"released density (P = 0)", format("%.1f kg/m^3", x.release.rho)});
    e.row({"breakout; window",
           format("%.4f us; %.4f-%.4f us", first.t_breakout * 1e6, first.window_begin * 1e6, first.window_end * 1e6)});
    const std::string text =
        "# Planar shock breakout: free-surface velocity\n\n" + deck.title + "\n\nExact (validation/breakout.hpp):\n\n" +
        e.markdown() +
        format(
            "\nSPH, time means over the window; last rows = the %d target particles farthest out, "
            "mass-weighted; shocked P and u: medians over the target particles above P_H / 2 at half the breakout "
            "time (against the exact Hugoniot state). Requirement: within %.1f %% of the exact u_fs.\n\n",
            BreakoutOptions{}.rows, 100.0 * tolerance) +
        t.markdown() + "\n![free-surface velocity](breakout.png)\n";
    std::ofstream md(out / "report.md");
    md << text;
    md.close();
    std::cout << text;
    const std::string dc = (out / "trace_deck.csv").string(), hc = (out / "trace_hydro.csv").string(),
                      ic = (out / "trace_instant.csv").string();
    run_plot("plot_curves.py",
             {(out / "breakout.png").string(),                                //
              "--curve", dc + ":t_us:rear_velocity:rear particle (deck):r-",  //
              "--curve", dc + ":t_us:rows_velocity:last rows (deck):m--",     //
              "--curve", ic + ":t_us:rear_velocity:rear particle (instant):g-", "--curve",
              hc + ":t_us:rear_velocity:rear particle (hydro-only):b-", "--curve",
              hc + ":t_us:rows_velocity:last rows (hydro-only):c--", "--curve", dc + ":t_us:exact:exact u_fs:k:",  //
              "--xlabel", "t [us]", "--ylabel", "velocity [m/s]", "--title", "Target rear surface after breakout"});
    figures.write(out, {deck.file.string()}, deck_particles(deck), setup->threads);
    return 0;
  } catch (const std::exception& e) {
    std::cerr << "breakout_report: " << e.what() << "\n";
    return 1;
  }
}
