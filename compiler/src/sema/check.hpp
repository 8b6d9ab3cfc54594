// Semantic analysis entry point: Check(module) resolves every identifier, computes the TP type
// (and constant value) of every expression and the semantic type of every type denoter, and
// stores the results in side tables indexed by AST node id, beside the tree (the tree itself
// is not rewritten). Errors are reported in Pascal terms to the DiagnosticEngine, with
// recovery (an erroneous expression gets the error type, which is compatible with everything).
#pragma once

#include <memory>
#include <optional>
#include <unordered_map>
#include <vector>

#include "ast/ast.hpp"
#include "ast/node_table.hpp"
#include "diag/diagnostic.hpp"
#include "sema/boxed.hpp"
#include "sema/builtins.hpp"
#include "sema/const_value.hpp"
#include "sema/layout.hpp"
#include "sema/scope.hpp"
#include "sema/type_rules.hpp"
#include "sema/types.hpp"
#include "source/source_manager.hpp"

namespace roopc::sema {

// What an expression (or a call) was resolved to.
enum class RefKind : std::uint8_t {
  Value,          // a computed value (literal, operator, call result)
  Constant,       // a named constant (symbol set)
  EnumValue,      // an enumeration constant (symbol set)
  Variable,       // a variable or typed constant (symbol set)
  Parameter,      // a parameter (symbol set)
  FunctionResult, // the name of an enclosing function used as its result variable (routine)
  WithField,      // a field reached through a `with` (withBinding, field)
  Field,          // base.field of a record
  Index,          // base[i]: an array element or a string character
  Deref,          // p^
  RoutineCall,    // a call of a user routine (routine), with or without parentheses
  BuiltinCall,    // a call of a standard routine (builtin)
  Typecast,       // T(x) (type = T)
  TypeName,       // a type identifier (only as the callee of a typecast)
  Format,         // value:w[:d] inside Write
  // Objects (check_object.cpp):
  SelfRef,        // `Self` inside a method (symbol set)
  ObjectField,    // a field of Self used unqualified inside a method (symbol: the field)
  MethodCall,     // a method call (routine, method): receiver.M, M inside a method (implicit
                  // Self), M through a `with` (withBinding), T.M or inherited M (staticOwner)
  NewObject,      // New(P, Init(..)) / New(PType, Init(..)) / Dispose(P, Done)
  TypeOfCall,     // TypeOf(x)
  // issue 3 (check_system.cpp):
  ProcValue,      // a routine as a procedural value: F := Square, @Square (routine, symbol)
  ProcVarCall,    // a call through a procedural value: F(3), Ops[i](1, 2), V
  VarTypecast,    // T(x) reinterpreting the variable x (or an untyped parameter) as a T
  ConstArray,     // [a, b, ...] passed for an `array of const` (type: that open array)
  // the Objects unit's idioms (check_code_address.cpp):
  MethodCode,     // @T.M: the code of a method or constructor as a pointer (staticOwner: T)
  VmtOffset,      // Ofs(TypeOf(T)^) / Ofs(TypeOf(x)^): the VMT identity of a type as a word
};

// One per node of the tree (CheckedProgram::exprs): the largest table of a translation, so the
// fields are ordered by size (pointers, ints, then the small ones), which keeps it at 80 bytes
// instead of 96 with padding between them (bench/NOTES.md).
struct ExprInfo {
  const Type *type = nullptr;      // the TP type; null until checked
  Boxed<ConstValue> value;         // set for constant expressions (boxed.hpp: why not optional)
  Symbol *symbol = nullptr;
  Routine *routine = nullptr;
  const BuiltinInfo *builtin = nullptr;
  // Set on arguments and assignment sources (with `conversion` below): the type the
  // conversion reaches.
  const Type *convertedTo = nullptr;
  // MethodCall: the method; staticOwner is set for a call bound at compile time to the
  // ancestor's implementation (T.M or inherited M).
  const Method *method = nullptr;
  const Type *staticOwner = nullptr;
  int withBinding = -1;            // index into CheckedProgram::withBindings
  int fieldIndex = -1;             // Field/WithField: index into the record's fields
  // Set on arguments and assignment sources: the conversion applied to reach the target type.
  Conversion conversion = Conversion::None;
  RefKind ref = RefKind::Value;
  bool assignable = false;         // a variable reference (may be the target of := or var)
  // A procedural value of a parameterless type, called where it stands (TP calls `F` in
  // `x := F + 1`, `Writeln(F)`, `Rec.Handler;`): the node is emitted as itself followed by
  // `()`; `type` is then the function's result (Void for a procedure).
  bool implicitCall = false;
};

// One record of a `with` statement: the C++ reference the emitter declares for it.
struct WithBinding {
  const ast::Expr *record = nullptr;
  const Type *type = nullptr;
  std::string cppName;   // r1, r2, ... unique within the routine
  bool readOnly = false; // (part of) a const parameter: its fields are not assignable
};

// A translated used unit (user units are compiled with the program; runtime units like crt
// come with the runtime).
struct UsedUnitInfo {
  std::string name;
  bool runtimeUnit = false;
  std::string header; // runtimeUnit: the runtime header that declares it ("roopl/units/crt.hpp")
};

// A variable declared `absolute` (check_dosmachine.cpp): over another variable (`variable`,
// the checked expression naming it) or at a constant address of the PC's memory.
struct AbsoluteAt {
  const ast::Expr *variable = nullptr;
  std::uint16_t segment = 0, offset = 0;
};

struct CheckedProgram {
  const ast::Module *module = nullptr;
  std::unique_ptr<TypeTable> types;
  std::unique_ptr<SymbolTable> symbols;
  Scope *systemScope = nullptr;
  Scope *globalScope = nullptr;

