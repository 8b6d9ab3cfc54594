// The Checker's share of issue 3 (the rest of Turbo Pascal 7): procedural values and calls
// through them, the address operator @ and Addr, SizeOf (folded to the C++ size where sema
// knows it, see CppLayout), untyped var/const parameters, typecasts of variables and pointers,
// and the standard routines that take a type or must say "not supported".
#include <algorithm>

#include "sema/checker.hpp"

namespace roopc::sema {

using diag::DiagId;

// Whether t is or holds (in records and arrays) an object type.
bool ContainsObject(const Type *t);

const Type *Checker::untypedType() {
  if (!untyped_) {
    Type *t = types_.make(TypeKind::Void);
    t->name = "untyped";
    untyped_ = t;
  }
  return untyped_;
}

// System's TVarRec, the element of an `array of const`: the tag VType, then one variant per
// kind of value (runtime: pas::TVarRec in rt/varrec.hpp, with the same field names).
const Type *Checker::varRecType() {
  if (varRec_)
    return varRec_;
  Type *r = types_.make(TypeKind::Record);
  r->name = "TVarRec";
  r->cppName = "pas::TVarRec";
  auto pointerTo = [&](const Type *t) {
    Type *p = types_.make(TypeKind::Pointer);
    p->base = t;
    return p;
  };
  r->fields.push_back(Field{"VType", types_.integer(IntKind::Byte), {}});
  const std::pair<const char *, const Type *> variants[] = {
      {"VInteger", types_.integer(IntKind::LongInt)},
      {"VBoolean", types_.boolean()},
      {"VChar", types_.charType()},
      {"VExtended", pointerTo(types_.real(RealKind::Extended))},
      {"VString", pointerTo(types_.string255())},
      {"VPointer", types_.untypedPointer()},
      {"VPChar", pointerTo(types_.charType())}};
  int v = 0;
  for (const auto &[name, t] : variants)
    r->fields.push_back(Field{name, t, {v++}});
  varRec_ = r;
  return r;
}

// [x, 'a', s, 2.5, True] passed for an `array of const` parameter: each element becomes a
// TVarRec by its type (the emitter tags it: pas::VInt, pas::VStr, ...).
void Checker::checkConstArray(const ast::SetExpr &e, const Type *param) {
  for (const ast::SetElement &el : e.elements) {
    const Type *t = checkExpr(*el.low);
    if (el.high) {
      checkExpr(*el.high);
      diags_.Report(el.high->loc, DiagId::array_of_const_element, "a range");
      continue;
    }
    if (IsError(t))
      continue;
    const bool ok = IsIntegerLike(t) || IsBooleanLike(t) || IsCharLike(t) || IsReal(t) ||
                    t->kind == TypeKind::String || t->kind == TypeKind::Pointer ||
                    t->kind == TypeKind::Nil;
    if (!ok)
      diags_.Report(el.low->loc, DiagId::array_of_const_element, quote(t));
  }
  ExprInfo &info = infoOf(e);
  info.type = param;
  info.ref = RefKind::ConstArray;
}

const Type *Checker::procTypeOf(const Routine *r) {
  Type *t = types_.make(TypeKind::Procedural);
  t->params = r->params;
  t->result = r->result;
  return t;
}

// A routine named where a procedural value is expected (F := Square, Sort(Ascending)).
const Type *Checker::procValue(Symbol *s, ExprInfo &info, SourceLoc loc) {
  Routine *r = s->routine;
  if (r->level > 1)
    diags_.Report(loc, DiagId::nested_proc_value, s->name);
  info.ref = RefKind::ProcValue;
  info.routine = r;
  info.symbol = s;
  return procTypeOf(r);
}

// TP: a procedural variable (field, element, p^) of a parameterless function type standing in
// an expression is a call of the function it holds (`x := F + 1`, `if F then`, `Writeln(F)`),
// except where its procedural value is wanted: assigned to a procedural variable or passed
// for a procedural parameter (procTargetExpr_), as an assignment's target, under @, or as the
// callee of an explicit call (noProcCall_). Compared with nil it is the value too, unless the
// function returns a pointer (TP would call it and compare the result; roopc follows TP there
// and accepts `F <> nil` for other results, which TP rejects).
void Checker::callIfParameterless(const ast::Expr &e) {
  ExprInfo &info = infoOf(e);
  const Type *t = info.type;
  if (!t || t->kind != TypeKind::Procedural || !t->result || !t->params.empty() ||
      info.implicitCall || &e == procTargetExpr_ || &e == noProcCall_)
    return;
  if (&e == nilOperand_ && t->result->kind != TypeKind::Pointer &&
      t->result->kind != TypeKind::Procedural)
    return;
  switch (info.ref) {
  case RefKind::Variable:
  case RefKind::Parameter:
  case RefKind::WithField:
  case RefKind::Field:
  case RefKind::Index:
  case RefKind::Deref:
  case RefKind::ObjectField:
    break;
  default:
    return;
  }
  info.implicitCall = true;
  info.assignable = false;
  info.type = t->result;
}

const Type *Checker::checkProcVarCall(const ast::Expr &callee, const Type *pt,
                                      const std::vector<ast::ExprPtr> *args, ExprInfo &info) {
  const std::size_t n = args ? args->size() : 0;
  const Type *result = pt->result ? pt->result : types_.voidType();
  if (n != pt->params.size()) {
    const std::size_t want = pt->params.size();
    diags_.Report(callee.loc, DiagId::wrong_arg_count, PascalName(pt),
                  std::to_string(want) + (want == 1 ? " argument" : " arguments"), n);
    if (args)
      for (const ast::ExprPtr &a : *args)
        checkExpr(*a);
    return result;
  }
  for (std::size_t i = 0; i < n; ++i)
    checkArgument(*(*args)[i], pt->params[i], i, PascalName(pt));
  if (!args && &info == &infoOf(callee)) {
    // a bare `V;` / `Rec.Handler;` statement: the reference itself, called
    info.implicitCall = true;
    info.assignable = false;
    return result;
  }
  info.ref = RefKind::ProcVarCall;
  return result;
}

// One actual argument against its formal parameter (user routines and procedural values).
void Checker::checkArgument(const ast::Expr &a, const Param &p, std::size_t i,
                            const std::string &routineName) {
  if (p.type && p.type->arrayOfConst)
    if (const auto *set = ast::As<ast::SetExpr>(&a)) {
      checkConstArray(*set, p.type);
      return;
    }
  const bool proc = p.type && p.type->kind == TypeKind::Procedural;
  const ast::Expr *savedTarget = procTargetExpr_;
  if (proc)
    procTargetExpr_ = &a;
  const ast::Expr *savedNoCall = noProcCall_;
  if (!p.type || p.mode == Param::Mode::Var)
    noProcCall_ = &a; // a variable is passed, not the result of the function it holds
  const Type *at = checkExpr(a);
  noProcCall_ = savedNoCall;
  procTargetExpr_ = savedTarget;
  if (!p.type)
    markAddressed(a);
  else if (p.mode == Param::Mode::Var)
    markVarArgument(a);
  if (p.type && p.type->kind == TypeKind::Array && p.type->openArray)
    markOpenArrayArgument(a);
  if (!p.type) {
    // untyped var/const parameter: any variable (const: any variable or typed constant)
    const ExprInfo &ai = infoOf(a);
    if (!IsError(at) && !ai.assignable && ai.ref != RefKind::Parameter)
      diags_.Report(a.loc, isPortElement(a) ? DiagId::port_var_arg : DiagId::var_arg_not_variable,
                    isPortElement(a) ? std::string(ai.builtin->name) : std::to_string(i + 1),
                    routineName);
    return;
  }
  if (p.mode == Param::Mode::Var) {
    if (!infoOf(a).assignable) {
      if (isPortElement(a))
        diags_.Report(a.loc, DiagId::port_var_arg, infoOf(a).builtin->name);
      else
        diags_.Report(a.loc, DiagId::var_arg_not_variable, i + 1, routineName);
      return;
    }
    if (p.type->kind == TypeKind::Array && p.type->openArray) {
      if (!OpenArrayAccepts(p.type, at))
        diags_.Report(a.loc, DiagId::var_arg_type, quote(p.type), quote(at));
      return;
    }
    // {$V-} (TP's relaxed var-string checking), and always for the routines of the built-in
    // units (FSplit's DirStr, NameStr, ExtStr): a var parameter of a string type takes a
    // string variable of any maximum length
    if (p.type->kind == TypeKind::String && !IsError(at) && at->kind == TypeKind::String &&
        at->maxLen != p.type->maxLen && (anyVarString_ || !switchOn(a.loc, "V", true))) {
      infoOf(a).conversion = Conversion::VarStringProxy;
      return;
    }
    // a var parameter of an object type takes a descendant too
    if (!SameType(p.type, at) &&
        !(p.type->kind == TypeKind::Object && IsObjectDescendant(at, p.type)))
      diags_.Report(a.loc, DiagId::var_arg_type, quote(p.type), quote(at));
    return;
  }
  if (p.type->kind == TypeKind::Array && p.type->openArray) {
    if (!OpenArrayAccepts(p.type, at))
      diags_.Report(a.loc, DiagId::type_mismatch, quote(p.type), quote(at));
    return;
  }
  checkAssignable(a, p.type);
}

bool Checker::OpenArrayAccepts(const Type *open, const Type *actual) const {
  if (IsError(actual))
    return true;
  if (actual->kind != TypeKind::Array)
    return false;
  const Type *ea = actual->base;
  const Type *eo = open->base;
  if (SameType(ea, eo) || (!ea->cppName.empty() && ea->cppName == eo->cppName))
    return true;
  return IsOrdinal(ea) && IsOrdinal(eo) && OrdinalBase(ea) == OrdinalBase(eo) &&
         IntKindOf(ea) == IntKindOf(eo);
}

const Type *Checker::checkAddressOf(const ast::Expr &x, ExprInfo &info, SourceLoc loc) {
  if (const Type *t = checkMethodAddress(x, info, loc))
    return t; // @T.M (check_code_address.cpp)
  Symbol *s = nullptr;
  if (const auto *n = ast::As<ast::NameExpr>(&x)) {
    bool withField = false;
    for (int b : withStack_)
      for (const Field &f : out_.withBindings[static_cast<std::size_t>(b)].type->fields)
        withField = withField || ast::SameName(f.name, n->name.name);
    if (!withField)
      s = scope_->lookup(n->name.name);
  } else if (const auto *f = ast::As<ast::FieldExpr>(&x)) {
    s = qualifiedSymbol(*f);
  }
  if (s && s->kind == Symbol::Kind::Routine && s->routine && !s->routine->method) {
    info.ref = RefKind::Value;
    if (s->routine->level > 1) // @Nested: a far local routine (check_code_address.cpp)
      return checkLocalRoutineAddress(s, infoOf(x), loc);
    // @Proc: the routine's address (ExitProc := @Done)
    ExprInfo &xi = infoOf(x);
    xi.type = procValue(s, xi, loc);
    info.ref = RefKind::Value;
    return types_.untypedPointer();
  }
  // @@P of a procedural variable P: the address of the variable itself (@P is the address of
  // the routine it holds)
  if (const auto *inner = ast::As<ast::UnaryExpr>(&x); inner && inner->op == ast::UnaryOp::AddressOf) {
    const ast::Expr *savedNoCall = noProcCall_;
    noProcCall_ = inner->operand.get();
    const Type *pt = checkExpr(*inner->operand);
    noProcCall_ = savedNoCall;
    if (IsError(pt))
      return pt;
    if (pt->kind != TypeKind::Procedural || !infoOf(*inner->operand).assignable) {
      diags_.Report(loc, DiagId::address_needs_variable);
      return types_.error();
    }
    ExprInfo &xi = infoOf(x);
    xi.type = types_.untypedPointer();
    xi.ref = RefKind::Value;
    return types_.untypedPointer();
  }
  const ast::Expr *savedNoCall = noProcCall_;
  noProcCall_ = &x; // @F: the routine F holds, not F's result
  const Type *t = checkExpr(x);
  noProcCall_ = savedNoCall;
  if (IsError(t))
    return t;
  markAddressed(x);
  const ExprInfo &xi = infoOf(x);
  if (t->kind == TypeKind::Procedural && xi.assignable)
    return types_.untypedPointer(); // @V: the routine V holds
  if (!xi.assignable && xi.ref != RefKind::Parameter && xi.ref != RefKind::Variable) {
    diags_.Report(loc, DiagId::address_needs_variable);
    return types_.error();
  }
  if (t->kind == TypeKind::Void)
    return types_.untypedPointer(); // an untyped parameter
  // {$T-} (TP's default): @x is an untyped pointer, compatible with every pointer type;
  // {$T+}: a ^T, checked like any typed pointer
  if (!switchOn(loc, "T"))
    return types_.untypedPointer();
  Type *p = types_.make(TypeKind::Pointer);
  p->base = t;
  return p;
}

// The state of switch `letter` ({$T+}...) at loc: the last such directive before it in the
// same file; byDefault (off unless told) when there is none.
bool Checker::switchOn(SourceLoc loc, const char *letter, bool byDefault) const {
  bool on = byDefault;
  for (const ast::Directive &d : module_.directives) {
    if (d.loc.file != loc.file || d.loc.offset > loc.offset)
      continue;
    if (d.name == letter && !d.argument.empty() && (d.argument[0] == '+' || d.argument[0] == '-'))
      on = d.argument[0] == '+';
  }
  return on;
}

const Type *Checker::checkSystemBuiltin(const ast::Expr &callee, const BuiltinInfo &b,
                                        const std::vector<ast::ExprPtr> *args, ExprInfo &info) {
  info.ref = RefKind::BuiltinCall;
  info.builtin = &b;
  if (b.shape == BuiltinShape::Unsupported) {
    diags_.Report(callee.loc, DiagId::not_supported_memory, b.name);
    if (args)
      for (const ast::ExprPtr &a : *args)
        checkExpr(*a);
    return types_.error();
  }
  if (!args || args->size() != 1) {
    diags_.Report(callee.loc, DiagId::bad_builtin_call,
                  std::string("'") + b.name + "' expects 1 argument");
    return types_.error();
  }
  const ast::Expr &a = *(*args)[0];
  if (b.shape == BuiltinShape::AddrShape) {
    const Type *r = checkAddressOf(a, info, a.loc);
    info.ref = RefKind::BuiltinCall;
    info.builtin = &b;
    // Addr(X) is an untyped pointer whatever $T says
    return r->kind == TypeKind::Pointer ? types_.untypedPointer() : r;
  }
  // SizeOf(T) or SizeOf(x)
  const Type *t = nullptr;
  if (const auto *n = ast::As<ast::NameExpr>(&a)) {
    Symbol *s = scope_->lookup(n->name.name);
    if (s && s->kind == Symbol::Kind::TypeName) {
      t = s->type;
      ExprInfo &ai = infoOf(a);
      ai.ref = RefKind::TypeName;
      ai.symbol = s;
      ai.type = t;
    }
  }
  if (!t) {
    const ast::Expr *savedNoCall = noProcCall_;
    noProcCall_ = &a; // SizeOf(F): the procedural variable's size
    t = checkExpr(a);
    noProcCall_ = savedNoCall;
  }
  if (IsError(t))
    return types_.error();
  const Type *r = types_.integer(IntKind::Integer);
  markObserved(t); // (GetMem(p, SizeOf(T)) must agree with the C++ type)
  if (!(t->kind == TypeKind::Array && t->openArray))
    if (auto l = CppLayout(t))
      info.value = ConstValue::Ordinal(l->size, r);
  return r;
}

// T(x) where T or x is not ordinal: pointers to pointers (reinterpreted), and variables
// reinterpreted as another type of the same size (TP's variable typecast, also of untyped
// parameters). The result of a variable typecast is itself a variable.
const Type *Checker::checkOtherTypecast(const ast::Expr &callee, const Type *target,
                                        const ast::Expr &arg, ExprInfo &info) {
  bool fileCast = false; // FileRec(F), TextRec(T), file(F): check_filerec.cpp
  if (const Type *r = checkFileTypecast(callee, target, arg, info, fileCast); fileCast)
    return r;
  const Type *from = infoOf(arg).type;
  const bool ptrT = target->kind == TypeKind::Pointer || target->kind == TypeKind::Procedural;
  const bool ptrF = from->kind == TypeKind::Pointer || from->kind == TypeKind::Procedural ||
                    from->kind == TypeKind::Nil;
  if (ptrT && ptrF) {
    info.ref = RefKind::Typecast;
    markPointerConversion(target, from);
    // Pointer(P) of a pointer variable is itself a variable (TP's variable typecast): it
    // can be assigned to and passed for a var parameter (`var Res: Pointer`)
    info.assignable = infoOf(arg).assignable && from->kind != TypeKind::Nil;
    return target;
  }
  const ExprInfo &ai = infoOf(arg);
  const bool variable = ai.assignable || ai.ref == RefKind::Parameter;
  if (variable) {
    markAddressed(arg); // (T(x) of a variable sees its bytes)
    markObserved(target);
  }
  if (variable && from->kind == TypeKind::Void) {
    info.ref = RefKind::VarTypecast; // an untyped parameter seen as T
    info.assignable = true;
    return target;
  }
  // (the C++ classes of objects are not laid out as TP's objects: no reinterpreting them)
  auto lt = ContainsObject(target) ? std::nullopt : CppLayout(target);
  auto lf = ContainsObject(from) ? std::nullopt : CppLayout(from);
  if (variable && lt && lf && lt->size == lf->size && !ptrT && !ptrF &&
      target->kind != TypeKind::Text && target->kind != TypeKind::File) {
    info.ref = RefKind::VarTypecast;
    info.assignable = ai.assignable;
    return target;
  }
  notSupported(callee.loc, "a typecast from " + quote(from) + " to " + quote(target));
  return types_.error();
}

void Checker::markAddressed(const ast::Expr &a) {
  const ExprInfo &ai = infoOf(a);
  if (ai.symbol && (ai.ref == RefKind::Variable || ai.ref == RefKind::Parameter) &&
      (ai.symbol->kind == Symbol::Kind::Variable || ai.symbol->kind == Symbol::Kind::Parameter))
    ai.symbol->addressed = true;
  markBytesObserved(a);
}

// ---- C++ layout (sema/layout.cpp) ----------------------------------------------------------

std::optional<Layout> Checker::RecordLayout(const Type *t, const std::vector<int> &prefix) const {
  return RecordPartLayout(t, prefix, options_.layout);
}

std::optional<Layout> Checker::CppLayout(const Type *t) const {
  return TypeLayout(t, options_.layout);
}

bool ContainsObject(const Type *t) {
  for (int depth = 0; t && depth < 64; ++depth) {
    if (t->kind == TypeKind::Object)
      return true;
    if (t->kind == TypeKind::Record) {
      for (const Field &f : t->fields)
        if (ContainsObject(f.type))
          return true;
      return false;
    }
    if (t->kind != TypeKind::Array)
      return false;
    t = t->base;
  }
  return false;
}

} // namespace roopc::sema
