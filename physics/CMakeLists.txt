# physics/: particle table, kernel, EOS, viscosity, the SPH equations, the
# integrator, smoothing-length rules. Depends on neighbour/ (pair-list contract).
add_library(sph_physics STATIC eos.cpp gradh.cpp strength.cpp rate_evaluator_1d.cpp rate_evaluator_2d.cpp rate_evaluator_3d.cpp)
target_include_directories(sph_physics PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(sph_physics PUBLIC sph_neighbour Eigen3::Eigen OpenMP::OpenMP_CXX)

# The pair rows with 8 partners per step (AVX-512): see the top-level
# SPH_AVX512; the CPU is asked at run time (pair_terms.hpp:
# vector_rows_supported).
# The equations of state 8 particles at a time (eos_rows.hpp), without fused
# multiply-adds so that they are bitwise the scalar ones.
if(SPH_AVX512)
  target_sources(sph_physics PRIVATE pair_rows_avx512.cpp eos_rows_avx512.cpp)
  set_source_files_properties(pair_rows_avx512.cpp PROPERTIES COMPILE_OPTIONS "${SPH_AVX512_FLAGS}")
  set_source_files_properties(eos_rows_avx512.cpp PROPERTIES COMPILE_OPTIONS "${SPH_AVX512_FLAGS};-ffp-contract=off")
endif()

if(BUILD_TESTING)
  add_executable(test_physics tests/main.cpp tests/test_kernel.cpp tests/test_eos.cpp tests/test_equations.cpp tests/test_tension.cpp tests/test_density.cpp tests/test_viscosity.cpp tests/test_gradh.cpp tests/test_strength.cpp tests/test_damage.cpp)
  target_link_libraries(test_physics PRIVATE sph_physics Catch2::Catch2)
  catch_discover_tests(test_physics EXTRA_ARGS -w NoTests PROPERTIES ENVIRONMENT "OMP_WAIT_POLICY=PASSIVE")
endif()
