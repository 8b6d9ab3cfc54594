# Translation snapshots: Pascal in (cases/*.pas), expected C++ out (cases/*.cpp), and
# cases/fail_*.pas with the expected diagnostics (cases/fail_*.err). One CTest test per case;
# `cmake --build build --target update-snapshots` (or scripts/update-snapshots) rewrites every
# expected file from roopc's current output, for review with `git diff`.
if(NOT TARGET roopc)
  return()
endif()
find_program(ROOPL_BASH bash REQUIRED)
file(GLOB cases CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/cases/*.pas)
list(SORT cases)
set(runtime_include ${PROJECT_SOURCE_DIR}/runtime/include)
set(update_commands)
foreach(case IN LISTS cases)
  get_filename_component(name ${case} NAME_WE)
  set(work ${CMAKE_CURRENT_BINARY_DIR}/${name})
  add_test(NAME snapshot.${name}
    COMMAND ${ROOPL_BASH} ${CMAKE_CURRENT_SOURCE_DIR}/snapshot.sh $<TARGET_FILE:roopc>
            ${runtime_include} ${case} ${work})
  set_tests_properties(snapshot.${name} PROPERTIES LABELS snapshot TIMEOUT 300)
  list(APPEND update_commands
    COMMAND ${ROOPL_BASH} ${CMAKE_CURRENT_SOURCE_DIR}/snapshot.sh $<TARGET_FILE:roopc>
            ${runtime_include} ${case} ${work} --update)
endforeach()
add_custom_target(update-snapshots ${update_commands}
  DEPENDS roopc
  COMMENT "Regenerating the expected files of tests/snapshot/cases (review with git diff)"
  VERBATIM)

# #line maps the C++ back to the Pascal source: g++ warns about a comparison in line_map.pas
# and the warning must name line_map.pas and the Pascal line.
add_test(NAME snapshot.line_directives
  COMMAND ${ROOPL_BASH} ${CMAKE_CURRENT_SOURCE_DIR}/line_map.sh $<TARGET_FILE:roopc>
          ${runtime_include} ${CMAKE_CURRENT_SOURCE_DIR}/line_map.pas
          ${CMAKE_CURRENT_BINARY_DIR}/line_map)
set_tests_properties(snapshot.line_directives PROPERTIES LABELS snapshot TIMEOUT 300)

# The driver end to end: exit statuses, --depfile, --no-line-directives, JSON diagnostics,
# roopc build -o, roopc run -- ARGS and its cache.
add_test(NAME snapshot.driver
  COMMAND ${ROOPL_BASH} ${CMAKE_CURRENT_SOURCE_DIR}/driver.sh $<TARGET_FILE:roopc>
          ${CMAKE_CURRENT_BINARY_DIR}/driver)
set_tests_properties(snapshot.driver PROPERTIES LABELS snapshot TIMEOUT 600)

# roopc --version (the project's version), -D NAME in a program and its unit, --help.
add_test(NAME snapshot.cli
  COMMAND ${ROOPL_BASH} ${CMAKE_CURRENT_SOURCE_DIR}/cli.sh $<TARGET_FILE:roopc>
          ${PROJECT_VERSION} ${CMAKE_CURRENT_BINARY_DIR}/cli)
set_tests_properties(snapshot.cli PROPERTIES LABELS snapshot TIMEOUT 600)

# The same sources give the same bytes of C++ from two copies of the tree (relative and
# absolute paths, add_roopl_program with the build folder inside and outside the tree).
add_test(NAME snapshot.reproducible
  COMMAND ${ROOPL_BASH} ${CMAKE_CURRENT_SOURCE_DIR}/reproducible.sh $<TARGET_FILE:roopc>
          ${PROJECT_SOURCE_DIR}/cmake ${CMAKE_CURRENT_BINARY_DIR}/reproducible)
set_tests_properties(snapshot.reproducible PROPERTIES LABELS snapshot TIMEOUT 600)

# roopc never crashes, hangs or accepts what it cannot translate: every .pas of the suite and
# twenty malformed inputs.
add_test(NAME snapshot.no_crash
  COMMAND ${ROOPL_BASH} ${CMAKE_CURRENT_SOURCE_DIR}/nocrash.sh $<TARGET_FILE:roopc>
          ${runtime_include} ${PROJECT_SOURCE_DIR}/tests ${CMAKE_CURRENT_BINARY_DIR}/no_crash)
# (it translates and compiles every Pascal file of the suite, about 370 now: on a machine
# loaded by several builds that took 21 minutes, hence the hour)
set_tests_properties(snapshot.no_crash PROPERTIES LABELS snapshot TIMEOUT 3600)
