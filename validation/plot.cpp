#include "validation/plot.hpp"

#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <stdexcept>

extern char** environ;

#ifndef SPH_PYTHON
#error "SPH_PYTHON (the interpreter with matplotlib) must be defined by the build"
#endif
#ifndef SPH_PLOT_SCRIPT_DIR
#error "SPH_PLOT_SCRIPT_DIR (validation/ in the source tree) must be defined by the build"
#endif

namespace sph::validation {

namespace {

/// Spawns argv[0] with argv and waits for it; with `output` given, the child's
/// stdout goes into it through a pipe. Returns the exit status (128 + signal).
int spawn_and_wait(const std::vector<std::string>& argv, std::string* output) {
  if (argv.empty()) throw std::invalid_argument("run_program: no program");
  std::vector<char*> args;
  for (const auto& a : argv) args.push_back(const_cast<char*>(a.c_str()));
  args.push_back(nullptr);
  std::fflush(stdout);
  std::fflush(stderr);
  int pipe_fd[2] = {-1, -1};
  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  if (output) {
    if (pipe(pipe_fd) != 0) throw std::runtime_error("cannot make a pipe for " + argv[0] + ": " + std::strerror(errno));
    posix_spawn_file_actions_adddup2(&actions, pipe_fd[1], STDOUT_FILENO);
    posix_spawn_file_actions_addclose(&actions, pipe_fd[0]);
    posix_spawn_file_actions_addclose(&actions, pipe_fd[1]);
  }
  pid_t pid = 0;
  const int err = posix_spawn(&pid, args[0], &actions, nullptr, args.data(), environ);
  posix_spawn_file_actions_destroy(&actions);
  if (output) close(pipe_fd[1]);
  if (err) {
    if (output) close(pipe_fd[0]);
    throw std::runtime_error("cannot start " + argv[0] + ": " + std::strerror(err));
  }
  if (output) {
    char buffer[4096];
    for (;;) {
      const ssize_t n = read(pipe_fd[0], buffer, sizeof buffer);
      if (n > 0) output->append(buffer, static_cast<std::size_t>(n));
      else if (n == 0 || errno != EINTR) break;
    }
    close(pipe_fd[0]);
  }
  int status = 0;
  while (waitpid(pid, &status, 0) < 0)
    if (errno != EINTR) throw std::runtime_error("waiting for " + argv[0] + ": " + std::strerror(errno));
  if (WIFEXITED(status)) return WEXITSTATUS(status);
  if (WIFSIGNALED(status)) return 128 + WTERMSIG(status);
  return 1;
}

}  // namespace

int run_program(const std::vector<std::string>& argv) { return spawn_and_wait(argv, nullptr); }

int run_program(const std::vector<std::string>& argv, std::string& output) { return spawn_and_wait(argv, &output); }

const char* plot_python() { return SPH_PYTHON; }
std::string plot_script_dir() { return SPH_PLOT_SCRIPT_DIR; }

void run_plot(const std::string& script, const std::vector<std::string>& arguments) {
  std::vector<std::string> argv{plot_python(), plot_script_dir() + "/" + script};
  argv.insert(argv.end(), arguments.begin(), arguments.end());
  if (run_program(argv) != 0) {
    std::string command;
    for (const auto& a : argv) command += (command.empty() ? "" : " ") + ("'" + a + "'");
    throw std::runtime_error("plot failed (needs " + std::string(plot_python()) +
                             " with python3-matplotlib): " + command);
  }
}

}  // namespace sph::validation
