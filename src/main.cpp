// sph: the command-line driver.
//   sph run DECK [--threads N] [--out DIR] [--set section.key=value ...] [--max-steps N] [--no-output]
//   sph keys     (every deck key: unit, default or derived rule, range or choices, variant, meaning)
#include <iostream>

#include <CLI/CLI.hpp>

#include "src/run.hpp"

int main(int argc, char** argv) {
  using namespace sph::driver;
  CLI::App app{
      "sph: a shared-memory SPH hydrocode (Buruchenko 2002 method and test cases).\n"
      "Decks are TOML files; values are SI unless written as \"value unit\" strings."};
  app.footer(
      "Exit codes: 0 done (also --help); 1 an input/output or system error (the message says which);\n"
      "2 bad input: a deck that cannot be run (file:line: key: what is allowed) or bad arguments;\n"
      "3 the run stopped on a non-physical state (step, particle, field; what was written stays valid).");
  app.require_subcommand(1);

  std::string deck_file;
  std::vector<std::string> overrides;
  RunOptions options;
  long max_steps = 0;
  std::string out_dir;
  auto* run = app.add_subcommand("run", "run a deck, writing DIR/<deck>.pvd, .vtu snapshots and DIR/summary.json");
  run->add_option("deck", deck_file, "input deck (TOML)")->required();
  run->add_option("--threads,-t", options.threads, "OpenMP threads (default: all cores)")->check(CLI::PositiveNumber);
  run->add_option("--out,-o", out_dir, "output folder (default: the deck's output.directory)");
  run->add_option("--set,-s", overrides,
                  "override a deck value, e.g. --set numerics.end_time=1e-6 --set block.0.density=\"8.93 g/cm3\"")
      ->take_all();
  run->add_option("--max-steps", max_steps, "stop after N cycles")->check(CLI::PositiveNumber);
  run->add_flag("--no-output", options.no_output, "write no snapshots (summary.json is still written)");
  run->add_flag("--quiet,-q", options.quiet, "no progress lines");
  run->add_option("--progress", options.progress_every, "cycles between progress lines (default 100)");

  auto* keys = app.add_subcommand(
      "keys", "list every deck key: unit, default (or derived rule), range or allowed choices (with their "
              "dimensions), the variant it applies to, and meaning");

  try {
    app.parse(argc, argv);
  } catch (const CLI::Success& e) {  // --help
    return app.exit(e);
  } catch (const CLI::ParseError& e) {  // bad arguments are bad input: exit 2, not CLI11's own 1xx codes
    app.exit(e);
    return 2;
  }

  if (keys->parsed()) {
    std::cout << describe_deck_keys();
    return 0;
  }
  try {
    const Deck deck = load_deck(deck_file, overrides);
    if (max_steps > 0) options.max_steps = max_steps;
    if (!out_dir.empty()) options.out = out_dir;
    const RunReport r = run_deck(deck, options);
    std::cout << deck_file << ": " << r.steps << " cycles to t = " << r.time << " s, " << r.particles
              << " particles, " << r.wall_seconds << " s wall (" << (r.wall_seconds > 0 ? r.steps / r.wall_seconds : 0)
              << " cycles/s)\n";
    return 0;
  } catch (const DeckError& e) {
    std::cerr << "sph: bad deck: " << e.what() << "\n";
    return 2;
  } catch (const RunError& e) {
    std::cerr << "sph: run stopped: " << e.what() << "\n";
    return 3;
  } catch (const std::exception& e) {
    std::cerr << "sph: error: " << e.what() << "\n";
    return 1;
  }
}
