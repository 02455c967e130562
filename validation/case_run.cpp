#include "validation/case_run.hpp"

#include <omp.h>

#include <cstdlib>

#include <CLI/CLI.hpp>
#include <stdexcept>

namespace sph::validation {

std::optional<ReportSetup> report_setup(int argc, char** argv, const std::string& description,
                                        const std::string& default_deck, const std::string& default_out,
                                        int& exit_code, const std::vector<ReportFlag>& flags) {
  CLI::App app{description};
  std::string deck_file = default_deck, out = default_out;
  int threads = 2;
  std::vector<std::string> overrides;
  app.add_option("deck", deck_file, "deck (default " + default_deck + ")");
  app.add_option("--out,-o", out, "report folder (default " + default_out + ")");
  app.add_option("--threads,-t", threads, "OpenMP threads")->check(CLI::PositiveNumber);
  app.add_option("--set,-s", overrides, "override deck values")->take_all();
  for (const ReportFlag& f : flags) app.add_flag("--" + f.name, *f.value, f.description);
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    exit_code = app.exit(e);
    return std::nullopt;
  }
  omp_set_num_threads(threads);
  std::filesystem::create_directories(out);
  return ReportSetup{driver::load_deck(deck_file, overrides), out};
}

void run_plot(const std::string& script, const std::string& arguments) {
  const std::string command = "/usr/bin/python3 \"" SPH_SOURCE_DIR "/validation/" + script + "\" " + arguments;
  if (std::system(command.c_str()) != 0)
    throw std::runtime_error("plot failed (needs /usr/bin/python3 with python3-matplotlib): " + command);
}

}  // namespace sph::validation
