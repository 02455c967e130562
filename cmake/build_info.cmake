# Run at every build (cmake -P, from the sph_build_info target in
# src/CMakeLists.txt): the code version as `git describe` sees the source tree
# now (and whether it differs from that commit: "dirty"), written into
# build_info.cpp. configure_file rewrites the file only when a value changed,
# so an unchanged tree recompiles nothing.
# In: SOURCE_DIR, TEMPLATE, OUTPUT, and the configure-time values COMPILER,
# BUILD_TYPE, FLAGS, OPTIONS.
set(SPH_GIT_DESCRIBE "unknown (not a git checkout)")
set(SPH_GIT_COMMIT "unknown")
set(SPH_GIT_DIRTY "false")
find_program(GIT git)
if(GIT)
  execute_process(COMMAND ${GIT} -C ${SOURCE_DIR} describe --always --tags --abbrev=12 --dirty=-dirty
                  OUTPUT_VARIABLE describe OUTPUT_STRIP_TRAILING_WHITESPACE RESULT_VARIABLE rc ERROR_QUIET)
  if(rc EQUAL 0 AND describe)
    set(SPH_GIT_DESCRIBE "${describe}")
    execute_process(COMMAND ${GIT} -C ${SOURCE_DIR} rev-parse HEAD OUTPUT_VARIABLE SPH_GIT_COMMIT
                    OUTPUT_STRIP_TRAILING_WHITESPACE ERROR_QUIET)
    if(describe MATCHES "-dirty$")
      set(SPH_GIT_DIRTY "true")
    endif()
  endif()
endif()
set(SPH_COMPILER "${COMPILER}")
set(SPH_BUILD_TYPE "${BUILD_TYPE}")
string(STRIP "${FLAGS}" SPH_BUILD_FLAGS)
set(SPH_BUILD_OPTIONS "${OPTIONS}")
configure_file(${TEMPLATE} ${OUTPUT} @ONLY)
