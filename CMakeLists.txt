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

# Two files are compiled for AVX-512 where the compiler has it: the 8-lane
# list filter (neighbour/candidate_filter_avx512.cpp) and pair rows
# (physics/pair_rows_avx512.cpp). The program asks the CPU before it uses
# them and runs the scalar code elsewhere.
include(CheckCXXCompilerFlag)
check_cxx_compiler_flag("-mavx512f -mavx512dq -mavx512vl" SPH_COMPILER_HAS_AVX512)
option(SPH_AVX512 "Build the AVX-512 list filter and pair rows" ${SPH_COMPILER_HAS_AVX512})
# (GCC 12's avx512fintrin.h trips -Wmaybe-uninitialized on its own
# _mm512_undefined_pd, GCC bug 105593: silenced for these files.)
set(SPH_AVX512_FLAGS -mavx512f -mavx512dq -mavx512vl -Wno-uninitialized -Wno-maybe-uninitialized)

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
