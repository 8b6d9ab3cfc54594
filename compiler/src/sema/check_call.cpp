// The Checker's calls: user procedures and functions (value, var and const parameters), the
// standard routines of builtins.def (Write/Read items with :w:d formats, Inc/Dec variables,
// constant folding of Ord/Chr/Succ/Pred/...), and ordinal typecasts T(x).
#include <cctype>
#include <cmath>

#include "sema/checker.hpp"

namespace roopc::sema {

using diag::DiagId;

void Checker::noteCall(Routine *r) {
  if (r && r->level > 1 && (!r->defined || inRoutineChain(r)))
    r->calledBeforeDefined = true;
}

const Type *Checker::checkCall(const ast::CallExpr *call, const ast::Expr &callee,
                               const std::vector<ast::ExprPtr> *args, ExprInfo &info,
                               bool statement) {
  (void)call;
  if (const auto *name = ast::As<ast::NameExpr>(&callee)) {
    ExprInfo &ci = infoOf(callee);
    const Type *ct = checkName(*name, ci, true);
    ci.type = ct;
    if (IsError(ct))
      return ct;
    switch (ci.ref) {
    case RefKind::RoutineCall:
      return checkUserCall(callee, ci.routine, args, info);
    case RefKind::MethodCall: {
      const int withBinding = ci.withBinding;
      const Type *r = checkMethodArgs(callee, *ci.method, args, info);
      info.withBinding = withBinding;
      return r;
    }
    case RefKind::BuiltinCall:
      return checkBuiltinCall(callee, *ci.builtin, args, info, statement);
    case RefKind::TypeName:
      if (!args) {
        diags_.Report(callee.loc, DiagId::type_not_value, name->name.name);
        return types_.error();
      }
      return checkTypecast(callee, ct, *args, info);
    default:
      if (ct->kind == TypeKind::Procedural)
        return checkProcVarCall(callee, ct, args, info);
      diags_.Report(callee.loc, DiagId::not_callable, name->name.name);
      return types_.error();
    }
  }
  if (const auto *fe = ast::As<ast::FieldExpr>(&callee)) {
    Symbol *s = qualifiedSymbol(*fe);
    if (!s)
      if (const auto *base = ast::As<ast::NameExpr>(fe->base.get()))
        if (const ExprInfo &bi = infoOf(*base); bi.symbol && bi.symbol->kind == Symbol::Kind::Module) {
          // Unit.Name where the unit has no Name
          diags_.Report(fe->field.loc, DiagId::unknown_identifier,
                        base->name.name + "." + fe->field.name);
          if (args)
            for (const ast::ExprPtr &a : *args)
              checkExpr(*a);
          return types_.error();
        }
    if (!s && procFieldCallee(*fe)) {
      // Rec.Handler(x), P^.OnEvent(x), Obj.Callback: a field of a procedural type, called
      const ast::Expr *savedNoCall = noProcCall_;
      noProcCall_ = &callee;
      const Type *ct = checkExpr(callee);
      noProcCall_ = savedNoCall;
      if (IsError(ct))
        return ct;
      if (ct->kind == TypeKind::Procedural)
        return checkProcVarCall(callee, ct, args, info);
      diags_.Report(callee.loc, DiagId::not_callable, fe->field.name);
      return types_.error();
    }
    if (!s) {
      // a method call: receiver.M(...) or T.M(...)
      const Type *r = checkMember(*fe, args, info, true);
      if (args) {
        ExprInfo &ci = infoOf(callee);
        ci.ref = info.ref;
        ci.symbol = info.symbol;
        ci.routine = info.routine;
        ci.method = info.method;
        ci.staticOwner = info.staticOwner;
        ci.type = types_.voidType();
      }
      if (!IsError(r) && info.ref != RefKind::MethodCall) {
        diags_.Report(callee.loc, DiagId::not_callable, fe->field.name);
        return types_.error();
      }
      return r;
    }
    ExprInfo &ci = infoOf(callee);
    const Type *ct = checkSymbolRef(s, callee, fe->field, ci, true);
    ci.type = ct;
    if (IsError(ct))
      return ct;
    switch (ci.ref) {
    case RefKind::RoutineCall:
      return checkUserCall(callee, ci.routine, args, info);
    case RefKind::BuiltinCall:
      return checkBuiltinCall(callee, *ci.builtin, args, info, statement);
    case RefKind::TypeName:
      if (args)
        return checkTypecast(callee, ct, *args, info);
      break;
    default:
      if (ct->kind == TypeKind::Procedural) // Unit.Handler(x): a unit's procedural variable
        return checkProcVarCall(callee, ct, args, info);
      break;
    }
    diags_.Report(callee.loc, DiagId::not_callable, fe->field.name);
    return types_.error();
  }
  if (const auto *ie = ast::As<ast::InheritedExpr>(&callee))
    return checkInherited(*ie, args, info);
  const ast::Expr *savedNoCall = noProcCall_;
  noProcCall_ = &callee; // the procedural value called with the arguments that follow
  const Type *ct = checkExpr(callee);
  noProcCall_ = savedNoCall;
  if (IsError(ct))
    return ct;
  if (ct->kind == TypeKind::Procedural)
    return checkProcVarCall(callee, ct, args, info); // Ops[i](1, 2), P^(x), GetOp(1)(2, 3)
  diags_.Report(callee.loc, DiagId::not_callable_expr);
  return types_.error();
}

// Whether base.field names a field (not a method) of a record or object value: then a call
// of it calls the procedural value it holds. A type or unit name as the base is not a value.
bool Checker::procFieldCallee(const ast::FieldExpr &fe) {
  if (const auto *bn = ast::As<ast::NameExpr>(fe.base.get())) {
    bool shadowed = false;
    for (int b : withStack_)
      shadowed = shadowed ||
                 withBindingHas(out_.withBindings[static_cast<std::size_t>(b)], bn->name.name);
    Symbol *bs = shadowed ? nullptr : scope_->lookup(bn->name.name);
    if (bs && (bs->kind == Symbol::Kind::TypeName || bs->kind == Symbol::Kind::Module))
      return false;
  }
  const Type *bt = checkExpr(*fe.base);
  if (bt->kind == TypeKind::Record)
    return true;
  if (bt->kind == TypeKind::Object) {
    Member m = findMember(bt, fe.field.name);
    return m && !m.method;
  }
  return false;
}

const Type *Checker::checkUserCall(const ast::Expr &callee, Routine *r,
                                   const std::vector<ast::ExprPtr> *args, ExprInfo &info) {
  noteCall(r);
  if (r->interrupt)
    diags_.Report(callee.loc, DiagId::interrupt_called, r->name);
  const std::size_t n = args ? args->size() : 0;
  if (n != r->params.size()) {
    const std::size_t want = r->params.size();
    diags_.Report(callee.loc, DiagId::wrong_arg_count, r->name,
                  std::to_string(want) + (want == 1 ? " argument" : " arguments"), n);
    if (args)
      for (const ast::ExprPtr &a : *args)
        checkExpr(*a);
    return r->result ? r->result : types_.voidType();
  }
  const bool savedAnyVarString = anyVarString_;
  anyVarString_ = r->symbol && builtinUnits_.count(Lower(r->symbol->unit)) != 0;
  for (std::size_t i = 0; i < n; ++i)
    checkArgument(*(*args)[i], r->params[i], i, r->name);
  anyVarString_ = savedAnyVarString;
  if (r->linkedBgiFile) // code of an object file ({$L}): check.cpp
    diags_.Report(callee.loc, DiagId::object_code_call, r->name);
  info.ref = RefKind::RoutineCall;
  info.routine = r;
  return r->result ? r->result : types_.voidType();
}

namespace {

std::optional<ConstValue> FoldBuiltin(Builtin id, const std::vector<const ConstValue *> &v,
                                      const Type *result) {
  for (const ConstValue *c : v)
    if (!c)
      return std::nullopt;
  switch (id) {
  case Builtin::Ord:
    if (v[0]->kind == ConstValue::Kind::Ordinal)
      return ConstValue::Ordinal(v[0]->ord, result);
    return std::nullopt;
  case Builtin::Chr:
    return ConstValue::Ordinal(v[0]->ord & 0xFF, result);
  case Builtin::Succ:
  case Builtin::Pred: {
    const std::int64_t x = v[0]->ord + (id == Builtin::Succ ? 1 : -1);
    if (x < OrdLow(result) || x > OrdHigh(result))
      return std::nullopt;
    return ConstValue::Ordinal(x, result);
  }
  case Builtin::Odd:
    return ConstValue::Ordinal(v[0]->ord & 1 ? 1 : 0, result);
  case Builtin::Hi:
    return ConstValue::Ordinal((v[0]->ord >> 8) & 0xFF, result);
  case Builtin::Lo:
    return ConstValue::Ordinal(v[0]->ord & 0xFF, result);
  case Builtin::Swap: {
    const std::int64_t x = v[0]->ord;
    const std::int64_t swapped = (x & ~0xFFFFLL) | ((x & 0xFF) << 8) | ((x >> 8) & 0xFF);
    return ConstValue::Ordinal(WrapTo(result->intKind, swapped), result);
  }
  case Builtin::Abs:
    if (v[0]->kind == ConstValue::Kind::Real)
      return ConstValue::Real(std::fabs(v[0]->real), result);
    return ConstValue::Ordinal(WrapTo(result->intKind, v[0]->ord < 0 ? -v[0]->ord : v[0]->ord),
                               result);
  case Builtin::Sqr:
    if (v[0]->kind == ConstValue::Kind::Real)
      return ConstValue::Real(v[0]->real * v[0]->real, result);
    return ConstValue::Ordinal(WrapTo(result->intKind, v[0]->ord * v[0]->ord), result);
  case Builtin::Length:
    if (v[0]->kind == ConstValue::Kind::String)
      return ConstValue::Ordinal(static_cast<std::int64_t>(v[0]->str.size()), result);
    return ConstValue::Ordinal(1, result);
  case Builtin::UpCase:
    return ConstValue::Ordinal(std::toupper(static_cast<int>(v[0]->ord & 0xFF)), result);
  case Builtin::Trunc:
  case Builtin::Round: {
    const double x = v[0]->asReal();
    const double r = id == Builtin::Trunc ? std::trunc(x) : std::round(x); // halves away from 0
    if (r < -2147483648.0 || r > 2147483647.0)
      return std::nullopt;
    return ConstValue::Ordinal(static_cast<std::int64_t>(r), result);
  }
  default:
    return std::nullopt;
  }
}

} // namespace

const Type *Checker::checkBuiltinCall(const ast::Expr &callee, const BuiltinInfo &b,
                                      const std::vector<ast::ExprPtr> *args, ExprInfo &info,
                                      bool statement) {
  const bool functionNew = b.id == Builtin::New && args && !args->empty();
  if (!b.isFunction && !statement && !functionNew) {
    diags_.Report(callee.loc, DiagId::procedure_in_expression, b.name);
    if (args)
      for (const ast::ExprPtr &a : *args)
        checkExpr(*a);
    return types_.error();
  }
  if (b.shape == BuiltinShape::HighLow)
    return checkHighLow(callee, b, args, info);
  // Ofs(TypeOf(T)^): the VMT identity word, whatever Ofs does otherwise (check_code_address.cpp)
  if (b.id == Builtin::Ofs && args)
    if (const Type *t = checkVmtOffset(callee, *args, info))
      return t;
  if (b.shape == BuiltinShape::SizeOfShape || b.shape == BuiltinShape::AddrShape ||
      b.shape == BuiltinShape::Unsupported)
    return checkSystemBuiltin(callee, b, args, info);
  if (b.shape == BuiltinShape::TypeOfShape)
    return checkTypeOf(callee, args, info);
  if (b.shape == BuiltinShape::MachineShape)
    return checkMachineBuiltin(callee, b, args, info);
  if (b.shape == BuiltinShape::NewDispose && args) {
    bool handled = false;
    const Type *t = checkNewDispose(callee, b, *args, info, statement, handled);
    if (handled)
      return t;
  }
  if (b.id == Builtin::Fail &&
      !(routine_ && routine_->method && routine_->method->kind == Method::Kind::Constructor))
    diags_.Report(callee.loc, DiagId::fail_outside_constructor);
  if (b.shape == BuiltinShape::LoopControl && loopDepth_ == 0)
    diags_.Report(callee.loc, DiagId::outside_loop, b.name);
  std::vector<const Type *> argTypes;
  std::vector<const ConstValue *> argValues;
  const bool isWrite = b.shape == BuiltinShape::WriteArgs;
  const bool isStr = b.shape == BuiltinShape::StrProc;
  if (args) {
    for (std::size_t i = 0; i < args->size(); ++i) {
      const ast::Expr &a = *(*args)[i];
      if (const auto *f = ast::As<ast::FormatExpr>(&a)) {
        const Type *vt = checkExpr(*f->value);
        ExprInfo &fi = infoOf(a);
        fi.ref = RefKind::Format;
        fi.type = vt;
        if (!isWrite && !(isStr && i == 0)) {
          diags_.Report(a.loc, DiagId::format_outside_write);
        } else {
          const Type *wt = checkExpr(*f->width);
          if (!IsError(wt) && !IsIntegerLike(wt))
            diags_.Report(f->width->loc, DiagId::type_mismatch, "'integer'", quote(wt));
          if (f->decimals) {
            const Type *dt = checkExpr(*f->decimals);
            if (!IsError(dt) && !IsIntegerLike(dt))
              diags_.Report(f->decimals->loc, DiagId::type_mismatch, "'integer'", quote(dt));
            if (!IsError(vt) && !IsReal(vt))
              diags_.Report(f->decimals->loc, DiagId::decimals_need_real, quote(vt));
          }
        }
        argTypes.push_back(vt);
        argValues.push_back(nullptr);
        continue;
      }
      const ast::Expr *savedNoCall = noProcCall_;
      if (BuiltinArgIsVar(b, static_cast<int>(i)) || b.id == Builtin::Assigned)
        noProcCall_ = &a; // FillChar(F, ...), Assigned(F): the variable F, not its result
      const Type *t = checkExpr(a);
      noProcCall_ = savedNoCall;
      argTypes.push_back(t);
      const ExprInfo &ai = infoOf(a);
      argValues.push_back(ai.value ? &*ai.value : nullptr);
      // Dispose(PItem(Item)): a typecast of a pointer variable is one too (TP's variable
      // typecast), as Turbo Vision's FreeItem overrides write it
      const auto *cast = ast::As<ast::CallExpr>(&a);
      const bool castVariable = b.id == Builtin::Dispose && cast && ai.ref == RefKind::Typecast &&
                                cast->args.size() == 1 && infoOf(*cast->args[0]).assignable;
      if (BuiltinArgIsVar(b, static_cast<int>(i)) && !IsError(t) && !ai.assignable &&
          !castVariable) {
        if (isPortElement(a))
          diags_.Report(a.loc, DiagId::port_var_arg, ai.builtin->name);
        else
          diags_.Report(a.loc, DiagId::var_arg_not_variable, i + 1, b.name);
      }
      // FillChar, Move, BlockRead, BlockWrite see the bytes of their buffers
      if ((b.shape == BuiltinShape::FillCharShape && i == 0) ||
          (b.shape == BuiltinShape::MoveShape && i <= 1) ||
          (b.shape == BuiltinShape::BlockShape && i == 1))
        markAddressed(a);
      // GetMem(p, n): p^ is as many bytes as the program says
      if (b.shape == BuiltinShape::GetMemShape && i == 0 && t && t->kind == TypeKind::Pointer)
        markObserved(t->base);
    }
  }
  if (args)
    pcharBuiltinArgs(b, *args, argTypes); // {$X+}: null-terminated strings (check_pchar.cpp)
  BuiltinCheck c = CheckBuiltinCall(b, argTypes, types_);
  if (!c.message.empty()) {
    SourceLoc loc = callee.loc;
    if (c.badArg >= 0 && args && static_cast<std::size_t>(c.badArg) < args->size())
      loc = (*args)[static_cast<std::size_t>(c.badArg)]->loc;
    diags_.Report(loc, DiagId::bad_builtin_call, c.message);
  }
  ExprInfo &self = info;
  self.ref = RefKind::BuiltinCall;
  self.builtin = &b;
  if (b.isFunction && !IsError(c.result) && args && !args->empty())
    if (auto v = FoldBuiltin(b.id, argValues, c.result))
      self.value = *v;
  return c.result;
}

const Type *Checker::checkHighLow(const ast::Expr &callee, const BuiltinInfo &b,
                                  const std::vector<ast::ExprPtr> *args, ExprInfo &info) {
  info.ref = RefKind::BuiltinCall;
  info.builtin = &b;
  if (!args || args->size() != 1) {
    diags_.Report(callee.loc, DiagId::bad_builtin_call,
                  std::string("'") + b.name + "' expects 1 argument");
    return types_.error();
  }
  const ast::Expr &a = *(*args)[0];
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
  if (!t)
    t = checkExpr(a);
  if (IsError(t))
    return types_.error();
  const bool high = b.id == Builtin::High;
  if (IsOrdinal(t)) {
    const Type *r = IsIntegerLike(t) ? types_.integer(IntKindOf(t)) : OrdinalBase(t);
    if (t->kind == TypeKind::Subrange && !IsIntegerLike(t))
      r = OrdinalBase(t);
    info.value = ConstValue::Ordinal(high ? OrdHigh(t) : OrdLow(t), r);
    return r;
  }
  if (t->kind == TypeKind::Array && t->openArray) {
    // an open array parameter: Low is 0, High its element count - 1 (known at run time)
    const Type *r = types_.integer(IntKind::Integer);
    if (!high)
      info.value = ConstValue::Ordinal(0, r);
    return r;
  }
  if (t->kind == TypeKind::Array) {
    const Type *ix = t->index;
    const Type *r = IsIntegerLike(ix) ? types_.integer(IntKindOf(ix)) : OrdinalBase(ix);
    info.value = ConstValue::Ordinal(high ? OrdHigh(ix) : OrdLow(ix), r);
    return r;
  }
  if (t->kind == TypeKind::String) {
    const Type *r = types_.integer(IntKind::Integer);
    info.value = ConstValue::Ordinal(high ? t->maxLen : 0, r);
    return r;
  }
  diags_.Report(a.loc, DiagId::type_mismatch, "an ordinal type, array or string", quote(t));
  return types_.error();
}

const Type *Checker::checkTypecast(const ast::Expr &callee, const Type *target,
                                   const std::vector<ast::ExprPtr> &args, ExprInfo &info) {
  for (const ast::ExprPtr &a : args)
    checkExpr(*a);
  if (args.size() != 1) {
    diags_.Report(callee.loc, DiagId::typecast_one_arg, PascalName(target));
    return types_.error();
  }
  const Type *from = infoOf(*args[0]).type;
  if (IsError(from) || IsError(target))
    return types_.error();
  if (!IsOrdinal(target) || !IsOrdinal(from))
    return checkOtherTypecast(callee, target, *args[0], info);
  info.ref = RefKind::Typecast;
  if (const auto &v = infoOf(*args[0]).value) {
    std::int64_t x = v->ord;
    if (IsIntegerLike(target))
      x = WrapTo(IntKindOf(target), x);
    else if (OrdCount(target) > 0 && OrdHigh(target) < 256)
      x &= 0xFF;
    info.value = ConstValue::Ordinal(x, target);
  }
  return target;
}

} // namespace roopc::sema
