# perf/: benchmarks (not tests: CI never fails on speed).
add_executable(sph_benchmark benchmark.cpp)
target_link_libraries(sph_benchmark PRIVATE sph_driver CLI11::CLI11)
target_compile_definitions(sph_benchmark PRIVATE SPH_SOURCE_DIR="${PROJECT_SOURCE_DIR}")

add_executable(sph_pair_benchmark pair_benchmark.cpp)
target_link_libraries(sph_pair_benchmark PRIVATE sph_driver CLI11::CLI11)
target_compile_definitions(sph_pair_benchmark PRIVATE SPH_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
