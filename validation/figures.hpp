#pragma once
// A report's headline figures as data: DIR/figures.json, the machine-readable
// twin of the report's tables, from which docs/generate_readme.py writes the
// README's validation table and gallery (committed snapshots in docs/figures/).
//
//   Figures f(ref, "sod.png", "Fig. 1");   // at the start of main: the wall clock starts
//   f.add(Figure::against("L1(rho)", l1, "1", ref_value, "recorded").within_relative(0.3));
//   f.write(out, {"cases/sod.toml"}, particles, threads);
//
// Each figure: its name, the measured number and unit, optionally a reference
// (a value or a range, and what it is: exact, experiment, paper, theory,
// recorded, estimate, issue), the error (a percentage against the reference by
// default, or the report's own metric) and a target with pass or fail.
// Provenance, taken when write() runs: the UTC date, `git describe --always
// --dirty` of the source tree then (not of the tree the binary was built
// from, which the build does not record), decks, particles, threads and the
// report's wall seconds.
#include <chrono>
#include <cstddef>
#include <filesystem>
#include <limits>
#include <optional>
#include <string>
#include <vector>

#include "validation/reference.hpp"

namespace sph::validation {

struct Figure {
  static constexpr double none = std::numeric_limits<double>::quiet_NaN();
  std::string name;
  double measured = none;
  std::string unit;  ///< "1" for a dimensionless number
  // the reference: one value, or a range [lo, hi]; both NaN: none
  double reference = none, reference_lo = none, reference_hi = none;
  std::string reference_what;  ///< exact, experiment, paper, theory, recorded, estimate, issue
  double error = none;         ///< in error_unit
  std::string error_unit = "%";
  std::string target;  ///< e.g. "|error| <= 10 %", "<= 0.004", "in the paper's range"
  std::optional<bool> pass;

  /// measured against a reference value; error = 100 (measured/reference - 1) %.
  static Figure against(std::string name, double measured, std::string unit, double reference, std::string what);
  /// measured beside a reference range [lo, hi] (no error; within_range() makes it a target).
  static Figure in_range(std::string name, double measured, std::string unit, double lo, double hi, std::string what);
  /// a number without a reference (an observed order, a roundness).
  static Figure measurement(std::string name, double measured, std::string unit);

  /// target lo <= measured <= hi.
  Figure& within_range();
  /// target |error| <= tolerance_percent % (pass when the error is finite and within it).
  Figure& within_percent(double tolerance_percent);
  /// target measured <= bound / >= bound (bound in the figure's unit; `why` names it, e.g. "issue 15").
  Figure& at_most(double bound, const std::string& why);
  Figure& at_least(double bound, const std::string& why);
  /// the error in the report's own metric instead of the percentage.
  Figure& error_as(double value, std::string unit);
};

class Figures {
 public:
  /// `picture`: the report's main PNG (a file name in the report folder) for
  /// the gallery; `paper_figure`: the paper's figure/table it matches ("" for
  /// none). Starts the wall clock.
  Figures(const Reference& reference, std::string picture, std::string paper_figure);
  void add(Figure f) { figures_.push_back(std::move(f)); }
  /// For a report that knows its main picture only once it has run.
  void set_picture(std::string picture, std::string paper_figure) {
    picture_ = std::move(picture), paper_figure_ = std::move(paper_figure);
  }
  /// The figure the gallery shows beside the picture; the first added when
  /// none is set or it was not measured (a scheme not run, say).
  void set_headline(std::string name) { headline_ = std::move(name); }
  /// Writes DIR/figures.json (whole or not at all); wall seconds since construction.
  void write(const std::filesystem::path& dir, const std::vector<std::string>& decks, std::size_t particles,
             int threads) const;
  const std::vector<Figure>& figures() const { return figures_; }

 private:
  std::string case_name_, title_, picture_, paper_figure_, headline_;
  std::chrono::steady_clock::time_point start_;
  std::vector<Figure> figures_;
};

/// The code version that built this program (src/build_info.hpp: `git describe --always --tags
/// --dirty` of the source tree at build time; "unknown (not a git checkout)" outside one).
std::string source_describe();

}  // namespace sph::validation
