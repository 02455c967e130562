#pragma once
// What built this program (the provenance every output file records, src/provenance.hpp):
// the source tree's `git describe` at build time, the compiler and the build's options.
// The values are generated at each build (cmake/build_info.cmake -> build_info.cpp).

namespace sph::driver {

struct BuildInfo {
  const char* version;   ///< `git describe --always --tags --dirty`: a tag or commit, "-dirty" if the tree had changes
  const char* commit;    ///< the full commit hash ("unknown" outside a git checkout)
  bool dirty;            ///< the tree differed from `commit` when this was built
  const char* compiler;  ///< e.g. "GNU 12.2.0"
  const char* build_type;  ///< CMAKE_BUILD_TYPE
  const char* flags;       ///< the C++ flags of that build type
  const char* options;     ///< the project's options (SPH_AVX512, SPH_NATIVE, SPH_SANITIZE)
};

const BuildInfo& build_info();

}  // namespace sph::driver
