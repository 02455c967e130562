// output/checkpoint_file.cpp -- see checkpoint_file.hpp.
#include "output/checkpoint_file.hpp"

#include <cstring>
#include <fstream>
#include <sstream>

#include "output/atomic_file.hpp"

namespace sph::output {

namespace {

constexpr char kMagic[8] = {'S', 'P', 'H', 'C', 'K', 'P', 'T', '\n'};
constexpr char kEnd[4] = {'E', 'N', 'D', '\n'};
constexpr std::uint32_t kVersion = 1;

/// FNV-1a, 64 bits (Fowler, Noll, Vo): detects truncation and flipped bytes.
std::uint64_t fnv1a(const char* data, std::size_t n) {
  std::uint64_t hash = 14695981039346656037ull;
  for (std::size_t i = 0; i < n; ++i) {
    hash ^= static_cast<unsigned char>(data[i]);
    hash *= 1099511628211ull;
  }
  return hash;
}

std::size_t value_size(CheckpointRecords::Kind kind) { return kind == CheckpointRecords::Kind::bytes ? 1 : 8; }

const char* kind_name(CheckpointRecords::Kind kind) {
  switch (kind) {
    case CheckpointRecords::Kind::f64: return "64-bit floats";
    case CheckpointRecords::Kind::i64: return "64-bit integers";
    default: return "bytes";
  }
}

template <class T>
void append(std::string& out, T x) {
  char b[sizeof(T)];
  std::memcpy(b, &x, sizeof(T));
  out.append(b, sizeof(T));
}

/// Reads the layout front to back; every read checks that the bytes are there.
class Cursor {
 public:
  Cursor(const std::string& bytes, std::size_t end, const std::string& origin)
      : bytes_(bytes), end_(end), origin_(origin) {}
  template <class T>
  T take(const char* what) {
    T x;
    std::memcpy(&x, need(sizeof(T), what), sizeof(T));
    return x;
  }
  std::string take_bytes(std::uint64_t n, const char* what) {
    const char* p = need(n, what);
    return std::string(p, n);
  }
  std::size_t position() const { return at_; }

