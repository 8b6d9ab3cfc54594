# The ROOPL toolchain: roopc (Turbo Pascal 7 to C++), the Turbo Pascal runtime with the roopl
# unit, the VAL II command interpreter and the val2sim PUMA 560 simulator, examples and tests.
cmake_minimum_required(VERSION 3.25)
project(roopl VERSION 0.1.0 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE RelWithDebInfo CACHE STRING "Build type" FORCE)
endif()

# Every executable of the project lands in build/bin (SPEC 1).
set(CMAKE_RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/bin)
set(CMAKE_LIBRARY_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/lib)
set(CMAKE_ARCHIVE_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/lib)

option(ROOPL_SANITIZE "Build everything with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(ROOPL_BUILD_TESTS "Build the test suite" ON)
option(ROOPL_FUZZ "Build the libFuzzer targets in fuzz/ (clang only; everything gets ASan+UBSan)" OFF)
# One compiler run per batch of a library's sources instead of one per file: a build from
# scratch parses the heavy headers (the standard library, fmt, Eigen) a few times instead of a
# hundred (scripts/build and scripts/demo turn it on; an edit recompiles the file's batch).
option(ROOPL_UNITY_BUILD "Compile the libraries and roopc as unity batches" OFF)
# Full debug info (-g) is about 40 % of the compile time of this tree; line tables (-g1) keep
# backtraces and stepping by line, not the variables (scripts/build and scripts/demo).
option(ROOPL_LINE_TABLES_ONLY "Debug info: line tables only (-g1) instead of -g" OFF)

add_compile_options(-Wall -Wextra)
if(ROOPL_LINE_TABLES_ONLY)
  add_compile_options(-g1) # comes after CMAKE_CXX_FLAGS_<CONFIG>'s -g: the last one counts
endif()
if(ROOPL_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=undefined)
  add_link_options(-fsanitize=address,undefined)
endif()
if(ROOPL_FUZZ)
  if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
    message(FATAL_ERROR "ROOPL_FUZZ needs clang (cmake --preset fuzz sets CMAKE_CXX_COMPILER=clang++)")
  endif()
  add_compile_options(-fsanitize=fuzzer-no-link,address,undefined -fno-omit-frame-pointer
                      -fno-sanitize-recover=undefined)
  add_link_options(-fsanitize=address,undefined)
endif()

find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(fmt REQUIRED)
find_package(CLI11 REQUIRED)
if(ROOPL_BUILD_TESTS)
  find_package(GTest REQUIRED)
  enable_testing()
endif()

include(GNUInstallDirs)
list(APPEND CMAKE_MODULE_PATH ${PROJECT_SOURCE_DIR}/cmake)

# The libraries and roopc (not the tests, examples or benchmarks) follow ROOPL_UNITY_BUILD.
set(CMAKE_UNITY_BUILD ${ROOPL_UNITY_BUILD})
add_subdirectory(runtime)
if(EXISTS ${PROJECT_SOURCE_DIR}/runtime/src/link/CMakeLists.txt)
  add_subdirectory(runtime/src/link)  # the controller link (protocol client and transports)
endif()
if(EXISTS ${PROJECT_SOURCE_DIR}/runtime/src/roopl/CMakeLists.txt)
  add_subdirectory(runtime/src/roopl)  # the roopl unit's C++ side (frames on Eigen, the robot)
endif()
add_subdirectory(runtime/src/graph)  # the Graph unit's C++ side (BGI drawing, PNG, window)
add_subdirectory(compiler)
add_subdirectory(val2)
set(CMAKE_UNITY_BUILD OFF)
add_subdirectory(cmake)
add_subdirectory(examples)
if(ROOPL_BUILD_TESTS)
  add_subdirectory(tests)
endif()
if(ROOPL_FUZZ)
  add_subdirectory(fuzz)
elseif(EXISTS ${PROJECT_SOURCE_DIR}/bench/CMakeLists.txt)
  add_subdirectory(bench)
endif()
