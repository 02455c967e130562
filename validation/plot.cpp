#include "validation/plot.hpp"

#ifndef SPH_PLOT_SCRIPT_DIR
#error "SPH_PLOT_SCRIPT_DIR (validation/ in the source tree) must be defined by the build"
#endif

namespace sph::validation {

std::string plot_script_dir() { return SPH_PLOT_SCRIPT_DIR; }

void run_plot(const std::string& script, const std::vector<std::string>& arguments) {
  driver::run_python_script(plot_script_dir() + "/" + script, arguments);
}

void plot_particles(const std::vector<std::string>& arguments) {
  driver::run_python_script(driver::plot_script("particles.py"), arguments);
}

}  // namespace sph::validation
