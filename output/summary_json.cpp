// output/summary_json.cpp -- see summary_json.hpp.
#include "output/summary_json.hpp"

#include <cmath>
#include <cstdio>
#include <stdexcept>
#include <utility>
#include <variant>

#include "output/atomic_file.hpp"

namespace sph::output {

struct JsonObject::Entry {
  std::string key;
  std::variant<double, std::int64_t, bool, std::string, std::vector<double>, JsonObject> value;
};

JsonObject::JsonObject() = default;
JsonObject::JsonObject(const JsonObject&) = default;
JsonObject::JsonObject(JsonObject&&) noexcept = default;
JsonObject& JsonObject::operator=(const JsonObject&) = default;
JsonObject& JsonObject::operator=(JsonObject&&) noexcept = default;
JsonObject::~JsonObject() = default;

void JsonObject::throw_out_of_range(const std::string& key) {
  throw std::out_of_range("JsonObject::set: value of '" + key + "' exceeds the int64 range");
}

// Replace the value of an existing key in place, or append a new member.
void JsonObject::put(Entry entry) {
  for (Entry& e : entries_) {
    if (e.key == entry.key) {
      e.value = std::move(entry.value);
      return;
    }
  }
  entries_.push_back(std::move(entry));
}

JsonObject& JsonObject::set(const std::string& key, double v) { put({key, v}); return *this; }
JsonObject& JsonObject::set(const std::string& key, std::int64_t v) { put({key, v}); return *this; }
JsonObject& JsonObject::set(const std::string& key, bool v) { put({key, v}); return *this; }
JsonObject& JsonObject::set(const std::string& key, std::string v) {
  put({key, std::move(v)});
  return *this;
}
JsonObject& JsonObject::set(const std::string& key, const char* v) {
  return set(key, std::string(v));
}
JsonObject& JsonObject::set(const std::string& key, std::vector<double> v) {
  put({key, std::move(v)});
  return *this;
}
JsonObject& JsonObject::set(const std::string& key, JsonObject v) {
  put({key, std::move(v)});
  return *this;
}

std::size_t JsonObject::size() const { return entries_.size(); }

bool JsonObject::contains(const std::string& key) const {
  for (const Entry& e : entries_)
    if (e.key == key) return true;
  return false;
}

namespace {

// A JSON string literal for s: quote, backslash and the control characters
// U+0000..U+001F escaped, every other byte copied.
void append_string(std::string& out, const std::string& s) {
  out += '"';
  for (unsigned char c : s) {
    switch (c) {
      case '"': out += "\\\""; break;
      case '\\': out += "\\\\"; break;
      case '\b': out += "\\b"; break;
      case '\f': out += "\\f"; break;
      case '\n': out += "\\n"; break;
      case '\r': out += "\\r"; break;
      case '\t': out += "\\t"; break;
      default:
        if (c < 0x20) {
          char buf[8];
          std::snprintf(buf, sizeof buf, "\\u%04x", c);
          out += buf;
        } else {
          out += static_cast<char>(c);
        }
    }
  }
  out += '"';
}

// %.17g for finite x, null otherwise.
void append_double(std::string& out, double x) {
  if (!std::isfinite(x)) {
    out += "null";
    return;
  }
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.17g", x);
  out += buf;
}

}  // namespace

void JsonObject::dump_to(std::string& out, int indent, int level) const {
  if (entries_.empty()) {
    out += "{}";
    return;
  }
  const bool pretty = indent > 0;
  const std::string pad(pretty ? static_cast<std::size_t>(indent) * (level + 1) : 0, ' ');
  out += '{';
  for (std::size_t k = 0; k < entries_.size(); ++k) {
    const Entry& e = entries_[k];
    if (k > 0) out += ',';
    if (pretty) out += '\n' + pad;
    append_string(out, e.key);
    out += pretty ? ": " : ":";
    std::visit(
        [&](const auto& v) {
          using T = std::decay_t<decltype(v)>;
          if constexpr (std::is_same_v<T, double>) {
            append_double(out, v);
          } else if constexpr (std::is_same_v<T, std::int64_t>) {
            out += std::to_string(v);
          } else if constexpr (std::is_same_v<T, bool>) {
            out += v ? "true" : "false";
          } else if constexpr (std::is_same_v<T, std::string>) {
            append_string(out, v);
          } else if constexpr (std::is_same_v<T, std::vector<double>>) {
            out += '[';
            for (std::size_t i = 0; i < v.size(); ++i) {
              if (i > 0) out += pretty ? ", " : ",";
              append_double(out, v[i]);
            }
            out += ']';
          } else {
            v.dump_to(out, indent, level + 1);
          }
        },
        e.value);
  }
  if (pretty) out += '\n' + std::string(static_cast<std::size_t>(indent) * level, ' ');
  out += '}';
}

std::string JsonObject::dump(int indent) const {
  if (indent < 0) throw std::invalid_argument("JsonObject::dump: negative indent");
  std::string out;
  dump_to(out, indent, 0);
  return out;
}

void write_json_atomically(const std::filesystem::path& path, const JsonObject& object) {
  write_text_atomically(path, object.dump(2) + "\n");
}

}  // namespace sph::output
