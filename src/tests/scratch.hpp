#pragma once
// Scratch folders and decks for the driver tests. ctest runs test cases as
// parallel processes, so every folder carries the process id: no test can
// remove or rewrite another's files. A process removes its folders when it
// exits.
#include <unistd.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>
#include <system_error>
#include <vector>

namespace sph::test {

/// The scratch folders this process made, removed at its exit.
struct ScratchFolders {
  std::vector<std::filesystem::path> made;
  ~ScratchFolders() {
    std::error_code ignored;
    for (const auto& dir : made) std::filesystem::remove_all(dir, ignored);
  }
};
inline ScratchFolders& scratch_folders() {
  static ScratchFolders folders;
  return folders;
}

/// An empty folder of the system's temporary directory, unique to `name` and
/// this process.
inline std::filesystem::path scratch(const std::string& name) {
  const auto dir =
      std::filesystem::temp_directory_path() / ("sph_test_" + name + "_" + std::to_string(::getpid()));
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  auto& made = scratch_folders().made;
  if (std::find(made.begin(), made.end(), dir) == made.end()) made.push_back(dir);
  return dir;
}

/// A file's bytes.
inline std::string file_bytes(const std::filesystem::path& file) {
  std::ifstream in(file, std::ios::binary);
  return std::string(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
}

/// A .vtu snapshot's state: its bytes from `<Piece` on (points, point arrays).
/// The field data before it also holds the run's provenance (deck file, start
/// time, threads: src/provenance.hpp), which two runs of one state differ in.
inline std::string snapshot_state(const std::filesystem::path& vtu) {
  const std::string bytes = file_bytes(vtu);
  const auto piece = bytes.find("<Piece");
  return piece == std::string::npos ? std::string() : bytes.substr(piece);
}

/// Write `text` as deck `file` in scratch folder `name`; returns its path.
inline std::filesystem::path write_deck(const std::string& name, const std::string& file, const std::string& text) {
  const auto path = scratch(name) / file;
  std::ofstream(path) << text;
  return path;
}

/// A copper block (12 x 6) hitting a plate (40 x 5) of `plate` at 5 km/s, 272 particles to 2 us,
/// snapshots every `interval`, in pressure form `formulation` (empty: the deck's default), as
/// deck small_impact.toml in scratch folder `folder`.
inline std::filesystem::path small_impact_deck(const std::string& folder, const std::string& formulation,
                                               const std::string& plate, const std::string& interval) {
  return write_deck(folder, "small_impact.toml",
                    std::string(R"(
[case]
title = "small Cu/Al impact"
dimension = 2
[numerics]
)") + (formulation.empty() ? "" : "formulation = \"" + formulation + "\"\n") +
                        R"(end_time = "2 us"
[output]
interval = ")" + interval +
                        R"("
[[material]]
name = "copper"
eos = "mie_gruneisen"
library = "copper"
[[material]]
name = "aluminium"
eos = "mie_gruneisen"
library = "aluminium"
[[block]]
material = "copper"
lower = ["-1.2 mm", "0 mm"]
count = [12, 6]
spacing = "0.2 mm"
velocity = ["0 m/s", "-5 km/s"]
[[block]]
material = ")" + plate + R"("
lower = ["-4 mm", "-1 mm"]
count = [40, 5]
spacing = "0.2 mm"
)");
}

}  // namespace sph::test
