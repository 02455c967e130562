// impact_report: a hypervelocity impact deck (Buruchenko 2002 §1.5-1.8) run
// and its debris cloud measured (validation/cases/impact/impact_case.hpp): cloud length
// from the plate's rear face (extreme particle and cone vertex), front
// velocity, width, hole in the plate, cycles and conservation, beside the
// experiment and the paper where they exist (T4-1554, Tables 2-4), and PNG
// pictures of the cloud at each measurement time.
//   impact_report [DECK=cases/cu_al_impact.toml] [--out reports/cu_al_impact] [--threads 2]
//                 [--set k=v ...] [--tension-study]
// Measurement times: the deck's output.times, else its end time.
// --tension-study also runs the deck hydro-only (no spall cut-off, no
// artificial stress) and with the spall cut-off alone, to the last time.
#include <algorithm>
#include <cmath>
#include <limits>
#include <cstdio>
#include <fstream>
#include <iostream>
#include <string>

#include "validation/case_run.hpp"
#include "validation/cases/impact/impact_case.hpp"

namespace {

using namespace sph::validation;

/// T4-1554: experiment (Table 2) and the paper's SPH (Tables 3-4; the tables'
/// percentages recomputed from their values, some printed ones are typos).
struct Reference {
  double t, length, velocity;  // experiment [mm], [km/s] (NaN: none)
  double coarse_extreme, coarse_vertex, fine_extreme, fine_vertex;  // paper SPH [mm]
  double coarse_velocity, fine_velocity;                            // paper SPH [km/s]
};
constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
const Reference kZinc[] = {
    {10.5e-6, 55.4, kNaN, 61.63, 56.54, 59.2, 56.48, kNaN, 5.73},
    {18.2e-6, 96.8, 5.38, 106.03, 97.24, 103.0, 97.265, 5.28, 5.73},
    {25.9e-6, 135.4, 5.01, 151.03, 139.63, 148.03, 138.1, 5.505, 5.73},
};
constexpr double kZincHole = 10.0, kPaperHole = 13.709;  // mm: experiment and CTH; the paper's SPH

const Reference* zinc_reference(double t) {
  for (const auto& r : kZinc)
    if (std::abs(r.t - t) < 1e-9) return &r;
  return nullptr;
}

std::string pct(double value, double reference) {
  if (!std::isfinite(value) || !std::isfinite(reference)) return "";
  char buf[32];
  std::snprintf(buf, sizeof buf, " (%+.1f %%)", 100.0 * (value / reference - 1.0));
  return buf;
}

std::string num(double v, const char* fmt = "%.2f") {
  if (!std::isfinite(v)) return "-";
  char buf[32];
  std::snprintf(buf, sizeof buf, fmt, v);
  return buf;
}

bool is_zinc_test(const sph::driver::Deck& deck, const ImpactGeometry& g) {
  return deck.materials.size() == 1 && std::abs(g.speed - 4970.0) < 1.0;
}

}  // namespace

