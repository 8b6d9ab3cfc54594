// The Emitter class behind EmitProgram (internal to emit): emit_decl.cpp writes types,
// constants, variables and routines (nested routines as lambdas), emit_stmt.cpp statements,
// emit_expr.cpp expressions with TP's 16-bit narrowing.
#pragma once

#include <string>
#include <unordered_map>
#include <unordered_set>
#include <vector>

#include "emit/cpp_writer.hpp"
#include "emit/emit.hpp"

namespace roopc::emit {

// C++ operator precedence, higher binds tighter (for minimal parentheses).
enum Prec : int {
  kComma = 1,
  kAssign = 2,
  kLogOr = 3,
  kLogAnd = 4,
  kBitOr = 5,
  kBitXor = 6,
  kBitAnd = 7,
  kEquality = 8,
  kRelational = 9,
  kShift = 11,
  kAdditive = 12,
  kMultiplicative = 13,
  kUnary = 15,
  kPostfix = 16,
};

struct CppExpr {
  std::string text;
  int prec = kPostfix;
};

class Emitter {
public:
  Emitter(const sema::CheckedProgram &program, const SourceManager &sources,
          const EmitOptions &options);
  std::string run();
  EmittedUnit runUnit();

private:
  // ---- emit_decl.cpp
  // Where declarations go: a program or unit implementation, a routine's locals, a unit's
  // interface (the .hpp: extern variables, prototypes) or the .cpp definitions of the
  // interface's variables.
  enum class DeclMode { Global, Local, Interface, InterfaceDefinitions };
  void emitDecls(const std::vector<ast::DeclPtr> &decls, bool local) {
    emitDecls(decls, local ? DeclMode::Local : DeclMode::Global);
  }
  void emitDecls(const std::vector<ast::DeclPtr> &decls, DeclMode mode);
  void emitConst(const ast::ConstDecl &d, DeclMode mode);
  void emitType(const ast::TypeDecl &d);
  void emitTypeInner(const ast::TypeDecl &d);
  // Before a pointer alias spelling out its target (PGrid = ^Grid written as `Array<Cell..> *`):
  // declares ahead the record the target's elements are (`struct Cell;`); false when an
  // element type still to come cannot be declared ahead (the alias must wait for the target).
  bool declareAheadForPointer(const sema::Type *t);
  void emitVar(const ast::VarDecl &d, DeclMode mode);
  std::string qualify(const std::string &unit, const std::string &name) const;
  std::string lvalue(const ast::Expr &e);
  bool memberTypeClashes(const sema::Type *owner, const std::string &text) const;
  std::unordered_map<const sema::Field *, std::string> fieldAliases_; // see emitTypeDefinition
  void preamble(const std::string &what);
  std::string unitInclude(const std::string &name) const;
  void emitRoutine(const ast::RoutineDecl &d);
  void emitNestedRoutine(const ast::RoutineDecl &d);
  void emitExternal(const sema::Routine &r);
  void emitRoutineBody(const ast::RoutineDecl &d, const sema::Routine &r);
  void declareAnonymous(const sema::Type *t, const std::string &hint);
  void emitTypeDefinition(const sema::Type *t, const std::string &name);
  std::string paramType(const sema::Param &p);
  std::string paramList(const sema::Routine &r);
  std::string functionType(const sema::Routine &r);
  std::string initializer(const ast::Expr &init, const sema::Type *type);
  void comments(const ast::Node &n);
  void comments(const std::vector<ast::Comment> &cs);
  int lineOf(SourceLoc loc) const;
  void at(const ast::Node &n);
  void at(SourceLoc loc);

  // ---- emit_stmt.cpp
  void stmt(const ast::Stmt &s);
  void stmts(const std::vector<ast::StmtPtr> &list);
  void nested(const ast::Stmt &s); // the body of if/while/for: braces for compounds
  void assign(const ast::AssignStmt &s);
  bool appendAssign(const ast::AssignStmt &s); // s := s + x ... as pas::AppendTo(s, x, ...)
  bool appendablePart(const ast::Expr &e, const sema::Symbol *target) const;
  void callStmt(const ast::Expr &call);
  void caseStmt(const ast::CaseStmt &s);
  void forStmt(const ast::ForStmt &s);
  void withStmt(const ast::WithStmt &s);
  std::string exitStatement() const;

