// Which record, array and object types of a program keep Turbo Pascal's bytes (docs/codegen.md,
// "Data layout"). A type whose values the program never sees as bytes keeps native storage
// (multi-byte integers as plain C++ integers, reals as pas::RoundedReal: doubles rounded to the
// 6-byte real on every store), which the program cannot tell from TP's; a type it observes
// (check_observed.cpp lists how) has TP's packed layout, and so has every type inside it.
#pragma once

#include <unordered_set>
#include <vector>

#include "sema/check.hpp"

namespace roopc::sema {

class ObservedTypes {
public:
  // Every type keeps TP's bytes (what a module translated without a plan gets).
  ObservedTypes() = default;

  struct Module {
    const CheckedProgram *checked = nullptr;
    // a built-in unit (runtime/units): the C++ of its external routines is the runtime's,
    // which serves each representation of the types they take (roopl_rt.hpp's matrices)
    bool builtin = false;
  };

  // The plan for the modules translated together: a program and all its units, or a unit on
  // its own (unitAlone: the unit's interface types keep TP's bytes, since programs it cannot
  // see may observe them). Types of runtime units (crt, dos) keep the runtime's TP layout;
  // the types an external routine of a module that is not built in takes or returns, and the
  // types they point to, keep TP's bytes (their C++ was written against them).
  static ObservedTypes Find(const std::vector<Module> &modules, bool unitAlone);

  // Whether values of t (a record, array or object type) have TP's bytes.
  bool tpBytes(const Type *t) const { return all_ || set_.count(t) != 0; }

private:
  void add(const Type *t, bool throughPointers = false);
  bool all_ = true;
  std::unordered_set<const Type *> set_;
};

} // namespace roopc::sema
