// The Checker's expressions: names (through `with` bindings and nested scopes), literals,
// operators with TP's result types, record fields, array and string indexing, and constant
// folding with TP semantics.
#include <algorithm>

#include "sema/checker.hpp"
#include "sema/pchar.hpp"

namespace roopc::sema {

using diag::DiagId;

namespace {

std::optional<FoldOp> FoldOpOf(ast::BinaryOp op) {
  switch (op) {
  case ast::BinaryOp::Add:
    return FoldOp::Add;
  case ast::BinaryOp::Sub:
    return FoldOp::Sub;
  case ast::BinaryOp::Mul:
    return FoldOp::Mul;
  case ast::BinaryOp::RealDiv:
    return FoldOp::RealDiv;
  case ast::BinaryOp::Div:
    return FoldOp::IntDiv;
  case ast::BinaryOp::Mod:
    return FoldOp::Mod;
  case ast::BinaryOp::And:
    return FoldOp::And;
  case ast::BinaryOp::Or:
    return FoldOp::Or;
  case ast::BinaryOp::Xor:
    return FoldOp::Xor;
  case ast::BinaryOp::Shl:
    return FoldOp::Shl;
  case ast::BinaryOp::Shr:
    return FoldOp::Shr;
  case ast::BinaryOp::Eq:
    return FoldOp::Eq;
  case ast::BinaryOp::Ne:
    return FoldOp::Ne;
  case ast::BinaryOp::Lt:
    return FoldOp::Lt;
  case ast::BinaryOp::Le:
    return FoldOp::Le;
  case ast::BinaryOp::Gt:
    return FoldOp::Gt;
  case ast::BinaryOp::Ge:
    return FoldOp::Ge;
  case ast::BinaryOp::In:
    return std::nullopt;
  }
  return std::nullopt;
}

} // namespace

const Type *Checker::checkExpr(const ast::Expr &e) {
  ExprInfo &info = infoOf(e);
  if (info.type)
    return info.type;
  const Type *t = checkExprInner(e, info);
  ExprInfo &again = infoOf(e); // checking children may have grown the table
  again.type = t ? t : types_.error();
  callIfParameterless(e);
  return infoOf(e).type;
}

std::optional<ConstValue> Checker::constantOf(const ast::Expr &e) {
  const ExprInfo &info = infoOf(e);
  if (info.value)
    return info.value;
  if (!IsError(info.type))
    diags_.Report(e.loc, DiagId::not_constant);
  return std::nullopt;
}

void Checker::checkCondition(const ast::Expr &e) {
  const Type *t = checkExpr(e);
  if (!IsError(t) && !IsBooleanLike(t))
    diags_.Report(e.loc, DiagId::type_mismatch, "'boolean'", quote(t));
}

bool Checker::checkAssignable(const ast::Expr &e, const Type *to, std::string_view context) {
  (void)context;
  ExprInfo &info = infoOf(e);
  const Type *from = info.type ? info.type : checkExpr(e);
  if (IsError(to) || IsError(from))
    return true;
  if (from->kind == TypeKind::Void && from->name.empty()) {
    diags_.Report(e.loc, DiagId::no_value);
    return false;
  }
  Conversion c = AssignConversion(to, from);
  if (c == Conversion::Incompatible)
    c = pcharConversion(e, to, from); // {$X+}: PChar := 'text', PChar := Buf (check_pchar.cpp)
  // array[lo..hi] of char := 'exactly hi-lo+1 characters'
  if (c == Conversion::Incompatible && to->kind == TypeKind::Array && IsCharLike(to->base) &&
      info.value && (info.value->kind == ConstValue::Kind::String || IsCharLike(from))) {
    const std::int64_t len =
        info.value->kind == ConstValue::Kind::String ? static_cast<std::int64_t>(info.value->str.size()) : 1;
    if (len == OrdCount(to->index)) {
      c = Conversion::StringToCharArray;
    } else {
      diags_.Report(e.loc, DiagId::char_array_length, PascalName(to), OrdCount(to->index), len);
      return false;
    }
  }
  if (c == Conversion::Incompatible) {
    diags_.Report(e.loc, DiagId::type_mismatch, quote(to), quote(from));
    return false;
  }
  markPointerConversion(to, from); // (through an untyped pointer: check_observed.cpp)
  ExprInfo &i2 = infoOf(e);
  i2.conversion = c;
  i2.convertedTo = to;
  if (i2.value && i2.value->kind == ConstValue::Kind::Ordinal && IsOrdinal(to) &&
      (i2.value->ord < OrdLow(to) || i2.value->ord > OrdHigh(to))) {
    diags_.Report(e.loc, DiagId::constant_out_of_range, i2.value->ord, PascalName(to));
    return false;
  }
  return true;
}

bool Checker::isFunctionResultName(const Symbol *s) const {
  // (a constructor's boolean result is not assignable: it is false only after Fail)
  return s && s->kind == Symbol::Kind::Routine && s->routine && s->routine->result &&
         !(s->routine->method && s->routine->method->kind == Method::Kind::Constructor) &&
         inRoutineChain(s->routine);
}

const Type *Checker::checkExprInner(const ast::Expr &e, ExprInfo &info) {
  switch (e.kind) {
  case ast::NodeKind::NameExpr:
    return checkName(ast::Cast<ast::NameExpr>(e), info, false);
  case ast::NodeKind::IntLiteral: {
    const auto &lit = ast::Cast<ast::IntLiteral>(e);
    std::int64_t v = static_cast<std::int64_t>(lit.value);
    if (lit.value > 0xFFFFFFFFull || (!lit.hex && lit.value > 2147483647ull)) {
      diags_.Report(e.loc, DiagId::integer_too_large, lit.spelling);
      return types_.error();
    }
    if (lit.hex && v > 2147483647)
      v = WrapTo(IntKind::LongInt, v); // $FFFFFFFF is -1
    const Type *t = types_.integer(ConstantIntKind(v));
    info.value = ConstValue::Ordinal(v, t);
    return t;
  }
  case ast::NodeKind::RealLiteral: {
    const auto &lit = ast::Cast<ast::RealLiteral>(e);
    const Type *t = types_.real(RealKind::Real);
    info.value = ConstValue::Real(lit.value, t);
    return t;
  }
  case ast::NodeKind::StringLiteral: {
    const auto &lit = ast::Cast<ast::StringLiteral>(e);
    if (lit.value.size() == 1) {
      info.value = ConstValue::Ordinal(static_cast<unsigned char>(lit.value[0]),
                                       types_.charType());
      return types_.charType();
    }
    if (lit.value.size() > 255) {
      diags_.Report(e.loc, DiagId::string_too_long);
      return types_.error();
    }
    info.value = ConstValue::String(lit.value, types_.string255());
    return types_.string255();
  }
  case ast::NodeKind::NilLiteral:
    info.value = ConstValue{};
    info.value->kind = ConstValue::Kind::Nil;
    info.value->type = types_.nil();
    return types_.nil();
  case ast::NodeKind::ParenExpr: {
    const auto &p = ast::Cast<ast::ParenExpr>(e);
    const Type *t = checkExpr(*p.inner);
    const ExprInfo &inner = infoOf(*p.inner);
    ExprInfo &self = infoOf(e);
    self.value = inner.value;
    return t;
  }
  case ast::NodeKind::UnaryExpr:
    return checkUnary(ast::Cast<ast::UnaryExpr>(e), info);
  case ast::NodeKind::BinaryExpr:
    return checkBinary(ast::Cast<ast::BinaryExpr>(e), info);
  case ast::NodeKind::FieldExpr:
    return checkField(ast::Cast<ast::FieldExpr>(e), info);
  case ast::NodeKind::IndexExpr:
    return checkIndex(ast::Cast<ast::IndexExpr>(e), info);
  case ast::NodeKind::CallExpr: {
    const auto &c = ast::Cast<ast::CallExpr>(e);
    return checkCall(&c, *c.callee, &c.args, info, false);
  }
  case ast::NodeKind::DerefExpr: {
    const auto &d = ast::Cast<ast::DerefExpr>(e);
    const Type *pt = checkExpr(*d.operand);
    if (IsError(pt))
      return pt;
    if (pt->kind == TypeKind::Pointer && !pt->base) {
      // P^ of an untyped pointer: a variable without a type, as an untyped parameter is; TP
      // takes it for untyped var/const arguments (Move, FillChar, BlockRead, user routines)
      // and in variable typecasts (TBytes(P^)[i])
      ExprInfo &self = infoOf(e);
      self.ref = RefKind::Deref;
      self.assignable = true;
      return untypedType();
    }
    if (pt->kind != TypeKind::Pointer) {
      diags_.Report(e.loc, DiagId::not_a_pointer, quote(pt));
      return types_.error();
    }
    ExprInfo &self = infoOf(e);
    self.ref = RefKind::Deref;
    self.assignable = true;
    return pt->base;
  }
  case ast::NodeKind::FormatExpr:
    diags_.Report(e.loc, DiagId::format_outside_write);
    return types_.error();
  case ast::NodeKind::SetExpr:
    return checkSet(ast::Cast<ast::SetExpr>(e), info);
  case ast::NodeKind::InheritedExpr:
    return checkInherited(ast::Cast<ast::InheritedExpr>(e), nullptr, info);
  case ast::NodeKind::ArrayInit:
  case ast::NodeKind::RecordInit:
    diags_.Report(e.loc, DiagId::structured_constant_here);
    return types_.error();
  case ast::NodeKind::ErrorExpr:
  default:
    return types_.error();
  }
}

const Type *Checker::checkName(const ast::NameExpr &e, ExprInfo &info, bool asCallee) {
  if (&e == resultTarget_) { // F in `F[i] := c` (checkAssign): F's result
    Symbol *sym = routineNamed(e);
    info.ref = RefKind::FunctionResult;
    info.symbol = sym;
    info.routine = sym->routine;
    info.assignable = true;
    return sym->routine->result;
  }
  // Fields of the records of enclosing `with` statements come first, innermost first.
  for (auto it = withStack_.rbegin(); it != withStack_.rend(); ++it) {
    const WithBinding &b = out_.withBindings[static_cast<std::size_t>(*it)];
    if (b.type->kind == TypeKind::Object) {
      if (Member m = findMember(b.type, e.name.name))
        return checkMemberRef(m, e, e.name, info, asCallee, *it);
      continue;
    }
    for (std::size_t i = 0; i < b.type->fields.size(); ++i)
      if (ast::SameName(b.type->fields[i].name, e.name.name)) {
        info.ref = RefKind::WithField;
        info.withBinding = *it;
        info.fieldIndex = static_cast<int>(i);
        info.assignable = !b.readOnly;
        return b.type->fields[i].type;
      }
  }
  Symbol *s = scope_->lookup(e.name.name);
  if (!s) {
    diags_.Report(e.name.loc, DiagId::unknown_identifier, e.name.name);
    return types_.error();
  }
  return checkSymbolRef(s, e, e.name, info, asCallee);
}

Symbol *Checker::qualifiedSymbol(const ast::FieldExpr &e) {
  const auto *base = ast::As<ast::NameExpr>(e.base.get());
  if (!base)
    return nullptr;
  for (int b : withStack_)
    if (withBindingHas(out_.withBindings[static_cast<std::size_t>(b)], base->name.name))
      return nullptr;
  Symbol *m = scope_->lookup(base->name.name);
  if (!m || m->kind != Symbol::Kind::Module || !m->unitScope)
    return nullptr;
  infoOf(*base).symbol = m;
  infoOf(*base).type = types_.voidType();
  return m->unitScope->lookupLocal(e.field.name);
}

const Type *Checker::checkSymbolRef(Symbol *s, const ast::Expr &e, const ast::Ident &name,
                                    ExprInfo &info, bool asCallee) {
  // inside a method: the object's fields and methods, and Self
  if (s->kind == Symbol::Kind::Field ||
      (s->kind == Symbol::Kind::Routine && s->routine && s->routine->method)) {
    if (const Type *obj = currentObject())
      if (Member m = findMember(obj, s->name); m && m.symbol == s)
        return checkMemberRef(m, e, name, info, asCallee, -1);
  }
  for (const Routine *r = routine_; r; r = r->parent)
    if (r->selfSymbol == s) {
      info.symbol = s;
      info.ref = RefKind::SelfRef;
      info.assignable = true;
      return s->type;
    }
  info.symbol = s;
  switch (s->kind) {
  case Symbol::Kind::Constant:
    info.ref = s->type && s->type->kind == TypeKind::Enum ? RefKind::EnumValue : RefKind::Constant;
    if (!IsError(s->type))
      info.value = s->value;
    return s->type;
  case Symbol::Kind::Variable:
    info.ref = RefKind::Variable;
    info.assignable = true;
    return s->type;
  case Symbol::Kind::Parameter:
    info.ref = RefKind::Parameter;
    info.assignable = s->mode != Param::Mode::Const;
    return s->type;
  case Symbol::Kind::TypeName:
    if (asCallee) {
      info.ref = RefKind::TypeName;
      return s->type;
    }
    diags_.Report(name.loc, DiagId::type_not_value, name.name);
    return types_.error();
  case Symbol::Kind::Routine:
    if (asCallee) {
      info.ref = RefKind::RoutineCall;
      info.routine = s->routine;
      return types_.voidType();
    }
    if (procTargetExpr_ == &e && s->routine && !s->routine->method)
      return procValue(s, info, name.loc);
    return checkUserCall(e, s->routine, nullptr, info);
  case Symbol::Kind::Builtin:
    if (asCallee) {
      info.ref = RefKind::BuiltinCall;
      info.builtin = s->builtin;
      return types_.voidType();
    }
    return checkBuiltinCall(e, *s->builtin, nullptr, info, false);
  case Symbol::Kind::Module:
  case Symbol::Kind::Field:
    break;
  }
  diags_.Report(name.loc, DiagId::type_not_value, name.name);
  return types_.error();
}

const Type *Checker::checkUnary(const ast::UnaryExpr &e, ExprInfo &info) {
  if (e.op == ast::UnaryOp::AddressOf)
    return checkAddressOf(*e.operand, info, e.loc);
  const Type *t = checkExpr(*e.operand);
  if (IsError(t))
    return t;
  const auto &operandValue = infoOf(*e.operand).value;
  switch (e.op) {
  case ast::UnaryOp::Plus:
  case ast::UnaryOp::Minus: {
    const Type *r = nullptr;
    if (IsIntegerLike(t)) {
      const IntKind k = IntKindOf(t);
      if (operandValue) {
        // a negated constant has the type of its value: -32768 is an integer
        const std::int64_t v = e.op == ast::UnaryOp::Minus ? -operandValue->ord : operandValue->ord;
        r = types_.integer(ConstantIntKind(v));
        info.value = ConstValue::Ordinal(WrapTo(IntKind::LongInt, v), r);
        return r;
      }
      IntKind rk = IntBits(k) < 16 ? IntKind::Integer : k;
      if (e.op == ast::UnaryOp::Minus && rk == IntKind::Word)
        rk = IntKind::LongInt; // -w needs the sign
      r = types_.integer(rk);
    } else if (IsReal(t)) {
      r = t;
      if (operandValue)
        info.value = ConstValue::Real(
            e.op == ast::UnaryOp::Minus ? -operandValue->asReal() : operandValue->asReal(), r);
    } else {
      diags_.Report(e.loc, DiagId::bad_unary_operand, ast::Spelling(e.op), quote(t));
      return types_.error();
    }
    return r;
  }
  case ast::UnaryOp::Not:
    if (IsBooleanLike(t)) {
      if (operandValue)
        info.value = ConstValue::Ordinal(operandValue->ord ? 0 : 1, types_.boolean());
      return types_.boolean();
    }
    if (IsIntegerLike(t)) {
      const Type *r = types_.integer(IntKindOf(t));
      if (operandValue)
        info.value = ConstValue::Ordinal(WrapTo(r->intKind, ~operandValue->ord), r);
      return r;
    }
    diags_.Report(e.loc, DiagId::bad_unary_operand, "not", quote(t));
    return types_.error();
  case ast::UnaryOp::AddressOf:
    return types_.error(); // checkAddressOf
  }
  return types_.error();
}

// `x = nil` / `nil <> x` (through parentheses): the operand compared with nil.
static const ast::Expr *ComparedWithNil(const ast::BinaryExpr &e) {
  if (e.op != ast::BinaryOp::Eq && e.op != ast::BinaryOp::Ne)
    return nullptr;
  auto isNil = [](const ast::Expr *x) {
    while (const auto *p = ast::As<ast::ParenExpr>(x))
      x = p->inner.get();
    return ast::As<ast::NilLiteral>(x) != nullptr;
  };
  if (isNil(e.rhs.get()))
    return e.lhs.get();
  if (isNil(e.lhs.get()))
    return e.rhs.get();
  return nullptr;
}

const Type *Checker::checkBinary(const ast::BinaryExpr &e, ExprInfo &info) {
  const ast::Expr *savedNil = nilOperand_;
  nilOperand_ = ComparedWithNil(e); // F <> nil: is F assigned (see callIfParameterless)
  const Type *lt = checkExpr(*e.lhs);
  const Type *rt = checkExpr(*e.rhs);
  nilOperand_ = savedNil;
  if (IsError(lt) || IsError(rt))
    return types_.error();
  if (e.op == ast::BinaryOp::In) {
    if (rt->kind != TypeKind::Set || !IsOrdinal(lt) ||
        (rt->base && !Comparable(rt->base, lt))) {
      diags_.Report(e.op_loc, DiagId::bad_operands, "in", quote(lt), quote(rt));
      return types_.error();
    }
    const auto &lv = infoOf(*e.lhs).value;
    const auto &rv = infoOf(*e.rhs).value;
    if (lv && rv && rv->kind == ConstValue::Kind::Set)
      infoOf(e).value = ConstValue::Ordinal(
          std::binary_search(rv->set.begin(), rv->set.end(), lv->ord) ? 1 : 0, types_.boolean());
    return types_.boolean();
  }
  if (lt->kind == TypeKind::Set || rt->kind == TypeKind::Set) {
    const bool both = lt->kind == TypeKind::Set && rt->kind == TypeKind::Set &&
                      (!lt->base || !rt->base || Comparable(lt->base, rt->base));
    switch (e.op) {
    case ast::BinaryOp::Add:
    case ast::BinaryOp::Sub:
    case ast::BinaryOp::Mul:
      if (both)
        return lt->base ? lt : rt;
      break;
    case ast::BinaryOp::Eq:
    case ast::BinaryOp::Ne:
    case ast::BinaryOp::Le:
    case ast::BinaryOp::Ge:
      if (both)
        return types_.boolean();
      break;
    default:
      break;
    }
    diags_.Report(e.op_loc, DiagId::bad_operands, ast::Spelling(e.op), quote(lt), quote(rt));
    return types_.error();
  }
  if (const Type *r = checkPCharBinary(e, lt, rt)) // P + I, P - Q, P < Q (check_pchar.cpp)
    return r;
  if (lt->kind == TypeKind::Pointer || lt->kind == TypeKind::Nil ||
      rt->kind == TypeKind::Pointer || rt->kind == TypeKind::Nil) {
    if ((e.op == ast::BinaryOp::Eq || e.op == ast::BinaryOp::Ne) && Comparable(lt, rt))
      return types_.boolean();
    diags_.Report(e.op_loc, DiagId::bad_operands, ast::Spelling(e.op), quote(lt), quote(rt));
    return types_.error();
  }
  const Type *result = nullptr;
  auto mismatch = [&]() {
    diags_.Report(e.op_loc, DiagId::bad_operands, ast::Spelling(e.op), quote(lt), quote(rt));
    return types_.error();
  };
  auto realResult = [&]() {
    if ((IsReal(lt) && lt->realKind == RealKind::Extended) ||
        (IsReal(rt) && rt->realKind == RealKind::Extended))
      return types_.real(RealKind::Extended);
    return types_.real(RealKind::Real);
  };
  const bool ints = IsIntegerLike(lt) && IsIntegerLike(rt);
  switch (e.op) {
  case ast::BinaryOp::Add:
  case ast::BinaryOp::Sub:
  case ast::BinaryOp::Mul:
    if (ints)
      result = types_.integer(ArithIntKind(IntKindOf(lt), IntKindOf(rt)));
    else if (IsNumeric(lt) && IsNumeric(rt))
      result = realResult();
    else if (e.op == ast::BinaryOp::Add && IsStringValue(lt) && IsStringValue(rt))
      result = types_.string255();
    else
      return mismatch();
    break;
  case ast::BinaryOp::RealDiv:
    if (!IsNumeric(lt) || !IsNumeric(rt))
      return mismatch();
    result = realResult();
    break;
  case ast::BinaryOp::Div:
  case ast::BinaryOp::Mod:
    if (!ints)
      return mismatch();
    result = types_.integer(ArithIntKind(IntKindOf(lt), IntKindOf(rt)));
    break;
  case ast::BinaryOp::And:
  case ast::BinaryOp::Or:
  case ast::BinaryOp::Xor:
    if (IsBooleanLike(lt) && IsBooleanLike(rt))
      result = types_.boolean();
    else if (ints)
      result = types_.integer(CommonIntKind(IntKindOf(lt), IntKindOf(rt)));
    else
      return mismatch();
    break;
  case ast::BinaryOp::Shl:
  case ast::BinaryOp::Shr:
    if (!ints)
      return mismatch();
    result = types_.integer(ArithIntKind(IntKindOf(lt), IntKindOf(lt)));
    break;
  case ast::BinaryOp::Eq:
  case ast::BinaryOp::Ne:
  case ast::BinaryOp::Lt:
  case ast::BinaryOp::Gt:
  case ast::BinaryOp::Le:
  case ast::BinaryOp::Ge:
    if (!Comparable(lt, rt) || lt->kind == TypeKind::Record ||
        (lt->kind == TypeKind::Array && !IsCharArray(lt)) || lt->kind == TypeKind::Object)
      return mismatch();
    result = types_.boolean();
    break;
  case ast::BinaryOp::In:
    return types_.error();
  }
  const auto &lv = infoOf(*e.lhs).value;
  const auto &rv = infoOf(*e.rhs).value;
  if (lv && rv) {
    if ((e.op == ast::BinaryOp::Div || e.op == ast::BinaryOp::Mod ||
         e.op == ast::BinaryOp::RealDiv) &&
        rv->asReal() == 0 && rv->kind != ConstValue::Kind::String) {
      diags_.Report(e.rhs->loc, DiagId::division_by_zero);
      return result;
    }
    if (auto op = FoldOpOf(e.op))
      if (auto v = FoldBinary(*op, *lv, *rv, result))
        infoOf(e).value = *v;
  }
  (void)info;
  return result;
}

const Type *Checker::checkField(const ast::FieldExpr &e, ExprInfo &info) {
  if (const auto *base = ast::As<ast::NameExpr>(e.base.get())) {
    Symbol *m = scope_->lookup(base->name.name);
    if (m && m->kind == Symbol::Kind::Module) {
      Symbol *s = qualifiedSymbol(e);
      if (!s) {
        diags_.Report(e.field.loc, DiagId::unknown_identifier,
                      base->name.name + "." + e.field.name);
        return types_.error();
      }
      return checkSymbolRef(s, e, e.field, info, false);
    }
  }
  if (const auto *bn = ast::As<ast::NameExpr>(e.base.get())) {
    Symbol *ts = scope_->lookup(bn->name.name);
    bool shadowed = false;
    for (int b : withStack_)
      shadowed = shadowed ||
                 withBindingHas(out_.withBindings[static_cast<std::size_t>(b)], bn->name.name);
    if (!shadowed && ts && ts->kind == Symbol::Kind::TypeName && ts->type &&
        ts->type->kind == TypeKind::Object)
      return checkMember(e, nullptr, info, false); // T.M inside a method
  }
  const Type *bt = checkExpr(*e.base);
  if (IsError(bt))
    return bt;
  if (bt->kind == TypeKind::Object)
    return checkMember(e, nullptr, info, false);
  if (bt->kind != TypeKind::Record) {
    diags_.Report(e.field.loc, DiagId::not_a_record, quote(bt), e.field.name);
    return types_.error();
  }
  for (std::size_t i = 0; i < bt->fields.size(); ++i)
    if (ast::SameName(bt->fields[i].name, e.field.name)) {
      ExprInfo &self = infoOf(e);
      self.ref = RefKind::Field;
      self.fieldIndex = static_cast<int>(i);
      self.assignable = infoOf(*e.base).assignable;
      return bt->fields[i].type;
    }
  diags_.Report(e.field.loc, DiagId::unknown_field, PascalName(bt), e.field.name);
  (void)info;
  return types_.error();
}

const Type *Checker::checkIndex(const ast::IndexExpr &e, ExprInfo &info) {
  if (const BuiltinInfo *machine = machineArrayOf(*e.base)) // Mem[seg:ofs], Port[p]
    return checkMachineIndex(e, *machine, info);
  if (e.offset) {
    diags_.Report(e.offset->loc, DiagId::segment_offset_outside_mem);
    checkExpr(*e.offset);
  }
  const Type *cur = checkExpr(*e.base);
  // the TVarRecs of an array of const are the caller's, read only (pas::ConstArgs)
  bool assignable = infoOf(*e.base).assignable && !(cur && cur->arrayOfConst);
  for (const ast::ExprPtr &ix : e.indices) {
    const Type *it = checkExpr(*ix);
    if (IsError(cur) || IsError(it))
      cur = types_.error();
    else if (IsCharPointer(cur) && extendedSyntax(ix->loc)) {
      cur = checkPCharIndex(*ix, it); // P[I] (check_pchar.cpp)
      assignable = true;
    } else if (cur->kind == TypeKind::Array) {
      if (!IsOrdinal(it) || !Comparable(cur->index, it)) {
        diags_.Report(ix->loc, DiagId::type_mismatch, quote(cur->index), quote(it));
        cur = types_.error();
        continue;
      }
      const auto &v = infoOf(*ix).value;
      if (v && (v->ord < OrdLow(cur->index) || v->ord > OrdHigh(cur->index)))
        diags_.Report(ix->loc, DiagId::constant_out_of_range, v->ord, PascalName(cur->index));
      cur = cur->base;
    } else if (cur->kind == TypeKind::String) {
      if (!IsIntegerLike(it)) {
        diags_.Report(ix->loc, DiagId::type_mismatch, "'integer'", quote(it));
        cur = types_.error();
        continue;
      }
      const auto &v = infoOf(*ix).value;
      if (v && (v->ord < 0 || v->ord > cur->maxLen))
        diags_.Report(ix->loc, DiagId::constant_out_of_range, v->ord,
                      "0.." + std::to_string(cur->maxLen));
      cur = types_.charType();
    } else {
      if (ix.get() != e.indices.front().get())
        diags_.Report(ix->loc, DiagId::too_many_indexes, quote(infoOf(*e.base).type), quote(cur));
      else
        diags_.Report(ix->loc, DiagId::not_an_array, quote(cur));
      cur = types_.error();
    }
  }
  ExprInfo &self = infoOf(e);
  self.ref = RefKind::Index;
  self.assignable = assignable;
  (void)info;
  return cur;
}

const Type *Checker::checkSet(const ast::SetExpr &e, ExprInfo &info) {
  (void)info;
  const Type *elem = nullptr;
  bool constant = true, bad = false;
  std::vector<std::int64_t> members;
  for (const ast::SetElement &el : e.elements) {
    for (const ast::Expr *x : {el.low.get(), el.high.get()}) {
      if (!x)
        continue;
      const Type *t = checkExpr(*x);
      if (IsError(t)) {
        bad = true;
        continue;
      }
      if (!IsOrdinal(t)) {
        diags_.Report(x->loc, DiagId::bad_set_element, quote(t));
        bad = true;
        continue;
      }
      if (elem && !Comparable(elem, t)) {
        diags_.Report(x->loc, DiagId::type_mismatch, quote(elem), quote(t));
        bad = true;
        continue;
      }
      if (!elem)
        elem = t;
      const auto &v = infoOf(*x).value;
      if (!v)
        constant = false;
      else if (v->ord < 0 || v->ord > 255) {
        diags_.Report(x->loc, DiagId::constant_out_of_range, v->ord, "0..255");
        bad = true;
      }
    }
    if (constant && !bad) {
      const auto &lo = infoOf(*el.low).value;
      const auto &hi = el.high ? infoOf(*el.high).value : lo;
      if (lo && hi)
        for (std::int64_t v = lo->ord; v <= hi->ord; ++v)
          members.push_back(v);
    }
  }
  if (bad)
    return types_.error();
  Type *empty = nullptr;
  const Type *r = elem ? setOf(elem) : (empty = types_.make(TypeKind::Set));
  (void)empty;
  if (constant) {
    ConstValue v;
    v.kind = ConstValue::Kind::Set;
    v.type = r;
    std::sort(members.begin(), members.end());
    members.erase(std::unique(members.begin(), members.end()), members.end());
    v.set = std::move(members);
    infoOf(e).value = v;
  }
  return r;
}

} // namespace roopc::sema
