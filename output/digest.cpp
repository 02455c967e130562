#include "output/digest.hpp"

#include <vtksys/MD5.h>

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

}  // namespace sph::output
