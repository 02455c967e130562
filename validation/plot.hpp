#pragma once
// Running the validation's plot scripts (validation/plot_*.py) - and any
// other program - from a report, with an argument vector and no shell: each
// argument reaches the program as written, whatever quotes, '$', spaces or
// backslashes it holds (a deck title goes into a plot title unchanged).
#include <string>
#include <vector>

namespace sph::validation {

/// Spawns argv[0] (a path; not looked up in PATH) with argv as its
/// arguments, waits for it and returns its exit status (128 + signal number
/// if a signal ended it). Throws std::runtime_error if it cannot be started.
/// Flushes stdout first, so the child's output follows the caller's.
int run_program(const std::vector<std::string>& argv);
/// The same, the program's stdout collected into `output`.
int run_program(const std::vector<std::string>& argv, std::string& output);

/// The Python that has matplotlib (Debian's python3-matplotlib): /usr/bin/python3.
const char* plot_python();
/// Where the plot scripts live (the source tree's validation/).
std::string plot_script_dir();

/// Runs validation/<script> under plot_python() with `arguments`; throws
/// std::runtime_error naming the command if it fails.
void run_plot(const std::string& script, const std::vector<std::string>& arguments);

}  // namespace sph::validation
