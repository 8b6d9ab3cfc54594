// The emitter's entry point: EmitProgram turns a checked program (sema's side tables over the
// AST) into readable C++ following docs/codegen.md.
#pragma once

#include <string>
#include <vector>

#include "sema/check.hpp"
#include "sema/observed.hpp"
#include "source/source_manager.hpp"

namespace roopc::emit {

struct EmitOptions {
  bool lineDirectives = true;
  std::string sourceName; // the .pas path written into #line (relative, as given)
  // A program's translated units in initialization order (dependencies first), by name.
  std::vector<std::string> unitInitOrder;
  // The runtime headers of the built-in units the program uses (crt, dos), in that order.
  std::vector<std::string> runtimeHeaders;
  // A unit: the file name of its own header, which its .cpp includes ("" = the unit's name
  // lower-cased + ".hpp"; the driver names it after the source file, which may differ).
  std::string ownHeader;
  // Which record, array and object types keep TP's bytes (sema/observed.hpp); null: all.
  const sema::ObservedTypes *observed = nullptr;
};

struct EmittedUnit {
  std::string hpp; // the interface
  std::string cpp; // the implementation and the initialization part
};

// The C++ translation of a program (the checked program must have no errors).
std::string EmitProgram(const sema::CheckedProgram &program, const SourceManager &sources,
                        const EmitOptions &options);

// The C++ translation of a unit: `name.hpp` and `name.cpp` (namespace = the unit's name).
EmittedUnit EmitUnit(const sema::CheckedProgram &unit, const SourceManager &sources,
                     const EmitOptions &options);

} // namespace roopc::emit
