// The DOS machine in the language (docs/codegen.md, "The DOS machine"): `absolute` variables,
// the predefined arrays Mem, MemW, MemL (Mem[segment:offset]) and Port, PortW (Port[port]),
// Seg, Ofs, Ptr, CSeg, DSeg, SSeg, SPtr, PrefixSeg, and interrupt procedures. TP 7's rules:
// - `var X: T absolute Seg:Ofs` takes two constants in 0..$FFFF; `var X: T absolute V` a
//   variable or parameter identifier (possibly Unit.V), not a typed constant; sizes are not
//   compared (an array may overlay a byte, as TP allows);
// - Mem elements are variables (assignable, passable as var and untyped parameters); Port
//   elements may be read and assigned but not passed as variables; a Port access warns that
//   a native executable has no I/O ports;
// - Seg(X) and Ofs(X) take a variable or a routine; Ptr(Seg, Ofs) is an untyped pointer;
//   PrefixSeg is a Word variable;
// - an interrupt procedure is a procedure at the outermost level whose parameters, if any,
//   are the register pseudo-parameters Flags, CS, IP, AX, BX, CX, DX, SI, DI, DS, ES, BP of
//   type Word in that order, leading ones left out; it is not called, only installed with
//   SetIntVec (its address, @P).
#include "sema/checker.hpp"

