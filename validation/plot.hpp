#pragma once
// Running the validation's plot scripts (validation/plot_*.py) and the
// driver's particle pictures (src/plot/particles.py, the script `sph plot`
// draws with) from a report. Programs are spawned by the driver's
// run_program (src/spawn.hpp): an argument vector, no shell.
#include <string>
#include <vector>

#include "src/spawn.hpp"

namespace sph::validation {

using driver::plot_python;
using driver::run_program;

/// Where the validation's plot scripts live (the source tree's validation/).
std::string plot_script_dir();

/// Runs validation/<script> under plot_python() with `arguments`; throws
/// std::runtime_error naming the command if it fails.
void run_plot(const std::string& script, const std::vector<std::string>& arguments);

/// A picture of particles from a CSV through the script `sph plot` uses
/// (src/plot/particles.py; its arguments in its usage text): `arguments` are
/// the CSV, the PNG, then options such as --color COLUMN --categorical --names ...
void plot_particles(const std::vector<std::string>& arguments);

}  // namespace sph::validation
