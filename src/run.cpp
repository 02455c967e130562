#include "src/run.hpp"

#include <omp.h>

#include "src/checkpoints.hpp"

namespace sph::driver {

namespace {

template <int Dim>
RunReport run_dim(const Deck& deck, const RunOptions& options) {
  Simulation<Dim> sim(deck);
  const RunResult<Dim> r = sim.run(options);
  if (r.failure) throw *r.failure;
  return RunReport{r.first_step,
                   r.steps,
                   r.time,
                   r.wall_seconds,
                   sim.particles().real(),
                   r.shares,
                   r.neighbour_builds,
                   r.pairs,
                   r.vector_rows,
                   r.interrupted_by,
                   options.out.value_or(deck.output_directory),
                   r.checkpoint};
}

}  // namespace

RunReport run_deck(const Deck& deck, const RunOptions& options) {
  if (options.threads > 0) omp_set_num_threads(options.threads);
  switch (deck.dimension) {
    case 1: return run_dim<1>(deck, options);
    case 2: return run_dim<2>(deck, options);
    default: return run_dim<3>(deck, options);
  }
}

RunReport restart_run(const std::filesystem::path& from, RunOptions options) {
  namespace fs = std::filesystem;
  fs::path file = from;
  std::string older;  // for a damaged newest checkpoint of a folder: the one before it
  std::error_code ec;
  if (fs::is_directory(from, ec)) {
    const std::vector<fs::path> found = checkpoints_in(from);
    if (found.empty())
      throw output::CheckpointError(from.string() +
                                    ": no checkpoint here (a run writes one with --checkpoint-every N, and always "
                                    "when a signal or a non-physical state stops it)");
    file = found.back();
    older = found.size() > 1 ? "; the one before it: sph restart " + found[found.size() - 2].string()
                             : "; there is no older checkpoint";
  }
  try {
    options.resume = std::make_shared<output::CheckpointRecords>(output::read_checkpoint(file));
  } catch (const output::CheckpointError& e) {
    throw output::CheckpointError(e.what() + older);
  }
  const output::CheckpointRecords& c = *options.resume;
  const Deck deck = load_deck_text(c.text("deck/file"), c.text("deck/resolved"));
  options.out = file.parent_path().empty() ? fs::path(".") : file.parent_path();
  return run_deck(deck, options);
}

}  // namespace sph::driver
