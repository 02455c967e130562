// output/atomic_file.hpp -- all-or-nothing file replacement.
//
// A file produced through these functions is, at any instant, either absent,
// its previous content, or its complete new content: it is never observed
// half written.  The bytes go to a temporary file in the target's own
// directory (so both are on one file system), "<target>.tmp.<pid>.<serial>",
// written with POSIX open/write/fsync/close (every return checked, partial
// writes and EINTR retried), then renamed onto the target; POSIX rename()
// replaces the target atomically.  The fsync before the rename means a crash
// of the machine after the rename shows the new content, not an empty file.
// A full disk, a quota or an unwritable folder is a std::runtime_error of one
// line naming the target and the OS error; the temporary is removed.
#pragma once

#include <sys/types.h>

#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>
#include <string_view>

namespace sph::output {

// Replace target by exactly these bytes.  On any failure the temporary is
// removed, target is left as it was, and a std::runtime_error says
// "cannot write '<target>': <OS error> (<step> '<temporary>')".
void write_file_atomically(const std::filesystem::path& target, std::string_view bytes);

// The same for text (.pvd, summary.json, resolved.toml): the bytes of text, as they are.
void write_text_atomically(const std::filesystem::path& target, const std::string& text);

// A file grown by appending (a run's history.csv): not atomic, but every
// byte an append() hands over is written with POSIX write (partial writes and
// EINTR retried) before it returns. Opening keeps the first `keep` bytes of
// the present content and cuts the rest (keep 0: an empty file). A failure is
// a std::runtime_error of one line, "cannot write '<file>': <OS error>
// (<step>)", as the atomic writes'.
class AppendFile {
 public:
  AppendFile(const std::filesystem::path& file, std::uintmax_t keep);
  AppendFile(AppendFile&& other) noexcept;
  AppendFile& operator=(AppendFile&&) = delete;
  AppendFile(const AppendFile&) = delete;
  ~AppendFile();
  void append(std::string_view bytes);
  // fsync and close (the destructor closes without syncing, and reports nothing).
  void close();
  const std::filesystem::path& path() const { return file_; }

 private:
  std::filesystem::path file_;
  int fd_ = -1;
};

// The process id in a temporary's file name "<name>.tmp.<pid>.<serial>", or
// nothing if file_name is not one (prepare_directory finds stale ones by it).
std::optional<pid_t> temporary_owner(const std::string& file_name);

namespace testing {
// The two system calls whose failure a test cannot provoke on demand (a full
// disk, an I/O error at fsync) go through this seam; nullptr means the real call.
struct FileCalls {
  ssize_t (*write)(int fd, const void* data, size_t size) = nullptr;
  int (*fsync)(int fd) = nullptr;
};
// Install calls for the writes that follow; returns the calls it replaces.
FileCalls set_file_calls(FileCalls calls);
}  // namespace testing

}  // namespace sph::output
