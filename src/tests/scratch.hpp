#pragma once
// Scratch folders and decks for the driver tests. ctest runs test cases as
// parallel processes, so every folder carries the process id: no test can
// remove or rewrite another's files.
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <string>

namespace sph::test {

/// An empty folder of the system's temporary directory, unique to `name` and
/// this process.
inline std::filesystem::path scratch(const std::string& name) {
  const auto dir =
      std::filesystem::temp_directory_path() / ("sph_test_" + name + "_" + std::to_string(::getpid()));
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  return dir;
}

/// Write `text` as deck `file` in scratch folder `name`; returns its path.
inline std::filesystem::path write_deck(const std::string& name, const std::string& file, const std::string& text) {
  const auto path = scratch(name) / file;
  std::ofstream(path) << text;
  return path;
}

}  // namespace sph::test
