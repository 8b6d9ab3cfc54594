# roopl_graph (alias roopl::graph): the Graph unit's C++ (runtime/units/graph.pas declares it,
# runtime/include/roopl/units/graph.hpp is its header) in one static archive,
# libroopl_graph.a: the rasteriser, the fonts, the BGI's state, PNG output through libpng and
# the window through SDL2 loaded with dlopen. `roopc build` and add_roopl_program() link it
# (libpng under --as-needed), so a program that does not use Graph pulls none of its objects
# and does not depend on libpng.
find_package(PNG REQUIRED)
add_library(roopl_graph STATIC
  api.cpp
  curves.cpp
  device.cpp
  font8x8.cpp
  modes.cpp
  output.cpp
  png.cpp
  raster.cpp
  stroke_font.cpp
  text.cpp
  window.cpp
)
add_library(roopl::graph ALIAS roopl_graph)
target_include_directories(roopl_graph PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
# libpng's headers only to compile png.cpp: taken as an include folder, so the installed
# package does not need libpng's CMake files (the link names -lpng).
target_include_directories(roopl_graph PRIVATE ${PNG_INCLUDE_DIRS})
find_package(Threads REQUIRED)
target_link_libraries(roopl_graph PUBLIC roopl_rt ${PNG_LIBRARIES} Threads::Threads
  ${CMAKE_DL_LIBS})
set_target_properties(roopl_graph PROPERTIES EXPORT_NAME graph)
