#pragma once
// A validation case's reference numbers, read from its reference.toml
// (validation/cases/<case>/reference.toml). The report and the test of a case
// read the same file at run time, so every number they compare against -
// the paper's, the experiment's, the theory's, this code's recorded
// measurements and the tests' tolerances - is written once, with its source.
//
// Schema (version 1):
//
//   schema = 1
//   [case]
//   name  = "jet"                       # the case folder's name
//   title = "Cumulative jet (§1.3)"
//   decks = ["jet.toml"]                # symlinks in the case folder to cases/*.toml
//
//   [jet_velocity.peak]                 # a quantity (dotted names group them)
//   description = "..."                 # optional
//   paper     = { value = <number>, unit = "m/s", source = "Buruchenko 2002 §1.3: '...'" }
//   measured  = { value = <number>, unit = "m/s", source = "this code, <deck>, <date>" }
//   tolerance = { value = <number>, unit = "1", source = "test_jet: why this bound", note = "..." }
//
// A quantity holds entries; an entry is an inline table with
//  - exactly one of `value` (a number), `range` ([lo, hi], lo <= hi) or
//    `values` (an array of numbers, e.g. one per measurement time; `nan`
//    marks a cell the source leaves empty),
//  - `unit` (text; "1" for a pure number) and `source` (text, not empty),
//  - optionally `note` (text).
// Nothing else is allowed. Entry names say where the number comes from; the
// files use experiment, paper, theory, literature, estimate (a derived
// bound), measured (this code, with the date) and tolerance / bound (what a
// test accepts, and why). A reader asks for a number in a unit and gets it
// only if the file states exactly that unit: there is no conversion, so the
// number is the one written.
#include <filesystem>
#include <map>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

namespace sph::validation {

/// A malformed file or a missing / mismatched entry; the message names the
/// file, the quantity and entry and (when known) the line.
class ReferenceError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

struct ReferenceEntry {
  enum class Kind { value, range, series };
  Kind kind = Kind::value;
  std::vector<double> numbers;  ///< value: 1, range: 2 (lo, hi), series: the values
  std::string unit, source, note;
  long line = 0;  ///< in the file
};

class Reference {
 public:
  /// Reads and checks the whole file (ReferenceError on any schema error).
  static Reference load(const std::filesystem::path& file);
  /// The same from TOML text (`file` names it in messages).
  static Reference parse(const std::string& text, const std::filesystem::path& file);

  const std::filesystem::path& file() const { return file_; }
  const std::string& case_name() const { return case_name_; }
  const std::string& title() const { return title_; }
  const std::vector<std::string>& decks() const { return decks_; }

  bool has(const std::string& quantity, const std::string& entry) const;
  const ReferenceEntry& entry(const std::string& quantity, const std::string& entry) const;
  /// Quantities in the file, dotted names in file order.
  std::vector<std::string> quantities() const;

  /// The number of a `value` entry, whose unit must be `unit`.
  double value(const std::string& quantity, const std::string& entry, const std::string& unit) const;
  /// The bounds of a `range` entry.
  std::pair<double, double> range(const std::string& quantity, const std::string& entry, const std::string& unit) const;
  /// The numbers of a `values` entry.
  const std::vector<double>& series(const std::string& quantity, const std::string& entry,
                                    const std::string& unit) const;
  const std::string& source(const std::string& quantity, const std::string& entry) const;

 private:
  const ReferenceEntry& typed(const std::string& quantity, const std::string& entry, const std::string& unit,
                              ReferenceEntry::Kind kind) const;
  std::filesystem::path file_;
  std::string case_name_, title_;
  std::vector<std::string> decks_;
  std::vector<std::string> order_;                                           ///< quantities in file order
  std::map<std::string, std::map<std::string, ReferenceEntry>> quantities_;  ///< quantity -> entry -> number
};

}  // namespace sph::validation
