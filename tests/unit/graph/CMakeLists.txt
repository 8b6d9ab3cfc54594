# Tests of the Graph unit's C++ side (runtime/src/graph): the rasteriser's pixel rules, the
# fonts, the BGI semantics through the graph:: routines programs call, and PNG files.
include(GoogleTest)
add_executable(graph_tests raster_test.cpp font_test.cpp device_test.cpp png_test.cpp)
target_link_libraries(graph_tests PRIVATE roopl_graph GTest::gtest_main)
target_include_directories(graph_tests PRIVATE ${PROJECT_SOURCE_DIR}/runtime/src/graph)
gtest_discover_tests(graph_tests TEST_PREFIX "graph." DISCOVERY_TIMEOUT 30
  PROPERTIES TIMEOUT 120 LABELS graph ENVIRONMENT "ROOPL_GRAPH=none")
