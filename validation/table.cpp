#include "validation/table.hpp"

#include <cmath>
#include <cstdarg>
#include <cstdio>
#include <stdexcept>

namespace sph::validation {

namespace {

std::string vformat(const char* fmt, std::va_list args) {
  std::va_list copy;
  va_copy(copy, args);
  const int n = std::vsnprintf(nullptr, 0, fmt, copy);
  va_end(copy);
  if (n < 0) throw std::runtime_error(std::string("format: bad format string ") + fmt);
  std::string out(static_cast<std::size_t>(n) + 1, '\0');
  std::vsnprintf(out.data(), out.size(), fmt, args);
  out.resize(static_cast<std::size_t>(n));
  return out;
}

std::string number(double v, int digits, char conversion, const char* missing) {
  if (missing && !std::isfinite(v)) return missing;
  if (digits < 0 || digits > 30) throw std::invalid_argument("number format: digits out of [0, 30]");
  const char fmt[] = {'%', '.', '*', conversion, '\0'};
  return format(fmt, digits, v);
}

std::string cell_text(const std::string& s) {
  std::string out;
  out.reserve(s.size());
  for (char c : s) {
    if (c == '|') out += "\\|";
    else if (c == '\n' || c == '\r') out += ' ';
    else out += c;
  }
  return out;
}

std::string line(const std::vector<std::string>& cells) {
  std::string out = "|";
  for (const auto& c : cells) out += c.empty() ? std::string(" |") : " " + cell_text(c) + " |";  // "| |": empty
  return out + "\n";
}

}  // namespace

std::string format(const char* fmt, ...) {
  std::va_list args;
  va_start(args, fmt);
  std::string out;
  try {
    out = vformat(fmt, args);
  } catch (...) {
    va_end(args);
    throw;
  }
  va_end(args);
  return out;
}

std::string fixed(double v, int digits, const char* missing) { return number(v, digits, 'f', missing); }
std::string scientific(double v, int digits, const char* missing) { return number(v, digits, 'e', missing); }
std::string general(double v, int digits, const char* missing) { return number(v, digits, 'g', missing); }

std::string percent_change(double value, double reference, int digits, const char* missing) {
  if (!std::isfinite(value) || !std::isfinite(reference)) return missing;
  return format("%+.*f %%", digits, 100.0 * (value / reference - 1.0));
}

std::string range_text(double lo, double hi) { return format("%g-%g", lo, hi); }

Table::Table(std::vector<std::string> columns) : columns_(std::move(columns)) {
  if (columns_.empty()) throw std::invalid_argument("Table: no columns");
}

Table& Table::row(std::vector<std::string> cells) {
  if (cells.size() != columns_.size())
    throw std::invalid_argument("Table: a row of " + std::to_string(cells.size()) + " cells for " +
                                std::to_string(columns_.size()) + " columns");
  rows_.push_back(std::move(cells));
  return *this;
}

std::string Table::markdown_header() const {
  std::string out = line(columns_) + "|";
  for (std::size_t k = 0; k < columns_.size(); ++k) out += "---|";
  return out + "\n";
}

std::string Table::markdown_row(std::size_t k) const { return line(rows_.at(k)); }

std::string Table::markdown() const {
  std::string out = markdown_header();
  for (const auto& r : rows_) out += line(r);
  return out;
}

}  // namespace sph::validation
