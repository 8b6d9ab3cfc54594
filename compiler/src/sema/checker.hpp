// The Checker class behind sema::Check (internal to sema). Its work is split by grammar area:
// check.cpp (entry, predefined identifiers, declarations), check_types.cpp (type denoters),
// check_expr.cpp (expressions and constant folding), check_call.cpp (calls of user and
// standard routines, typecasts), check_stmt.cpp (statements).
#pragma once

#include <string>
#include <unordered_set>
#include <vector>

#include "sema/check.hpp"
#include "sema/labels.hpp"
#include "sema/type_rules.hpp"

namespace roopc::sema {

class Checker {
public:
  Checker(const ast::Module &module, const SourceManager &sources, diag::DiagnosticEngine &diags,
          const CheckOptions &options, CheckedProgram &out);
  void run();

private:
  // ---- check.cpp: scopes and declarations
  void declarePredefined();
  void checkUses(const std::vector<ast::UsedUnit> &uses);
  void checkDecls(const std::vector<ast::DeclPtr> &decls);
  void checkConstDecl(const ast::ConstDecl &d);
  void checkTypeDecl(const ast::TypeDecl &d);
  void checkVarDecl(const ast::VarDecl &d);
  void checkLabelDecl(const ast::LabelDecl &d);
  void checkRoutineDecl(const ast::RoutineDecl &d);
  void checkExternalDecl(const ast::RoutineDecl &d, Symbol *prev);
  static bool LinksObjectFiles(const ast::Module &m);
  // The body of routine r (a method's when `object` is set: its members are visible inside).
  void checkRoutineBody(const ast::RoutineDecl &d, Routine *r, const Type *object);
  Routine *makeRoutine(const ast::RoutineHeading &h);
  bool sameHeading(const Routine &a, const Routine &b) const;
  void checkBlock(const ast::Block &block);
  void checkUnresolvedForwards(Scope *scope);
  Symbol *declare(Symbol::Kind kind, const ast::Ident &name);
  void checkTypedConstInit(const ast::Expr &init, const Type *type);
  bool IsGlobalAddress(const ast::Expr &e);

  // ---- check_types.cpp
  const Type *resolveType(const ast::TypeNode &t);
  const Type *resolveTypeUncached(const ast::TypeNode &t);
  const Type *resolveOrdinalIndex(const ast::TypeNode &t);
  void checkFieldList(const ast::FieldList &fields, Type *record);
  void resolvePendingPointers();
  const Type *setOf(const Type *element);
  struct PendingPointer {
    Type *pointer;
    const ast::NamedType *target;
  };
  std::vector<PendingPointer> pendingPointers_;
  bool inTypeSection_ = false;

  // ---- check_expr.cpp
  const Type *checkExpr(const ast::Expr &e);
  const Type *checkExprInner(const ast::Expr &e, ExprInfo &info);
  const Type *checkName(const ast::NameExpr &e, ExprInfo &info, bool asCallee);
  const Type *checkSymbolRef(Symbol *s, const ast::Expr &e, const ast::Ident &name,
                             ExprInfo &info, bool asCallee);
  // `Unit.Name`: the symbol, or null when `e` is not a unit-qualified name.
  Symbol *qualifiedSymbol(const ast::FieldExpr &e);
  const Type *checkUnary(const ast::UnaryExpr &e, ExprInfo &info);
  const Type *checkBinary(const ast::BinaryExpr &e, ExprInfo &info);
  const Type *checkField(const ast::FieldExpr &e, ExprInfo &info);
  const Type *checkIndex(const ast::IndexExpr &e, ExprInfo &info);
  const Type *checkSet(const ast::SetExpr &e, ExprInfo &info);
  // A constant expression's value, reporting `not_constant` when it has none.
  std::optional<ConstValue> constantOf(const ast::Expr &e);
  // Checks that `e` can be assigned to a target of type `to`; records the conversion.
  bool checkAssignable(const ast::Expr &e, const Type *to, std::string_view context = {});
  void checkCondition(const ast::Expr &e);
  bool isFunctionResultName(const Symbol *s) const;

