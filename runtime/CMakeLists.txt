# runtime: the Turbo Pascal runtime that roopc's C++ includes (<roopl/pascal.hpp>) and links
# (roopl_rt, alias roopl::runtime). The public headers stay light; the work is in src/.
add_library(roopl_rt STATIC
  src/math.cpp
  src/memory.cpp
  src/crt.cpp
  src/dirs.cpp
  src/dos.cpp
  src/dosmachine/bios.cpp
  src/dosmachine/clock.cpp
  src/dosmachine/dos_unit.cpp
  src/dosmachine/dosint.cpp
  src/dosmachine/drives.cpp
  src/dosmachine/guard.cpp
  src/dosmachine/interrupts.cpp
  src/dosmachine/keyboard.cpp
  src/dosmachine/memory.cpp
  src/dosmachine/screen.cpp
  src/dosmachine/segments.cpp
  src/fileio.cpp
  src/localcode.cpp
  src/objects_rt.cpp
  src/files.cpp
  src/input_wait.cpp
  src/realfmt.cpp
  src/strconv.cpp
  src/system.cpp
  src/text.cpp
  src/units/strings.cpp
  src/units/windos.cpp
)
add_library(roopl::runtime ALIAS roopl_rt)
target_include_directories(roopl_rt PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_compile_features(roopl_rt PUBLIC cxx_std_20)
# TP's longint arithmetic wraps: every translated program linking the runtime gets -fwrapv.
target_compile_options(roopl_rt PUBLIC -fwrapv -fno-strict-aliasing)
# A run-time error found by a fault (a stack overflow: 202, a wild pointer: 216) names the
# Pascal line from the program's line tables (roopc build compiles with -g1) through GCC's
# libbacktrace (libgcc-12-dev, there with g++); without it the message names the file only.
include(CheckCXXSourceCompiles)
set(CMAKE_REQUIRED_LIBRARIES backtrace)
check_cxx_source_compiles("#include <backtrace.h>
int main() { return backtrace_create_state(nullptr, 0, nullptr, nullptr) != nullptr; }"
  ROOPL_HAVE_BACKTRACE)
unset(CMAKE_REQUIRED_LIBRARIES)
if(ROOPL_HAVE_BACKTRACE)
  target_compile_definitions(roopl_rt PRIVATE ROOPL_HAVE_BACKTRACE)
  target_link_libraries(roopl_rt PUBLIC backtrace)
endif()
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
