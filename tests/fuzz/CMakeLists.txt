# fuzz.*: the fuzz targets of fuzz/ built with the normal compiler and a replay main(), run over
# tests/fuzz/TARGET/: every input a fuzzer once crashed, hung or tripped a sanitizer on (named
# after the finding; not .pas, so the parse corpus test leaves them alone), plus a seed so the
# folder is never empty. Under the asan preset the
# replay runs with the sanitizers, as the fuzzer did.
function(roopl_fuzz_replay name dir)
  add_executable(${name}_replay ${PROJECT_SOURCE_DIR}/fuzz/${name}.cpp
                                ${PROJECT_SOURCE_DIR}/fuzz/replay_main.cpp)
  target_link_libraries(${name}_replay PRIVATE ${ARGN})
  add_test(NAME fuzz.${dir} COMMAND ${name}_replay ${CMAKE_CURRENT_SOURCE_DIR}/${dir})
  set_tests_properties(fuzz.${dir} PROPERTIES TIMEOUT 120)
endfunction()

roopl_fuzz_replay(roopc_fuzz roopc roopc_parse roopc_sema roopc_emit)
target_include_directories(roopc_fuzz_replay PRIVATE ${PROJECT_SOURCE_DIR}/compiler/src)
roopl_fuzz_replay(val2_parse_fuzz val2 val2_lang)
roopl_fuzz_replay(link_codec_fuzz link roopl_link)

# fuzz.roopc_cpp: the C++ roopc emits for accepted fuzz inputs compiles (SPEC 2). The inputs in
# roopc-cpp/ are mutants the roopc fuzzer produced that roopc accepts (and any that once gave
# C++ that did not compile); scripts/fuzz-compile-check runs the sampled check over the corpus.
if(TARGET roopc)
  find_program(ROOPL_BASH bash REQUIRED)
  add_test(NAME fuzz.roopc_cpp
           COMMAND ${ROOPL_BASH} ${PROJECT_SOURCE_DIR}/scripts/fuzz-compile-check
                   --roopc $<TARGET_FILE:roopc> --test 0 ${CMAKE_CURRENT_SOURCE_DIR}/roopc-cpp)
  set_tests_properties(fuzz.roopc_cpp PROPERTIES TIMEOUT 1800) # 9 min at load 11

  # fuzz.mutants: one mutant of every program of tests/programs (but fail/): whatever roopc
  # accepts of them compiles (scripts/mutants-compile-check; a fixed seed, so the same
  # mutants each run; other seeds for longer runs, fuzz/RUNS.md). The unmutated programs are
  # compiled by their programs.* tests.
  find_package(Python3 REQUIRED COMPONENTS Interpreter) # scripts/setup installs it
  add_test(NAME fuzz.mutants
           COMMAND ${Python3_EXECUTABLE} ${PROJECT_SOURCE_DIR}/scripts/mutants-compile-check
                   --roopc $<TARGET_FILE:roopc> --test --mutants 1 --seed 1)
  set_tests_properties(fuzz.mutants PROPERTIES TIMEOUT 3600)
endif()