  // ---- check_call.cpp
  const Type *checkCall(const ast::CallExpr *call, const ast::Expr &callee,
                        const std::vector<ast::ExprPtr> *args, ExprInfo &info, bool statement);
  const Type *checkUserCall(const ast::Expr &callee, Routine *r,
                            const std::vector<ast::ExprPtr> *args, ExprInfo &info);
  const Type *checkBuiltinCall(const ast::Expr &callee, const BuiltinInfo &b,
                               const std::vector<ast::ExprPtr> *args, ExprInfo &info,
                               bool statement);
  const Type *checkTypecast(const ast::Expr &callee, const Type *target,
                            const std::vector<ast::ExprPtr> &args, ExprInfo &info);
  void noteCall(Routine *r);
  bool procFieldCallee(const ast::FieldExpr &fe);
  const Type *checkHighLow(const ast::Expr &callee, const BuiltinInfo &b,
                           const std::vector<ast::ExprPtr> *args, ExprInfo &info);

  // ---- check_stmt.cpp
  void checkStmt(const ast::Stmt &s);
  void checkStmts(const std::vector<ast::StmtPtr> &stmts);
  void checkAssign(const ast::AssignStmt &s);
  Symbol *routineNamed(const ast::NameExpr &n);
  const ast::Expr *resultTarget_ = nullptr; // F in `F[i] := c` inside string function F
  void checkCallStmt(const ast::CallStmt &s);
  void checkCase(const ast::CaseStmt &s);
  void checkFor(const ast::ForStmt &s);
  bool fixedForVariable(const ast::Expr &e);
  void checkWith(const ast::WithStmt &s);

  // ---- check_labels.cpp: labels and goto (labels.hpp)
  void checkLabeledStmt(const ast::LabeledStmt &l);
  void checkGoto(const ast::GotoStmt &g);
  bool labelOfOuterBlock(const std::string &key) const;
  void finishLabels();

  // ---- check_object.cpp: object types, methods, member access, New/Dispose, TypeOf
  struct Member {
    const Type *owner = nullptr; // the object type declaring it (null: not found)
    Symbol *symbol = nullptr;    // Field or Routine symbol
    const Method *method = nullptr;
    bool isPrivate = false;
    explicit operator bool() const { return owner != nullptr; }
  };
  const Type *resolveObjectType(const ast::ObjectType &t);
  // (X: 1; Y: 2) for a typed constant of an object type: its fields, ancestors' first
  void checkObjectConstInit(const ast::RecordInit &init, const Type *obj);
  void checkObjectMethods(const ast::ObjectType &node, Type *obj);
  void checkMethodImpl(const ast::RoutineDecl &d);
  void checkMethodsImplemented();
  Member findMember(const Type *obj, std::string_view name) const;
  Scope *objectScope(const Type *obj, Scope *parent);
  bool checkMemberVisible(const Member &m, const ast::Ident &name);
  bool sameSignature(const Routine &a, const Routine &b) const;
  const Type *currentObject() const; // the object type of the method being checked, or null
  // receiver.name / T.name / inherited name as a field or method call
  const Type *checkMember(const ast::FieldExpr &e, const std::vector<ast::ExprPtr> *args,
                          ExprInfo &info, bool asCallee);
  const Type *checkInherited(const ast::InheritedExpr &e, const std::vector<ast::ExprPtr> *args,
                             ExprInfo &info);
  const Type *checkMethodArgs(const ast::Expr &callee, const Method &m,
                              const std::vector<ast::ExprPtr> *args, ExprInfo &info);
  // A member reached through `with` (object bindings) or unqualified inside a method.
  const Type *checkMemberRef(const Member &m, const ast::Expr &e, const ast::Ident &name,
                             ExprInfo &info, bool asCallee, int withBinding);
  bool withBindingHas(const WithBinding &b, std::string_view name) const;
  // Whether `e` (checked) is a const parameter or a field or element of one.
  bool rootedInConstParam(const ast::Expr &e);
  // New/Dispose with a constructor/destructor, New(PType): null when not such a call.
  const Type *checkNewDispose(const ast::Expr &callee, const BuiltinInfo &b,
                              const std::vector<ast::ExprPtr> &args, ExprInfo &info,
                              bool statement, bool &handled);
  const Type *checkTypeOf(const ast::Expr &callee, const std::vector<ast::ExprPtr> *args,
                          ExprInfo &info);
  Symbol *currentTypeDecl_ = nullptr; // the type declaration being resolved (names objects)
  std::vector<std::pair<const Method *, SourceLoc>> declaredMethods_;

