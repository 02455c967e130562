#include "validation/figures.hpp"

#include <cmath>

#include "output/digest.hpp"
#include "output/summary_json.hpp"
#include "src/build_info.hpp"
#include "validation/plot.hpp"
#include "validation/table.hpp"

namespace sph::validation {

Figure Figure::against(std::string name, double measured, std::string unit, double reference, std::string what) {
  Figure f;
  f.name = std::move(name), f.measured = measured, f.unit = std::move(unit), f.reference = reference;
  f.reference_what = std::move(what);
  if (std::isfinite(measured) && std::isfinite(reference) && reference != 0)
    f.error = 100.0 * (measured / reference - 1.0);
  return f;
}

Figure Figure::in_range(std::string name, double measured, std::string unit, double lo, double hi, std::string what) {
  Figure f;
  f.name = std::move(name), f.measured = measured, f.unit = std::move(unit), f.reference_lo = lo, f.reference_hi = hi;
  f.reference_what = std::move(what);
  return f;
}

Figure& Figure::within_range() {
  target = "in the range";
  pass = std::isfinite(measured) && measured >= reference_lo && measured <= reference_hi;
  return *this;
}

Figure Figure::measurement(std::string name, double measured, std::string unit) {
  Figure f;
  f.name = std::move(name), f.measured = measured, f.unit = std::move(unit);
  return f;
}

Figure& Figure::within_percent(double tolerance_percent) {
  target = "|error| <= " + general(tolerance_percent, 3) + " %";
  pass = std::isfinite(error) && std::abs(error) <= tolerance_percent;
  return *this;
}

Figure& Figure::at_most(double bound, const std::string& why) {
  target = "<= " + general(bound, 4) + (why.empty() ? "" : " (" + why + ")");
  pass = std::isfinite(measured) && measured <= bound;
  return *this;
}

Figure& Figure::at_least(double bound, const std::string& why) {
  target = ">= " + general(bound, 4) + (why.empty() ? "" : " (" + why + ")");
  pass = std::isfinite(measured) && measured >= bound;
  return *this;
}

Figure& Figure::error_as(double value, std::string unit) {
  error = value, error_unit = std::move(unit);
  return *this;
}

Figures::Figures(const Reference& reference, std::string picture, std::string paper_figure)
    : case_name_(reference.case_name()),
      title_(reference.title()),
      picture_(std::move(picture)),
      paper_figure_(std::move(paper_figure)),
      start_(std::chrono::steady_clock::now()) {}

std::string source_describe() { return driver::build_info().version; }

void Figures::write(const std::filesystem::path& dir, const std::vector<std::string>& decks, std::size_t particles,
                    int threads) const {
  using output::JsonObject;
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
  JsonObject provenance;
  provenance.set("date", output::utc_now());
  provenance.set("source", source_describe());
  // decks as one string: JsonObject holds no arrays of strings
  std::string deck_list;
  for (const auto& d : decks)
    deck_list += (deck_list.empty() ? "" : ", ") + std::filesystem::path(d).filename().string();
  provenance.set("decks", deck_list);
  provenance.set("particles", particles);
  provenance.set("threads", threads);
  provenance.set("wall_seconds", seconds);

  // figures keyed by name (names are unique within a report), in the report's order
  JsonObject figures;
  for (const Figure& f : figures_) {
    if (figures.contains(f.name)) throw std::invalid_argument("figures.json: two figures named '" + f.name + "'");
    JsonObject o;
    o.set("measured", f.measured);
    o.set("unit", f.unit);
    if (std::isfinite(f.reference)) o.set("reference", f.reference);
    if (std::isfinite(f.reference_lo)) o.set("reference_range", std::vector<double>{f.reference_lo, f.reference_hi});
    if (!f.reference_what.empty()) o.set("reference_what", f.reference_what);
    if (std::isfinite(f.error)) {
      o.set("error", f.error);
      o.set("error_unit", f.error_unit);
    }
    if (!f.target.empty()) o.set("target", f.target);
    if (f.pass) o.set("pass", *f.pass);
    figures.set(f.name, std::move(o));
  }

  const std::string headline = figures.contains(headline_) ? headline_
                               : figures_.empty()          ? std::string()
                                                           : figures_.front().name;

  JsonObject root;
  root.set("schema", 1);
  root.set("case", case_name_);
  root.set("title", title_);
  root.set("picture", picture_);
  root.set("paper_figure", paper_figure_);
  root.set("headline", headline);
  root.set("provenance", std::move(provenance));
  root.set("figures", std::move(figures));
  output::write_json_atomically(dir / "figures.json", root);
}

}  // namespace sph::validation
