# physics/: particle table, kernel, EOS, viscosity, the SPH equations, the
# integrator, smoothing-length rules. Depends on neighbour/ (pair-list contract).
add_library(sph_physics STATIC eos.cpp)
target_include_directories(sph_physics PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(sph_physics PUBLIC sph_neighbour Eigen3::Eigen OpenMP::OpenMP_CXX)

# The pair rows with 8 partners per step (AVX-512), where the compiler has the
# instructions; the program asks the CPU before it uses them
# (physics/pair_terms.hpp: vector_rows_supported), and runs the scalar rows
# elsewhere. Only this file is compiled for AVX-512.
include(CheckCXXCompilerFlag)
# (GCC 12's avx512fintrin.h trips -Wmaybe-uninitialized on its own
# _mm512_undefined_pd, GCC bug 105593: silenced for this file.)
set(SPH_AVX512_FLAGS -mavx512f -mavx512dq -mavx512vl -Wno-uninitialized -Wno-maybe-uninitialized)
check_cxx_compiler_flag("-mavx512f -mavx512dq -mavx512vl" SPH_COMPILER_HAS_AVX512)
option(SPH_VECTOR_ROWS "Build the AVX-512 pair rows" ${SPH_COMPILER_HAS_AVX512})
if(SPH_VECTOR_ROWS)
  target_sources(sph_physics PRIVATE pair_rows_avx512.cpp)
  set_source_files_properties(pair_rows_avx512.cpp PROPERTIES COMPILE_OPTIONS "${SPH_AVX512_FLAGS}")
  target_compile_definitions(sph_physics PUBLIC SPH_VECTOR_ROWS)
endif()

if(BUILD_TESTING)
  add_executable(test_physics tests/main.cpp tests/test_kernel.cpp tests/test_eos.cpp tests/test_equations.cpp tests/test_tension.cpp tests/test_density.cpp)
  target_link_libraries(test_physics PRIVATE sph_physics Catch2::Catch2)
  catch_discover_tests(test_physics PROPERTIES ENVIRONMENT "OMP_WAIT_POLICY=PASSIVE")
endif()