  // ---- check_system.cpp (issue 3)
  const Type *procTypeOf(const Routine *r);
  const Type *varRecType();
  const Type *varRec_ = nullptr;
  void checkConstArray(const ast::SetExpr &e, const Type *param);
  const Type *procValue(Symbol *s, ExprInfo &info, SourceLoc loc);
  const Type *checkProcVarCall(const ast::Expr &callee, const Type *pt,
                               const std::vector<ast::ExprPtr> *args, ExprInfo &info);
  void checkArgument(const ast::Expr &a, const Param &p, std::size_t i,
                     const std::string &routineName);
  bool OpenArrayAccepts(const Type *open, const Type *actual) const;
  const Type *checkAddressOf(const ast::Expr &x, ExprInfo &info, SourceLoc loc);
  bool switchOn(SourceLoc loc, const char *letter, bool byDefault = false) const;
  const Type *checkSystemBuiltin(const ast::Expr &callee, const BuiltinInfo &b,
                                 const std::vector<ast::ExprPtr> *args, ExprInfo &info);
  const Type *checkOtherTypecast(const ast::Expr &callee, const Type *target,
                                 const ast::Expr &arg, ExprInfo &info);
  void checkVariantPart(const ast::VariantPart &v, Type *record, std::vector<int> path);
  // The integer constant `e` is the bare name of (check_types.cpp), or null.
  const Symbol *namedConstant(const ast::Expr &e);
  // The variable `a` names (a name, not a field or an element) is seen through its address.
  void markAddressed(const ast::Expr &a);

  // ---- check_observed.cpp: the types whose bytes the program sees (sema/observed.hpp)
  // t (a record, array or object type) keeps TP's bytes.
  void markObserved(const Type *t);
  // The bytes of the variable e are seen (@, Move, typecasts...): its type, and the container
  // of a scalar field or element, keep TP's bytes.
  void markBytesObserved(const ast::Expr &e);
  // e (a field or element of a multi-byte scalar type) must be in TP's storage type: its
  // container keeps TP's bytes.
  void markComponentStorage(const ast::Expr &e);
  const Type *containerOf(const ast::Expr &e);
  // a is passed to a typed `var` parameter (a reference to TP's storage type).
  void markVarArgument(const ast::Expr &a);
  // a is passed to an open array parameter (a view of TP's storage types).
  void markOpenArrayArgument(const ast::Expr &a);
  // A pointer of type `from` becomes one of type `to` (an assignment, a cast).
  void markPointerConversion(const Type *to, const Type *from);
  std::unordered_set<const Type *> observedSeen_;
  // The C++ layout of t in the module's data layout (layout.hpp).
  std::optional<Layout> CppLayout(const Type *t) const;
  std::optional<Layout> RecordLayout(const Type *t, const std::vector<int> &prefix) const;
  // The type of an untyped parameter's name: a no-value type that diagnostics call "untyped".
  const Type *untypedType();
  const Type *untyped_ = nullptr;
  const ast::Expr *procTargetExpr_ = nullptr; // the expression that may be a routine's name
                                              // standing for a procedural value
  // The expression whose procedural value is wanted as it is, not called (an assignment's
  // target, the operand of @, a comparison with nil, the callee of an explicit call).
  const ast::Expr *noProcCall_ = nullptr;
  const ast::Expr *nilOperand_ = nullptr; // the operand of `x = nil` / `x <> nil`
  // A parameterless function's procedural value used as a value: called (TP's rule).
  void callIfParameterless(const ast::Expr &e);

  // ---- check_pchar.cpp: PChar and {$X+}'s null-terminated strings (issue 14)
  void declarePredefinedIssue14();
  bool extendedSyntax(SourceLoc loc) const; // {$X+} (TP's default) at loc
  Conversion pcharConversion(const ast::Expr &e, const Type *to, const Type *from);
  bool isGlobalCharArray(const ast::Expr &e);
  const Type *checkPCharBinary(const ast::BinaryExpr &e, const Type *lt, const Type *rt);
  const Type *checkPCharIndex(const ast::Expr &ix, const Type *indexType);
  void pcharBuiltinArgs(const BuiltinInfo &b, const std::vector<ast::ExprPtr> &args,
                        std::vector<const Type *> &types);
  const Type *pchar_ = nullptr;

