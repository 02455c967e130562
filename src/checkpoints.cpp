#include "src/checkpoints.hpp"

#include <algorithm>
#include <cstdio>
#include <regex>
#include <system_error>
#include <utility>

namespace sph::driver {

namespace {

const std::regex& checkpoint_name() {
  static const std::regex name(R"((.*)_step([0-9]{10,})\.checkpoint)");
  return name;
}

/// (cycle, path) of dir's checkpoints whose stem matches (any, when stem is empty).
std::vector<std::pair<long long, std::filesystem::path>> listed(const std::filesystem::path& dir,
                                                                const std::string& stem) {
  std::vector<std::pair<long long, std::filesystem::path>> found;
  std::error_code ec;
  for (const auto& entry : std::filesystem::directory_iterator(dir, ec)) {
    std::smatch m;
    const std::string name = entry.path().filename().string();
    if (!entry.is_regular_file(ec) || !std::regex_match(name, m, checkpoint_name())) continue;
    if (!stem.empty() && m[1].str() != stem) continue;
    found.emplace_back(std::stoll(m[2].str()), entry.path());
  }
  std::sort(found.begin(), found.end());
  return found;
}

}  // namespace

std::filesystem::path checkpoint_path(const std::filesystem::path& dir, const std::string& stem, long step) {
  char digits[32];
  std::snprintf(digits, sizeof digits, "%010ld", step);
  return dir / (stem + "_step" + digits + ".checkpoint");
}

std::vector<std::filesystem::path> checkpoints_in(const std::filesystem::path& dir) {
  std::vector<std::filesystem::path> paths;
  for (auto& [step, path] : listed(dir, "")) paths.push_back(path);
  return paths;
}

void prune_checkpoints(const std::filesystem::path& dir, const std::string& stem, std::size_t keep) {
  const auto found = listed(dir, stem);
  std::error_code ignored;  // a checkpoint that cannot be removed is only disk space
  for (std::size_t k = 0; k + keep < found.size(); ++k) std::filesystem::remove(found[k].second, ignored);
}

}  // namespace sph::driver