namespace roopc::sema {

using diag::DiagId;

namespace {

constexpr const char *kRegisterNames[] = {"Flags", "CS", "IP", "AX", "BX", "CX",
                                          "DX",    "SI", "DI", "DS", "ES", "BP"};

bool IsMemory(Builtin id) { return id == Builtin::Mem || id == Builtin::MemW || id == Builtin::MemL; }
bool IsPort(Builtin id) { return id == Builtin::Port || id == Builtin::PortW; }

} // namespace

// `absolute` of a variable declaration (before its names are declared, so that `absolute X`
// cannot name one of them).
bool Checker::checkAbsolute(const ast::VarDecl &d, AbsoluteAt &at) {
  if (d.absolute_offset) {
    const ast::Expr *parts[2] = {d.absolute.get(), d.absolute_offset.get()};
    std::uint16_t values[2] = {0, 0};
    for (int i = 0; i < 2; ++i) {
      const Type *t = checkExpr(*parts[i]);
      if (IsError(t))
        return false;
      std::optional<ConstValue> v = constantOf(*parts[i]);
      if (!v)
        return false;
      if (v->kind != ConstValue::Kind::Ordinal || !IsIntegerLike(t)) {
        diags_.Report(parts[i]->loc, DiagId::type_mismatch, "'word'", quote(t));
        return false;
      }
      if (v->ord < 0 || v->ord > 0xFFFF) {
        diags_.Report(parts[i]->loc, DiagId::absolute_address_range, i == 0 ? "the segment" : "the offset",
                      v->ord);
        return false;
      }
      values[i] = static_cast<std::uint16_t>(v->ord);
    }
    at.segment = values[0];
    at.offset = values[1];
    return true;
  }
  const ast::Expr &x = *d.absolute;
  Symbol *s = nullptr;
  if (const auto *n = ast::As<ast::NameExpr>(&x))
    s = scope_->lookup(n->name.name);
  else if (const auto *f = ast::As<ast::FieldExpr>(&x))
    s = qualifiedSymbol(*f);
  if (!s) {
    if (ast::As<ast::NameExpr>(&x)) {
      checkExpr(x); // unknown identifier
      return false;
    }
    diags_.Report(x.loc, DiagId::absolute_target);
    return false;
  }
  if (s->kind == Symbol::Kind::Variable && s->typedConstant) {
    diags_.Report(x.loc, DiagId::absolute_typed_constant, s->name);
    return false;
  }
  if (s->kind != Symbol::Kind::Variable && s->kind != Symbol::Kind::Parameter) {
    diags_.Report(x.loc, DiagId::absolute_target);
    return false;
  }
  if (IsError(checkExpr(x)))
    return false;
  markAddressed(x); // its bytes are seen through the other variable: TP's layout
  at.variable = &x;
  return true;
}

const BuiltinInfo *Checker::machineArrayOf(const ast::Expr &base) {
  const auto *n = ast::As<ast::NameExpr>(&base);
  if (!n)
    return nullptr;
  for (int b : withStack_)
    if (withBindingHas(out_.withBindings[static_cast<std::size_t>(b)], n->name.name))
      return nullptr;
  Symbol *s = scope_->lookup(n->name.name);
  if (!s || s->kind != Symbol::Kind::Builtin || !s->builtin)
    return nullptr;
  return IsMemory(s->builtin->id) || IsPort(s->builtin->id) ? s->builtin : nullptr;
}

bool Checker::isPortElement(const ast::Expr &e) {
  const ExprInfo &i = infoOf(e);
  return i.ref == RefKind::Index && i.builtin && IsPort(i.builtin->id);
}

// Mem[seg:ofs], MemW[...], MemL[...], Port[p], PortW[p].
const Type *Checker::checkMachineIndex(const ast::IndexExpr &e, const BuiltinInfo &b,
                                       ExprInfo &info) {
  ExprInfo &base = infoOf(*e.base);
  base.ref = RefKind::BuiltinCall;
  base.builtin = &b;
  base.type = types_.voidType();
  info.ref = RefKind::Index;
  info.builtin = &b;
  bool ok = true;
  const bool memory = IsMemory(b.id);
  if (e.indices.size() != 1 || (memory != (e.offset != nullptr))) {
    diags_.Report(e.loc, memory ? DiagId::memory_index_form : DiagId::port_array_needs_index,
                  b.name);
    ok = false;
  }
  for (const ast::ExprPtr &ix : e.indices) {
    const Type *t = checkExpr(*ix);
    if (!IsError(t) && !IsIntegerLike(t)) {
      diags_.Report(ix->loc, DiagId::type_mismatch, "'word'", quote(t));
      ok = false;
    }
  }
  if (e.offset) {
    const Type *t = checkExpr(*e.offset);
    if (!IsError(t) && !IsIntegerLike(t)) {
      diags_.Report(e.offset->loc, DiagId::type_mismatch, "'word'", quote(t));
      ok = false;
    }
  }
  if (!ok)
    return types_.error();
  if (!memory)
    diags_.Report(e.loc, DiagId::port_access, b.name);
  // Mem elements are variables; a Port element is assigned or read only (isPortElement).
  info.assignable = memory;
  switch (b.id) {
  case Builtin::Mem:
  case Builtin::Port:
    return types_.integer(IntKind::Byte);
  case Builtin::MemW:
  case Builtin::PortW:
    return types_.integer(IntKind::Word);
  default:
    return types_.integer(IntKind::LongInt);
  }
}

// Special argument shapes of Seg and Ofs, recognised before the general rule. Helper objects
// puts Ofs(TypeOf(T)^) here (the identity word of a VMT, as TP's stream registrations use it);
// true when the argument was one, with `result` its type.
bool Checker::segOfsSpecialForm(const BuiltinInfo &b, const ast::Expr &arg, ExprInfo &info,
                                const Type *&result) {
  (void)b;
  (void)arg;
  (void)info;
  (void)result;
  return false;
}

const Type *Checker::checkMachineBuiltin(const ast::Expr &callee, const BuiltinInfo &b,
                                         const std::vector<ast::ExprPtr> *args, ExprInfo &info) {
  info.ref = RefKind::BuiltinCall;
  info.builtin = &b;
  auto checkArgs = [&] {
    if (args)
      for (const ast::ExprPtr &a : *args)
        checkExpr(*a);
  };
  if (IsMemory(b.id) || IsPort(b.id)) {
    diags_.Report(callee.loc,
                  IsMemory(b.id) ? DiagId::memory_array_needs_index : DiagId::port_array_needs_index,
                  b.name);
    checkArgs();
    return types_.error();
  }
  const std::size_t n = args ? args->size() : 0;
  if (static_cast<int>(n) < b.minArgs || static_cast<int>(n) > b.maxArgs) {
    diags_.Report(callee.loc, DiagId::bad_builtin_call,
                  b.maxArgs == 0 ? std::string("'") + b.name + "' takes no arguments"
                                 : std::string("'") + b.name + "' expects " +
                                       std::to_string(b.minArgs) +
                                       (b.minArgs == 1 ? " argument" : " arguments"));
    checkArgs();
    return types_.error();
  }
  const Type *word = types_.integer(IntKind::Word);
  switch (b.id) {
  case Builtin::Seg:
  case Builtin::Ofs: {
    const ast::Expr &a = *(*args)[0];
    const Type *special = nullptr;
    if (segOfsSpecialForm(b, a, info, special))
      return special;
    // a routine's name: its address (as @P); anything else must be a variable
    Symbol *s = nullptr;
    if (const auto *n = ast::As<ast::NameExpr>(&a))
      s = scope_->lookup(n->name.name);
    else if (const auto *f = ast::As<ast::FieldExpr>(&a))
      s = qualifiedSymbol(*f);
    if (s && s->kind == Symbol::Kind::Routine) {
      ExprInfo scratch;
      const Type *t = checkAddressOf(a, scratch, a.loc);
      return IsError(t) ? t : word;
    }
    const ast::Expr *savedNoCall = noProcCall_;
    noProcCall_ = &a;
    const Type *t = checkExpr(a);
    noProcCall_ = savedNoCall;
    if (IsError(t))
      return t;
    const ExprInfo &ai = infoOf(a);
    if (!ai.assignable && ai.ref != RefKind::Parameter && ai.ref != RefKind::Variable) {
      diags_.Report(a.loc, DiagId::segment_needs_variable, b.name);
      return types_.error();
    }
    markAddressed(a); // Ptr(Seg(X), Ofs(X)) reaches its bytes
    return word;
  }
  case Builtin::Ptr: {
    bool ok = true;
    for (const ast::ExprPtr &a : *args) {
      const Type *t = checkExpr(*a);
      if (!IsError(t) && !IsIntegerLike(t)) {
        diags_.Report(a->loc, DiagId::type_mismatch, "'word'", quote(t));
        ok = false;
      }
    }
    return ok ? types_.untypedPointer() : types_.error();
  }
  case Builtin::PrefixSeg:
    info.assignable = true; // a System variable
    return word;
  default: // CSeg, DSeg, SSeg, SPtr
    return word;
  }
}

void Checker::checkInterruptHeading(const ast::RoutineDecl &d, Routine *r) {
  const ast::RoutineHeading &h = d.heading;
  r->interrupt = true;
  out_.hasInterruptProcedures = true;
  if (h.kind != ast::RoutineKind::Procedure || !h.object_name.empty() || r->level > 1) {
    diags_.Report(h.loc, DiagId::interrupt_not_procedure);
    return;
  }
  // The parameters are the tail of the register list, each a value parameter of type Word.
  constexpr std::size_t kRegisters = sizeof kRegisterNames / sizeof kRegisterNames[0];
  const std::size_t n = r->params.size();
  if (n == 0)
    return;
  SourceLoc where = h.params.empty() ? h.name.loc : h.params.front().loc;
  if (n > kRegisters) {
    diags_.Report(where, DiagId::interrupt_params, r->params[kRegisters].name);
    return;
  }
  const Type *word = types_.integer(IntKind::Word);
  for (std::size_t i = 0; i < n; ++i) {
    const Param &p = r->params[i];
    const char *expected = kRegisterNames[kRegisters - n + i];
    if (!ast::SameName(p.name, expected) || p.mode != Param::Mode::Value || !p.type ||
        !SameType(p.type, word)) {
      diags_.Report(where, DiagId::interrupt_params, p.name);
      return;
    }
  }
}

} // namespace roopc::sema
