#include "output/digest.hpp"

#include <vtksys/MD5.h>

#include <ctime>

namespace sph::output {

std::string md5_hex(const std::string& bytes) {
  vtksysMD5* md5 = vtksysMD5_New();
  vtksysMD5_Initialize(md5);
  vtksysMD5_Append(md5, reinterpret_cast<const unsigned char*>(bytes.data()), static_cast<int>(bytes.size()));
  char hex[33];
  vtksysMD5_FinalizeHex(md5, hex);
  vtksysMD5_Delete(md5);
  return std::string(hex, 32);
}

std::string utc_now() {
  const std::time_t now = std::time(nullptr);
  std::tm utc{};
  gmtime_r(&now, &utc);
  char text[32];
  std::strftime(text, sizeof text, "%Y-%m-%dT%H:%M:%SZ", &utc);
  return text;
}

}  // namespace sph::output
