# sph_validation_case(): one call registers a validation case - the folder
# validation/cases/<name>/ that holds the case's deck links, reference.toml,
# measurement code, report main and test.
#
#   sph_validation_case(NAME <name>
#     [DECKS <deck.toml> ...]      links in the case folder to cases/*.toml (must resolve)
#     [SOURCES <file.cpp> ...]     the case's own measurement code: library sph_case_<name>
#     [LIBRARIES <target> ...]     the shared code it builds on (default: sph_cases)
#     REPORT <report.cpp>          the report main: executable <report's file stem>
#     [TEST <test.cpp> ...]        its Catch2 test: executable test_<name>, one ctest
#                                  test per TEST_CASE, label validation_<name> (one
#                                  label: Catch2's discovery cannot pass a list);
#                                  ctest -L validation runs every case's and the
#                                  shared library's, ctest -L '^validation_jet$' one
#     [RUN <argument> ...] ...     one report run of the opt-in `validation` target
#                                  per RUN (arguments as for the report, run from the
#                                  source folder); RUN may be given several times
#   )
#
# The report and the test are compiled with
#   SPH_SOURCE_DIR       the source tree
#   SPH_CASE_DIR         the case folder (decks: SPH_CASE_DIR "/<deck>.toml")
#   SPH_CASE_REFERENCE   SPH_CASE_DIR "/reference.toml", the case's reference numbers
# Each case also gets a target `validation_<name>` that runs its RUNs alone;
# sph_validation_target() (called once, after every case) makes `validation`,
# which runs all of them in registration order.

function(sph_validation_case)
  # RUN starts a new group each time, so parse by hand.
  set(keywords NAME DECKS SOURCES LIBRARIES REPORT TEST RUN)
  set(key "")
  set(runs 0)
  foreach(arg IN LISTS ARGN)
    if(arg IN_LIST keywords)
      set(key ${arg})
      if(key STREQUAL "RUN")
        math(EXPR runs "${runs} + 1")
        set(run_${runs} "")
      endif()
      continue()
    endif()
    if(key STREQUAL "")
      message(FATAL_ERROR "sph_validation_case: '${arg}' before any keyword")
    elseif(key STREQUAL "RUN")
      list(APPEND run_${runs} "${arg}")
    else()
      list(APPEND case_${key} "${arg}")
    endif()
  endforeach()
  set(name ${case_NAME})
  if(NOT name)
    message(FATAL_ERROR "sph_validation_case: NAME is required")
  endif()
  list(LENGTH case_REPORT n_reports)
  if(NOT n_reports EQUAL 1)
    message(FATAL_ERROR "sph_validation_case(${name}): exactly one REPORT")
  endif()
  if(NOT case_LIBRARIES)
    set(case_LIBRARIES sph_cases)
  endif()
  set(dir ${CMAKE_CURRENT_SOURCE_DIR})
  foreach(deck IN LISTS case_DECKS)
    if(NOT EXISTS ${dir}/${deck})
      message(FATAL_ERROR "sph_validation_case(${name}): ${dir}/${deck} does not exist (a link to cases/${deck}?)")
    endif()
  endforeach()
  set(definitions SPH_SOURCE_DIR="${PROJECT_SOURCE_DIR}" SPH_CASE_DIR="${dir}"
                  SPH_CASE_REFERENCE="${dir}/reference.toml")

  # the case's own measurement code, shared by its report and its test
  set(libraries ${case_LIBRARIES})
  if(case_SOURCES)
    add_library(sph_case_${name} STATIC ${case_SOURCES})
    target_link_libraries(sph_case_${name} PUBLIC ${case_LIBRARIES})
    target_compile_definitions(sph_case_${name} PRIVATE ${definitions})
    set(libraries sph_case_${name})
  endif()

  get_filename_component(report ${case_REPORT} NAME_WE)
  add_executable(${report} ${case_REPORT})
  target_link_libraries(${report} PRIVATE ${libraries} CLI11::CLI11)
  target_compile_definitions(${report} PRIVATE ${definitions})

  if(BUILD_TESTING AND case_TEST)
    add_executable(test_${name} ${case_TEST})
    target_link_libraries(test_${name} PRIVATE ${libraries} sph_catch_main)
    target_compile_definitions(test_${name} PRIVATE ${definitions})
    # -w NoTests: a test whose name ctest got wrong (a ';' splits it) matches
    # nothing and fails instead of passing without running
    catch_discover_tests(test_${name} WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR} EXTRA_ARGS -w NoTests
                         PROPERTIES ENVIRONMENT "OMP_WAIT_POLICY=PASSIVE" LABELS validation_${name})
  endif()

  # the report's runs, for validation_<name> and (in order) for `validation`
  if(runs GREATER 0)
    set(commands "")
    foreach(k RANGE 1 ${runs})
      list(APPEND commands COMMAND $<TARGET_FILE:${report}> ${run_${k}})
      set_property(GLOBAL APPEND PROPERTY SPH_VALIDATION_RUNS "${name}.${k}")
      set_property(GLOBAL PROPERTY SPH_VALIDATION_RUN_${name}.${k} ${report} ${run_${k}})
    endforeach()
    add_custom_target(validation_${name} ${commands}
      WORKING_DIRECTORY ${PROJECT_SOURCE_DIR}
      DEPENDS ${report}
      COMMENT "Validation report of ${name} in reports/"
      USES_TERMINAL)
  endif()
  set_property(GLOBAL APPEND PROPERTY SPH_VALIDATION_CASES ${name})
  set_property(GLOBAL APPEND PROPERTY SPH_VALIDATION_REPORTS ${report})
endfunction()

# The opt-in `validation` target: every registered case's runs, one after the
# other, in the order the cases were registered (not part of ctest).
function(sph_validation_target)
  get_property(runs GLOBAL PROPERTY SPH_VALIDATION_RUNS)
  get_property(reports GLOBAL PROPERTY SPH_VALIDATION_REPORTS)
  get_property(cases GLOBAL PROPERTY SPH_VALIDATION_CASES)
  set(commands "")
  foreach(run IN LISTS runs)
    get_property(command GLOBAL PROPERTY SPH_VALIDATION_RUN_${run})
    list(POP_FRONT command report)
    list(APPEND commands COMMAND $<TARGET_FILE:${report}> ${command})
  endforeach()
  list(JOIN cases ", " case_list)
  add_custom_target(validation ${commands}
    WORKING_DIRECTORY ${PROJECT_SOURCE_DIR}
    DEPENDS ${reports}
    COMMENT "Validation reports in reports/ (${case_list})"
    USES_TERMINAL)
endfunction()
