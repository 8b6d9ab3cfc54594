# layout.tp_files: Turbo Pascal's data layout byte for byte (README.md here). Free Pascal
# (installed by scripts/setup) writes the TP-layout data; roopc builds the TP program that
# reads and writes it.
find_program(ROOPL_FPC fpc)
find_program(ROOPL_BASH bash REQUIRED)
if(NOT ROOPL_FPC)
  message(WARNING "fpc not found: layout.tp_files needs it (run scripts/setup)")
elseif(TARGET roopc)
  add_test(NAME layout.tp_files
    COMMAND ${ROOPL_BASH} ${CMAKE_CURRENT_SOURCE_DIR}/run.sh $<TARGET_FILE:roopc> ${ROOPL_FPC}
            ${CMAKE_CURRENT_BINARY_DIR}/work)
  set_tests_properties(layout.tp_files PROPERTIES LABELS "layout" TIMEOUT 600)
endif()

# layout.native: the opt-out, through add_roopl_program's NATIVE_LAYOUT
if(TARGET roopc AND TARGET roopl_rt AND TARGET roopl_unit)
  add_roopl_program(layout_native SOURCES native.pas NATIVE_LAYOUT)
  add_test(NAME layout.native
    COMMAND bash ${PROJECT_SOURCE_DIR}/tests/e2e/run_example.sh $<TARGET_FILE:layout_native>
            ${CMAKE_CURRENT_SOURCE_DIR}/native)
endif()
