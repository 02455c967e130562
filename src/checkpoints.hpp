#pragma once
// Where a run's checkpoints live and which is newest: DIR/<stem>_step<NNNNNNNNNN>.checkpoint
// (the cycle, ten digits), the format output/checkpoint_file.hpp. A new one is
// written whole (temporary, then rename) before the older ones go; the two
// newest are kept, so a checkpoint found damaged has a predecessor.
#include <filesystem>
#include <string>
#include <vector>

namespace sph::driver {

std::filesystem::path checkpoint_path(const std::filesystem::path& dir, const std::string& stem, long step);

/// The checkpoints in dir (any stem), oldest first by cycle.
std::vector<std::filesystem::path> checkpoints_in(const std::filesystem::path& dir);

/// Remove the checkpoints of `stem` in dir but the `keep` newest.
void prune_checkpoints(const std::filesystem::path& dir, const std::string& stem, std::size_t keep = 2);

}  // namespace sph::driver
