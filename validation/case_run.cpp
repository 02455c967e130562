#include "validation/case_run.hpp"

#include <omp.h>

#include <CLI/CLI.hpp>

#include "src/setup.hpp"

namespace sph::validation {

std::size_t deck_particles(const driver::Deck& deck) {
  switch (deck.dimension) {
    case 1: return driver::particles_from_deck<1>(deck).real();
    case 2: return driver::particles_from_deck<2>(deck).real();
    case 3: return driver::particles_from_deck<3>(deck).real();
  }
  throw std::invalid_argument("deck_particles: dimension " + std::to_string(deck.dimension) + " is not 1, 2 or 3");
}

std::optional<ReportSetup> report_setup(int argc, char** argv, const ReportDefaults& defaults, int& exit_code) {
  CLI::App app{defaults.description};
  std::string deck_file = defaults.deck, out = defaults.out, reference = defaults.reference;
  int threads = 2;
  std::vector<std::string> overrides;
  app.add_option("deck", deck_file, "deck (default " + defaults.deck + ")");
  app.add_option("--out,-o", out, "report folder (default " + defaults.out + ")");
  app.add_option("--threads,-t", threads, "OpenMP threads")->check(CLI::PositiveNumber);
  app.add_option("--set,-s", overrides, "override deck values")->take_all();
  app.add_option("--reference", reference, "the case's reference numbers (default " + defaults.reference + ")");
  for (const ReportFlag& f : defaults.flags) app.add_flag("--" + f.name, *f.value, f.description);
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    exit_code = app.exit(e);
    return std::nullopt;
  }
  omp_set_num_threads(threads);
  std::filesystem::create_directories(out);
  auto deck = driver::load_deck(deck_file, overrides);
  return ReportSetup{std::move(deck), out, Reference::load(reference), threads};
}

}  // namespace sph::validation
