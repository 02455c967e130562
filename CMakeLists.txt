cmake_minimum_required(VERSION 3.18)
project(sph LANGUAGES CXX VERSION 0.1.0)

# One target per layer; includes never point upward:
#   neighbour/  (geometry only)  <- physics/ (particle table, kernel, EOS, equations)
#   output/     (named arrays -> VTK files, knows no physics)
#   src/        (deck, CLI, run loop: ties the layers together)
#   validation/ (exact solutions, figures of merit; uses the driver as a library)
#   perf/       (benchmarks)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()
# -fno-math-errno: the code never reads errno; sqrt in the pair loop is then
# one instruction, without a branch to the library's errno path.
set(CMAKE_CXX_FLAGS_RELEASE "-O3 -DNDEBUG -fno-math-errno")
option(SPH_NATIVE "Tune for this machine's CPU (-march=native)" OFF)
if(SPH_NATIVE)
  add_compile_options(-march=native)
endif()
add_compile_options(-Wall -Wextra -Wno-unused-parameter)

# Sanitizer trees (./build.sh test builds two, with clang: ARCHITECTURE.md,
# "Sanitizer trees"): SPH_SANITIZE=address,undefined or thread. Any report
# stops the program (-fno-sanitize-recover=all; halt_on_error for TSan in the
# environment). -O1 -g, asserts on, whatever the build type's flags.
set(SPH_SANITIZE "" CACHE STRING "Sanitizers to build with: address,undefined or thread (clang)")
if(SPH_SANITIZE)
  if(NOT SPH_SANITIZE MATCHES "^(address|undefined|address,undefined|undefined,address|thread)$")
    message(FATAL_ERROR "SPH_SANITIZE=${SPH_SANITIZE}: address,undefined or thread")
  endif()
  if(SPH_SANITIZE STREQUAL "thread" AND NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
    # TSan does not see libgomp's barriers (it is not instrumented): every
    # parallel loop would be a false race. LLVM's libomp with its TSan tool
    # (libarcher) tells TSan about them.
    message(FATAL_ERROR "SPH_SANITIZE=thread needs clang (LLVM's OpenMP runtime): CXX=clang++")
  endif()
  set(sph_sanitize_flags -fsanitize=${SPH_SANITIZE} -fno-sanitize-recover=all -fno-omit-frame-pointer -O1 -g -UNDEBUG)
  add_compile_options(${sph_sanitize_flags})
  add_link_options(-fsanitize=${SPH_SANITIZE})
endif()
# The libFuzzer target for the deck reader (fuzz/), in an address,undefined
# tree: every object gets libFuzzer's coverage counters (its guide).
option(SPH_FUZZ "Build the libFuzzer deck-reader target fuzz_deck (clang, with SPH_SANITIZE=address,undefined)" OFF)
if(SPH_FUZZ)
  if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
    message(FATAL_ERROR "SPH_FUZZ needs clang (libFuzzer): CXX=clang++")
  endif()
  add_compile_options(-fsanitize=fuzzer-no-link)
endif()

# Three files are compiled for AVX-512 where the compiler has it: the 8-lane
# list filter (neighbour/candidate_filter_avx512.cpp), pair rows
# (physics/pair_rows_avx512.cpp) and EOS rows (physics/eos_rows_avx512.cpp). The program asks the CPU before it uses
# them and runs the scalar code elsewhere.
include(CheckCXXCompilerFlag)
check_cxx_compiler_flag("-mavx512f -mavx512dq -mavx512vl" SPH_COMPILER_HAS_AVX512)
option(SPH_AVX512 "Build the AVX-512 list filter and pair rows" ${SPH_COMPILER_HAS_AVX512})
# (GCC 12's avx512fintrin.h trips -Wmaybe-uninitialized on its own
# _mm512_undefined_pd, GCC bug 105593: silenced for these files.)
set(SPH_AVX512_FLAGS -mavx512f -mavx512dq -mavx512vl -Wno-uninitialized)
if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU")
  list(APPEND SPH_AVX512_FLAGS -Wno-maybe-uninitialized)  # (clang has no such warning)
endif()

set(CMAKE_RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bin)

find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(nanoflann REQUIRED)
find_package(OpenMP REQUIRED)
find_package(VTK REQUIRED COMPONENTS CommonCore CommonDataModel IOXML)
find_package(tomlplusplus REQUIRED)
find_package(CLI11 REQUIRED)

include(CTest)
if(BUILD_TESTING)
  find_package(Catch2 2 REQUIRED)
  include(Catch)
endif()

add_subdirectory(neighbour)
add_subdirectory(physics)
add_subdirectory(output)
add_subdirectory(src)
add_subdirectory(validation)
add_subdirectory(perf)
if(SPH_FUZZ)
  add_subdirectory(fuzz)
endif()
