# validation/: exact solutions and figures of merit for the validation cases.

add_library(sph_validation STATIC
  exact_riemann.cpp
  profile_error.cpp
)
target_compile_features(sph_validation PUBLIC cxx_std_17)
target_include_directories(sph_validation PUBLIC ${PROJECT_SOURCE_DIR})

if(BUILD_TESTING)
  add_executable(test_validation
    tests/main.cpp
    tests/test_exact_riemann.cpp
  )
  target_link_libraries(test_validation PRIVATE sph_validation Catch2::Catch2)
  catch_discover_tests(test_validation)
endif()

# ---------------------------------------------------------------------------
# More validation targets (drivers, e.g. Sod) go below this line.
# ---------------------------------------------------------------------------
