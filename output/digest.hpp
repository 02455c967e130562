#pragma once
// A file's identity for provenance records: the MD5 digest (VTK's kwsys), as
// 32 lower-case hex digits, the same as `md5sum FILE` prints. An identity,
// not a security measure.
#include <string>

namespace sph::output {

std::string md5_hex(const std::string& bytes);

}  // namespace sph::output
