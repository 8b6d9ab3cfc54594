# driver: the roopc executable (command line, translation, roopc build / roopc run).
add_executable(roopc main.cpp translate.cpp build.cpp layout.cpp)
target_include_directories(roopc PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/..
                                         ${CMAKE_CURRENT_BINARY_DIR}/generated)
# `roopc --version` prints the toolchain's version (project(roopl VERSION ...) at the top).
configure_file(roopc_version.hpp.in ${CMAKE_CURRENT_BINARY_DIR}/generated/roopc_version.hpp
               @ONLY)
target_link_libraries(roopc PRIVATE roopc_parse roopc_sema roopc_emit CLI11::CLI11)
# The built-in units (crt, dos, graph, printer, roopl: Pascal sources) of the source tree; an installed
# roopc reads <prefix>/share/roopl/units.
target_compile_definitions(roopc PRIVATE
  ROOPC_BUILD_UNITS_DIR="${PROJECT_SOURCE_DIR}/runtime/units")
# In the build tree roopc finds the runtime where CMake builds it; an installed roopc looks in
# <prefix>/include and <prefix>/lib instead (see build.cpp).
if(TARGET roopl_rt)
  target_compile_definitions(roopc PRIVATE
    ROOPC_BUILD_RUNTIME_INCLUDE="${PROJECT_SOURCE_DIR}/runtime/include"
    ROOPC_BUILD_RUNTIME_LIBRARY="$<TARGET_FILE:roopl_rt>")
  add_dependencies(roopc roopl_rt)
  # the runtime names the line of a fault through libbacktrace: programs link it
  if(ROOPL_HAVE_BACKTRACE)
    target_compile_definitions(roopc PRIVATE ROOPC_RUNTIME_BACKTRACE)
  endif()
endif()
# roopc of a sanitizer build (preset asan) links with an instrumented runtime, so it compiles
# the programs it builds with the same sanitizers.
if(ROOPL_SANITIZE)
  target_compile_definitions(roopc PRIVATE ROOPC_SANITIZE_FLAGS="-fsanitize=address,undefined")
endif()
# The roopl unit's archive (runtime/src/roopl) sits beside libroopl_rt.a; roopc build links it.
if(TARGET roopl_unit)
  add_dependencies(roopc roopl_unit)
endif()
# The Graph unit's archive (runtime/src/graph) sits there too.
if(TARGET roopl_graph)
  add_dependencies(roopc roopl_graph)
endif()
