#pragma once
// Shared plumbing of the 2D case reports: the real particles as plain arrays,
// and the command line every report takes.
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "physics/particles.hpp"
#include "src/deck.hpp"

namespace sph::validation {

struct Arrays2D {
  std::vector<double> x, y, vx, vy, rho, p, m;
  std::vector<std::int64_t> material, id;
};

inline Arrays2D arrays_of(const physics::Particles<2>& p) {
  Arrays2D a;
  for (std::size_t i = 0; i < p.real(); ++i) {
    a.x.push_back(p.x[i][0]);
    a.y.push_back(p.x[i][1]);
    a.vx.push_back(p.v[i][0]);
    a.vy.push_back(p.v[i][1]);
    a.rho.push_back(p.rho[i]);
    a.p.push_back(p.pressure[i]);
    a.m.push_back(p.m[i]);
    a.material.push_back(p.material[i]);
    a.id.push_back(p.id[i]);
  }
  return a;
}

/// The command line every case report takes:
///   NAME [DECK] [--out DIR] [--threads N] [--set section.key=value ...]
/// It loads the deck, sets the thread count and creates DIR.
struct ReportSetup {
  driver::Deck deck;
  std::filesystem::path out;
};

/// A report's own on/off switch, e.g. --tension-study.
struct ReportFlag {
  std::string name, description;
  bool* value;
};

/// `default_deck` is a path (a report passes SPH_CASE_DIR "/<deck>.toml", the
/// case folder's link to cases/). Parse argv; on --help or a bad command line returns the exit code to
/// leave main with in `exit_code` and no setup.
std::optional<ReportSetup> report_setup(int argc, char** argv, const std::string& description,
                                        const std::string& default_deck, const std::string& default_out,
                                        int& exit_code, const std::vector<ReportFlag>& flags = {});

/// Run a plotting script under Debian's python (python3-matplotlib); throws on failure.
void run_plot(const std::string& script, const std::string& arguments);

}  // namespace sph::validation