int main(int argc, char** argv) {
  try {
    namespace fs = std::filesystem;
    int exit_code = 0;
    bool tension_study = false;
    const auto setup = report_setup(argc, argv, "Hypervelocity impact: debris cloud against experiment and paper",
                                    SPH_CASE_DIR "/cu_al_impact.toml", "reports/cu_al_impact", exit_code,
                                    {{"tension-study", "also run hydro-only and spall-only, to the last time", &tension_study}});
    if (!setup) return exit_code;
    const auto& deck = setup->deck;
    const fs::path out = setup->out;
    std::vector<double> times = deck.output_times;
    if (times.empty()) times.push_back(deck.end_time);
    std::sort(times.begin(), times.end());

    const auto h = measure_impact(deck, times, out);
    const auto& g = h.geometry;
    const bool zinc = is_zinc_test(deck, g);
    std::size_t particles = 0;
    for (const auto& b : deck.blocks) {
      std::size_t n = 1;
      for (long c : b.count) n *= static_cast<std::size_t>(c);
      particles += n;
    }

    std::ofstream md(out / "report.md");
    char buf[2048];
    std::snprintf(buf, sizeof buf,
                  "# %s\n\n%zu particles, %ld cycles to t = %.4g us%s, "
                  "%.1f s wall on the report's threads; total energy change %.2e, axial momentum change %.2e "
                  "(relative).\n\nFormulation '%s'; artificial stress epsilon = %g; spall cut-off P_min per material:",
                  deck.title.c_str(), particles, h.cycles, times.back() * 1e6,
                  zinc ? "" : " (the paper: 3551 cycles for the Cu/Al impact)", h.wall_seconds,
                  (h.energy_end - h.energy_start) / h.energy_start,
                  (h.momentum_end - h.momentum_start) / std::abs(h.momentum_start), deck.formulation.c_str(),
                  deck.pressure_terms.artificial_stress.epsilon);
    md << buf;
    for (const auto& m : deck.materials)
      md << " " << m.name << " " << (m.spall.active() ? num(m.spall.minimum_pressure / 1e9, "%.3g") + " GPa" : "none");
    std::snprintf(buf, sizeof buf,
                  ".\n\nPlate rear face at axial %.4g mm, thickness %.4g mm; impact speed %.4g km/s.\n\n"
                  "Definitions (validation/cases/impact/impact_case.hpp): debris = particles beyond the plate's rear face; "
                  "length = front - rear face, the front being the farthest debris particle (extreme) or the "
                  "farthest with >= 3 debris neighbours within 2h (cone vertex, ignoring isolated particles); "
                  "front velocity = axial velocity of the extreme particle, and mass-weighted over 2h behind the "
                  "cone-vertex front; '1 %% mass' = the front with 1 %% of the debris mass ahead of it; FD = finite difference of the cone-vertex front between measurement times; "
                  "width = lateral extent of the debris (extreme; 1-99 %% by mass); hole = empty run of 2-spacing "
                  "lateral bins around the axis with no plate particle within one plate thickness of the plate's "
                  "faces.\n\n",
                  g.rear_face * 1e3, g.plate_thickness * 1e3, g.speed / 1e3);
    md << buf;

    md << "| t [us] | length extreme [mm] | length cone vertex [mm] | front velocity extreme / slab / FD [km/s] | "
          "width extreme / 1-99 % [mm] | hole [mm] | failed particles |\n|---|---|---|---|---|---|---|\n";
    std::ofstream csv(out / "cloud.csv");
    csv << "t_us,length_extreme_mm,length_vertex_mm,velocity_extreme,velocity_slab,width_mm,robust_width_mm,hole_mm\n";
    double previous_front = kNaN, previous_t = kNaN;
    std::vector<double> fd;
    for (const auto& s : h.samples) {
      const double v_fd = std::isfinite(previous_t) ? front_velocity_fd(previous_front, previous_t, s.front_vertex, s.t) : kNaN;
      fd.push_back(v_fd);
      previous_front = s.front_vertex;
      previous_t = s.t;
      std::snprintf(buf, sizeof buf, "| %.4g | %s | %s | %s / %s / %s | %s / %s | %s%s | %zu |\n", s.t * 1e6,
                    num(s.cloud.length_extreme * 1e3).c_str(), num(s.length_vertex * 1e3).c_str(),
                    num(s.cloud.velocity_extreme / 1e3).c_str(), num(s.velocity_vertex.velocity / 1e3).c_str(),
                    num(v_fd / 1e3).c_str(), num(s.cloud.lateral.width * 1e3).c_str(),
                    num(s.cloud.lateral.robust_width * 1e3).c_str(), num(s.hole.width * 1e3).c_str(),
                    s.hole.open_low || s.hole.open_high ? " (open to the plate's edge)" : "", s.failed);
      md << buf;
      std::printf("%s", buf);
      csv << s.t * 1e6 << "," << s.cloud.length_extreme * 1e3 << "," << s.length_vertex * 1e3 << ","
          << s.cloud.velocity_extreme / 1e3 << "," << s.velocity_vertex.velocity / 1e3 << ","
          << s.cloud.lateral.width * 1e3 << "," << s.cloud.lateral.robust_width * 1e3 << "," << s.hole.width * 1e3
          << "\n";
    }

    if (!h.samples.empty() && h.samples.front().two_materials) {
      md << "\n## The material interface\n\nNeighbours within 2h. Interpenetrated = particles whose neighbours are "
            "mostly of the other material (of those with >= 4 neighbours); gap = nearest other-material over nearest "
            "own-material distance at the contact (1 for a clean contact).\n\n"
            "| t [us] | interface particles | interpenetrated (projectile / plate) | gap median | gap 95 % | gap max |\n"
            "|---|---|---|---|---|---|\n";
      for (const auto& s : h.samples) {
        const auto& q = s.interface;
        std::snprintf(buf, sizeof buf, "| %.4g | %zu%s | %zu of %zu / %zu of %zu | %s | %s | %s |\n", s.t * 1e6,
                      q.interface_particles, q.interface_particles ? "" : " (materials separated beyond 2h)", q.mixed_a,
                      q.judged_a, q.mixed_b, q.judged_b, num(q.gap_median).c_str(), num(q.gap_p95).c_str(),
                      num(q.gap_max).c_str());
        md << buf;
        std::printf("%s", buf);
      }
    }

    if (zinc) {
      md << "\n## Against the experiment (T4-1554, Table 2) and the paper's SPH (Tables 3-4)\n\n"
            "Percentages are against the experiment. The paper's starred values are 'at the cone vertex'.\n\n"
            "| t [us] | experiment length [mm] | this run: extreme | this run: cone vertex | this run: 1 % mass | "
            "paper 9 980: extreme | paper 9 980: cone vertex | paper 19 544: extreme | paper 19 544: cone vertex |\n"
            "|---|---|---|---|---|---|---|---|---|\n";
      for (const auto& s : h.samples) {
        const Reference* r = zinc_reference(s.t);
        if (!r) continue;
        const double le = s.cloud.length_extreme * 1e3, lv = s.length_vertex * 1e3, lq = s.cloud.length_robust * 1e3;
        std::snprintf(buf, sizeof buf, "| %.4g | %.1f | %s%s | %s%s | %s%s | %.2f%s | %.2f%s | %.2f%s | %.2f%s |\n",
                      s.t * 1e6, r->length, num(le).c_str(), pct(le, r->length).c_str(), num(lv).c_str(),
                      pct(lv, r->length).c_str(), num(lq).c_str(), pct(lq, r->length).c_str(),
                      r->coarse_extreme, pct(r->coarse_extreme, r->length).c_str(), r->coarse_vertex,
                      pct(r->coarse_vertex, r->length).c_str(), r->fine_extreme, pct(r->fine_extreme, r->length).c_str(),
                      r->fine_vertex, pct(r->fine_vertex, r->length).c_str());
        md << buf;
      }
      md << "\n| t [us] | experiment front velocity [km/s] | this run: extreme | slab at cone vertex | FD of cone vertex | "
            "slab at 1 % mass front | paper 9 980 (cone vertex) | paper 19 544 |\n|---|---|---|---|---|---|---|---|\n";
      for (std::size_t k = 0; k < h.samples.size(); ++k) {
        const auto& s = h.samples[k];
        const Reference* r = zinc_reference(s.t);
        if (!r) continue;
        const double ve = s.cloud.velocity_extreme / 1e3, vs = s.velocity_vertex.velocity / 1e3, vf = fd[k] / 1e3,
                     vq = s.cloud.velocity_robust.velocity / 1e3;
        std::snprintf(buf, sizeof buf, "| %.4g | %s | %s%s | %s%s | %s%s | %s%s | %s%s | %s%s |\n", s.t * 1e6,
                      num(r->velocity).c_str(), num(ve).c_str(), pct(ve, r->velocity).c_str(), num(vs).c_str(),
                      pct(vs, r->velocity).c_str(), num(vf).c_str(), pct(vf, r->velocity).c_str(), num(vq).c_str(),
                      pct(vq, r->velocity).c_str(),
                      num(r->coarse_velocity).c_str(), pct(r->coarse_velocity, r->velocity).c_str(),
                      num(r->fine_velocity).c_str(), pct(r->fine_velocity, r->velocity).c_str());
        md << buf;
      }
      const double hole = h.samples.back().hole.width * 1e3;
      std::snprintf(buf, sizeof buf,
                    "\nHole in the plate at %.4g us: %.2f mm%s; experiment and CTH 10 mm, the paper's SPH %.3f mm%s.\n",
                    h.samples.back().t * 1e6, hole, pct(hole, kZincHole).c_str(), kPaperHole,
                    pct(kPaperHole, kZincHole).c_str());
      md << buf;
    } else {
      md << "\nNo published cloud dimensions were found for this shot (shared/reference/validation-notes.md §5); "
            "the 1D impedance-match estimates there put the cloud front at roughly 40-48 mm and the bulk of the "
            "copper 28-32 mm beyond the rear face at 6.4 us (crude bounds, not measurements). The paper took 3551 "
            "cycles.\n";
    }

    const bool by_material = deck.materials.size() > 1;
    md << "\nPictures (coloured by " << (by_material ? "material" : "body: rod / plate") << "):\n\n";
    for (const auto& s : h.samples) {
      std::snprintf(buf, sizeof buf, "particles_%.4gus", s.t * 1e6);
      const std::string stem = buf;
      run_plot("plot_particles.py", "\"" + (out / (stem + ".csv")).string() + "\" \"" + (out / (stem + ".png")).string() +
                                        "\" --color " + (by_material ? "material" : "body") +
                                        " --categorical --scale 1e3 --unit mm --title \"" + deck.title + ", t = " +
                                        num(s.t * 1e6, "%.4g") + " us\"");
      md << "![" << stem << "](" << stem << ".png) ";
    }
    md << "\n";

    if (tension_study) {
      md << "\n## Tension handling: its effect at t = " << num(times.back() * 1e6, "%.4g") << " us\n\n"
         << "| run | length extreme [mm] | cone vertex [mm] | width [mm] | hole [mm] | failed | energy change | cycles |\n"
         << "|---|---|---|---|---|---|---|---|\n";
      struct Variant {
        std::string name;
        bool spall, stress;
      };
      const Variant variants[] = {{"hydro-only (no spall cut-off, no artificial stress)", false, false},
                                  {"spall cut-off only", true, false},
                                  {"as the deck", true, true}};
      int k = 0;
      std::string pictures_md;  // after the table, so the table stays whole
      for (const auto& v : variants) {
        sph::driver::Deck d = deck;
        if (!v.spall)
          for (auto& m : d.materials) m.spall = {};
        if (!v.stress) d.pressure_terms.artificial_stress.epsilon = 0.0;
        const fs::path dir = out / ("tension_" + std::to_string(k++));
        fs::create_directories(dir);
        const auto r = (v.spall && v.stress) ? h : measure_impact(d, {times.back()}, dir);
        const auto& s = r.samples.back();
        std::snprintf(buf, sizeof buf, "| %s | %s | %s | %s | %s | %zu | %.2e | %ld |\n", v.name.c_str(),
                      num(s.cloud.length_extreme * 1e3).c_str(), num(s.length_vertex * 1e3).c_str(),
                      num(s.cloud.lateral.width * 1e3).c_str(), num(s.hole.width * 1e3).c_str(), s.failed,
                      (r.energy_end - r.energy_start) / r.energy_start, r.cycles);
        md << buf;
        std::printf("%s", buf);
        if (!(v.spall && v.stress)) {
          std::snprintf(buf, sizeof buf, "particles_%.4gus", times.back() * 1e6);
          run_plot("plot_particles.py", "\"" + (dir / (std::string(buf) + ".csv")).string() + "\" \"" +
                                            (dir / (std::string(buf) + ".png")).string() + "\" --color " +
                                            (by_material ? "material" : "body") +
                                            " --categorical --scale 1e3 --unit mm --title \"" + v.name + "\"");
          pictures_md += "![" + v.name + "](" + dir.filename().string() + "/" + buf + ".png) ";
        }
      }
      md << "\n" << pictures_md << "\n";
    }
    return 0;
  } catch (const std::exception& e) {
    std::cerr << "impact_report: " << e.what() << "\n";
    return 1;
  }
}
