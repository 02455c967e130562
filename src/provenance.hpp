#pragma once
// Where a result came from, recorded in every file a run writes (each .vtu's
// field data, summary.json's "provenance", each checkpoint's provenance/
// records): the code version and build (src/build_info.hpp), which pair rows
// ran, the thread count, the host and its CPU, the start time and the deck
// (its file and the MD5 digest of the resolved record, DIR/resolved.toml, so
// `md5sum DIR/resolved.toml` matches it).
#include <string>
#include <utility>
#include <vector>

#include "output/summary_json.hpp"

namespace sph::driver {

struct Provenance {
  /// (name, value) in a fixed order; names are the .vtu field-data array names.
  std::vector<std::pair<std::string, std::string>> items;
  /// The value of `name`; throws std::out_of_range if there is none.
  const std::string& at(const std::string& name) const;
  output::JsonObject json() const;
};

/// The provenance of a run starting now. `vector_rows`: the pair rates run the
/// 8-lane rows; `threads`: OpenMP's team size for the run.
Provenance run_provenance(const std::string& deck_file, const std::string& resolved_toml, bool vector_rows,
                          int threads);

/// The first "model name" of /proc/cpuinfo ("unknown" where there is none).
std::string host_cpu();

}  // namespace sph::driver