 private:
  const char* need(std::uint64_t n, const char* what) {
    if (n > end_ - at_)
      throw CheckpointError(origin_ + ": truncated or corrupted (the " + what + " at byte " + std::to_string(at_) +
                            " runs past the end)");
    const char* p = bytes_.data() + at_;
    at_ += n;
    return p;
  }
  const std::string& bytes_;
  std::size_t end_, at_ = 0;
  const std::string& origin_;
};

}  // namespace

void CheckpointRecords::put(const std::string& name, Kind kind, std::uint32_t components, std::uint64_t tuples,
                            const void* data) {
  Record r{kind, components, tuples, {}};
  const std::size_t n = tuples * components * value_size(kind);
  if (n > 0) r.values.assign(static_cast<const char*>(data), n);
  records_[name] = std::move(r);
}

const CheckpointRecords::Record& CheckpointRecords::get(const std::string& name, Kind kind,
                                                        std::uint32_t components) const {
  const auto it = records_.find(name);
  if (it == records_.end())
    throw CheckpointError(origin_ + ": has no record '" + name +
                          "' (written by another version of sph, or for another deck)");
  const Record& r = it->second;
  if (r.kind != kind || r.components != components)
    throw CheckpointError(origin_ + ": record '" + name + "' holds " + std::to_string(r.components) + " " +
                          kind_name(r.kind) + " per entry; this build expects " + std::to_string(components) + " " +
                          kind_name(kind));
  return r;
}

void CheckpointRecords::get_into(const std::string& name, Kind kind, std::uint32_t components, std::uint64_t tuples,
                                 void* out) const {
  const Record& r = get(name, kind, components);
  if (r.tuples != tuples)
    throw CheckpointError(origin_ + ": record '" + name + "' has " + std::to_string(r.tuples) + " entries; expected " +
                          std::to_string(tuples));
  if (!r.values.empty()) std::memcpy(out, r.values.data(), r.values.size());
}

double CheckpointRecords::f64(const std::string& name) const {
  double x;
  get_into(name, Kind::f64, 1, 1, &x);
  return x;
}
std::int64_t CheckpointRecords::i64(const std::string& name) const {
  std::int64_t x;
  get_into(name, Kind::i64, 1, 1, &x);
  return x;
}
std::vector<double> CheckpointRecords::f64s(const std::string& name) const {
  const Record& r = get(name, Kind::f64, 1);
  std::vector<double> x(r.tuples);
  if (!x.empty()) std::memcpy(x.data(), r.values.data(), r.values.size());
  return x;
}
std::vector<std::int64_t> CheckpointRecords::i64s(const std::string& name) const {
  const Record& r = get(name, Kind::i64, 1);
  std::vector<std::int64_t> x(r.tuples);
  if (!x.empty()) std::memcpy(x.data(), r.values.data(), r.values.size());
  return x;
}
std::string CheckpointRecords::text(const std::string& name) const { return get(name, Kind::bytes, 1).values; }

std::string CheckpointRecords::serialise() const {
  std::string out(kMagic, sizeof kMagic);
  append<std::uint32_t>(out, kVersion);
  append<std::uint64_t>(out, records_.size());
  for (const auto& [name, r] : records_) {
    append<std::uint32_t>(out, static_cast<std::uint32_t>(name.size()));
    out += name;
    append<std::uint8_t>(out, static_cast<std::uint8_t>(r.kind));
    append<std::uint32_t>(out, r.components);
    append<std::uint64_t>(out, r.tuples);
    out += r.values;
  }
  append<std::uint64_t>(out, fnv1a(out.data(), out.size()));
  out.append(kEnd, sizeof kEnd);
  return out;
}

CheckpointRecords CheckpointRecords::parse(const std::string& bytes, const std::string& origin) {
  const std::size_t tail = sizeof(std::uint64_t) + sizeof kEnd;
  if (bytes.size() < sizeof kMagic || std::memcmp(bytes.data(), kMagic, sizeof kMagic) != 0)
    throw CheckpointError(origin + ": not an sph checkpoint (it does not start with the checkpoint header)");
  if (bytes.size() < sizeof kMagic + tail || std::memcmp(bytes.data() + bytes.size() - sizeof kEnd, kEnd, sizeof kEnd))
    throw CheckpointError(origin + ": truncated (" + std::to_string(bytes.size()) +
                          " bytes, the end marker is missing): the write did not finish; use an older checkpoint");
  const std::size_t body = bytes.size() - tail;
  std::uint64_t stored;
  std::memcpy(&stored, bytes.data() + body, sizeof stored);
  if (stored != fnv1a(bytes.data(), body))
    throw CheckpointError(origin + ": corrupted (the checksum does not match its contents); use an older checkpoint");
  Cursor c(bytes, body, origin);
  c.take_bytes(sizeof kMagic, "header");
  const auto version = c.take<std::uint32_t>("format version");
  if (version != kVersion)
    throw CheckpointError(origin + ": checkpoint format " + std::to_string(version) + ", this build reads format " +
                          std::to_string(kVersion));
  CheckpointRecords out;
  out.origin_ = origin;
  const auto count = c.take<std::uint64_t>("record count");
  for (std::uint64_t k = 0; k < count; ++k) {
    const auto name_size = c.take<std::uint32_t>("record name length");
    std::string name = c.take_bytes(name_size, "record name");
    Record r;
    const auto kind = c.take<std::uint8_t>("record kind");
    if (kind < 1 || kind > 3) throw CheckpointError(origin + ": record '" + name + "' has an unknown kind");
    r.kind = static_cast<Kind>(kind);
    r.components = c.take<std::uint32_t>("component count");
    r.tuples = c.take<std::uint64_t>("entry count");
    const std::uint64_t limit = bytes.size() / value_size(r.kind);
    if (r.components > limit || (r.components > 0 && r.tuples > limit / r.components))
      throw CheckpointError(origin + ": record '" + name + "' claims more values than the file holds");
    r.values = c.take_bytes(r.tuples * r.components * value_size(r.kind), "values");
    out.records_[std::move(name)] = std::move(r);
  }
  if (c.position() != body) throw CheckpointError(origin + ": corrupted (bytes after the last record)");
  return out;
}

void write_checkpoint(const std::filesystem::path& file, const CheckpointRecords& records) {
  write_text_atomically(file, records.serialise());
}

CheckpointRecords read_checkpoint(const std::filesystem::path& file) {
  std::ifstream in(file, std::ios::binary);
  if (!in) throw CheckpointError(file.string() + ": cannot read the checkpoint (no such file, or not readable)");
  std::ostringstream bytes;
  bytes << in.rdbuf();
  if (in.bad()) throw CheckpointError(file.string() + ": read error");
  return CheckpointRecords::parse(bytes.str(), file.string());
}

}  // namespace sph::output
