// output/atomic_file.cpp -- see atomic_file.hpp.
#include "output/atomic_file.hpp"

#include <fcntl.h>
#include <unistd.h>

#include <atomic>
#include <cerrno>
#include <cstdlib>
#include <cstring>
#include <stdexcept>

namespace sph::output {

namespace {

testing::FileCalls file_calls;

ssize_t call_write(int fd, const void* data, size_t size) {
  return file_calls.write ? file_calls.write(fd, data, size) : ::write(fd, data, size);
}

int call_fsync(int fd) { return file_calls.fsync ? file_calls.fsync(fd) : ::fsync(fd); }

const char* const temporary_infix = ".tmp.";

// A temporary name next to target, unique within this process (serial) and
// across processes (pid), so concurrent writers never share a temporary.
std::filesystem::path temporary_name(const std::filesystem::path& target) {
  static std::atomic<unsigned long> serial{0};
  std::filesystem::path tmp = target;
  tmp += temporary_infix + std::to_string(static_cast<long>(::getpid())) + "." + std::to_string(serial.fetch_add(1));
  return tmp;
}

// One line: the target, the OS error (errno at the failed call), then which step on which temporary.
[[noreturn]] void fail(const std::filesystem::path& target, int error, const char* step,
                       const std::filesystem::path& tmp) {
  throw std::runtime_error("cannot write '" + target.string() + "': " + std::strerror(error) + " (" + step + " '" +
                           tmp.string() + "')");
}

// Write all of bytes to fd; a write may take fewer bytes than asked (a signal, a pipe) or be interrupted.
// Returns 0, or the errno of the failed write.
int write_all(int fd, std::string_view bytes) {
  const char* at = bytes.data();
  std::size_t left = bytes.size();
  while (left > 0) {
    const ssize_t n = call_write(fd, at, left);
    if (n < 0 && errno == EINTR) continue;
    if (n < 0) return errno;
    if (n == 0) return EIO;  // no progress on a regular file: give up rather than spin
    at += n;
    left -= static_cast<std::size_t>(n);
  }
  return 0;
}

}  // namespace

void write_file_atomically(const std::filesystem::path& target, std::string_view bytes) {
  const std::filesystem::path tmp = temporary_name(target);
  int fd;
  do fd = ::open(tmp.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0666);
  while (fd < 0 && errno == EINTR);
  if (fd < 0) fail(target, errno, "creating its temporary", tmp);

  // Past the open, every failure closes and removes the temporary: the target and the folder stay as they were.
  auto give_up = [&](int error, const char* step) {
    if (fd >= 0) ::close(fd);
    ::unlink(tmp.c_str());
    fail(target, error, step, tmp);
  };
  if (const int error = write_all(fd, bytes)) give_up(error, "writing its temporary");
  // Data on disk before the rename, so a machine crash never leaves the new name with no content.
  int synced;
  do synced = call_fsync(fd);
  while (synced != 0 && errno == EINTR);
  if (synced != 0) give_up(errno, "syncing its temporary");
  // close can report a deferred write error (NFS, quotas); the descriptor is gone either way.
  const int closed = ::close(fd);
  fd = -1;
  if (closed != 0 && errno != EINTR) give_up(errno, "closing its temporary");
  if (::rename(tmp.c_str(), target.c_str()) != 0) give_up(errno, "renaming its temporary");
}

void write_text_atomically(const std::filesystem::path& target, const std::string& text) {
  write_file_atomically(target, std::string_view(text));
}

AppendFile::AppendFile(const std::filesystem::path& file, std::uintmax_t keep) : file_(file) {
  auto fail_here = [&](const char* step) {
    const int error = errno;
    if (fd_ >= 0) ::close(fd_);
    fd_ = -1;
    throw std::runtime_error("cannot write '" + file_.string() + "': " + std::strerror(error) + " (" + step + ")");
  };
  do fd_ = ::open(file_.c_str(), O_WRONLY | O_CREAT | O_CLOEXEC, 0666);
  while (fd_ < 0 && errno == EINTR);
  if (fd_ < 0) fail_here("opening it");
  if (::ftruncate(fd_, static_cast<off_t>(keep)) != 0) fail_here("cutting it to the rows kept");
  if (::lseek(fd_, 0, SEEK_END) < 0) fail_here("seeking its end");
}

AppendFile::AppendFile(AppendFile&& other) noexcept : file_(std::move(other.file_)), fd_(other.fd_) { other.fd_ = -1; }

AppendFile::~AppendFile() {
  if (fd_ >= 0) ::close(fd_);
}

void AppendFile::append(std::string_view bytes) {
  if (fd_ < 0) throw std::runtime_error("cannot write '" + file_.string() + "': it is closed");
  if (const int error = write_all(fd_, bytes))
    throw std::runtime_error("cannot write '" + file_.string() + "': " + std::strerror(error) + " (appending)");
}

void AppendFile::close() {
  if (fd_ < 0) return;
  int synced;
  do synced = call_fsync(fd_);
  while (synced != 0 && errno == EINTR);
  const int sync_error = synced != 0 ? errno : 0;
  const int closed = ::close(fd_);
  const int close_error = closed != 0 && errno != EINTR ? errno : 0;
  fd_ = -1;
  if (sync_error || close_error)
    throw std::runtime_error("cannot write '" + file_.string() +
                             "': " + std::strerror(sync_error ? sync_error : close_error) +
                             (sync_error ? " (syncing it)" : " (closing it)"));
}

std::optional<pid_t> temporary_owner(const std::string& file_name) {
  // "<name>.tmp.<pid>.<serial>": a name, the infix, then two decimal numbers.
  const std::size_t serial_dot = file_name.rfind('.');
  if (serial_dot == std::string::npos || serial_dot == 0) return std::nullopt;
  const std::size_t pid_dot = file_name.rfind('.', serial_dot - 1);
  const std::size_t infix = std::char_traits<char>::length(temporary_infix);
  if (pid_dot == std::string::npos || pid_dot + 1 <= infix) return std::nullopt;  // no name before ".tmp."
  if (file_name.compare(pid_dot + 1 - infix, infix, temporary_infix) != 0) return std::nullopt;
  auto digits = [&](std::size_t from, std::size_t to) {
    if (from == to || to - from > 18) return false;  // empty, or more digits than any pid or serial we write
    for (std::size_t k = from; k < to; ++k)
      if (file_name[k] < '0' || file_name[k] > '9') return false;
    return true;
  };
  if (!digits(pid_dot + 1, serial_dot) || !digits(serial_dot + 1, file_name.size())) return std::nullopt;
  const long long pid = std::strtoll(file_name.c_str() + pid_dot + 1, nullptr, 10);
  if (pid <= 0 || static_cast<long long>(static_cast<pid_t>(pid)) != pid) return std::nullopt;
  return static_cast<pid_t>(pid);
}

namespace testing {
FileCalls set_file_calls(FileCalls calls) {
  const FileCalls before = file_calls;
  file_calls = calls;
  return before;
}
}  // namespace testing

}  // namespace sph::output
