# GoogleTest unit tests of the Turbo Pascal runtime (roopl_rt).
add_executable(runtime_tests
  arith_test.cpp
  crt_test.cpp
  dos_test.cpp
  pchar_test.cpp
  dosmachine_test.cpp
  eigen_map_test.cpp
  real48_test.cpp
  objects_test.cpp
  realfmt_test.cpp
  string_test.cpp
  system_test.cpp
  set_array_test.cpp
  text_test.cpp
)
target_link_libraries(runtime_tests PRIVATE roopl::runtime Eigen3::Eigen GTest::gtest_main)
# The runtime's headers are compiled into every translated program: keep them warning-free.
target_compile_options(runtime_tests PRIVATE -Werror)
# The private header realfmt.hpp is tested directly.
target_include_directories(runtime_tests PRIVATE ${PROJECT_SOURCE_DIR}/runtime/src)
gtest_discover_tests(runtime_tests TEST_PREFIX runtime. DISCOVERY_TIMEOUT 30)
