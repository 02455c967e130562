#pragma once
// Running other programs - the plotting scripts under the Python that has
// matplotlib - with an argument vector and no shell: each argument reaches
// the program as written, whatever quotes, '$', spaces or backslashes it holds
// (a deck title goes into a plot title unchanged). Used by `sph plot` and by
// the validation reports (validation/plot.hpp).
#include <filesystem>
#include <string>
#include <vector>

namespace sph::driver {

/// Spawns argv[0] (a path; not looked up in PATH) with argv as its
/// arguments, waits for it and returns its exit status (128 + signal number
/// if a signal ended it). Throws std::runtime_error if it cannot be started.
/// Flushes stdout first, so the child's output follows the caller's.
int run_program(const std::vector<std::string>& argv);

/// The Python that has matplotlib (Debian's python3-matplotlib): /usr/bin/python3.
const char* plot_python();

/// A plotting script the driver ships (src/plot/<name> in the source tree, whose path the
/// build compiles in: the scripts run from the sources, so an edit needs no rebuild).
std::filesystem::path plot_script(const std::string& name);

/// Runs `script` under plot_python() with `arguments`; throws std::runtime_error naming the
/// command (each argument quoted) if it does not exit with 0.
void run_python_script(const std::filesystem::path& script, const std::vector<std::string>& arguments);

}  // namespace sph::driver
