#!/usr/bin/env bash
# The front door. On a fresh Debian 12 machine, as root:
#   ./build.sh run    install packages, build, run the default case (Cu/Al impact) on 2 threads
#   ./build.sh test   install packages, build, run the whole test suite (ctest); then build the tests
#                     that depend on the AVX-512 switch once more with -DSPH_AVX512=OFF and run them
#   ./build.sh validate   ... and the opt-in validation reports (reports/)
set -euo pipefail
cd "$(dirname "$0")"

packages=(g++ cmake make libeigen3-dev libnanoflann-dev libvtk9-dev catch2 libtomlplusplus-dev libcli11-dev
          python3-matplotlib)

install_packages() {
  local missing=()
  for p in "${packages[@]}"; do
    dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
  done
  if ((${#missing[@]})); then
    echo "build.sh: installing ${missing[*]}"
    local sudo=""
    [[ $(id -u) -ne 0 ]] && sudo="sudo"
    $sudo apt-get update -qq
    DEBIAN_FRONTEND=noninteractive $sudo apt-get install -y -qq --no-install-recommends "${missing[@]}"
  fi
}

build() {
  cmake -S . -B build -DCMAKE_BUILD_TYPE=Release
  cmake --build build -j"$(nproc)"
}

# SPH_AVX512 decides whether the 8-lane list filter and pair rows exist; a CPU
# without AVX-512 runs the scalar ones, which the default tree tests too, but
# only a tree built with it OFF tests that build. Its tests are the ones that
# run the switched code: neighbour, physics and the driver's run tests. Not
# the validation tests: a second full tree would add as much build time again
# as the first (6m42s of CPU; these three 4m14s; sph for its exit-code tests), and the suite must stay
# within 15 minutes on 2 cores (measurements: perf/README.md, "Test suite").
noavx512_targets=(test_neighbour test_physics test_driver sph)
build_noavx512() {
  cmake -S . -B build-noavx512 -DCMAKE_BUILD_TYPE=Release -DSPH_AVX512=OFF
  cmake --build build-noavx512 -j"$(nproc)" --target "${noavx512_targets[@]}"
}

case "${1:-}" in
  run)
    install_packages
    build
    ./build/bin/sph run cases/cu_al_impact.toml --threads 2
    echo "build.sh: open out/cu_al_impact/cu_al_impact.pvd in ParaView"
    ;;
  test)
    install_packages
    build
    ctest --test-dir build --output-on-failure -j2
    build_noavx512
    # The executables not built in this tree leave a placeholder test each
    # (<target>_NOT_BUILT-...): skipped. The four built ones registered their
    # tests at build time, or the build above failed.
    ctest --test-dir build-noavx512 --output-on-failure -j2 --no-tests=error -E '_NOT_BUILT-'
    ;;
  validate)
    install_packages
    build
    cmake --build build --target validation
    ;;
  *)
    echo "usage: ./build.sh run | test | validate" >&2
    exit 2
    ;;
esac
