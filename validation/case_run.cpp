#include "validation/case_run.hpp"

#include <cstdlib>
#include <stdexcept>

namespace sph::validation {

void run_plot(const std::string& script, const std::string& arguments) {
  const std::string command = "/usr/bin/python3 \"" SPH_SOURCE_DIR "/validation/" + script + "\" " + arguments;
  if (std::system(command.c_str()) != 0)
    throw std::runtime_error("plot failed (needs /usr/bin/python3 with python3-matplotlib): " + command);
}

}  // namespace sph::validation
