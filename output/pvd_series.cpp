// output/pvd_series.cpp -- see pvd_series.hpp.
#include "output/pvd_series.hpp"

#include <cmath>
#include <cstdio>
#include <stdexcept>

#include "output/atomic_file.hpp"

namespace sph::output {

namespace {

// Escape the five XML special characters for use inside a quoted attribute.
std::string xml_attribute(const std::string& s) {
  std::string out;
  out.reserve(s.size());
  for (char c : s) {
    switch (c) {
      case '&': out += "&amp;"; break;
      case '<': out += "&lt;"; break;
      case '>': out += "&gt;"; break;
      case '"': out += "&quot;"; break;
      case '\'': out += "&apos;"; break;
      default: out += c;
    }
  }
  return out;
}

std::string full_precision(double x) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.17g", x);
  return buf;
}

}  // namespace

PvdSeries::PvdSeries(std::filesystem::path pvd_file) : pvd_file_(std::move(pvd_file)) {}

std::string PvdSeries::xml() const {
  std::string s =
      "<?xml version=\"1.0\"?>\n"
      "<VTKFile type=\"Collection\" version=\"0.1\" byte_order=\"LittleEndian\">\n"
      "  <Collection>\n";
  for (const auto& [time, file] : entries_) {
    s += "    <DataSet timestep=\"" + full_precision(time) + "\" group=\"\" part=\"0\" file=\"" +
         xml_attribute(file) + "\"/>\n";
  }
  s += "  </Collection>\n</VTKFile>\n";
  return s;
}

void PvdSeries::add(double time, const std::string& relative_vtu_name) {
  if (!std::isfinite(time))
    throw std::invalid_argument("PvdSeries::add: non-finite time for '" + relative_vtu_name + "'");
  entries_.emplace_back(time, relative_vtu_name);
  try {
    write_text_atomically(pvd_file_, xml());
  } catch (...) {
    entries_.pop_back();  // keep entries() equal to what is on disk
    throw;
  }
}

}  // namespace sph::output
