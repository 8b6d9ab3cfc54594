// `roopc build` and `roopc run`: translate into a temporary (or cache) folder, compile with the
// system C++ compiler against the runtime's headers and static library, and run the result.
#pragma once

#include <ostream>
#include <string>
#include <vector>

#include "driver/translate.hpp"

namespace roopc::driver {

// Where the runtime's headers and library are: next to an installed roopc
// (<prefix>/include, <prefix>/lib/libroopl_rt.a) or, in the build tree, where CMake said.
struct RuntimePaths {
  std::string includeDir;
  std::string library;
  std::string unitLibrary; // libroopl_unit.a beside it: the roopl unit, link and simulator
  std::string graphLibrary; // libroopl_graph.a beside it: the Graph unit (needs -lpng)
  std::string unitsDir; // the built-in units: <prefix>/share/roopl/units, or runtime/units
  bool found = false;
};
RuntimePaths FindRuntime();

struct BuildOptions {
  TranslateOptions translate;
  std::string output; // the executable; default: the input's stem in the current folder
  bool debug = false;
};

// Returns roopc's exit status (0, 1 source errors, 2 usage/unreadable, 3 the C++ step failed).
int Build(const BuildOptions &options, std::ostream &err);

// Builds (or reuses from the cache) and runs the program; returns its exit status.
int Run(const BuildOptions &options, const std::vector<std::string> &args, std::ostream &err);

} // namespace roopc::driver
