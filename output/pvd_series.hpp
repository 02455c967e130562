// output/pvd_series.hpp -- a ParaView collection (.pvd) indexing a time series.
#pragma once

#include <filesystem>
#include <string>
#include <utility>
#include <vector>

namespace sph::output {

// The .pvd is the ParaView "Collection" XML file: one <DataSet timestep=...
// file=.../> per snapshot, in the order they were added.  File names are
// stored as given, relative to the directory of the .pvd.
class PvdSeries {
 public:
  // Bind the series to pvd_file.  Nothing is written until the first add().
  explicit PvdSeries(std::filesystem::path pvd_file);
  // A series that already lists `entries` (a restart: what its checkpoint
  // recorded); written at the next add().
  PvdSeries(std::filesystem::path pvd_file, std::vector<std::pair<double, std::string>> entries)
      : pvd_file_(std::move(pvd_file)), entries_(std::move(entries)) {}

  // Append (time, relative_vtu_name) and rewrite the whole .pvd atomically,
  // so the file on disk always lists every data set added so far.  Times are
  // printed with %.17g (exact round trip).  Throws std::invalid_argument for
  // a non-finite time, std::runtime_error if the file cannot be written (the
  // entry is then not recorded).
  void add(double time, const std::string& relative_vtu_name);

  const std::vector<std::pair<double, std::string>>& entries() const { return entries_; }
  const std::filesystem::path& path() const { return pvd_file_; }

  // The XML text of the collection with the current entries.
  std::string xml() const;

  // The series a .pvd lists (what xml() writes: one <DataSet timestep="t" ... file="f"/> per
  // snapshot, XML entities decoded), bound to that file. Throws std::runtime_error naming the
  // file and what is wrong: unreadable, no <Collection>, a DataSet without a finite timestep
  // or without a file.
  static PvdSeries read(const std::filesystem::path& pvd_file);

 private:
  std::filesystem::path pvd_file_;
  std::vector<std::pair<double, std::string>> entries_;
};

}  // namespace sph::output
