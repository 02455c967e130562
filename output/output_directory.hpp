// output/output_directory.hpp -- the output folder made ready for a run.
#pragma once

#include <filesystem>
#include <string>
#include <vector>

namespace sph::output {

// What prepare_directory removed, so the run can say it.
struct DirectoryCleanup {
  std::filesystem::path directory;
  std::string stem;
  std::vector<std::string> temporaries;  // "<file>.tmp.<pid>.<n>" of a writer no longer running
  std::vector<std::string> snapshots;    // "<stem>_NNNNNN.vtu" of an earlier series, in name order
  bool series_index = false;             // that series' "<stem>.pvd"

  // One line per kind of file removed (none if nothing was), e.g.
  // "removed 11 snapshots of an earlier run, out/sod_NNNNNN.vtu (sod_000000.vtu .. sod_000010.vtu),
  // and its index out/sod.pvd".
  std::vector<std::string> report() const;
};

// Create directory (and its parents) if need be, then remove what would
// mislead once this run writes there:
//  * temporaries of the atomic writer (atomic_file.hpp) whose process is no
//    longer alive, or is this one (a killed run's, or one before a restart
//    with the same pid; this run has written nothing there yet);
//  * if new_series: "<stem>_NNNNNN.vtu" (stem, '_', six or more digits) and
//    "<stem>.pvd", an earlier series the new .pvd would not list.  Other
//    files, other stems' series included, are left alone.
// Throws std::runtime_error naming directory and the OS error if it cannot be
// created or read, or a file cannot be removed.
DirectoryCleanup prepare_directory(const std::filesystem::path& directory, const std::string& stem, bool new_series);

}  // namespace sph::output
