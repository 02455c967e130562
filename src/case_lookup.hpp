#pragma once
// Shipped cases by name (`sph cases`, `sph run NAME`, `sph explain NAME`): the
// decks cases/<name>.toml. The binary runs from the build tree, so the folder
// is --cases DIR, else the environment's SPH_CASES_DIR, else the source tree's
// cases/ compiled in (SPH_CASES_DIR_DEFAULT, src/CMakeLists.txt).
#include <filesystem>
#include <string>
#include <vector>

namespace sph::driver {

/// The cases folder: `option` if not empty, else $SPH_CASES_DIR if set and not
/// empty, else the source tree's cases/.
std::filesystem::path cases_directory(const std::string& option = "");

struct ShippedCase {
  std::string name;            ///< the file's stem: "sod"
  std::filesystem::path file;  ///< <cases>/sod.toml
};

/// Every <dir>/*.toml, by name. Throws DeckError when the folder cannot be read.
std::vector<ShippedCase> shipped_cases(const std::filesystem::path& dir);

/// The deck file `deck` names: an existing file or folder (a path, as given:
/// load_deck judges it), a path with a folder in it (as given), else the shipped
/// case of that name ("sod" or "sod.toml"). Throws DeckError when it is none
/// of them, naming the close case names (or all of them).
std::filesystem::path find_deck(const std::string& deck, const std::filesystem::path& cases);

/// `sph cases`: every shipped case with its dimension and the deck's [case]
/// title, each deck read by load_deck (no particles laid); a deck that does not
/// load is listed with its error and counted in `failed`. A Markdown table if
/// `markdown`, else aligned text.
std::string list_cases(const std::filesystem::path& dir, bool markdown, int& failed);

}  // namespace sph::driver
