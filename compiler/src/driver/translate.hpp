// roopc's translation step, shared by `roopc FILE.pas`, `roopc build` and `roopc run`: read the
// program, parse, check, emit `<name>.cpp` and `<name>.units.cpp` into the output folder,
// write the depfile, render diagnostics.
#pragma once

#include <memory>
#include <ostream>
#include <string>
#include <vector>

#include "ast/ast.hpp"
#include "diag/render.hpp"

namespace roopc::driver {

struct TranslateOptions {
  std::string input;   // the .pas path as given
  std::string outDir;  // empty: beside the input
  std::vector<std::string> includeDirs;
  std::vector<std::string> defines; // -D NAME: conditional symbols for the program and its units
  std::string depfile; // empty: none
  bool lineDirectives = true;
  // The native data layout (C++ alignment, `real` as double) instead of TP's; also chosen by
  // {$ROOPL NATIVELAYOUT} in the program (docs/codegen.md, "Data layout").
  bool nativeLayout = false;
  diag::Format format = diag::Format::Text;
};

struct TranslateResult {
  int status = 0;          // 0 ok, 1 source errors, 2 unreadable input or unwritable output
  std::string cppPath;     // the program's .cpp
  std::string unitsPath;   // <name>.units.cpp (includes the translated units' .cpp files)
  std::string cppText;     // contents written, for cache keys
  bool isUnit = false;     // the input was a unit (FILE.hpp + FILE.cpp, nothing to link)
  bool nativeLayout = false; // translated in the native data layout (option or directive)
  // After a successful translation: the trees and tables, freed with the result (roopc's main
  // exits without freeing them: on a large program that was a tenth of the run).
  std::shared_ptr<void> trees;
};

TranslateResult Translate(const TranslateOptions &options, std::ostream &err);

// Whether the module asks for the native data layout: {$ROOPL NATIVELAYOUT} (layout.cpp).
bool WantsNativeLayout(const ast::Module &m);

// The path written into #line: `path` relative to the current directory when it is absolute.
std::string DisplayPath(const std::string &path);

} // namespace roopc::driver