  // ---- emit_expr.cpp
  CppExpr expr(const ast::Expr &e);
  // The value modulo 2^16 is enough: the consumer narrows to 16 bits or less.
  CppExpr exprLoose(const ast::Expr &e);
  CppExpr exprImpl(const ast::Expr &e, bool loose);
  CppExpr exprCore(const ast::Expr &e, bool loose); // exprImpl without an implicit call
  CppExpr constArray(const ast::SetExpr &e);
  static bool HasVariants(const sema::Type *t);
  std::string variantRecordInit(const ast::RecordInit &rec, const sema::Type *t,
                                const std::vector<int> &prefix);
  std::string typedPointer(const sema::Type *to, const ast::Expr &e, const std::string &text);
  std::string sub(const ast::Expr &e, int prec, bool loose = false);
  std::string wrap(const CppExpr &x, int prec) const;
  CppExpr binary(const ast::BinaryExpr &e, bool loose);
  CppExpr unary(const ast::UnaryExpr &e, bool loose);
  CppExpr name(const ast::NameExpr &e);
  CppExpr call(const ast::Expr &callee, const std::vector<ast::ExprPtr> *args,
               const sema::ExprInfo &info);
  CppExpr builtinCall(const sema::BuiltinInfo &b, const std::vector<ast::ExprPtr> *args);
  CppExpr constant(const sema::ConstValue &v, const sema::Type *t);
  std::string argument(const ast::Expr &e, const sema::Param *p);
  bool rangeChecksAt(SourceLoc loc) const { return switchAt(loc, "R"); }
  // {$X+} in force at loc (byDefault: the switch's state without a directive)
  bool switchAt(SourceLoc loc, const char *letter, bool byDefault = false) const;
  bool isStringObject(const ast::Expr &e) const; // C++ type is a pas::String

  // ---- emit_pchar.cpp: {$X+}'s null-terminated strings (issue 14)
  // `text` (the C++ of e) with the PChar or char-array conversion sema recorded on e applied.
  std::string converted(const ast::Expr &e, const sema::Type *to, const std::string &text);
  bool pcharBinary(const ast::BinaryExpr &e, CppExpr &out); // P + I, P - Q

  // ---- emit_object.cpp
  std::string methodHead(const sema::Routine &r, const std::string &qualifier);
  void emitObjectType(const ast::ObjectType &node, const sema::Type *t);
  void emitMethod(const ast::RoutineDecl &d, const sema::Routine &r);
  CppExpr methodCall(const ast::Expr &callee, const std::vector<ast::ExprPtr> *args,
                     const sema::ExprInfo &info);
  CppExpr newObject(const ast::Expr &callee, const std::vector<ast::ExprPtr> &args,
                    const sema::ExprInfo &info);
  CppExpr typeOf(const std::vector<ast::ExprPtr> &args);
  bool rootedInConst(const ast::Expr &e) const;
  std::string objectInitializer(const ast::RecordInit &init, const sema::Type *obj);
  std::string constructorArgs(const ast::Expr &second, const sema::Routine &r);

  // ---- emit_code_address.cpp: the Objects unit's addresses (docs/codegen.md)
  std::string localCodeName(const sema::Routine &r) const; // Name_far
  void emitLocalCode(const sema::Routine &r); // pas::LocalCode Name_far{Name}; once
  CppExpr methodCode(const ast::Expr &x);     // @T.M
  CppExpr vmtOffset(const std::vector<ast::ExprPtr> &args); // Ofs(TypeOf(T)^)
  std::string rootType(const sema::Type *t) const;          // the hierarchy's root class
  void emitZeroFields(const sema::Type *t);   // TObject.Init's zero-fill, per object type
  static bool ZeroingInit(const sema::Routine &r); // TObject.Init of the Objects unit
  std::unordered_set<const sema::Routine *> localCodes_;

  // ---- emit_dosmachine.cpp: absolute, Mem/Port, Seg/Ofs/Ptr, interrupt procedures, guards
  const sema::AbsoluteAt *absoluteOf(const sema::Symbol &s) const;
  std::string variableRef(const sema::Symbol &s) const; // a use of a variable (absolute: X())
  bool emitAbsoluteVar(const std::vector<sema::Symbol *> &syms, DeclMode mode);
  CppExpr machineIndex(const ast::IndexExpr &e, const sema::BuiltinInfo &b);
  CppExpr machineBuiltin(const sema::BuiltinInfo &b, const std::vector<ast::ExprPtr> *args);
  bool segOfsSpecialForm(const sema::BuiltinInfo &b, const ast::Expr &arg, CppExpr &out);
  std::string interruptParams() const;
  void interruptPrologue(const sema::Routine &r);
  void pollInLoop();


