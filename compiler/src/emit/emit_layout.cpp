// TP's data layout in the C++: the storage type of a Pascal variable (docs/codegen.md,
// "Data layout"). In TP's layout a variable of a multi-byte scalar type is a pas::Packed<T>
// (alignment 1) and a `real` a pas::Real48 (TP's 6 bytes), so records and arrays of them have
// TP's packed layout; values stay the plain types valueType() writes. In the native layout
// the two are the same.
#include "emit/emitter.hpp"

#include "sema/layout.hpp"

namespace roopc::emit {

using namespace sema;

std::string Emitter::cppType(const Type *t) const {
  if (!IsPackedScalar(t, p_.layout))
    return valueType(t);
  if (t->kind == TypeKind::Real && t->realKind == RealKind::Real)
    return "pas::Real48";
  return "pas::Packed<" + valueType(t) + ">";
}

std::string Emitter::heldType(const Type *t) const {
  if (!IsPackedScalar(t, p_.layout))
    return cppType(t);
  if (t->kind == TypeKind::Real && t->realKind == RealKind::Real)
    return "pas::RoundedReal";
  return valueType(t);
}

bool Emitter::tpBytes(const Type *container) const {
  return p_.layout != DataLayout::Turbo || !options_.observed ||
         options_.observed->tpBytes(container);
}

std::string Emitter::componentType(const Type *container, const Type *t) const {
  return tpBytes(container) ? cppType(t) : heldType(t);
}

std::string Emitter::varType(const Symbol &s) const {
  if (s.addressed || s.exported)
    return cppType(s.type);
  return heldType(s.type);
}

bool Emitter::shadowedParam(const Routine &r, std::size_t i) const {
  if (i >= r.params.size() || i >= r.paramSymbols.size() || !r.paramSymbols[i])
    return false;
  const Param &p = r.params[i];
  return p.mode == Param::Mode::Value && p.type && IsPackedScalar(p.type, p_.layout) &&
         r.paramSymbols[i]->addressed && !r.external;
}

std::string Emitter::externalParamType(const Param &p) const {
  if (!p.type || !IsPackedScalar(p.type, p_.layout))
    return paramTypeOf(p);
  switch (p.mode) {
  case Param::Mode::Var:
    return valueType(p.type) + " &";
  case Param::Mode::Const:
    return "const " + valueType(p.type) + " &";
  case Param::Mode::Value:
    break;
  }
  return valueType(p.type);
}

std::string Emitter::externalArgument(const ast::Expr &e, const Param *p) {
  const std::string a = argument(e, p);
  if (p && p->type && p->mode == Param::Mode::Var && IsPackedScalar(p->type, p_.layout))
    return "pas::InOut(" + a + ")"; // a copy for the call, stored back when it returns
  return a;
}

namespace {
// Whether the constant v is a 6-byte real as it is (40 significant bits, in range): then it
// needs no rounding (2.5, 0.5, 100; not 0.1). Veltkamp's split, as the runtime rounds.
bool IsReal48Exact(double v) {
  volatile double c = v * 8193.0; // (volatile: no contraction or reassociation)
  const double r = c - (c - v);
  const double a = v < 0 ? -v : v;
  return r == v && (v == 0 || (a >= 0x1p-128 && a <= 0x1.fffffffffep+126));
}

// A variable of type real (its value is a 6-byte real already).
bool IsRealVariable(const CheckedProgram &p, const ast::Expr &e) {
  const ExprInfo &i = p.info(e);
  switch (i.ref) {
  case RefKind::Variable:
  case RefKind::Parameter:
  case RefKind::FunctionResult:
  case RefKind::WithField:
  case RefKind::Field:
  case RefKind::Index:
  case RefKind::Deref:
    return true;
  default:
    return false;
  }
}
} // namespace

std::string Emitter::real48Operand(const ast::Expr &e, int prec) {
  const ExprInfo &i = p_.info(e);
  if (p_.layout != DataLayout::Turbo || !i.type || i.type->kind != TypeKind::Real ||
      i.type->realKind != RealKind::Real || IsRealVariable(p_, e) ||
      (i.value && i.value->kind == ConstValue::Kind::Real && IsReal48Exact(i.value->real)) ||
      (i.value && i.value->kind == ConstValue::Kind::Ordinal))
    return sub(e, prec);
  return "pas::RoundToReal48(" + expr(e).text + ")";
}

} // namespace roopc::emit
