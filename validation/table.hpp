#pragma once
// Text for the validation reports: printf-style formatting into a string of
// the size it needs, number formats, and a Markdown table of named columns.
// Replaces the reports' fixed snprintf buffers (a long deck title truncated
// them silently).
//
//   Table t({"t [us]", "length [mm]", "error"});
//   t.row({general(t_us, 4), fixed(length, 2, "-"), percent_change(length, reference)});
//   md << t.markdown();
//
// Cells are text; '|' inside a cell is escaped and a line break becomes a
// space, so a cell cannot split the table.
#include <cstddef>
#include <string>
#include <vector>

namespace sph::validation {

/// printf-style formatting into a std::string (any length).
std::string format(const char* fmt, ...) __attribute__((format(printf, 1, 2)));

/// Numbers as printf writes them: fixed(v, 4) = "%.4f", scientific(v, 3) =
/// "%.3e", general(v, 4) = "%.4g". With `missing` given, a NaN or infinite
/// value is written as `missing` instead (e.g. "-" for "no value").
std::string fixed(double v, int digits, const char* missing = nullptr);
std::string scientific(double v, int digits, const char* missing = nullptr);
std::string general(double v, int digits, const char* missing = nullptr);

/// 100 (value / reference - 1) as "%+.{digits}f %", e.g. "+3.2 %"; `missing`
/// (default "") when either is not finite.
std::string percent_change(double value, double reference, int digits = 1, const char* missing = "");

/// A range of reference numbers, e.g. "6-8" (each bound "%g").
std::string range_text(double lo, double hi);

/// A Markdown table: a header of column names, then rows of as many cells.
class Table {
 public:
  explicit Table(std::vector<std::string> columns);
  /// Appends a row; throws std::invalid_argument unless it has one cell per column.
  Table& row(std::vector<std::string> cells);
  std::size_t rows() const { return rows_.size(); }
  std::size_t columns() const { return columns_.size(); }
  /// "| a | b |\n|---|---|\n| 1 | 2 |\n..."
  std::string markdown() const;
  /// The header and separator lines alone, and one row alone (for reports
  /// that print each row to the terminal as it is measured).
  std::string markdown_header() const;
  std::string markdown_row(std::size_t k) const;

 private:
  std::vector<std::string> columns_;
  std::vector<std::vector<std::string>> rows_;
};

}  // namespace sph::validation
