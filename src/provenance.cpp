#include "src/provenance.hpp"

#include <unistd.h>

#include <fstream>
#include <stdexcept>

#include "output/digest.hpp"
#include "src/build_info.hpp"

namespace sph::driver {

const std::string& Provenance::at(const std::string& name) const {
  for (const auto& [key, value] : items)
    if (key == name) return value;
  throw std::out_of_range("provenance: no record '" + name + "'");
}

output::JsonObject Provenance::json() const {
  output::JsonObject o;
  for (const auto& [key, value] : items) {
    if (key == "code_dirty")  // typed in JSON: a flag and a count
      o.set(key, value == "true");
    else if (key == "threads") o.set(key, std::stol(value));
    else o.set(key, value);
  }
  return o;
}

std::string host_cpu() {
  std::ifstream cpuinfo("/proc/cpuinfo");
  std::string line;
  while (std::getline(cpuinfo, line))
    if (line.rfind("model name", 0) == 0) {
      const auto colon = line.find(':');
      if (colon != std::string::npos) return line.substr(line.find_first_not_of(" \t", colon + 1));
    }
  return "unknown";
}

Provenance run_provenance(const std::string& deck_file, const std::string& resolved_toml, bool vector_rows,
                          int threads) {
  const BuildInfo& b = build_info();
  char host[256] = "unknown";
  if (gethostname(host, sizeof host) != 0) host[0] = '\0';
  host[sizeof host - 1] = '\0';
  Provenance p;
  p.items = {{"code_version", b.version},
             {"code_commit", b.commit},
             {"code_dirty", b.dirty ? "true" : "false"},
             {"compiler", b.compiler},
             {"build_type", b.build_type},
             {"build_flags", b.flags},
             {"build_options", b.options},
             {"pair_rows", vector_rows ? "8-lane (AVX-512)" : "scalar"},
             {"threads", std::to_string(threads)},
             {"host", host},
             {"host_cpu", host_cpu()},
             {"start_time", output::utc_now()},
             {"deck", deck_file},
             {"resolved_deck_md5", output::md5_hex(resolved_toml)}};
  return p;
}

}  // namespace sph::driver
