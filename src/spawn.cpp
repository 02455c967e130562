// src/spawn.cpp -- see spawn.hpp.
#include "src/spawn.hpp"

#include <spawn.h>
#include <sys/wait.h>

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <stdexcept>

extern char** environ;

#ifndef SPH_PYTHON
#error "SPH_PYTHON (the interpreter with matplotlib) must be defined by the build"
#endif
#ifndef SPH_DRIVER_PLOT_DIR
#error "SPH_DRIVER_PLOT_DIR (src/plot/ in the source tree) must be defined by the build"
#endif

namespace sph::driver {

int run_program(const std::vector<std::string>& argv) {
  if (argv.empty()) throw std::invalid_argument("run_program: no program");
  std::vector<char*> args;
  for (const auto& a : argv) args.push_back(const_cast<char*>(a.c_str()));
  args.push_back(nullptr);
  std::fflush(stdout);
  std::fflush(stderr);
  pid_t pid = 0;
  if (const int err = posix_spawn(&pid, args[0], nullptr, nullptr, args.data(), environ))
    throw std::runtime_error("cannot start " + argv[0] + ": " + std::strerror(err));
  int status = 0;
  while (waitpid(pid, &status, 0) < 0)
    if (errno != EINTR) throw std::runtime_error("waiting for " + argv[0] + ": " + std::strerror(errno));
  if (WIFEXITED(status)) return WEXITSTATUS(status);
  if (WIFSIGNALED(status)) return 128 + WTERMSIG(status);
  return 1;
}

const char* plot_python() { return SPH_PYTHON; }

std::filesystem::path plot_script(const std::string& name) { return std::filesystem::path(SPH_DRIVER_PLOT_DIR) / name; }

void run_python_script(const std::filesystem::path& script, const std::vector<std::string>& arguments) {
  std::vector<std::string> argv{plot_python(), script.string()};
  argv.insert(argv.end(), arguments.begin(), arguments.end());
  if (run_program(argv) != 0) {
    std::string command;
    for (const auto& a : argv) command += (command.empty() ? "" : " ") + ("'" + a + "'");
    throw std::runtime_error("plot failed (needs " + std::string(plot_python()) +
                             " with python3-matplotlib): " + command);
  }
}

}  // namespace sph::driver
