# neighbour/: kd-tree (nanoflann) and Verlet pair lists. Depends on nothing physical.
add_library(sph_neighbour INTERFACE)
target_include_directories(sph_neighbour INTERFACE ${PROJECT_SOURCE_DIR})
target_link_libraries(sph_neighbour INTERFACE nanoflann::nanoflann OpenMP::OpenMP_CXX)

if(BUILD_TESTING)
  add_executable(test_neighbour tests/main.cpp tests/test_neighbour.cpp)
  target_link_libraries(test_neighbour PRIVATE sph_neighbour Catch2::Catch2)
  catch_discover_tests(test_neighbour PROPERTIES ENVIRONMENT "OMP_WAIT_POLICY=PASSIVE")
endif()
