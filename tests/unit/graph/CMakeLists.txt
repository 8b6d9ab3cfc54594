# Tests of the Graph unit's C++ side (runtime/src/graph): the rasteriser's pixel rules, the
# fonts, the BGI semantics through the graph:: routines programs call, and PNG files.
include(GoogleTest)
add_executable(graph_tests raster_test.cpp font_test.cpp device_test.cpp png_test.cpp)
target_link_libraries(graph_tests PRIVATE roopl_graph GTest::gtest_main)
target_include_directories(graph_tests PRIVATE ${PROJECT_SOURCE_DIR}/runtime/src/graph)
gtest_discover_tests(graph_tests TEST_PREFIX "graph." DISCOVERY_TIMEOUT 30
  PROPERTIES TIMEOUT 120 LABELS graph ENVIRONMENT "ROOPL_GRAPH=none")

# A program without Graph links none of it; ROOPL_GRAPH=window under Xvfb and without a display.
if(TARGET roopc)
  find_program(ROOPL_BASH bash REQUIRED)
  add_test(NAME graph.link.no_growth
    COMMAND ${ROOPL_BASH} ${CMAKE_CURRENT_SOURCE_DIR}/no_growth.sh $<TARGET_FILE:roopc>
            ${CMAKE_CURRENT_BINARY_DIR}/no_growth)
  add_test(NAME graph.window.xvfb
    COMMAND ${ROOPL_BASH} ${CMAKE_CURRENT_SOURCE_DIR}/window_xvfb.sh $<TARGET_FILE:roopc>
            ${CMAKE_CURRENT_BINARY_DIR}/window_xvfb)
  set_tests_properties(graph.link.no_growth graph.window.xvfb PROPERTIES LABELS graph TIMEOUT 600)
endif()
