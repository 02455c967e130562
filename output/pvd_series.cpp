// output/pvd_series.cpp -- see pvd_series.hpp.
#include "output/pvd_series.hpp"

#include <charconv>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <sstream>
#include <stdexcept>
#include <utility>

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

// The inverse of xml_attribute.
std::string xml_unescaped(const std::string& s) {
  static const std::pair<std::string, char> entities[] = {
      {"&amp;", '&'}, {"&lt;", '<'}, {"&gt;", '>'}, {"&quot;", '"'}, {"&apos;", '\''}};
  std::string out;
  for (std::size_t i = 0; i < s.size();) {
    bool decoded = false;
    for (const auto& [entity, c] : entities)
      if (s.compare(i, entity.size(), entity) == 0) {
        out += c, i += entity.size(), decoded = true;
        break;
      }
    if (!decoded) out += s[i++];
  }
  return out;
}

// The value of attribute `name` in the element text `element` (either quote), or nothing.
bool attribute(const std::string& element, const std::string& name, std::string& value) {
  for (std::size_t at = element.find(name); at != std::string::npos; at = element.find(name, at + 1)) {
    const bool starts_word = at > 0 && (element[at - 1] == ' ' || element[at - 1] == '\t' || element[at - 1] == '\n' ||
                                        element[at - 1] == '\r');
    std::size_t k = at + name.size();
    while (k < element.size() && (element[k] == ' ' || element[k] == '\t')) ++k;
    if (!starts_word || k >= element.size() || element[k] != '=') continue;
    ++k;
    while (k < element.size() && (element[k] == ' ' || element[k] == '\t')) ++k;
    if (k >= element.size() || (element[k] != '"' && element[k] != '\'')) continue;
    const auto end = element.find(element[k], k + 1);
    if (end == std::string::npos) continue;
    value = xml_unescaped(element.substr(k + 1, end - k - 1));
    return true;
  }
  return false;
}

}  // namespace

PvdSeries PvdSeries::read(const std::filesystem::path& pvd_file) {
  const std::string name = pvd_file.string();
  std::ifstream in(pvd_file, std::ios::binary);
  if (!in) throw std::runtime_error("cannot read '" + name + "': no such file or not readable");
  std::ostringstream text_stream;
  text_stream << in.rdbuf();
  if (in.bad()) throw std::runtime_error("cannot read '" + name + "': read error");
  const std::string text = text_stream.str();
  if (text.find("<Collection") == std::string::npos)
    throw std::runtime_error("'" + name + "' is not a ParaView collection (.pvd): no <Collection> element");
  std::vector<std::pair<double, std::string>> entries;
  for (auto at = text.find("<DataSet"); at != std::string::npos; at = text.find("<DataSet", at + 1)) {
    const auto end = text.find('>', at);
    if (end == std::string::npos) throw std::runtime_error("'" + name + "': a <DataSet element that does not end");
    const std::string element = text.substr(at, end - at);
    const std::string which = "'" + name + "': DataSet " + std::to_string(entries.size() + 1);
    std::string time_text, file;
    if (!attribute(element, "timestep", time_text)) throw std::runtime_error(which + " has no timestep");
    double time = 0.0;  // from_chars: the shortest round trip of %.17g, whatever the locale
    const auto [stop, error] = std::from_chars(time_text.data(), time_text.data() + time_text.size(), time);
    if (error != std::errc() || stop != time_text.data() + time_text.size() || !std::isfinite(time))
      throw std::runtime_error(which + ": timestep '" + time_text + "' is not a finite number");
    if (!attribute(element, "file", file) || file.empty()) throw std::runtime_error(which + " has no file");
    entries.emplace_back(time, file);
  }
  return PvdSeries(pvd_file, std::move(entries));
}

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
