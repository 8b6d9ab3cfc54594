# Turbo Pascal test programs with expected output (README.md here describes the files and the
# markers). One CTest test per program in each enabled folder: programs in `fail` and
# `fail_objects` must be rejected by roopc (check-fail.sh); all others are built with
# `roopc build`, run, and their
# stdout and exit status compared with NAME.out and NAME.exit (run-program.sh).
set(ROOPL_PROGRAM_FOLDERS "core;fail;tp7;objects;fail_objects;roopl;legacy;layout;realcode;dosmachine;graph" CACHE STRING
  "Folders of tests/programs whose programs become CTest tests (core, fail, tp7, objects, fail_objects, roopl, legacy, layout, realcode, dosmachine, graph)")

# The Graph programs' golden pictures (NAME.png, NAME-N.png beside NAME.pas) are compared with
# the pictures the run leaves by roopl_pngcmp, which compare-run.sh finds beside roopc.
if(TARGET roopl_graph)
  add_executable(roopl_pngcmp pngcmp.cpp)
  target_link_libraries(roopl_pngcmp PRIVATE roopl_graph)
  target_include_directories(roopl_pngcmp PRIVATE ${PROJECT_SOURCE_DIR}/runtime/src/graph)
endif()

# roopl_test_programs(FOLDER OUT_VAR): the test programs of FOLDER, as absolute paths: every
# FOLDER/*.pas, and FOLDER/<test>/main.pas for multi-file tests (a folder per test).
function(roopl_test_programs folder out_var)
  set(dir ${CMAKE_CURRENT_FUNCTION_LIST_DIR}/${folder})
  file(GLOB singles CONFIGURE_DEPENDS ${dir}/*.pas)
  file(GLOB multis CONFIGURE_DEPENDS ${dir}/*/main.pas)
  list(SORT singles)
  list(SORT multis)
  set(${out_var} ${singles} ${multis} PARENT_SCOPE)
endfunction()

# roopl_test_name(PATH FOLDER OUT_VAR): `name` for FOLDER/name.pas, `dir` for FOLDER/dir/main.pas.
function(roopl_test_name path out_var)
  get_filename_component(stem ${path} NAME_WE)
  if(stem STREQUAL "main")
    get_filename_component(parent ${path} DIRECTORY)
    get_filename_component(stem ${parent} NAME)
  endif()
  set(${out_var} ${stem} PARENT_SCOPE)
endfunction()

find_program(ROOPL_BASH bash REQUIRED)

if(TARGET roopc)
  foreach(folder IN LISTS ROOPL_PROGRAM_FOLDERS)
    if(NOT IS_DIRECTORY ${CMAKE_CURRENT_SOURCE_DIR}/${folder})
      message(WARNING "ROOPL_PROGRAM_FOLDERS names ${folder}, which tests/programs lacks")
      continue()
    endif()
    roopl_test_programs(${folder} programs)
    foreach(program IN LISTS programs)
      roopl_test_name(${program} name)
      set(work ${CMAKE_CURRENT_BINARY_DIR}/${folder}/${name})
      if(folder MATCHES "^fail")
        set(driver ${CMAKE_CURRENT_SOURCE_DIR}/check-fail.sh)
      else()
        set(driver ${CMAKE_CURRENT_SOURCE_DIR}/run-program.sh)
      endif()
      add_test(NAME programs.${folder}.${name}
        COMMAND ${ROOPL_BASH} ${driver} $<TARGET_FILE:roopc> ${program} ${work})
      set_tests_properties(programs.${folder}.${name} PROPERTIES
        LABELS "programs;programs.${folder}" TIMEOUT 600)
    endforeach()
  endforeach()
endif()
