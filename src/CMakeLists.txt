# src/: the driver (deck, units, set-up, run loop, CLI). Ties the layers together.
add_library(sph_driver STATIC units.cpp registry.cpp deck_schema.cpp deck.cpp simulation.cpp run.cpp)
target_include_directories(sph_driver PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(sph_driver PUBLIC sph_physics sph_neighbour sph_output tomlplusplus::tomlplusplus OpenMP::OpenMP_CXX)

add_executable(sph main.cpp)
target_link_libraries(sph PRIVATE sph_driver CLI11::CLI11)

if(BUILD_TESTING)
  add_executable(test_driver tests/main.cpp tests/test_deck.cpp tests/test_run.cpp tests/test_smoothing_length.cpp tests/test_boundaries.cpp tests/test_output_schedule.cpp tests/test_fields.cpp)
  target_link_libraries(test_driver PRIVATE sph_driver Catch2::Catch2 ${VTK_LIBRARIES})
  target_compile_definitions(test_driver PRIVATE SPH_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  catch_discover_tests(test_driver WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR} PROPERTIES ENVIRONMENT "OMP_WAIT_POLICY=PASSIVE")
endif()
