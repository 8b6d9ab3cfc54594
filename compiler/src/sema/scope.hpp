// Symbols and scopes: every declared name (constant, type, variable, parameter, routine, field,
// standard routine) is one Symbol owned by a SymbolTable; Scopes nest to any depth and look
// names up case-insensitively, innermost first.
#pragma once

#include <deque>
#include <string>
#include <string_view>
#include <unordered_map>
#include <vector>

#include "sema/builtins.hpp"
#include "sema/const_value.hpp"
#include "sema/types.hpp"

namespace roopc::sema {

struct Scope;
struct Routine;

struct Symbol {
  enum class Kind { Constant, TypeName, Variable, Parameter, Routine, Builtin, Module, Field };
  Kind kind = Kind::Variable;
  std::string name;                // spelling of the declaration
  const Type *type = nullptr;      // the declared type (routines: null, see `routine`)
  ConstValue value;                // Constant
  bool typedConstant = false;      // Variable declared as a typed constant
  Param::Mode mode = Param::Mode::Value; // Parameter
  Routine *routine = nullptr;      // Routine
  const BuiltinInfo *builtin = nullptr; // Builtin
  int level = 0;                   // 0 = program/unit level, +1 per routine nesting
  std::uint32_t declOffset = 0;    // where it was declared (byte offset in its file)
  std::string unit;                // the unit (C++ namespace) declaring it, "" for the program
  bool exported = false;           // declared in a unit's interface part
  // Variable/Parameter: its address is taken or its bytes are seen (a var or untyped
  // argument of a user routine, @x, Addr, a variable typecast, FillChar/Move/BlockRead/
  // BlockWrite): it must be held in TP's storage layout (sema/layout.hpp, MarkAddressed).
  bool addressed = false;
  Scope *unitScope = nullptr;      // Module: the unit's interface symbols
};

// A procedure or function being declared, with what the emitter needs to know about it.
struct Routine {
  std::string name;
  std::vector<Param> params;
  std::vector<Symbol *> paramSymbols;
  const Type *result = nullptr; // null for a procedure
  Routine *parent = nullptr;    // enclosing routine, null at program level
  Scope *scope = nullptr;       // its parameters and locals
  Symbol *symbol = nullptr;
  bool forward = false;         // declared `forward` (and not yet defined)
  bool defined = false;         // a body has been seen
  bool calledBeforeDefined = false; // nested: needs the std::function form
  bool resultAssigned = false;
  int level = 1;                // nesting depth of its body (its locals' level)
  // `external ['ns::Name']`: no Pascal body; the C++ definition comes from a library.
  // externalNs is "" for the routine's own (unit or program) namespace.
  bool external = false;
  std::string externalNs;
  std::string externalName;
  // A parameterless external procedure of a module that links only Borland's BGI driver and
  // font files ({$L EGAVGA.OBJ}): the data RegisterBGIdriver/RegisterBGIfont are given, which
  // the Graph unit has built in; it gets an empty C++ body (emitExternal).
  bool linkedBgiFile = false;
  // Methods: the object type and the method; `Self` inside the body.
  const Type *objectType = nullptr;
  const Method *method = nullptr;
  Symbol *selfSymbol = nullptr;
};

struct Scope {
  Scope *parent = nullptr;
  Routine *routine = nullptr; // the routine whose scope this is, null for the module scope
  std::unordered_map<std::string, Symbol *> byName; // key: lower-cased name
  std::vector<Symbol *> ordered;                    // declaration order

  Symbol *lookupLocal(std::string_view name) const;
  Symbol *lookup(std::string_view name) const;
};

std::string Lower(std::string_view s);

class SymbolTable {
public:
  Scope *pushScope(Scope *parent, Routine *routine);
  Symbol *newSymbol(Symbol::Kind kind, std::string name);
  Routine *newRoutine();
  // Declares `s` in `scope`; returns the earlier symbol of the same name if there is one (and
  // then does not declare).
  Symbol *declare(Scope *scope, Symbol *s);

private:
  std::deque<Scope> scopes_;
  std::deque<Symbol> symbols_;
  std::deque<Routine> routines_;
};

} // namespace roopc::sema