  // By node id, in the module's arena (ast/node_table.hpp).
  ast::NodeTable<ExprInfo> exprs;            // by node id (expressions)
  ast::NodeTable<const Type *> typeOf;       // by node id (type denoters)
  ast::NodeMap<std::vector<Symbol *>> declared; // decl id -> its names
  ast::NodeMap<Routine *> routines;             // RoutineDecl id
  std::vector<WithBinding> withBindings;
  ast::NodeMap<int> withFirstBinding;           // WithStmt id -> first binding
  // Routines (by their body's RoutineDecl id) that contain a `goto` or label statement.
  std::vector<UsedUnitInfo> units;
  // The DOS machine: `absolute` variables, and whether the module declares an interrupt
  // procedure (its loops then poll for the timer).
  std::unordered_map<const Symbol *, AbsoluteAt> absolutes;
  bool hasInterruptProcedures = false;
  std::string unitName; // for a unit: its name as declared (the C++ namespace, lower case)
  // A built-in unit whose C++ is in the runtime library (crt, dos): the header to include
  // instead of translating it. Set by the driver.
  std::string runtimeHeader;
  // The data layout the module was checked in (SizeOf's sizes; the emitter's storage types).
  DataLayout layout = DataLayout::Turbo;
  // Record, array and object types whose bytes this module sees or whose scalar components
  // must be in TP's storage types (check_observed.cpp); sema/observed.hpp closes them over
  // the program.
  std::vector<const Type *> observedTypes;
  // The parameter and result types of the module's external routines (their C++ bodies see
  // them; sema/observed.hpp).
  std::vector<const Type *> externalTypes;
  // A unit of the built-in unit directory (Crt, Dos, Printer, roopl, ...): its routines'
  // var parameters of string types take every string type, as TP's standard routines do.
  // Set by the driver.
  bool builtinUnit = false;

  const ExprInfo &info(const ast::Expr &e) const { return exprs[e.id]; }
  const Type *typeOfNode(const ast::TypeNode &t) const { return typeOf[t.id]; }
};

struct CheckedProgram;

struct CheckOptions {
  bool rangeChecks = false; // {$R+} default off as in TP
  // The user units this module may use, already checked (their tables stay alive).
  std::vector<const CheckedProgram *> units;
  // Check only a unit's interface (for a unit whose implementation uses this one back).
  bool interfaceOnly = false;
  // TP's packed layout with 6-byte reals, or the native C++ one (layout.hpp).
  DataLayout layout = DataLayout::Turbo;
};

// Runs semantic analysis. The result is usable for emission only when `diags` has no errors.
CheckedProgram Check(const ast::Module &module, const SourceManager &sources,
                     diag::DiagnosticEngine &diags, const CheckOptions &options = {});

// A typed constant of a one-element array type written `(X)`: the parser cannot tell it from
// a parenthesised X and gives a ParenExpr; its element's initialiser X, or null.
const ast::Expr *OneElementArrayInit(const ast::Expr &init, const Type *type);

} // namespace roopc::sema