  // ---- types (emit_decl.cpp; emit_layout.cpp: TP's data layout)
  // The C++ type of a Pascal variable of type t (a field, an element, a variable, a
  // parameter, a pointer's target): in TP's layout a multi-byte scalar's storage type.
  std::string cppType(const sema::Type *t) const;
  // The C++ type of a value of type t (casts, constants, function results).
  std::string valueType(const sema::Type *t) const;
  // valueType of t written out even when t has a name (the alias's own declaration).
  std::string structuralType(const sema::Type *t) const;
  std::string constantOr(const sema::Symbol *c, std::int64_t value) const;
  // The C++ type of a field or element of type t inside `container` (a record, array or
  // object type): TP's storage type when the program sees the container's bytes
  // (sema/observed.hpp), the held value type otherwise.
  std::string componentType(const sema::Type *container, const sema::Type *t) const;
  bool tpBytes(const sema::Type *container) const;
  // A variable of type t held as a value (nothing sees its bytes): a multi-byte number's
  // plain C++ type, pas::RoundedReal for a real; cppType(t) for every other type.
  std::string heldType(const sema::Type *t) const;
  // The C++ type of variable s: heldType unless its bytes are seen (Symbol::addressed) or it
  // is in a unit's interface, cppType then.
  std::string varType(const sema::Symbol &s) const;
  // A value parameter held as a value but seen through its address inside the routine: the
  // C++ parameter is NAME_value, copied into a storage-typed NAME first.
  bool shadowedParam(const sema::Routine &r, std::size_t i) const;
  // An external routine's parameter: C++'s natural types (a value, `T &` for var), whatever
  // the layout; a var argument held in a storage type goes through pas::InOut.
  std::string externalParamType(const sema::Param &p) const;
  // The argument for parameter p of external routine r.
  std::string externalArgument(const ast::Expr &e, const sema::Param *p);
  // e as an operand TP sees as a 6-byte real (a comparison's, Trunc's, Sqrt's): rounded to
  // the 48-bit real unless it is a real variable already (emit_layout.cpp).
  std::string real48Operand(const ast::Expr &e, int prec);
  std::string intType(sema::IntKind k) const;
  std::string symbolName(const sema::Symbol &s) const;
  // issue 3
  // A routine as a procedural value (`F := Name`, `@Name` with address): its name, or an
  // adapter of the procedural signature for an external routine with natural C++ types.
  std::string procValue(const sema::Routine &r, bool address = false) const;
  std::string routineRef(const sema::Routine &r) const;
  bool ioChecksAt(SourceLoc loc) const;
  std::string fileArg(const std::string &f) const;
  CppExpr addressOf(const ast::Expr &x);
  void emitRecordFields(const sema::Type *t, const std::vector<int> &prefix);
  static bool VariantIsStruct(const sema::Type *t, const std::vector<int> &p);
  static std::string VariantMember(const std::vector<int> &p);
  std::string fieldPath(const sema::Type *t, std::size_t index) const;
  std::string procType(const sema::Type *t, const std::string &declarator) const;
  std::string paramTypeOf(const sema::Param &p) const;
  SourceLoc callLoc_; // the standard routine being emitted (its {$I} state)

  const sema::CheckedProgram &p_;
  const SourceManager &sources_;
  EmitOptions options_;
  CppWriter w_;
  std::string ns_;
  std::string unit_; // the unit being emitted (its namespace), "" for a program
  std::unordered_map<const sema::Type *, std::string> anonNames_;
  std::unordered_set<const sema::Type *> emittedRecords_;
  std::unordered_set<const sema::Type *> emittedTypes_; // declared types already written
  // pointer aliases waiting for their (later declared) non-class target type
  std::unordered_map<const sema::Type *, std::vector<std::string>> deferredPointers_;
  std::vector<const sema::Routine *> routineStack_;
  bool needsFunctional_ = false;
  bool qualifyAll_ = false; // qualify() names even the current unit's namespace
  // The member names (C++ spelling) of the object whose class or method is being written,
  // ancestors' included: a global type of one of these names is written qualified.
  std::unordered_set<std::string> memberNames_;
  // memberNames_ for object type t (emit_object.cpp).
  std::unordered_set<std::string> MemberNamesOf(const sema::Type *t) const;
  std::unordered_set<const sema::Routine *> emittedExternals_;
  int level_ = 0;
  // Enclosing loops and case statements: Break inside a case (a C++ switch) needs a goto.
  struct Breakable {
    bool loop = true;
    int id = 0;
    bool needsLabel = false;
  };
  std::vector<Breakable> breakables_;
  int nextLoopId_ = 0;
  void loopBody(const std::string &head, const ast::Stmt &body);
  int lastLine_ = 0; // Pascal line of the last statement or declaration written
  FileId lastFile_ = SourceLoc::kNoFile;
};

} // namespace roopc::emit
