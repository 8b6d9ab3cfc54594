// Symbols and scopes: every declared name (constant, type, variable, parameter, routine, field,
// standard routine) is one Symbol owned by a SymbolTable; Scopes nest to any depth and look
// names up case-insensitively, innermost first.
#pragma once

#include <cassert>
#include <deque>
#include <memory>
#include <memory_resource>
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
  bool addressTaken = false;    // nested: `@Name` taken (a far local routine's address)
  bool resultAssigned = false;
  int level = 1;                // nesting depth of its body (its locals' level)
  // `external ['ns::Name']`: no Pascal body; the C++ definition comes from a library.
  // externalNs is "" for the routine's own (unit or program) namespace.
  bool external = false;
  std::string externalNs;
  std::string externalName;
  // `procedure P; interrupt;` (check_dosmachine.cpp): its parameters are register names.
  bool interrupt = false;
  // A parameterless external procedure of a module that links only Borland's BGI driver and
  // font files ({$L EGAVGA.OBJ}): the data RegisterBGIdriver/RegisterBGIfont are given, which
  // the Graph unit has built in; it gets an empty C++ body (emitExternal).
  bool linkedBgiFile = false;
  // Methods: the object type and the method; `Self` inside the body.
  const Type *objectType = nullptr;
  const Method *method = nullptr;
  Symbol *selfSymbol = nullptr;
};

// The names of one scope and their symbols, compared as Pascal compares identifiers (ASCII
// letters in any case). Open addressing: each slot keeps its name's hash, so a probe that
// misses touches one slot, and the hash folds case itself, so no lower-cased copy is made;
// Scope::lookup hashes once for the whole chain of scopes. A slot's name is a view of the
// symbol's own name (symbols never move). (An unordered_map of lower-cased strings was the
// largest single cost of checking a large program: a lower-cased copy per lookup and a chain
// of heap nodes per bucket.)
class NameMap {
public:
  struct Key {
    std::string_view name;
    std::uint64_t hash;
  };
  static Key MakeKey(std::string_view name);

  // `memory`: where the slots live (the SymbolTable's arena); null: the heap.
  explicit NameMap(std::pmr::memory_resource *memory = nullptr)
      : slots_(memory ? memory : std::pmr::new_delete_resource()) {}

  Symbol *find(const Key &key) const;
  Symbol *find(std::string_view name) const { return find(MakeKey(name)); }
  // Adds name -> s unless the name is there; returns the symbol already there, or null.
  Symbol *insert(Symbol *s);
  // Sets the entry of s's name to s (replacing the one there).
  void assign(Symbol *s);

  // `map[name] = s` sets (name is s's name in any case); `Symbol *p = map[name]` reads.
  class Entry {
  public:
    Entry &operator=(Symbol *s) {
      assert(MakeKey(s->name).hash == MakeKey(name_).hash && "a symbol goes under its own name");
      map_.assign(s);
      return *this;
    }
    operator Symbol *() const { return map_.find(name_); }

  private:
    friend class NameMap;
    Entry(NameMap &map, std::string_view name) : map_(map), name_(name) {}
    NameMap &map_;
    std::string_view name_;
  };
  Entry operator[](std::string_view name) { return Entry(*this, name); }

  std::size_t size() const { return size_; }
  bool empty() const { return size_ == 0; }

private:
  struct Slot {
    std::uint64_t hash = 0; // 0: a free slot
    Symbol *symbol = nullptr;
    std::string_view name;
  };
  std::size_t slotOf(const Key &key) const; // the slot holding key, or the free one for it
  Slot &slotFor(const Key &key);            // the same, growing first when needed
  std::pmr::vector<Slot> slots_;            // a power of two, at most half full
  std::size_t size_ = 0;
};

struct Scope {
  explicit Scope(std::pmr::memory_resource *memory = nullptr) : byName(memory) {}
  Scope *parent = nullptr;
  Routine *routine = nullptr; // the routine whose scope this is, null for the module scope
  NameMap byName;                // any letter case
  std::vector<Symbol *> ordered; // declaration order

  Symbol *lookupLocal(std::string_view name) const;
  Symbol *lookup(std::string_view name) const;
};

std::string Lower(std::string_view s);

class SymbolTable {
public:
  // Symbols, routines and scopes live in `memory` (sema::Check passes the module's arena;
  // null: the heap).
  explicit SymbolTable(std::shared_ptr<std::pmr::memory_resource> memory = nullptr);
  Scope *pushScope(Scope *parent, Routine *routine);
  Symbol *newSymbol(Symbol::Kind kind, std::string name);
  Routine *newRoutine();
  // Declares `s` in `scope`; returns the earlier symbol of the same name if there is one (and
  // then does not declare).
  Symbol *declare(Scope *scope, Symbol *s);

private:
  std::shared_ptr<std::pmr::memory_resource> memory_; // kept alive while the symbols are
  std::pmr::deque<Scope> scopes_;
  std::pmr::deque<Symbol> symbols_;
  std::pmr::deque<Routine> routines_;
};

} // namespace roopc::sema
