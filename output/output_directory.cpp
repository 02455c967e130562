// output/output_directory.cpp -- see output_directory.hpp.
#include "output/output_directory.hpp"

#include <signal.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <stdexcept>
#include <system_error>

#include "output/atomic_file.hpp"

namespace sph::output {

namespace fs = std::filesystem;

namespace {

// A process that may still be writing its temporary: kill(pid, 0) succeeds, or is refused (another user's).
bool writer_alive(pid_t pid) {
  if (pid == ::getpid()) return false;  // this run has written nothing here yet: an earlier process with our pid
  return ::kill(pid, 0) == 0 || errno == EPERM;
}

// "<stem>_NNNNNN.vtu", the snapshot names of the driver's series (six digits or more).
bool is_snapshot_of(const std::string& name, const std::string& stem) {
  const std::string head = stem + "_", tail = ".vtu";
  if (name.size() < head.size() + 6 + tail.size()) return false;
  if (name.compare(0, head.size(), head) != 0 || name.compare(name.size() - tail.size(), tail.size(), tail) != 0)
    return false;
  return std::all_of(name.begin() + head.size(), name.end() - tail.size(), [](char c) { return c >= '0' && c <= '9'; });
}

[[noreturn]] void fail(const std::string& what, const fs::path& path, const std::error_code& ec) {
  throw std::runtime_error(what + " '" + path.string() + "': " + ec.message());
}

void remove_file(const fs::path& file) {
  std::error_code ec;
  if (!fs::remove(file, ec) && ec) fail("cannot remove", file, ec);
}

}  // namespace

std::vector<std::string> DirectoryCleanup::report() const {
  std::vector<std::string> lines;
  if (!temporaries.empty()) {
    std::string line = "removed " + std::to_string(temporaries.size()) +
                       (temporaries.size() == 1 ? " temporary" : " temporaries") + " of an interrupted run in " +
                       directory.string() + ":";
    for (std::size_t k = 0; k < temporaries.size(); ++k) line += (k ? ", " : " ") + temporaries[k];
    lines.push_back(line);
  }
  const std::string index = (directory / (stem + ".pvd")).string();
  if (!snapshots.empty()) {
    // Count, pattern, first and last name: which files, in one line however many.
    std::string line = "removed " + std::to_string(snapshots.size()) +
                       (snapshots.size() == 1 ? " snapshot" : " snapshots") + " of an earlier run, " +
                       (directory / (stem + "_NNNNNN.vtu")).string() + " (" + snapshots.front() +
                       (snapshots.size() > 1 ? " .. " + snapshots.back() : "") + ")";
    lines.push_back(line + (series_index ? ", and its index " + index : ""));
  } else if (series_index) {
    lines.push_back("removed an earlier run's series index " + index);
  }
  return lines;
}

DirectoryCleanup prepare_directory(const fs::path& directory, const std::string& stem, bool new_series) {
  std::error_code ec;
  fs::create_directories(directory, ec);
  if (ec) fail("cannot create output folder", directory, ec);
  const bool folder = fs::is_directory(directory, ec);
  if (ec) fail("cannot use as output folder", directory, ec);
  if (!folder) fail("cannot use as output folder", directory, std::make_error_code(std::errc::not_a_directory));

  DirectoryCleanup cleanup;
  cleanup.directory = directory;
  cleanup.stem = stem;
  const std::string index = stem + ".pvd";
  fs::directory_iterator entries(directory, ec);
  if (ec) fail("cannot read output folder", directory, ec);
  for (const fs::directory_entry& entry : entries) {
    if (!entry.is_regular_file(ec)) continue;  // folders, links and the like are not ours
    const std::string name = entry.path().filename().string();
    if (const auto pid = temporary_owner(name)) {
      if (!writer_alive(*pid)) cleanup.temporaries.push_back(name);
    } else if (new_series && is_snapshot_of(name, stem)) {
      cleanup.snapshots.push_back(name);
    } else if (new_series && name == index) {
      cleanup.series_index = true;
    }
  }
  std::sort(cleanup.temporaries.begin(), cleanup.temporaries.end());
  std::sort(cleanup.snapshots.begin(), cleanup.snapshots.end());
  // The index first: at no point does a .pvd list a snapshot already gone.
  if (cleanup.series_index) remove_file(directory / index);
  for (const std::string& name : cleanup.snapshots) remove_file(directory / name);
  for (const std::string& name : cleanup.temporaries) remove_file(directory / name);
  return cleanup;
}

}  // namespace sph::output
