// The Checker's statements: assignment (including a function's result through its name, also
// from nested routines), calls, compound, if, case, while, repeat, for, with, goto and labels.
#include <algorithm>

#include "sema/checker.hpp"

namespace roopc::sema {

using diag::DiagId;

void Checker::checkStmts(const std::vector<ast::StmtPtr> &stmts) {
  for (const ast::StmtPtr &s : stmts)
    if (s)
      checkStmt(*s);
}

void Checker::checkStmt(const ast::Stmt &s) {
  if (diags_.LimitReached())
    return;
  struct Depth {
    int &d;
    explicit Depth(int &x) : d(x) { ++d; }
    ~Depth() { --d; }
  } depth(stmtDepth_);
  switch (s.kind) {
  case ast::NodeKind::EmptyStmt:
    return;
  case ast::NodeKind::AssignStmt:
    checkAssign(ast::Cast<ast::AssignStmt>(s));
    return;
  case ast::NodeKind::CallStmt:
    checkCallStmt(ast::Cast<ast::CallStmt>(s));
    return;
  case ast::NodeKind::CompoundStmt:
    checkStmts(ast::Cast<ast::CompoundStmt>(s).stmts);
    return;
  case ast::NodeKind::IfStmt: {
    const auto &i = ast::Cast<ast::IfStmt>(s);
    checkCondition(*i.cond);
    checkStmt(*i.then_stmt);
    if (i.else_stmt)
      checkStmt(*i.else_stmt);
    return;
  }
  case ast::NodeKind::CaseStmt:
    checkCase(ast::Cast<ast::CaseStmt>(s));
    return;
  case ast::NodeKind::WhileStmt: {
    const auto &w = ast::Cast<ast::WhileStmt>(s);
    checkCondition(*w.cond);
    ++loopDepth_;
    checkStmt(*w.body);
    --loopDepth_;
    return;
  }
  case ast::NodeKind::RepeatStmt: {
    const auto &r = ast::Cast<ast::RepeatStmt>(s);
    ++loopDepth_;
    checkStmts(r.stmts);
    --loopDepth_;
    checkCondition(*r.cond);
    return;
  }
  case ast::NodeKind::ForStmt:
    checkFor(ast::Cast<ast::ForStmt>(s));
    return;
  case ast::NodeKind::WithStmt:
    checkWith(ast::Cast<ast::WithStmt>(s));
    return;
  case ast::NodeKind::LabeledStmt:
    checkLabeledStmt(ast::Cast<ast::LabeledStmt>(s));
    return;
  case ast::NodeKind::GotoStmt:
    checkGoto(ast::Cast<ast::GotoStmt>(s));
    return;
  case ast::NodeKind::AsmStmt:
    return; // the parser reported it
  default:
    return;
  }
}

// The routine a bare name denotes where it could be a function's result (not a field of an
// enclosing `with`), or null.
Symbol *Checker::routineNamed(const ast::NameExpr &n) {
  for (int b : withStack_)
    if (withBindingHas(out_.withBindings[static_cast<std::size_t>(b)], n.name.name))
      return nullptr;
  Symbol *sym = scope_->lookup(n.name.name);
  return sym && sym->kind == Symbol::Kind::Routine ? sym : nullptr;
}

void Checker::checkAssign(const ast::AssignStmt &s) {
  const Type *target = nullptr;
  // `F := x` inside F (or a routine nested in F) assigns F's result.
  if (const auto *n = ast::As<ast::NameExpr>(s.target.get())) {
    Symbol *sym = routineNamed(*n);
    if (sym && sym->kind == Symbol::Kind::Routine) {
      ExprInfo &ti = infoOf(*n);
      if (isFunctionResultName(sym)) {
        ti.ref = RefKind::FunctionResult;
        ti.symbol = sym;
        ti.routine = sym->routine;
        ti.assignable = true;
        ti.type = sym->routine->result;
        sym->routine->resultAssigned = true;
        target = ti.type;
      } else {
        diags_.Report(n->loc, DiagId::not_assignable, n->name.name);
        checkExpr(*s.value);
        return;
      }
    }
  }
  // `@P := Ptr` (also `@P := @Routine`, `@P := nil`): the procedural variable P takes the
  // routine address an untyped or typed pointer holds (TP's rule: @P of a procedural variable
  // is the address it holds)
  if (const auto *u = ast::As<ast::UnaryExpr>(s.target.get());
      u && u->op == ast::UnaryOp::AddressOf) {
    const ast::Expr *savedNoCall = noProcCall_;
    noProcCall_ = u->operand.get();
    const Type *pt = checkExpr(*u->operand);
    noProcCall_ = savedNoCall;
    const Type *vt = checkExpr(*s.value);
    if (IsError(pt) || IsError(vt))
      return;
    if (pt->kind != TypeKind::Procedural || !infoOf(*u->operand).assignable) {
      diags_.Report(s.target->loc, DiagId::not_assignable_expr);
      return;
    }
    if (vt->kind != TypeKind::Pointer && vt->kind != TypeKind::Nil)
      diags_.Report(s.value->loc, DiagId::type_mismatch, "'pointer'", quote(vt));
    return;
  }
  // `F[i] := c` inside a string function F (or a routine nested in F) assigns a character of
  // F's result, `F[0] := Chr(n)` its length: TP's idiom (in an expression F stays a call)
  const ast::Expr *savedResultTarget = resultTarget_;
  if (const auto *ix = ast::As<ast::IndexExpr>(s.target.get()))
    if (const auto *n = ast::As<ast::NameExpr>(ix->base.get()))
      if (Symbol *sym = routineNamed(*n); isFunctionResultName(sym) &&
                                          sym->routine->result->kind == TypeKind::String) {
        resultTarget_ = n;
        sym->routine->resultAssigned = true;
      }
  if (!target) {
    const ast::Expr *savedNoCall = noProcCall_;
    noProcCall_ = s.target.get(); // F := G assigns to F, it does not call it
    target = checkExpr(*s.target);
    noProcCall_ = savedNoCall;
    resultTarget_ = savedResultTarget;
    const ExprInfo &ti = infoOf(*s.target);
    if (!IsError(target) && !ti.assignable && !isPortElement(*s.target)) {
      diags_.Report(s.target->loc, DiagId::not_assignable_expr);
      checkExpr(*s.value);
      return;
    }
  }
  const ast::Expr *savedTarget = procTargetExpr_;
  if (target && target->kind == TypeKind::Procedural)
    procTargetExpr_ = s.value.get(); // F := Square assigns the routine
  checkExpr(*s.value);
  procTargetExpr_ = savedTarget;
  checkAssignable(*s.value, target);
}

void Checker::checkCallStmt(const ast::CallStmt &s) {
  const ast::Expr &c = *s.call;
  ExprInfo &info = infoOf(c);
  const Type *t = nullptr;
  if (const auto *call = ast::As<ast::CallExpr>(&c))
    t = checkCall(call, *call->callee, &call->args, info, true);
  else if (ast::As<ast::NameExpr>(&c))
    t = checkCall(nullptr, c, nullptr, info, true);
  else if (ast::As<ast::FieldExpr>(&c) || ast::As<ast::InheritedExpr>(&c))
    t = checkCall(nullptr, c, nullptr, info, true);
  else {
    checkExpr(c);
    diags_.Report(c.loc, DiagId::expected_statement_call);
    t = types_.error();
  }
  infoOf(c).type = t;
  // {$X-}: a user function's result may not be thrown away
  const RefKind k = infoOf(c).ref;
  const bool userCall =
      k == RefKind::RoutineCall || k == RefKind::MethodCall || k == RefKind::ProcVarCall;
  if (userCall && t && !IsError(t) && t != types_.voidType() && !switchOn(c.loc, "X", true))
    diags_.Report(c.loc, DiagId::function_as_statement);
}

void Checker::checkCase(const ast::CaseStmt &s) {
  const Type *sel = checkExpr(*s.selector);
  if (!IsError(sel) && !IsOrdinal(sel)) {
    diags_.Report(s.selector->loc, DiagId::expected_ordinal_type, quote(sel));
    sel = types_.error();
  }
  std::vector<std::pair<std::int64_t, std::int64_t>> seen;
  for (const ast::CaseArm &arm : s.arms) {
    for (const ast::CaseLabel &l : arm.labels) {
      const Type *lt = checkExpr(*l.low);
      auto lo = constantOf(*l.low);
      std::optional<ConstValue> hi = lo;
      if (l.high) {
        checkExpr(*l.high);
        hi = constantOf(*l.high);
      }
      if (!lo || !hi || IsError(sel) || IsError(lt))
        continue;
      if (!IsOrdinal(lt) || !Comparable(sel, lt)) {
        diags_.Report(l.low->loc, DiagId::type_mismatch, quote(sel), quote(lt));
        continue;
      }
      if (lo->ord > hi->ord) {
        diags_.Report(l.low->loc, DiagId::empty_range);
        continue;
      }
      for (const auto &[a, b] : seen)
        if (lo->ord <= b && hi->ord >= a) {
          diags_.Report(l.low->loc, DiagId::duplicate_case_label);
          break;
        }
      seen.emplace_back(lo->ord, hi->ord);
    }
    if (arm.stmt)
      checkStmt(*arm.stmt);
  }
  checkStmts(s.else_stmts);
}

// Whether e (checked) is a variable TP 7 takes for a for loop's control variable (checkFor).
bool Checker::fixedForVariable(const ast::Expr &e) {
  const ExprInfo &i = infoOf(e);
  switch (e.kind) {
  case ast::NodeKind::NameExpr: {
    if (i.ref == RefKind::WithField && i.withBinding >= 0) {
      const WithBinding &b = out_.withBindings[static_cast<std::size_t>(i.withBinding)];
      return !b.readOnly && b.type->kind == TypeKind::Record && b.record &&
             fixedForVariable(*b.record);
    }
    const Symbol *sym = i.symbol;
    if (!sym || (i.ref != RefKind::Variable && i.ref != RefKind::Parameter))
      return false;
    return (sym->kind == Symbol::Kind::Variable && (sym->level == level_ || sym->level == 0)) ||
           (sym->kind == Symbol::Kind::Parameter && sym->mode == Param::Mode::Value &&
            sym->level == level_);
  }
  case ast::NodeKind::FieldExpr: {
    const auto &f = ast::Cast<ast::FieldExpr>(e);
    if (i.ref == RefKind::Variable) // Unit.Name
      return i.symbol && i.symbol->kind == Symbol::Kind::Variable && i.symbol->level == 0;
    return i.ref == RefKind::Field && fixedForVariable(*f.base);
  }
  case ast::NodeKind::IndexExpr: {
    const auto &x = ast::Cast<ast::IndexExpr>(e);
    for (const ast::ExprPtr &ix : x.indices)
      if (!infoOf(*ix).value)
        return false;
    const Type *bt = infoOf(*x.base).type;
    return i.ref == RefKind::Index && bt && bt->kind == TypeKind::Array &&
           fixedForVariable(*x.base);
  }
  case ast::NodeKind::ParenExpr:
    return fixedForVariable(*ast::Cast<ast::ParenExpr>(e).inner);
  default:
    return false;
  }
}

void Checker::checkFor(const ast::ForStmt &s) {
  const Type *vt = checkExpr(*s.var);
  checkExpr(*s.start);
  checkExpr(*s.stop);
  if (IsError(vt))
    return;
  // TP 7's rule: the control variable has a fixed address, one TP's code generator could
  // name directly: a variable of the routine the loop is in (a local, a typed constant, a
  // value parameter) or a global one (of the program or a unit), or a field of one, or an
  // element at a constant index (Free Pascal's TP mode has the same rule: "record fields are
  // also allowed in tp7"); not a var/const parameter, a variable of an enclosing routine, a
  // pointer's target or an element at a variable index. "A simple local variable" is
  // Delphi's rule.
  if (!fixedForVariable(*s.var)) {
    diags_.Report(s.var->loc, DiagId::bad_for_variable);
    return;
  }
  if (!IsOrdinal(vt)) {
    diags_.Report(s.var->loc, DiagId::expected_ordinal_type, quote(vt));
    return;
  }
  checkAssignable(*s.start, vt);
  checkAssignable(*s.stop, vt);
  ++loopDepth_;
  jumpBarriers_.push_back(s.id);
  checkStmt(*s.body);
  jumpBarriers_.pop_back();
  --loopDepth_;
}

bool Checker::rootedInConstParam(const ast::Expr &e) {
  const ExprInfo &i = infoOf(e);
  switch (e.kind) {
  case ast::NodeKind::NameExpr:
    if (i.ref == RefKind::Parameter && i.symbol)
      return i.symbol->mode == Param::Mode::Const || (i.type && i.type->arrayOfConst);
    if (i.ref == RefKind::WithField && i.withBinding >= 0)
      return out_.withBindings[static_cast<std::size_t>(i.withBinding)].readOnly;
    return false;
  case ast::NodeKind::FieldExpr:
    return i.ref == RefKind::Field && rootedInConstParam(*ast::Cast<ast::FieldExpr>(e).base);
  case ast::NodeKind::IndexExpr:
    return rootedInConstParam(*ast::Cast<ast::IndexExpr>(e).base);
  case ast::NodeKind::ParenExpr:
    return rootedInConstParam(*ast::Cast<ast::ParenExpr>(e).inner);
  default:
    return false;
  }
}

void Checker::checkWith(const ast::WithStmt &s) {
  const std::size_t pushed = withStack_.size();
  bool first = true;
  for (const ast::ExprPtr &r : s.records) {
    const Type *t = checkExpr(*r);
    if (IsError(t))
      continue;
    if (t->kind != TypeKind::Record && t->kind != TypeKind::Object) {
      diags_.Report(r->loc, DiagId::with_needs_record, quote(t));
      continue;
    }
    // TP's `with` takes a variable reference; a const parameter (or a part of one) is one,
    // though not assignable: its fields then are not assignable either.
    const bool readOnly = !infoOf(*r).assignable && rootedInConstParam(*r);
    // (not an object: its methods are not const in C++)
    if (!infoOf(*r).assignable && (!readOnly || t->kind == TypeKind::Object)) {
      notSupported(r->loc, "'with' on a value that is not a variable");
      continue;
    }
    WithBinding b;
    b.record = r.get();
    b.type = t;
    b.readOnly = readOnly;
    b.cppName = "with" + std::to_string(++withCounter_);
    out_.withBindings.push_back(b);
    const int index = static_cast<int>(out_.withBindings.size()) - 1;
    if (first)
      out_.withFirstBinding[s.id] = index;
    first = false;
    withStack_.push_back(index);
  }
  jumpBarriers_.push_back(s.id);
  checkStmt(*s.body);
  jumpBarriers_.pop_back();
  withStack_.resize(pushed);
}

} // namespace roopc::sema
