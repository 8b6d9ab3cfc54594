# runtime: the Turbo Pascal runtime that roopc's C++ includes (<roopl/pascal.hpp>) and links
# (roopl_rt, alias roopl::runtime). The public headers stay light; the work is in src/.
add_library(roopl_rt STATIC
  src/math.cpp
  src/memory.cpp
  src/crt.cpp
  src/dirs.cpp
  src/dos.cpp
  src/fileio.cpp
  src/files.cpp
  src/input_wait.cpp
  src/realfmt.cpp
  src/strconv.cpp
  src/system.cpp
  src/text.cpp
)
add_library(roopl::runtime ALIAS roopl_rt)
target_include_directories(roopl_rt PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_compile_features(roopl_rt PUBLIC cxx_std_20)
# TP's longint arithmetic wraps: every translated program linking the runtime gets -fwrapv.
target_compile_options(roopl_rt PUBLIC -fwrapv -fno-strict-aliasing)
# A sanitizer build's runtime is instrumented: whoever links it (also from an install tree)
# needs the sanitizers' run-time libraries.
if(ROOPL_SANITIZE)
  target_link_options(roopl_rt INTERFACE -fsanitize=address,undefined)
endif()
# The lead installs the library with the project's export set (cmake/CMakeLists.txt); as
# exported it is roopl::runtime.
set_target_properties(roopl_rt PROPERTIES EXPORT_NAME runtime)
install(DIRECTORY include/ DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
# The built-in units' Pascal sources (crt, dos, graph, printer, roopl, and the include file holding
# roopl's interface): an installed roopc reads them from <prefix>/share/roopl/units
# (compiler/src/driver/build.cpp).
install(DIRECTORY units/ DESTINATION ${CMAKE_INSTALL_DATADIR}/roopl/units
  FILES_MATCHING PATTERN "*.pas" PATTERN "*.inc")
