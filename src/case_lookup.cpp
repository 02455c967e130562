#include "src/case_lookup.hpp"

#include <algorithm>
#include <cstdlib>
#include <sstream>

#include "src/deck.hpp"
#include "src/deck_docs.hpp"

namespace sph::driver {

namespace {

/// Levenshtein distance: how many one-character edits make `a` into `b`.
std::size_t edit_distance(const std::string& a, const std::string& b) {
  std::vector<std::size_t> row(b.size() + 1);
  for (std::size_t j = 0; j <= b.size(); ++j) row[j] = j;
  for (std::size_t i = 1; i <= a.size(); ++i) {
    std::size_t diagonal = row[0];
    row[0] = i;
    for (std::size_t j = 1; j <= b.size(); ++j) {
      const std::size_t above = row[j];
      row[j] = std::min({row[j] + 1, row[j - 1] + 1, diagonal + (a[i - 1] == b[j - 1] ? 0 : 1)});
      diagonal = above;
    }
  }
  return row[b.size()];
}

/// A name the user may have meant: a typo away (2 edits, or a third of its
/// length), or one holding the other ("sod" for "sod_equal_mass").
bool close_to(const std::string& given, const std::string& name) {
  if (name.find(given) != std::string::npos || given.find(name) != std::string::npos) return true;
  return edit_distance(given, name) <= std::max<std::size_t>(2, given.size() / 3);
}

std::string join(const std::vector<std::string>& items) {
  std::string out;
  for (const std::string& s : items) out += (out.empty() ? "" : ", ") + s;
  return out;
}

}  // namespace

std::filesystem::path cases_directory(const std::string& option) {
  if (!option.empty()) return option;
  if (const char* env = std::getenv("SPH_CASES_DIR"); env && *env) return env;
  return SPH_CASES_DIR_DEFAULT;
}

std::vector<ShippedCase> shipped_cases(const std::filesystem::path& dir) {
  std::error_code status;
  std::filesystem::directory_iterator it(dir, status);
  if (status)
    throw DeckError("cannot list the shipped cases in '" + dir.string() + "': " + status.message() +
                    " (set SPH_CASES_DIR or --cases DIR to the folder of the decks)");
  std::vector<ShippedCase> out;
  for (const std::filesystem::directory_entry& e : it)
    if (e.path().extension() == ".toml" && e.is_regular_file(status))
      out.push_back({e.path().stem().string(), e.path()});
  std::sort(out.begin(), out.end(), [](const ShippedCase& a, const ShippedCase& b) { return a.name < b.name; });
  return out;
}

std::filesystem::path find_deck(const std::string& deck, const std::filesystem::path& cases) {
  const std::filesystem::path given(deck);
  std::error_code status;
  // A path with a folder in it is a path: load_deck names it if it is missing.
  if (std::filesystem::exists(given, status) || given.has_parent_path()) return given;
  const std::string name = given.extension() == ".toml" ? given.stem().string() : deck;
  std::vector<ShippedCase> all;
  try {
    all = shipped_cases(cases);
  } catch (const DeckError& e) {
    throw DeckError("no deck '" + deck + "': not a file, and " + e.what());
  }
  std::vector<std::string> close, names;
  for (const ShippedCase& c : all) {
    if (c.name == name) return c.file;
    names.push_back(c.name);
    if (close_to(name, c.name)) close.push_back(c.name);
  }
  throw DeckError("no deck '" + deck + "': not a file, and not a shipped case in " + cases.string() +
                  " (sph cases lists them; " + (close.empty() ? "there are: " + join(names) : "close: " + join(close)) +
                  ")");
}

std::string list_cases(const std::filesystem::path& dir, bool markdown, int& failed) {
  struct Row {
    std::string name, dimension, title;
  };
  std::vector<Row> rows;
  failed = 0;
  for (const ShippedCase& c : shipped_cases(dir)) {
    try {
      const Deck deck = load_deck(c.file);
      rows.push_back({c.name, std::to_string(deck.dimension) + "D", deck.title});
    } catch (const DeckError& e) {
      ++failed;
      rows.push_back({c.name, "?", std::string("bad deck: ") + e.what()});
    }
  }
  std::ostringstream out;
  if (markdown) {
    out << "| case | dimension | title |\n|---|---|---|\n";
    for (const Row& r : rows)
      out << "| `" << r.name << "` | " << r.dimension << " | " << markdown_cell(r.title) << " |\n";
    return out.str();
  }
  out << "Shipped cases in " << dir.string() << " (sph run NAME runs one, sph explain NAME shows its keys):\n";
  std::size_t width = 0;
  for (const Row& r : rows) width = std::max(width, r.name.size());
  for (const Row& r : rows)
    out << "  " << r.name << std::string(width - r.name.size() + 2, ' ') << r.dimension << "  " << r.title << "\n";
  return out.str();
}

}  // namespace sph::driver
