# src/: the driver (deck, units, set-up, run loop, CLI). Ties the layers together.
# muParser (Debian's libmuparser-dev): the expressions of a deck's initial fields (initial_fields.cpp).
find_package(muparser REQUIRED)
add_library(sph_driver STATIC units.cpp registry.cpp deck_schema.cpp deck.cpp initial_fields.cpp simulation.cpp run.cpp
            checkpoints.cpp interrupt.cpp history.cpp impact_observables.cpp)
target_include_directories(sph_driver PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(sph_driver PUBLIC sph_physics sph_neighbour sph_output sph_validation tomlplusplus::tomlplusplus OpenMP::OpenMP_CXX
                      PRIVATE muparser::muparser)

add_executable(sph main.cpp)
target_link_libraries(sph PRIVATE sph_driver CLI11::CLI11)

if(BUILD_TESTING)
  # The documented exit codes of the command line (README, sph --help).
  function(sph_exit_code_test name code)
    add_test(NAME sph_exits_${code}_${name} COMMAND sh -c "\"$0\" \"$@\" >/dev/null 2>&1; test $? -eq ${code}"
             $<TARGET_FILE:sph> ${ARGN})
  endfunction()
  sph_exit_code_test(help 0 --help)
  sph_exit_code_test(keys 0 keys)
  sph_exit_code_test(no_subcommand 2)
  sph_exit_code_test(unknown_option 2 run ${PROJECT_SOURCE_DIR}/cases/sod.toml --bogus)
  sph_exit_code_test(threads_not_a_number 2 run ${PROJECT_SOURCE_DIR}/cases/sod.toml --threads two)
  sph_exit_code_test(missing_deck_file 2 run ${PROJECT_SOURCE_DIR}/cases/no_such_deck.toml)
  sph_exit_code_test(restart_without_checkpoint 2 restart ${CMAKE_CURRENT_BINARY_DIR}/no_such_run)
  sph_exit_code_test(bad_deck_value 2 run ${PROJECT_SOURCE_DIR}/cases/sod.toml --set numerics.courant=-1)
  # Signals, checkpoints and restart through the command line (Debian's python3: the standard library only).
  add_test(NAME sph_interrupt_and_restart
           COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/tests/test_interrupt.py $<TARGET_FILE:sph>
                   ${PROJECT_SOURCE_DIR}/cases ${CMAKE_CURRENT_BINARY_DIR}/interrupt_runs)
  set_tests_properties(sph_interrupt_and_restart PROPERTIES TIMEOUT 600)
  sph_exit_code_test(output_folder_below_a_file 1 run ${PROJECT_SOURCE_DIR}/cases/sod.toml --max-steps 3 --quiet
                     --out ${PROJECT_SOURCE_DIR}/cases/sod.toml/out)
  sph_exit_code_test(particles_outside_wall 2 run ${PROJECT_SOURCE_DIR}/cases/jet.toml --set boundary.0.normal=[0,-1]
                     --no-output --quiet --out ${CMAKE_CURRENT_BINARY_DIR}/exit_code_outside)
  sph_exit_code_test(inexact_integer 2 run ${PROJECT_SOURCE_DIR}/cases/sod.toml --set numerics.end_time=9007199254740993)
  sph_exit_code_test(completed_run 0 run ${PROJECT_SOURCE_DIR}/cases/sod.toml --max-steps 3 --no-output --quiet
                     --out ${CMAKE_CURRENT_BINARY_DIR}/exit_code_run)
endif()

if(BUILD_TESTING)
  add_executable(test_driver tests/main.cpp tests/test_deck.cpp tests/test_run.cpp tests/test_smoothing_length.cpp tests/test_boundaries.cpp tests/test_output_schedule.cpp tests/test_fields.cpp
                 tests/test_checkpoint.cpp tests/test_output_faults.cpp tests/test_guards.cpp tests/test_initial_fields.cpp tests/test_history.cpp)
  target_link_libraries(test_driver PRIVATE sph_driver Catch2::Catch2 ${VTK_LIBRARIES})
  target_compile_definitions(test_driver PRIVATE SPH_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  # test_output_faults.cpp runs the sph binary in a child process (a file-size limit, unwritable folders).
  set_source_files_properties(tests/test_output_faults.cpp PROPERTIES COMPILE_DEFINITIONS SPH_BINARY="$<TARGET_FILE:sph>")
  add_dependencies(test_driver sph)
  catch_discover_tests(test_driver WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR} PROPERTIES ENVIRONMENT "OMP_WAIT_POLICY=PASSIVE")
endif()
