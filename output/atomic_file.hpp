// output/atomic_file.hpp -- all-or-nothing file replacement.
//
// A file produced through these functions is, at any instant, either absent,
// its previous content, or its complete new content: it is never observed
// half written.  The new content goes to a temporary file in the target's own
// directory (so both are on one file system) which is then renamed onto the
// target; POSIX rename() replaces the target atomically.  The guarantee holds
// against the writing process failing or being killed; no fsync is done, so
// it is not a durability guarantee against power loss.
#pragma once

#include <filesystem>
#include <functional>
#include <string>

namespace sph::output {

// Call write(tmp) to create the content at the temporary path tmp (named
// "<target>.tmp.<pid>.<serial>"), then rename tmp onto target.
// On any failure -- write throwing, or the rename failing -- tmp is removed,
// target is left as it was, and a std::runtime_error whose message names
// target (and carries the original message) is thrown.
void write_file_atomically(const std::filesystem::path& target,
                           const std::function<void(const std::filesystem::path& tmp)>& write);

// Replace target by exactly the bytes of text, atomically as above.
void write_text_atomically(const std::filesystem::path& target, const std::string& text);

}  // namespace sph::output