  // ---- check_filerec.cpp: FileRec(F), TextRec(T), file(F) (issue 14)
  const Type *checkFileTypecast(const ast::Expr &callee, const Type *target, const ast::Expr &arg,
                                ExprInfo &info, bool &handled);
  const Type *fileViewType(bool text); // TP's FileRec / TextRec, as sema lays them out
  const Type *fileRecView_ = nullptr;
  const Type *textRecView_ = nullptr;

  // ---- check_code_address.cpp: what TP's Objects unit and its users take the address of
  // @Nested as an untyped pointer (a far local routine, as TCollection.ForEach calls it)
  const Type *checkLocalRoutineAddress(Symbol *s, ExprInfo &xi, SourceLoc loc);
  // @T.M of a method or constructor (TStreamRec's Load and Store): null when `x` is not T.M
  const Type *checkMethodAddress(const ast::Expr &x, ExprInfo &info, SourceLoc loc);
  // Ofs(TypeOf(T)^) / Ofs(TypeOf(x)^): null when the argument does not have that shape
  const Type *checkVmtOffset(const ast::Expr &callee, const std::vector<ast::ExprPtr> &args,
                             ExprInfo &info);
  // Whether a typed constant's initializer is one of these addresses (or @GlobalRoutine)
  bool IsCodeAddressConstant(const ast::Expr &e);
  // Marks the Objects unit's TObject (and, through the ancestor, its descendants)
  void markZeroInit(Type *obj);

  // ---- check_dosmachine.cpp: absolute, Mem/Port, Seg/Ofs/Ptr..., interrupt procedures
  bool checkAbsolute(const ast::VarDecl &d, AbsoluteAt &at);
  const BuiltinInfo *machineArrayOf(const ast::Expr &base); // Mem, MemW, MemL, Port, PortW
  bool isPortElement(const ast::Expr &e);
  const Type *checkMachineIndex(const ast::IndexExpr &e, const BuiltinInfo &b, ExprInfo &info);
  const Type *checkMachineBuiltin(const ast::Expr &callee, const BuiltinInfo &b,
                                  const std::vector<ast::ExprPtr> *args, ExprInfo &info);
  bool segOfsSpecialForm(const BuiltinInfo &b, const ast::Expr &arg, ExprInfo &info,
                         const Type *&result);
  void checkInterruptHeading(const ast::RoutineDecl &d, Routine *r);

  // ---- helpers
  ExprInfo &infoOf(const ast::Node &n) { // inline: called several times per node
    if (n.id >= out_.exprs.size())
      out_.exprs.resize(n.id + 1);
    return out_.exprs[n.id];
  }
  void notSupported(SourceLoc loc, const std::string &what);
  std::string quote(const Type *t) const { return "'" + PascalName(t) + "'"; }
  bool inRoutineChain(const Routine *r) const;

  const ast::Module &module_;
  const SourceManager &sources_;
  diag::DiagnosticEngine &diags_;
  CheckOptions options_;
  CheckedProgram &out_;
  TypeTable &types_;
  SymbolTable &symbols_;

  Scope *scope_ = nullptr;
  Routine *routine_ = nullptr; // the routine whose body is being checked
  int level_ = 0;
  std::vector<int> withStack_; // active with bindings, innermost last
  int withCounter_ = 0;        // per routine, for unique C++ names
  int stmtDepth_ = 0;          // nesting of the current statement inside its body
  int loopDepth_ = 0;          // enclosing loops of the current routine (for Break/Continue)
  std::vector<BlockLabels> labels_; // labels and gotos per block, innermost last
  std::vector<int> jumpBarriers_;   // the for/with statements around the current statement
  std::string unit_;        // namespace of the unit being checked, "" for a program
  std::unordered_set<std::string> builtinUnits_; // used units that are built in (lower case)
  bool anyVarString_ = false; // checking the arguments of a built-in unit's routine
  bool inInterface_ = false;
  Scope *importScope_ = nullptr; // symbols of the used units
};

} // namespace roopc::sema
