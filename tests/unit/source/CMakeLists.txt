# Unit tests of the SourceManager (line/column, CRLF, Ctrl-Z, code page 437) and of the
# diagnostics engine and renderers, and of the translation's memory (Arena, NodeTable,
# WordTable).
add_executable(source_test source_test.cpp diag_test.cpp arena_test.cpp)
target_link_libraries(source_test PRIVATE roopc_source roopc_diag roopc_ast GTest::gtest_main)
gtest_discover_tests(source_test TEST_PREFIX "source.")
