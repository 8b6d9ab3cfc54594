# roopc_source: the SourceManager (files as bytes, DOS line ends and Ctrl-Z, line/column
# lookup), code page 437 to UTF-8 conversion for diagnostics, and the Arena the translation
# allocates its tokens, tree and tables from.
add_library(roopc_source STATIC source_manager.cpp cp437.cpp arena.cpp)
target_include_directories(roopc_source PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/..)
