#pragma once
// What provenance records are made of: a file's identity, the MD5 digest (VTK's
// kwsys) as 32 lower-case hex digits, the same as `md5sum FILE` prints (an
// identity, not a security measure); and the time a record was made.
#include <string>

namespace sph::output {

std::string md5_hex(const std::string& bytes);
/// Now, in UTC, ISO 8601 to the second: 2026-12-16T12:34:56Z.
std::string utc_now();

}  // namespace sph::output
