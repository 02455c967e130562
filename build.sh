#!/usr/bin/env bash
# The front door. On a fresh Debian 12 machine, as root:
#   ./build.sh run    install packages, build, run the default case (Cu/Al impact) on 2 threads
#   ./build.sh test   install packages, build, run the whole test suite (ctest); then build the tests
#                     that depend on the AVX-512 switch once more with -DSPH_AVX512=OFF and run them;
#                     then the sanitizer trees (clang): AddressSanitizer + UndefinedBehaviorSanitizer
#                     (the suite without the validation cases, and a bounded fuzz run of the deck
#                     reader) and ThreadSanitizer (the threaded tests on 2 threads)
#   ./build.sh validate   ... and the opt-in validation reports (reports/)
#   ./build.sh sanitize   only the sanitizer trees' steps of `test`
#   ./build.sh fuzz       only the fuzz run (SPH_FUZZ_SECONDS=3600 ./build.sh fuzz: an hour; the
#                         corpus in build-asan/fuzz/corpus grows from run to run)
set -euo pipefail
cd "$(dirname "$0")"

packages=(g++ cmake make libeigen3-dev libnanoflann-dev libvtk9-dev catch2 libtomlplusplus-dev libcli11-dev
          libmuparser-dev
          python3-matplotlib
          clang libclang-rt-14-dev libomp-14-dev llvm-14)
# clang, its sanitizer and libFuzzer runtimes (libclang-rt-14-dev: only
# recommended by clang, and CI installs without recommends), LLVM's OpenMP
# runtime with its ThreadSanitizer tool libarcher (libomp-14-dev) and
# llvm-symbolizer (llvm-14) for the sanitizer trees' reports.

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

# The sanitizer trees (ARCHITECTURE.md, "Sanitizer trees"): clang, -O1 -g,
# asserts on; any report fails the step. Neither builds the validation cases
# (their tests are the suite's long runs: they run once, in the release tree)
# nor the reports or benchmarks.
# build-asan: AddressSanitizer + UndefinedBehaviorSanitizer (+ LeakSanitizer),
# every test but the validation cases'; the tree is also the fuzz tree
# (SPH_FUZZ: libFuzzer's coverage counters in every object, fuzz_deck).
asan_targets=(test_neighbour test_physics test_driver test_output test_validation sph fuzz_deck)
build_asan() {  # [targets]: default asan_targets
  cmake -S . -B build-asan -DCMAKE_BUILD_TYPE=Release -DCMAKE_CXX_COMPILER=clang++ \
        -DSPH_SANITIZE=address,undefined -DSPH_FUZZ=ON
  local targets=("$@")
  ((${#targets[@]})) || targets=("${asan_targets[@]}")
  cmake --build build-asan -j"$(nproc)" --target "${targets[@]}"
}
sanitizer_env() {
  export ASAN_SYMBOLIZER_PATH=/usr/lib/llvm-14/bin/llvm-symbolizer
  export ASAN_OPTIONS=halt_on_error=1:detect_leaks=1:abort_on_error=1:strict_string_checks=1
  # libomp 14 leaks a hot team's thread descriptors when a program grows a
  # team past 4 threads after a smaller one (omp_set_num_threads 2 then 8: a
  # program of two parallel regions shows it); LeakSanitizer reports them.
  # Without hot teams (libomp's cache of the last team) it frees them.
  export KMP_HOT_TEAMS_MAX_LEVEL=0
  export UBSAN_OPTIONS=halt_on_error=1:print_stacktrace=1
  # OpenMP's barriers, as TSan's happens-before (libomp loads its tool
  # libarcher where the program has TSan; named here so it is found)
  export OMP_TOOL_LIBRARIES=/usr/lib/llvm-14/lib/libarcher.so
  # ignore_noninstrumented_modules: what libarcher asks for; libomp itself is
  # not instrumented, and its own mutexes (seen through TSan's interceptors
  # only) would read as races. Project code is instrumented: still checked.
  export TSAN_OPTIONS="halt_on_error=1:second_deadlock_stack=1:ignore_noninstrumented_modules=1:external_symbolizer_path=/usr/lib/llvm-14/bin/llvm-symbolizer"
  export OMP_NUM_THREADS=2 OMP_WAIT_POLICY=passive
}
# The deck reader under libFuzzer for a bounded time (fuzz/fuzz_deck.cpp): the
# shipped decks and fuzz/seeds/ as the corpus; a crash, a leak, a sanitizer
# report, an escaped non-DeckError exception or an input slower than
# -timeout fails the step (the input is left in build-asan/fuzz/). A deck
# reads in milliseconds; 30 s, not less: a fuzz run niced on a loaded machine
# once stalled 14 s in ASan's allocator on an input that reads in 68 ms.
fuzz_seconds=${SPH_FUZZ_SECONDS:-120}
run_fuzz() {
  local dir=build-asan/fuzz
  mkdir -p "$dir/corpus"  # (kept: a later run goes on from it; CI's clone starts empty)
  (cd "$dir" && ../bin/fuzz_deck -max_total_time="$fuzz_seconds" -rss_limit_mb=2048 -timeout=30 -max_len=16384 \
     -dict=../../fuzz/deck.dict -print_final_stats=1 corpus ../../cases ../../fuzz/seeds)
}
# build-tsan: ThreadSanitizer, clang with LLVM's OpenMP runtime (libgomp's
# barriers are invisible to TSan); the tests that run threads: neighbour,
# physics, driver (and sph's exit codes).
tsan_targets=(test_neighbour test_physics test_driver sph)
build_tsan() {
  cmake -S . -B build-tsan -DCMAKE_BUILD_TYPE=Release -DCMAKE_CXX_COMPILER=clang++ -DSPH_SANITIZE=thread
  cmake --build build-tsan -j"$(nproc)" --target "${tsan_targets[@]}"
}

# Both sanitizer trees: build, suite, fuzz run (./build.sh test's last steps).
sanitize() {
  build_asan
  (sanitizer_env && ctest --test-dir build-asan --output-on-failure -j2 --no-tests=error -E '_NOT_BUILT-')
  (sanitizer_env && run_fuzz)
  build_tsan
  # Not in this tree: the full-disk test (src/tests/test_output_faults.cpp),
  # which runs sph under a 32 KiB file-size limit: TSan's own runtime then dies
  # of SIGBUS at start-up, before any project code (seen in a clean-clone
  # run); the test is single-threaded output code and runs in the release and
  # ASan trees.
  (sanitizer_env && ctest --test-dir build-tsan --output-on-failure -j2 --no-tests=error \
     -E '_NOT_BUILT-|a disk that fills after the first snapshot')
}

case "${1:-}" in
  run)
    install_packages
    build
    ./build/bin/sph run cases/cu_al_impact.toml --threads 2
    echo "build.sh: pictures: build/bin/sph plot out/cu_al_impact; ParaView: paraview --script=out/cu_al_impact/view.py"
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
    sanitize
    ;;
  sanitize)
    install_packages
    sanitize
    ;;
  fuzz)
    install_packages
    build_asan fuzz_deck
    (sanitizer_env && run_fuzz)
    ;;
  validate)
    install_packages
    build
    cmake --build build --target validation
    ;;
  *)
    echo "usage: ./build.sh run | test | validate | sanitize | fuzz" >&2
    exit 2
    ;;
esac
