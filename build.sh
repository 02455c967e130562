#!/usr/bin/env bash
# The front door. On a fresh Debian 12 machine, as root:
#   ./build.sh run    install packages, build, run the default case (Cu/Al impact) on 2 threads
#   ./build.sh test   install packages, build, run the whole test suite (ctest)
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
