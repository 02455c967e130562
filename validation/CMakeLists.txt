# validation/: exact solutions, figures of merit and one folder per
# validation case (cases/<name>/: deck links, reference.toml, measurement
# code, report, test), each registered by sph_validation_case().

# Exact solutions and figures of merit: pure functions on plain arrays.
add_library(sph_validation STATIC
  exact_riemann.cpp
  profile_error.cpp
  sedov.cpp
  blast_measure.cpp
  jet_measure.cpp
  rt_measure.cpp
  cloud_measure.cpp
  interface_measure.cpp
  transition_width.cpp
  convergence.cpp
  shock_measure.cpp
  noh.cpp
  breakout.cpp
  elastic_plastic.cpp
  two_wave_measure.cpp
)
target_compile_features(sph_validation PUBLIC cxx_std_17)
target_include_directories(sph_validation PUBLIC ${PROJECT_SOURCE_DIR})

# The reports' tools: Markdown tables and number formats (table), the cases'
# reference files (reference), plot scripts run with an argument vector and no
# shell (plot: validation/*.py, and the driver's particle pictures, through
# src/spawn.hpp under the Python that has matplotlib), the headline figures as
# figures.json for the README's generated table (figures, via output's JSON
# writer; the code version from src/build_info.hpp).
add_library(sph_report STATIC table.cpp reference.cpp plot.cpp figures.cpp)
target_include_directories(sph_report PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(sph_report PUBLIC sph_spawn sph_output sph_build_info PRIVATE tomlplusplus::tomlplusplus)
target_compile_definitions(sph_report PRIVATE SPH_PLOT_SCRIPT_DIR="${CMAKE_CURRENT_SOURCE_DIR}")

# What several cases share on top of the driver: the reports' command line
# (case_run), the Sod runs (sod: the sod, sod_runs, sod_convergence and
# strong_shock cases), the list of schemes the shock reports run (schemes,
# reading validation/schemes.toml), a 1D flyer-plate deck's geometry and
# materials (flyer_plate: the breakout and flyer_plastic cases).
add_library(sph_cases STATIC case_run.cpp sod.cpp schemes.cpp flyer_plate.cpp)
target_link_libraries(sph_cases PUBLIC sph_validation sph_report sph_driver PRIVATE CLI11::CLI11 tomlplusplus::tomlplusplus)
target_compile_definitions(sph_cases PRIVATE SPH_SOURCE_DIR="${PROJECT_SOURCE_DIR}")

if(BUILD_TESTING)
  # Catch2's main, compiled once for every test executable here
  add_library(sph_catch_main STATIC tests/main.cpp)
  target_link_libraries(sph_catch_main PUBLIC Catch2::Catch2)

  add_executable(test_validation
    tests/test_exact_riemann.cpp
    tests/test_sedov.cpp
    tests/test_measures.cpp
    tests/test_cloud_measure.cpp
    tests/test_transition_width.cpp
    tests/test_report_tools.cpp
    tests/test_shock_measures.cpp
    tests/test_breakout.cpp
    tests/test_elastic_plastic.cpp
  )
  target_link_libraries(test_validation PRIVATE sph_validation sph_report sph_physics sph_catch_main)
  target_compile_definitions(test_validation PRIVATE SPH_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  catch_discover_tests(test_validation EXTRA_ARGS -w NoTests PROPERTIES ENVIRONMENT "OMP_WAIT_POLICY=PASSIVE" LABELS validation)

  # README.md's validation table and gallery against the committed snapshots
  # docs/figures/*.json (docs/generate_readme.py): fails, naming the command
  # that refreshes them, when README.md differs or a case has no snapshot.
  add_test(NAME readme_generated_up_to_date
           COMMAND /usr/bin/python3 ${PROJECT_SOURCE_DIR}/docs/generate_readme.py --check)
  # ... and the check itself fails on a README whose table was edited by hand
  file(READ ${PROJECT_SOURCE_DIR}/README.md readme_text)
  # (re-read when README.md changes: a copy from an older README would fail for the wrong reason)
  set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/README.md)
  string(REPLACE "<!-- BEGIN GENERATED: validation-table -->"
                 "<!-- BEGIN GENERATED: validation-table -->\n| hand-edited | row |" readme_text "${readme_text}")
  file(WRITE ${CMAKE_CURRENT_BINARY_DIR}/README_hand_edited.md "${readme_text}")
  add_test(NAME readme_check_detects_hand_edits
           COMMAND /usr/bin/python3 ${PROJECT_SOURCE_DIR}/docs/generate_readme.py --check
                   --readme ${CMAKE_CURRENT_BINARY_DIR}/README_hand_edited.md)
  set_tests_properties(readme_generated_up_to_date
                       readme_check_detects_hand_edits PROPERTIES LABELS validation)
  set_tests_properties(readme_check_detects_hand_edits PROPERTIES
                       PASS_REGULAR_EXPRESSION "README_hand_edited.md: the generated blocks differ")
endif()

include(cmake/sph_validation_case.cmake)

# The cases, in the order the `validation` target runs them.
add_subdirectory(cases/sod)
add_subdirectory(cases/sod_runs)
add_subdirectory(cases/sod_convergence)
add_subdirectory(cases/strong_shock)
add_subdirectory(cases/noh)
add_subdirectory(cases/jet)
add_subdirectory(cases/explosion)
add_subdirectory(cases/rayleigh_taylor)
add_subdirectory(cases/impact)
add_subdirectory(cases/breakout)
add_subdirectory(cases/flyer_plastic)
add_subdirectory(cases/plate)
add_subdirectory(cases/rings)
add_subdirectory(cases/sedov3d)
add_subdirectory(cases/sod3d)
add_subdirectory(cases/taylor)
add_subdirectory(cases/tube)

# Opt-in validation reports (not part of ctest): cmake --build build --target validation
# (one case: --target validation_<name>)
sph_validation_target()
