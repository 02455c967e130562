// output/checkpoint_file.hpp -- a checkpoint as named binary records with a checksum.
#pragma once
// The file knows no physics: it is a list of named arrays (64-bit floats,
// 64-bit integers or bytes, each with a component count), written in one
// piece through write_text_atomically (temporary, then rename), so a
// checkpoint on disk is either the old one or the whole new one. Layout,
// little-endian:
//   "SPHCKPT\n" | u32 format version | u64 record count |
//   per record: u32 name length, name, u8 kind, u32 components, u64 tuples, the values |
//   u64 FNV-1a hash of every byte before it | "END\n"
// A file that is truncated, has a wrong hash, or does not start and end as
// above is refused (CheckpointError) with the file and what is wrong.
#include <cstdint>
#include <filesystem>
#include <map>
#include <stdexcept>
#include <string>
#include <vector>

namespace sph::output {

struct CheckpointError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

class CheckpointRecords {
 public:
  enum class Kind : std::uint8_t { f64 = 1, i64 = 2, bytes = 3 };
  struct Record {
    Kind kind = Kind::bytes;
    std::uint32_t components = 1;
    std::uint64_t tuples = 0;
    std::string values;  ///< tuples * components values of the kind, raw
  };

  /// Store `tuples` tuples of `components` values at data (replacing a record of that name).
  void put(const std::string& name, Kind kind, std::uint32_t components, std::uint64_t tuples, const void* data);
  void put_f64(const std::string& name, double x) { put(name, Kind::f64, 1, 1, &x); }
  void put_i64(const std::string& name, std::int64_t x) { put(name, Kind::i64, 1, 1, &x); }
  void put_f64s(const std::string& name, const std::vector<double>& x) { put(name, Kind::f64, 1, x.size(), x.data()); }
  void put_i64s(const std::string& name, const std::vector<std::int64_t>& x) {
    put(name, Kind::i64, 1, x.size(), x.data());
  }
  void put_text(const std::string& name, const std::string& s) { put(name, Kind::bytes, 1, s.size(), s.data()); }

  bool has(const std::string& name) const { return records_.count(name) != 0; }
  /// The record `name`, which must have this kind and component count (else CheckpointError naming it).
  const Record& get(const std::string& name, Kind kind, std::uint32_t components = 1) const;
  /// Copy a record into `out` (tuples * components values); checks the kind, components and tuples.
  void get_into(const std::string& name, Kind kind, std::uint32_t components, std::uint64_t tuples, void* out) const;
  double f64(const std::string& name) const;
  std::int64_t i64(const std::string& name) const;
  std::vector<double> f64s(const std::string& name) const;
  std::vector<std::int64_t> i64s(const std::string& name) const;
  std::string text(const std::string& name) const;

  /// The file's bytes (layout above).
  std::string serialise() const;
  /// Parse bytes written by serialise(); `origin` names them in messages.
  static CheckpointRecords parse(const std::string& bytes, const std::string& origin);

  const std::string& origin() const { return origin_; }

 private:
  std::map<std::string, Record> records_;
  std::string origin_ = "checkpoint";
};

/// Write atomically (output/atomic_file.hpp); throws std::runtime_error naming the file.
void write_checkpoint(const std::filesystem::path& file, const CheckpointRecords& records);
/// Read and verify; throws CheckpointError naming the file and the fault.
CheckpointRecords read_checkpoint(const std::filesystem::path& file);

}  // namespace sph::output
