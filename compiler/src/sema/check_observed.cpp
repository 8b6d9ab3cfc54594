// Which types' bytes the module can see (docs/codegen.md, "Data layout"): the Checker records
// every record, array and object type whose values a program observes as bytes (SizeOf,
// `file of`, Move/FillChar/BlockRead/BlockWrite, untyped parameters, @, variable and pointer
// typecasts, conversions through untyped pointers, GetMem/FreeMem, variant parts) or whose
// scalar components must sit in TP's storage types (a field or element passed to a `var`
// parameter, an array passed to an open array). sema/observed.cpp closes the set over the whole
// program; every other type keeps native storage.
#include "sema/checker.hpp"

namespace roopc::sema {

void Checker::markObserved(const Type *t) {
  if (!t || IsError(t) || options_.layout != DataLayout::Turbo)
    return;
  switch (t->kind) {
  case TypeKind::Array:
  case TypeKind::Record:
  case TypeKind::Object:
    break;
  default:
    return; // (a scalar's storage is its container's business; pointers end the walk)
  }
  if (observedSeen_.insert(t).second)
    out_.observedTypes.push_back(t);
}

// The record, array or object type whose storage holds the variable `e` names, when `e` is a
// field or an element; null for a whole variable.
const Type *Checker::containerOf(const ast::Expr &e) {
  const ExprInfo &i = infoOf(e);
  switch (i.ref) {
  case RefKind::Field:
    if (const auto *f = ast::As<ast::FieldExpr>(&e))
      return infoOf(*f->base).type;
    return nullptr;
  case RefKind::Index:
    if (const auto *x = ast::As<ast::IndexExpr>(&e)) {
      const Type *bt = infoOf(*x->base).type;
      // a[i, j] is a[i][j]: the innermost array holds the element
      for (std::size_t n = 1; bt && bt->kind == TypeKind::Array && n < x->indices.size(); ++n)
        bt = bt->base;
      return bt && bt->kind == TypeKind::Array ? bt : nullptr;
    }
    return nullptr;
  case RefKind::WithField:
    if (i.withBinding >= 0 && static_cast<std::size_t>(i.withBinding) < out_.withBindings.size())
      return out_.withBindings[static_cast<std::size_t>(i.withBinding)].type;
    return nullptr;
  case RefKind::ObjectField:
    return currentObject(); // (the closure takes the field's declaring ancestor along)
  default:
    return nullptr;
  }
}

void Checker::markComponentStorage(const ast::Expr &e) {
  const ExprInfo &i = infoOf(e);
  if (!i.type || !IsPackedScalar(i.type, options_.layout))
    return;
  markObserved(containerOf(e));
}

void Checker::markBytesObserved(const ast::Expr &e) {
  markObserved(infoOf(e).type);
  markComponentStorage(e);
}

void Checker::markVarArgument(const ast::Expr &a) {
  const ExprInfo &ai = infoOf(a);
  if (ai.symbol && (ai.ref == RefKind::Variable || ai.ref == RefKind::Parameter) &&
      (ai.symbol->kind == Symbol::Kind::Variable || ai.symbol->kind == Symbol::Kind::Parameter))
    ai.symbol->addressed = true; // a `var` parameter refers to TP's storage type
  markComponentStorage(a);
}

void Checker::markOpenArrayArgument(const ast::Expr &a) {
  const Type *t = infoOf(a).type;
  if (t && t->kind == TypeKind::Array && !t->openArray && IsPackedScalar(t->base, options_.layout))
    markObserved(t); // the open array's elements are TP's storage types
}

void Checker::markPointerConversion(const Type *to, const Type *from) {
  if (!to || !from || to->kind != TypeKind::Pointer || from->kind != TypeKind::Pointer)
    return;
  if (to->base == from->base)
    return;
  // through an untyped pointer or a cast, the target may be read as another type
  markObserved(to->base);
  markObserved(from->base);
}

} // namespace roopc::sema
