// output/atomic_file.cpp -- see atomic_file.hpp.
#include "output/atomic_file.hpp"

#include <unistd.h>

#include <atomic>
#include <fstream>
#include <stdexcept>
#include <system_error>

namespace sph::output {

namespace {

// A temporary name next to target, unique within this process (serial) and
// across processes (pid), so concurrent writers never share a temporary.
std::filesystem::path temporary_name(const std::filesystem::path& target) {
  static std::atomic<unsigned long> serial{0};
  std::filesystem::path tmp = target;
  tmp += ".tmp." + std::to_string(static_cast<long>(::getpid())) + "." +
         std::to_string(serial.fetch_add(1));
  return tmp;
}

[[noreturn]] void fail(const std::filesystem::path& target, const std::string& why) {
  throw std::runtime_error("cannot write '" + target.string() + "': " + why);
}

}  // namespace

void write_file_atomically(const std::filesystem::path& target,
                           const std::function<void(const std::filesystem::path& tmp)>& write) {
  const std::filesystem::path tmp = temporary_name(target);
  std::string why;
  try {
    write(tmp);
    std::filesystem::rename(tmp, target);
    return;
  } catch (const std::exception& e) {
    why = e.what();
  } catch (...) {
    why = "unknown exception";
  }
  std::error_code ignored;  // the temporary may never have been created
  std::filesystem::remove(tmp, ignored);
  fail(target, why);
}

void write_text_atomically(const std::filesystem::path& target, const std::string& text) {
  write_file_atomically(target, [&text](const std::filesystem::path& tmp) {
    std::ofstream out(tmp, std::ios::binary | std::ios::trunc);
    if (!out) throw std::runtime_error("cannot open temporary file '" + tmp.string() + "'");
    out.write(text.data(), static_cast<std::streamsize>(text.size()));
    out.close();
    if (!out) throw std::runtime_error("write to temporary file '" + tmp.string() + "' failed");
  });
}

}  // namespace sph::output
