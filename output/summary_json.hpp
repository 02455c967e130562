// output/summary_json.hpp -- a minimal ordered JSON object writer.
//
// Enough JSON for run summaries: objects whose values are numbers, strings,
// booleans, arrays of doubles or nested objects.  Keys keep insertion order;
// setting an existing key replaces its value in place.  Doubles are printed
// with %.17g (exact round trip); NaN and infinities, which JSON cannot
// represent, are written as null.  Strings are taken as UTF-8 and escaped per
// RFC 8259 (quote, backslash and control characters).
#pragma once

#include <cstdint>
#include <filesystem>
#include <string>
#include <type_traits>
#include <vector>

namespace sph::output {

class JsonObject {
 public:
  JsonObject();
  JsonObject(const JsonObject&);
  JsonObject(JsonObject&&) noexcept;
  JsonObject& operator=(const JsonObject&);
  JsonObject& operator=(JsonObject&&) noexcept;
  ~JsonObject();

  JsonObject& set(const std::string& key, double value);
  JsonObject& set(const std::string& key, std::int64_t value);
  JsonObject& set(const std::string& key, bool value);
  JsonObject& set(const std::string& key, std::string value);
  JsonObject& set(const std::string& key, const char* value);  // not bool
  JsonObject& set(const std::string& key, std::vector<double> value);
  JsonObject& set(const std::string& key, JsonObject value);

  // Any other integer type (int, unsigned, std::size_t, ...) is stored as an
  // int64; an unsigned value above INT64_MAX throws std::out_of_range.
  template <class I, std::enable_if_t<std::is_integral_v<I> && !std::is_same_v<I, bool> &&
                                          !std::is_same_v<I, std::int64_t>,
                                      int> = 0>
  JsonObject& set(const std::string& key, I value) {
    if constexpr (std::is_unsigned_v<I>) {
      if (static_cast<std::uint64_t>(value) > static_cast<std::uint64_t>(INT64_MAX))
        throw_out_of_range(key);
    }
    return set(key, static_cast<std::int64_t>(value));
  }

  std::size_t size() const;
  bool contains(const std::string& key) const;

  // The JSON text, with no trailing newline.  indent > 0: one member per line,
  // nested levels indented by `indent` spaces, arrays of doubles on one line
  // ("[1, 2]"); indent == 0: a single line with no optional whitespace.
  std::string dump(int indent = 2) const;

 private:
  struct Entry;  // key and value; defined in summary_json.cpp
  std::vector<Entry> entries_;

  [[noreturn]] static void throw_out_of_range(const std::string& key);
  void put(Entry entry);
  void dump_to(std::string& out, int indent, int level) const;
};

// Write object.dump(2) followed by a newline to path, atomically.
void write_json_atomically(const std::filesystem::path& path, const JsonObject& object);

}  // namespace sph::output
