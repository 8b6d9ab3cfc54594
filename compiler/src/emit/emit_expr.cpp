// The Emitter's expressions. TP computes integer + - * in the operands' common type (16 bits
// for integer and word); C++ promotes to int, so where the value is observed the emitter
// narrows (`pas::integer(i * j)`), and where the consumer narrows anyway (assignment to a
// 16-bit variable, an operand of another 16-bit + - *) it leaves the cast out.
#include <cmath>
#include <cstdio>

#include "emit/emitter.hpp"
#include "sema/pchar.hpp"

namespace roopc::emit {

using namespace roopc::sema;

namespace {

bool HasUserCall(const ast::Expr &e, const CheckedProgram &p) {
  const ExprInfo &i = p.info(e);
  if (i.ref == RefKind::RoutineCall || i.ref == RefKind::MethodCall ||
      i.ref == RefKind::NewObject || i.ref == RefKind::ProcVarCall || i.implicitCall)
    return true;
  switch (e.kind) {
  case ast::NodeKind::BinaryExpr: {
    const auto &b = ast::Cast<ast::BinaryExpr>(e);
    return HasUserCall(*b.lhs, p) || HasUserCall(*b.rhs, p);
  }
  case ast::NodeKind::UnaryExpr:
    return HasUserCall(*ast::Cast<ast::UnaryExpr>(e).operand, p);
  case ast::NodeKind::ParenExpr:
    return HasUserCall(*ast::Cast<ast::ParenExpr>(e).inner, p);
  case ast::NodeKind::FormatExpr: {
    const auto &f = ast::Cast<ast::FormatExpr>(e);
    return HasUserCall(*f.value, p) || HasUserCall(*f.width, p) ||
           (f.decimals && HasUserCall(*f.decimals, p));
  }
  case ast::NodeKind::IndexExpr: {
    const auto &x = ast::Cast<ast::IndexExpr>(e);
    for (const ast::ExprPtr &i2 : x.indices)
      if (HasUserCall(*i2, p))
        return true;
    return HasUserCall(*x.base, p);
  }
  case ast::NodeKind::FieldExpr:
    return HasUserCall(*ast::Cast<ast::FieldExpr>(e).base, p);
  case ast::NodeKind::CallExpr: {
    const auto &c = ast::Cast<ast::CallExpr>(e);
    for (const ast::ExprPtr &a : c.args)
      if (HasUserCall(*a, p))
        return true;
    return false;
  }
  default:
    return false;
  }
}

// Whether C++ would look for functions in another unit's namespace for a value of type t.
bool MentionsOtherUnit(const Type *t, const std::string &unit) {
  for (int depth = 0; t && depth < 16; ++depth) {
    if (t->declared && t->unit != unit &&
        (t->kind == TypeKind::Record || t->kind == TypeKind::Enum))
      return true;
    if (t->kind == TypeKind::Record)
      return false; // a class's members do not add namespaces to the lookup
    t = (t->kind == TypeKind::Array || t->kind == TypeKind::Pointer ||
         t->kind == TypeKind::Subrange)
            ? t->base
            : nullptr;
  }
  return false;
}

bool Is16(const Type *t) {
  if (!IsIntegerLike(t))
    return false;
  const IntKind k = IntKindOf(t);
  return k == IntKind::Integer || k == IntKind::Word;
}

// The operand of `@x` / `Addr(x)` when e is one, else null.
const ast::Expr *AddressOperand(const ast::Expr &e, const CheckedProgram &p) {
  if (const auto *u = ast::As<ast::UnaryExpr>(&e); u && u->op == ast::UnaryOp::AddressOf)
    return u->operand.get();
  if (const auto *c = ast::As<ast::CallExpr>(&e)) {
    const ExprInfo &i = p.info(e);
    if (i.ref == RefKind::BuiltinCall && i.builtin && i.builtin->shape == BuiltinShape::AddrShape &&
        c->args.size() == 1)
      return c->args[0].get();
  }
  return nullptr;
}

} // namespace

std::string Emitter::wrap(const CppExpr &x, int prec) const {
  return x.prec < prec ? "(" + x.text + ")" : x.text;
}

std::string Emitter::sub(const ast::Expr &e, int prec, bool loose) {
  return wrap(exprImpl(e, loose), prec);
}

CppExpr Emitter::expr(const ast::Expr &e) { return exprImpl(e, false); }
CppExpr Emitter::exprLoose(const ast::Expr &e) { return exprImpl(e, true); }

bool Emitter::switchAt(SourceLoc loc, const char *letter, bool byDefault) const {
  bool on = byDefault;
  for (const ast::Directive &d : p_.module->directives) {
    if (d.loc.file != loc.file || d.loc.offset > loc.offset)
      continue;
    if (d.name == letter && !d.argument.empty())
      on = d.argument[0] == '+';
  }
  return on;
}

bool Emitter::isStringObject(const ast::Expr &e) const {
  const ExprInfo &i = p_.info(e);
  if (!i.type || i.type->kind != TypeKind::String)
    return false;
  // literals and folded constants are emitted as C string literals
  if (i.value && i.ref != RefKind::Constant)
    return false;
  return true;
}

CppExpr Emitter::constant(const ConstValue &v, const Type *t) {
  switch (v.kind) {
  case ConstValue::Kind::Ordinal: {
    const Type *b = OrdinalBase(t ? t : v.type);
    if (t && IsReal(t)) {
      return {std::to_string(v.ord) + ".0", v.ord < 0 ? kUnary : kPostfix};
    }
    if (b && b->kind == TypeKind::Boolean)
      return {v.ord ? "true" : "false"};
    if (b && b->kind == TypeKind::Char)
      return {CppCharLiteral(static_cast<unsigned char>(v.ord))};
    if (b && b->kind == TypeKind::Enum && v.ord >= 0 &&
        v.ord < static_cast<std::int64_t>(b->enumerators.size()))
      return {qualify(b->unit, CppName(b->enumerators[static_cast<std::size_t>(v.ord)]))};
    if (v.ord == -2147483648LL)
      return {"(-2147483647 - 1)"};
    return {std::to_string(v.ord), v.ord < 0 ? kUnary : kPostfix};
  }
  case ConstValue::Kind::Real: {
    if (std::isinf(v.real) || std::isnan(v.real))
      return {"0.0"};
    char buf[64];
    std::snprintf(buf, sizeof buf, "%.17g", v.real);
    std::string s = buf;
    // the shortest spelling that reads back exactly
    for (int digits = 1; digits < 17; ++digits) {
      std::snprintf(buf, sizeof buf, "%.*g", digits, v.real);
      if (std::strtod(buf, nullptr) == v.real) {
        s = buf;
        break;
      }
    }
    if (s.find_first_of(".eE") == std::string::npos)
      s += ".0";
    return {s, v.real < 0 ? kUnary : kPostfix};
  }
  case ConstValue::Kind::String:
    return {CppStringLiteral(v.str)};
  default:
    return {"0"};
  }
}

CppExpr Emitter::exprImpl(const ast::Expr &e, bool loose) {
  // a parameterless procedural value standing in an expression or as a statement: TP calls it
  if (p_.info(e).implicitCall)
    return {wrap(exprCore(e, loose), kPostfix) + "()"};
  return exprCore(e, loose);
}

CppExpr Emitter::exprCore(const ast::Expr &e, bool loose) {
  const ExprInfo &info = p_.info(e);
  // String (and char-valued) constant expressions are emitted folded: C++ cannot add two
  // literals, and 'a' + 'b' would be int arithmetic.
  if (info.value && info.type &&
      (info.type->kind == TypeKind::String || IsCharLike(info.type)) &&
      (e.kind == ast::NodeKind::BinaryExpr || e.kind == ast::NodeKind::ParenExpr ||
       e.kind == ast::NodeKind::StringLiteral))
    return constant(*info.value, info.type);
  switch (e.kind) {
  case ast::NodeKind::IntLiteral: {
    const auto &lit = ast::Cast<ast::IntLiteral>(e);
    if (lit.hex && info.value && info.value->ord >= 0) {
      char buf[32];
      std::snprintf(buf, sizeof buf, "0x%llX", static_cast<unsigned long long>(lit.value));
      return {buf};
    }
    return info.value ? constant(*info.value, info.type) : CppExpr{"0"};
  }
  case ast::NodeKind::RealLiteral: {
    const auto &lit = ast::Cast<ast::RealLiteral>(e);
    std::string s = lit.spelling;
    bool ok = !s.empty();
    for (char c : s)
      ok = ok && (std::isdigit(static_cast<unsigned char>(c)) || c == '.' || c == 'e' ||
                  c == 'E' || c == '+' || c == '-');
    if (!ok || s.find_first_of(".eE") == std::string::npos)
      return constant(*info.value, info.type);
    return {s};
  }
  case ast::NodeKind::StringLiteral:
    return constant(*info.value, info.type);
  case ast::NodeKind::NameExpr:
    return name(ast::Cast<ast::NameExpr>(e));
  case ast::NodeKind::ParenExpr:
    return {"(" + exprImpl(*ast::Cast<ast::ParenExpr>(e).inner, loose).text + ")"};
  case ast::NodeKind::UnaryExpr:
    return unary(ast::Cast<ast::UnaryExpr>(e), loose);
  case ast::NodeKind::BinaryExpr:
    return binary(ast::Cast<ast::BinaryExpr>(e), loose);
  case ast::NodeKind::FieldExpr: {
    const auto &f = ast::Cast<ast::FieldExpr>(e);
    if (info.ref == RefKind::MethodCall)
      return methodCall(e, nullptr, info);
    if (info.ref != RefKind::Field && info.symbol) {
      // Unit.Name
      if (info.ref == RefKind::RoutineCall || info.ref == RefKind::BuiltinCall)
        return call(e, nullptr, info);
      return {variableRef(*info.symbol)};
    }
    const Type *bt = p_.info(*f.base).type;
    std::string field = CppName(f.field.name);
    if (bt && info.fieldIndex >= 0 && static_cast<std::size_t>(info.fieldIndex) < bt->fields.size())
      field = fieldPath(bt, static_cast<std::size_t>(info.fieldIndex));
    if (info.symbol && info.symbol->kind == Symbol::Kind::Field)
      field = CppName(info.symbol->name); // an object's field, perhaps inherited
    if (p_.info(*f.base).ref == RefKind::SelfRef)
      return {"this->" + field};
    // p^.field reads best as p->field; nil is run-time error 216 (rt/guard.hpp)
    if (const auto *d = ast::As<ast::DerefExpr>(f.base.get()))
      return {"pas::Deref(" + expr(*d->operand).text + ")->" + field};
    return {sub(*f.base, kPostfix) + "." + field};
  }
  case ast::NodeKind::DerefExpr: {
    const auto &d = ast::Cast<ast::DerefExpr>(e);
    const Type *pt = p_.info(*d.operand).type;
    if (pt && pt->kind == TypeKind::Pointer && !pt->base) // P^ of an untyped pointer
      return {"pas::UntypedAt(" + expr(*d.operand).text + ")", kPostfix};
    return {"*pas::Deref(" + expr(*d.operand).text + ")", kUnary};
  }
  case ast::NodeKind::NilLiteral:
    return {"nullptr"};
  case ast::NodeKind::SetExpr: {
    const auto &se = ast::Cast<ast::SetExpr>(e);
    if (info.ref == RefKind::ConstArray)
      return constArray(se);
    std::string s = cppType(info.type) + "{";
    for (std::size_t i = 0; i < se.elements.size(); ++i) {
      const ast::SetElement &el = se.elements[i];
      s += i ? ", " : "";
      if (el.high)
        s += "pas::Range(" + expr(*el.low).text + ", " + expr(*el.high).text + ")";
      else
        s += expr(*el.low).text;
    }
    return {s + "}"};
  }
  case ast::NodeKind::IndexExpr: {
    const auto &ix = ast::Cast<ast::IndexExpr>(e);
    if (info.builtin) // Mem[seg:ofs], Port[p]
      return machineIndex(ix, *info.builtin);
    std::string s = sub(*ix.base, kPostfix);
    // P[i] of a PChar is plain pointer indexing: TP checks no range there
    const Type *bt = p_.info(*ix.base).type;
    const bool checked = rangeChecksAt(e.loc) && !(bt && bt->kind == TypeKind::Pointer);
    for (const ast::ExprPtr &i : ix.indices)
      s += checked ? ".at(" + expr(*i).text + ")" : "[" + expr(*i).text + "]";
    return {s};
  }
  case ast::NodeKind::InheritedExpr:
    return methodCall(e, nullptr, info);
  case ast::NodeKind::CallExpr: {
    const auto &c = ast::Cast<ast::CallExpr>(e);
    if (info.value && info.ref == RefKind::BuiltinCall && info.builtin &&
        (info.builtin->shape == BuiltinShape::HighLow ||
         info.builtin->shape == BuiltinShape::SizeOfShape))
      return constant(*info.value, info.type);
    return call(*c.callee, &c.args, info);
  }
  default:
    return {"0"};
  }
}

std::string Emitter::symbolName(const Symbol &s) const {
  if (s.level == 0 && p_.systemScope && p_.systemScope->lookupLocal(s.name) == &s) {
    const std::string lower = Lower(s.name);
    if (lower == "true" || lower == "false")
      return lower;
    if (lower == "maxint")
      return "pas::MaxInt";
    if (lower == "maxlongint")
      return "pas::MaxLongint";
    if (lower == "input")
      return "pas::Input";
    if (lower == "output")
      return "pas::Output";
    if (lower == "exitproc")
      return "pas::ExitProc()";
    if (lower == "exitcode")
      return "pas::ExitCode()";
    if (lower == "erroraddr")
      return "pas::ErrorAddr()";
    if (lower == "randseed")
      return "pas::RandSeed()";
    if (lower == "filemode")
      return "pas::FileMode()";
  }
  return qualify(s.unit, CppName(s.name));
}

CppExpr Emitter::name(const ast::NameExpr &e) {
  const ExprInfo &info = p_.info(e);
  switch (info.ref) {
  case RefKind::SelfRef:
    return {"*this", kUnary};
  case RefKind::ObjectField:
    return {CppName(info.symbol->name)};
  case RefKind::MethodCall:
    return methodCall(e, nullptr, info);
  case RefKind::WithField: {
    const WithBinding &b = p_.withBindings[static_cast<std::size_t>(info.withBinding)];
    if (b.type->kind == TypeKind::Object)
      return {b.cppName + "." + CppName(info.symbol->name)};
    return {b.cppName + "." + fieldPath(b.type, static_cast<std::size_t>(info.fieldIndex))};
  }
  case RefKind::FunctionResult:
    return {CppName(info.routine->name) + "_result"};
  case RefKind::ProcValue:
    return {procValue(*info.routine)};
  case RefKind::ProcVarCall:
    return {(info.symbol ? symbolName(*info.symbol) : CppName(e.name.name)) + "()"};
  case RefKind::RoutineCall:
  case RefKind::BuiltinCall:
    return call(e, nullptr, info);
  default:
    break;
  }
  if (info.symbol)
    return {variableRef(*info.symbol)};
  return {CppName(e.name.name)};
}

// An untyped pointer value (`pointer`, @x under {$T-}) where the typed pointer `to` is wanted:
// C++ needs the cast TP does not (none for @x of a variable of exactly to's target type).
std::string Emitter::typedPointer(const Type *to, const ast::Expr &e, const std::string &text) {
  const Type *from = p_.info(e).type;
  if (!to || to->kind != TypeKind::Pointer || !to->base || !from ||
      from->kind != TypeKind::Pointer || from->base)
    return text;
  if (const ast::Expr *x = AddressOperand(e, p_); x && !AddressOperand(*x, p_)) { // not @@P
    const Type *xt = p_.info(*x).type;
    if (xt && xt->kind != TypeKind::Procedural && xt->kind != TypeKind::Void &&
        p_.info(*x).ref != RefKind::ProcValue) {
      // the same type, or an object type's descendant (C++ converts to the base class)
      if (SameType(xt, to->base) || (xt->kind == TypeKind::Object &&
                                     to->base->kind == TypeKind::Object &&
                                     IsObjectDescendant(xt, to->base)))
        return text;
      return "reinterpret_cast<" + cppType(to) + ">(" + text + ")";
    }
  }
  return "static_cast<" + cppType(to) + ">(" + text + ")";
}

// An expression where a variable is wanted (the target of :=, a var argument): a pointer
// variable's typecast Pointer(P) is P's own storage seen as the other pointer type.
std::string Emitter::lvalue(const ast::Expr &e) {
  const ExprInfo &i = p_.info(e);
  if (const auto *c = ast::As<ast::CallExpr>(&e);
      c && c->args.size() == 1 && i.ref == RefKind::Typecast && i.assignable)
    return "pas::Reinterpret<" + cppType(i.type) + ">(" + lvalue(*c->args[0]) + ")";
  return expr(e).text;
}

std::string Emitter::argument(const ast::Expr &e, const Param *p) {
  if (p && p->mode == Param::Mode::Var && p_.info(e).conversion == Conversion::VarStringProxy)
    return "pas::VarString<" + std::to_string(p->type->maxLen) + ">(" + expr(e).text + ")";
  if (p && p->mode == Param::Mode::Var)
    return lvalue(e);
  const Conversion conv = p_.info(e).conversion;
  if (p && p->mode != Param::Mode::Var &&
      (conv == Conversion::StringToPChar || conv == Conversion::CharArrayToPChar ||
       conv == Conversion::StringToCharArray))
    return converted(e, p->type, expr(e).text); // 'text' or Buf as a PChar (emit_pchar.cpp)
  if (p && p->mode != Param::Mode::Var && p->type && p->type->kind == TypeKind::Pointer)
    return typedPointer(p->type, e, expr(e).text);
  if (p && p->mode != Param::Mode::Var && IsIntegerLike(p->type) &&
      IntBits(IntKindOf(p->type)) <= 16)
    return exprLoose(e).text;
  return expr(e).text;
}

// The C++ name of a routine, for calls and procedural values (external ones: ns::Name).
std::string Emitter::routineRef(const Routine &r) const {
  if (r.external)
    return r.externalNs.empty() ? qualify(r.symbol ? r.symbol->unit : "", r.externalName)
                                : r.externalNs + "::" + r.externalName;
  return r.symbol ? symbolName(*r.symbol) : CppName(r.name);
}

// A routine as a procedural value. An external routine whose C++ parameters are the natural
// types (pas::real, pas::integer &) where a procedural type has the storage and held types
// (docs/codegen.md, "Data layout") goes through a captureless lambda of the procedural
// type's signature that converts each argument, as a call of the routine does.
std::string Emitter::procValue(const Routine &r, bool address) const {
  bool same = true;
  for (const Param &p : r.params)
    same = same && externalParamType(p) == paramTypeOf(p);
  if (!r.external || same)
    return (address ? "&" : "") + routineRef(r);
  std::string params, args;
  for (std::size_t i = 0; i < r.params.size(); ++i) {
    const Param &p = r.params[i];
    const std::string a = "a" + std::to_string(i);
    const std::string t = paramTypeOf(p);
    params += (i ? ", " : "") + t + (t.back() == '&' ? "" : " ") + a;
    const bool inOut = p.type && p.mode == Param::Mode::Var && IsPackedScalar(p.type, p_.layout);
    args += (i ? ", " : "") + (inOut ? "pas::InOut(" + a + ")" : a);
  }
  const std::string result = r.result ? valueType(r.result) : "void";
  return "+[](" + params + ") -> " + result + " { " + (r.result ? "return " : "") +
         routineRef(r) + "(" + args + "); }";
}

bool Emitter::ioChecksAt(SourceLoc loc) const {
  bool on = true; // {$I+} is TP's default
  for (const ast::Directive &d : p_.module->directives) {
    if (d.loc.file != loc.file || d.loc.offset > loc.offset)
      continue;
    if (d.name == "I" && !d.argument.empty() && (d.argument[0] == '+' || d.argument[0] == '-'))
      on = d.argument[0] == '+';
  }
  return on;
}

// A file argument of an I/O routine: under {$I-} wrapped so errors wait for IOResult.
std::string Emitter::fileArg(const std::string &f) const {
  return ioChecksAt(callLoc_) ? f : "pas::NoIOCheck(" + f + ")";
}

CppExpr Emitter::call(const ast::Expr &callee, const std::vector<ast::ExprPtr> *args,
                      const ExprInfo &info) {
  if (info.ref == RefKind::MethodCall)
    return methodCall(callee, args, info);
  if (info.ref == RefKind::NewObject && args)
    return newObject(callee, *args, info);
  if (info.ref == RefKind::TypeOfCall && args && !args->empty())
    return typeOf(*args);
  if (info.ref == RefKind::VmtOffset && args && !args->empty())
    return vmtOffset(*args);
  if (info.ref == RefKind::BuiltinCall && info.builtin) {
    callLoc_ = callee.loc;
    return builtinCall(*info.builtin, args);
  }
  if (info.ref == RefKind::Typecast && args && args->size() == 1) {
    const Type *from = p_.info(*(*args)[0]).type;
    // between pointers to related object types: a checked-by-the-compiler class cast
    if (info.type && info.type->kind == TypeKind::Pointer && from &&
        from->kind == TypeKind::Pointer && info.type->base && from->base &&
        info.type->base->kind == TypeKind::Object && from->base->kind == TypeKind::Object &&
        (IsObjectDescendant(info.type->base, from->base) ||
         IsObjectDescendant(from->base, info.type->base)))
      return {"static_cast<" + cppType(info.type) + ">(" + expr(*(*args)[0]).text + ")"};
    if (info.type && (info.type->kind == TypeKind::Pointer ||
                      info.type->kind == TypeKind::Procedural) &&
        from && from->kind != TypeKind::Nil)
      return {"reinterpret_cast<" + cppType(info.type) + ">(" + expr(*(*args)[0]).text + ")"};
    return {valueType(info.type) + "(" + expr(*(*args)[0]).text + ")"};
  }
  if (info.ref == RefKind::VarTypecast && args && args->size() == 1)
    return {"pas::Reinterpret<" + cppType(info.type) + ">(" + expr(*(*args)[0]).text + ")"};
  if (info.ref == RefKind::ProcVarCall) {
    std::string s = sub(callee, kPostfix) + "(";
    const Type *pt = p_.info(callee).type;
    if (args)
      for (std::size_t i = 0; i < args->size(); ++i)
        s += (i ? ", " : "") +
             argument(*(*args)[i], pt && i < pt->params.size() ? &pt->params[i] : nullptr);
    return {s + ")"};
  }
  const Routine *r = info.routine;
  if (!r) {
    const ExprInfo &ci = p_.info(callee);
    r = ci.routine;
  }
  if (!r)
    return {"0"};
  std::string fn = routineRef(*r);
  // A namespace-level routine called with arguments of another unit's types: qualify it, or
  // C++'s argument-dependent lookup could also find a same-named routine of that unit.
  if (r->level == 1 && r->symbol && fn.find("::") == std::string::npos && args) {
    bool foreign = false;
    for (const ast::ExprPtr &a : *args)
      foreign = foreign || MentionsOtherUnit(p_.info(*a).type, r->symbol->unit);
    if (foreign)
      fn = (r->symbol->unit.empty() ? ns_ : CppNamespace(r->symbol->unit)) + "::" + fn;
  }
  std::string s = fn + "(";
  if (args)
    for (std::size_t i = 0; i < args->size(); ++i) {
      const Param *p = i < r->params.size() ? &r->params[i] : nullptr;
      s += (i ? ", " : "") + (r->external ? externalArgument(*(*args)[i], p)
                                          : argument(*(*args)[i], p));
    }
  return {s + ")"};
}

CppExpr Emitter::builtinCall(const BuiltinInfo &b, const std::vector<ast::ExprPtr> *args) {
  if (b.shape == BuiltinShape::MachineShape)
    return machineBuiltin(b, args); // emit_dosmachine.cpp
  const std::size_t n = args ? args->size() : 0;
  // {$X+}: a PChar or zero-based char array standing for a string (Val, Assign, Rename)
  auto arg = [&](std::size_t i) {
    const ast::Expr &a = *(*args)[i];
    return converted(a, nullptr, expr(a).text);
  };
  switch (b.shape) {
  case BuiltinShape::WriteArgs:
  case BuiltinShape::ReadArgs: {
    std::string file = b.shape == BuiltinShape::WriteArgs ? "pas::Output" : "pas::Input";
    std::size_t first = 0;
    if (n > 0) {
      const Type *t0 = p_.info(*(*args)[0]).type;
      if (t0 && (t0->kind == TypeKind::Text || t0->kind == TypeKind::File) &&
          !ast::As<ast::FormatExpr>((*args)[0].get())) {
        file = arg(0);
        first = 1;
      }
    }
    file = fileArg(file);
    // TP writes single/double/extended/comp values in the 8087's format: the runtime tells
    // them from `real` by the C++ type, so they are passed as pas::extended
    auto value = [&](const ast::Expr &v) {
      const Type *vt = p_.info(v).type;
      if (p_.info(v).conversion == Conversion::PCharToString)
        return converted(v, nullptr, expr(v).text); // up to the #0 (emit_pchar.cpp)
      if (b.shape == BuiltinShape::WriteArgs && IsCharArray(vt))
        return "pas::string(" + expr(v).text + ")";
      if (b.shape == BuiltinShape::WriteArgs && vt && IsReal(vt) &&
          vt->realKind != RealKind::Real)
        return "pas::extended(" + expr(v).text + ")";
      return expr(v).text;
    };
    auto item = [&](const ast::Expr &a) {
      if (const auto *f = ast::As<ast::FormatExpr>(&a)) {
        std::string s = "pas::Fmt(" + value(*f->value) + ", " + expr(*f->width).text;
        if (f->decimals)
          s += ", " + expr(*f->decimals).text;
        return s + ")";
      }
      return value(a);
    };
    // TP writes each item before evaluating the next: when a later item calls a user routine
    // (which may write too), write the items one by one, in order (comma operator).
    bool calls = false;
    for (std::size_t i = first; i < n && n - first > 1; ++i)
      calls = calls || HasUserCall(*(*args)[i], p_);
    if (b.shape == BuiltinShape::WriteArgs && calls) {
      std::string s;
      for (std::size_t i = first; i < n; ++i) {
        const bool last = i + 1 == n;
        s += std::string(i > first ? ", " : "") + (last ? b.cppName : "pas::Write") + "(" + file +
             ", " + item(*(*args)[i]) + ")";
      }
      return {s, kComma};
    }
    std::string s = std::string(b.cppName) + "(" + file;
    for (std::size_t i = first; i < n; ++i)
      s += ", " + item(*(*args)[i]);
    return {s + ")"};
  }
  case BuiltinShape::RealNoArgs:
    return {b.cppName};
  case BuiltinShape::ExitShape:
    return {exitStatement()};
  case BuiltinShape::StrProc: {
    std::string s = "pas::Str(";
    const ast::Expr &x = *(*args)[0];
    auto strValue = [&](const ast::Expr &v) {
      const Type *vt = p_.info(v).type;
      return vt && IsReal(vt) && vt->realKind != RealKind::Real ? "pas::extended(" + expr(v).text + ")"
                                                                 : expr(v).text;
    };
    if (const auto *f = ast::As<ast::FormatExpr>(&x)) {
      s += strValue(*f->value) + ", " + expr(*f->width).text;
      if (f->decimals)
        s += ", " + expr(*f->decimals).text;
    } else {
      s += strValue(x);
    }
    return {s + ", " + arg(1) + ")"};
  }
  case BuiltinShape::OptionalInteger:
    return {std::string(b.cppName) + "(" +
            (n ? arg(0) : std::string(b.id == Builtin::RunError ? "0" : "")) + ")"};
  case BuiltinShape::SizeOfShape: {
    const ast::Expr &a = *(*args)[0];
    const ExprInfo &ai = p_.info(a);
    const std::string what = ai.ref == RefKind::TypeName ? cppType(ai.type) : expr(a).text;
    if (ai.type && ai.type->kind == TypeKind::Array && ai.type->openArray)
      return {"pas::integer(" + what + ".size() * sizeof(" + what + "[0]))"};
    return {"pas::integer(sizeof(" + what + "))"};
  }
  case BuiltinShape::AddrShape:
    return addressOf(*(*args)[0]);
  case BuiltinShape::FileProc:
  case BuiltinShape::EofShape:
  case BuiltinShape::SeekShape:
  case BuiltinShape::FilePosShape:
  case BuiltinShape::BlockShape: {
    if (n == 0)
      return {std::string(b.cppName) + "()"};
    std::string s = std::string(b.cppName) + "(" + fileArg(arg(0));
    for (std::size_t i = 1; i < n; ++i)
      s += ", " + arg(i);
    return {s + ")"};
  }
  case BuiltinShape::StringArgProc: // ChDir, MkDir, RmDir: under {$I-} the error waits for IOResult
    return {std::string(b.cppName) + "(" + arg(0) +
            (ioChecksAt(callLoc_) ? std::string() : std::string(", pas::NoDirCheck()")) + ")"};
  case BuiltinShape::AssignProc:
    if (b.id == Builtin::Rename)
      return {"pas::Rename(" + fileArg(arg(0)) + ", " + arg(1) + ")"};
    return {"pas::Assign(" + arg(0) + ", " + arg(1) + ")"};
  default: {
    // a real argument of Trunc, Round, Int, Frac is a 6-byte real in TP (real48Operand): the
    // integer it gives may hang on the last bit (Trunc(2.1 * 10) is 21 in TP)
    const bool real48 = b.id == Builtin::Trunc || b.id == Builtin::Round ||
                        b.id == Builtin::Int || b.id == Builtin::Frac;
    std::string s = std::string(b.cppName) + "(";
    for (std::size_t i = 0; i < n; ++i)
      s += (i ? ", " : "") + (real48 ? real48Operand(*(*args)[i], kComma) : arg(i));
    return {s + ")"};
  }
  }
}

// [i, 'a', s, 2.5] for an `array of const`: the TVarRecs of the call, each element tagged
// with its kind (rt/varrec.hpp).
CppExpr Emitter::constArray(const ast::SetExpr &e) {
  std::string s = "pas::ConstArgs{";
  for (std::size_t i = 0; i < e.elements.size(); ++i) {
    const ast::Expr &x = *e.elements[i].low;
    const Type *t = p_.info(x).type;
    const char *tag = IsBooleanLike(t)                                         ? "pas::VBool("
                      : IsCharLike(t)                                          ? "pas::VChr("
                      : IsReal(t)                                              ? "pas::VReal("
                      : t && t->kind == TypeKind::String                       ? "pas::VStr("
                      : IsCharPointer(t)                                       ? "pas::VPChr("
                      : t && (t->kind == TypeKind::Pointer || t->kind == TypeKind::Nil) ? "pas::VPtr("
                                                                               : "pas::VInt(";
    s += (i ? ", " : "") + std::string(tag) + expr(x).text + ")";
  }
  return {s + "}"};
}

// @x and Addr(x): &x; a routine's or procedural variable's address as a pointer.
CppExpr Emitter::addressOf(const ast::Expr &x) {
  const ExprInfo &xi = p_.info(x);
  // @@P: the procedural variable's own address
  if (const auto *u = ast::As<ast::UnaryExpr>(&x); u && u->op == ast::UnaryOp::AddressOf)
    return {"static_cast<void *>(&" + sub(*u->operand, kUnary) + ")"};
  if (xi.ref == RefKind::ProcValue && xi.routine && xi.routine->level > 1)
    return {localCodeName(*xi.routine) + ".address()"}; // a far local routine
  if (xi.ref == RefKind::MethodCode)
    return methodCode(x);
  if (xi.ref == RefKind::ProcValue && xi.routine)
    return {"reinterpret_cast<void *>(" + procValue(*xi.routine, true) + ")"};
  if (xi.type && xi.type->kind == TypeKind::Procedural)
    return {"reinterpret_cast<void *>(" + expr(x).text + ")"};
  if ((xi.type && xi.type->kind == TypeKind::Void) ||
      (xi.ref == RefKind::Parameter && xi.symbol && xi.symbol->mode == Param::Mode::Const))
    return {"pas::AddrOf(" + expr(x).text + ")"};
  if (const auto *d = ast::As<ast::DerefExpr>(&x)) // @p^ is p (nil stays nil)
    return expr(*d->operand);
  return {"&" + sub(x, kUnary), kUnary};
}

CppExpr Emitter::unary(const ast::UnaryExpr &e, bool loose) {
  const ExprInfo &info = p_.info(e);
  const Type *t = info.type;
  if (e.op == ast::UnaryOp::AddressOf)
    return addressOf(*e.operand);
  switch (e.op) {
  case ast::UnaryOp::Plus:
    return exprImpl(*e.operand, loose);
  case ast::UnaryOp::Minus: {
    if (info.value && ast::As<ast::IntLiteral>(e.operand.get()))
      return constant(*info.value, t);
    const bool childLoose = Is16(t) && Is16(p_.info(*e.operand).type) &&
                            IntKindOf(p_.info(*e.operand).type) == IntKindOf(t);
    std::string s = "-" + sub(*e.operand, kUnary, childLoose);
    if (Is16(t) && !loose)
      return {intType(IntKindOf(t)) + "(" + s + ")"};
    return {s, kUnary};
  }
  case ast::UnaryOp::Not: {
    if (IsBooleanLike(t))
      return {"!" + sub(*e.operand, kUnary), kUnary};
    std::string s = "~" + sub(*e.operand, kUnary);
    const IntKind k = IntKindOf(t);
    if (!IntSigned(k))
      return {intType(k) + "(" + s + ")"};
    return {s, kUnary};
  }
  default:
    return {"0"};
  }
}

CppExpr Emitter::binary(const ast::BinaryExpr &e, bool loose) {
  const ExprInfo &info = p_.info(e);
  const Type *t = info.type;
  const Type *lt = p_.info(*e.lhs).type;
  const Type *rt = p_.info(*e.rhs).type;
  auto op2 = [&](const char *op, int prec, bool looseL, bool looseR) -> CppExpr {
    return {sub(*e.lhs, prec, looseL) + " " + op + " " + sub(*e.rhs, prec + 1, looseR), prec};
  };
  auto call2 = [&](const char *fn) -> CppExpr {
    return {std::string(fn) + "(" + expr(*e.lhs).text + ", " + expr(*e.rhs).text + ")"};
  };
  auto narrow = [&](CppExpr x, bool needed) -> CppExpr {
    if (needed && Is16(t) && !loose)
      return {intType(IntKindOf(t)) + "(" + x.text + ")"};
    return x;
  };
  // An operand of a 16-bit + - * may itself be computed modulo 2^16 when it has the same type.
  auto childLoose = [&](const Type *ct) {
    return Is16(t) && Is16(ct) && IntKindOf(ct) == IntKindOf(t);
  };
  switch (e.op) {
  case ast::BinaryOp::Add:
  case ast::BinaryOp::Sub:
  case ast::BinaryOp::Mul: {
    if (CppExpr pc; pcharBinary(e, pc)) // {$X+}: P + I, P - Q (emit_pchar.cpp)
      return pc;
    const char *op = e.op == ast::BinaryOp::Add ? "+" : e.op == ast::BinaryOp::Sub ? "-" : "*";
    const int prec = e.op == ast::BinaryOp::Mul ? kMultiplicative : kAdditive;
    if (t && t->kind == TypeKind::Set)
      return op2(op, prec, false, false);
    if (t && t->kind == TypeKind::String) {
      std::string l = sub(*e.lhs, kAdditive);
      if (!isStringObject(*e.lhs) && !isStringObject(*e.rhs))
        l = "pas::string(" + expr(*e.lhs).text + ")";
      return {l + " + " + sub(*e.rhs, kAdditive + 1), kAdditive};
    }
    if (IsIntegerLike(t) && switchAt(e.op_loc, "Q")) {
      // {$Q+}: computed in the expression's TP type, run-time error 215 outside it
      const char *fn = e.op == ast::BinaryOp::Add   ? "pas::CheckedAdd<"
                       : e.op == ast::BinaryOp::Sub ? "pas::CheckedSub<"
                                                    : "pas::CheckedMul<";
      return {fn + intType(IntKindOf(t)) + ">(" + expr(*e.lhs).text + ", " + expr(*e.rhs).text +
              ")"};
    }
    if (IsIntegerLike(t))
      return narrow(op2(op, prec, childLoose(lt), childLoose(rt)), true);
    return op2(op, prec, false, false);
  }
  case ast::BinaryOp::RealDiv:
    return call2("pas::Divide");
  case ast::BinaryOp::Div: {
    const auto &rv = p_.info(*e.rhs).value;
    const bool safe = rv && rv->kind == ConstValue::Kind::Ordinal && rv->ord != -1;
    return narrow(call2("pas::Div"), !safe);
  }
  case ast::BinaryOp::Mod:
    return call2("pas::Mod");
  case ast::BinaryOp::And:
  case ast::BinaryOp::Or:
  case ast::BinaryOp::Xor: {
    if (IsBooleanLike(t)) {
      if (e.op == ast::BinaryOp::Xor)
        return op2("!=", kEquality, false, false);
      if (switchAt(e.op_loc, "B")) // {$B+}: complete evaluation, left to right
        return {wrap(expr(*e.lhs), kPostfix) + (e.op == ast::BinaryOp::And ? " & " : " | ") +
                    wrap(expr(*e.rhs), kPostfix),
                e.op == ast::BinaryOp::And ? kBitAnd : kBitOr};
      const bool isAnd = e.op == ast::BinaryOp::And;
      const char *op = isAnd ? "&&" : "||";
      // parenthesise a different logical operator inside (g++ -Wparentheses)
      auto operand = [&](const ast::Expr &x) {
        CppExpr c = expr(x);
        const auto *bx = ast::As<ast::BinaryExpr>(&x);
        const bool same = bx && bx->op == e.op;
        return same ? c.text : wrap(c, kEquality);
      };
      return {operand(*e.lhs) + " " + op + " " + operand(*e.rhs), isAnd ? kLogAnd : kLogOr};
    }
    const char *op = e.op == ast::BinaryOp::And ? "&" : e.op == ast::BinaryOp::Or ? "|" : "^";
    const int prec = e.op == ast::BinaryOp::And  ? kBitAnd
                     : e.op == ast::BinaryOp::Or ? kBitOr
                                                 : kBitXor;
    return {wrap(expr(*e.lhs), kPostfix) + " " + op + " " + wrap(expr(*e.rhs), kPostfix), prec};
  }
  case ast::BinaryOp::Shl:
  case ast::BinaryOp::Shr: {
    const char *fn = e.op == ast::BinaryOp::Shl ? "pas::Shl" : "pas::Shr";
    std::string l = expr(*e.lhs).text;
    const bool plain = ast::As<ast::NameExpr>(e.lhs.get()) && lt && IntKindOf(lt) == IntKindOf(t);
    if (!plain)
      l = intType(IntKindOf(t)) + "(" + l + ")";
    return {std::string(fn) + "(" + l + ", " + expr(*e.rhs).text + ")"};
  }
  case ast::BinaryOp::Eq:
  case ast::BinaryOp::Ne:
  case ast::BinaryOp::Lt:
  case ast::BinaryOp::Gt:
  case ast::BinaryOp::Le:
  case ast::BinaryOp::Ge: {
    if (info.value && IsStringLike(lt) && IsStringLike(rt))
      return constant(*info.value, t);
    if (CppExpr pc; pcharBinary(e, pc)) // a PChar compared with a char array (emit_pchar.cpp)
      return pc;
    const char *op = e.op == ast::BinaryOp::Eq   ? "=="
                     : e.op == ast::BinaryOp::Ne ? "!="
                     : e.op == ast::BinaryOp::Lt ? "<"
                     : e.op == ast::BinaryOp::Gt ? ">"
                     : e.op == ast::BinaryOp::Le ? "<="
                                                 : ">=";
    const bool eq = e.op == ast::BinaryOp::Eq || e.op == ast::BinaryOp::Ne;
    // compare a char literal with a string through the runtime's string comparison; reals
    // compare as TP's 6-byte reals (real48Operand)
    std::string l = real48Operand(*e.lhs, eq ? kEquality : kRelational);
    std::string r = real48Operand(*e.rhs, (eq ? kEquality : kRelational) + 1);
    if (IsCharLike(lt) && rt && rt->kind == TypeKind::String && !isStringObject(*e.rhs))
      l = "pas::StrArg(" + expr(*e.lhs).text + ")";
    // char arrays compare as strings
    if (IsCharArray(lt))
      l = "pas::string(" + expr(*e.lhs).text + ")";
    if (IsCharArray(rt))
      r = "pas::string(" + expr(*e.rhs).text + ")";
    if (IsCharArray(lt) && !IsCharArray(rt) && !isStringObject(*e.rhs))
      r = "pas::string(" + expr(*e.rhs).text + ")";
    // @x (untyped under {$T-}) compared with a pointer of another type: as addresses
    if (eq && lt && rt && lt->kind == TypeKind::Pointer && rt->kind == TypeKind::Pointer &&
        (AddressOperand(*e.lhs, p_) || AddressOperand(*e.rhs, p_))) {
      l = "static_cast<const void *>(" + expr(*e.lhs).text + ")";
      r = "static_cast<const void *>(" + expr(*e.rhs).text + ")";
    }
    if (lt && lt->kind == TypeKind::String && !isStringObject(*e.lhs) && IsCharLike(rt))
      l = "pas::StrArg(" + expr(*e.lhs).text + ")";
    return {l + " " + op + " " + r, eq ? kEquality : kRelational};
  }
  case ast::BinaryOp::In:
    return {"pas::In(" + expr(*e.lhs).text + ", " + expr(*e.rhs).text + ")"};
  default:
    return {"0"};
  }
  (void)rt;
}

} // namespace roopc::emit
