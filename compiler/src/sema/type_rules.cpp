// Implementation of TP's integer common-type rule and assignment compatibility.
#include "sema/type_rules.hpp"

#include <algorithm>

namespace roopc::sema {

namespace {

constexpr IntKind kOrder[] = {IntKind::ShortInt, IntKind::Byte, IntKind::Integer, IntKind::Word,
                              IntKind::LongInt};

bool SameOrdinalHost(const Type *a, const Type *b) {
  const Type *x = OrdinalBase(a);
  const Type *y = OrdinalBase(b);
  if (!x || !y)
    return false;
  if (x->kind == TypeKind::Integer && y->kind == TypeKind::Integer)
    return true;
  if (x->kind != y->kind)
    return false;
  if (x->kind == TypeKind::Enum)
    return x == y;
  return true; // boolean, char
}

} // namespace

IntKind ConstantIntKind(std::int64_t v) {
  for (IntKind k : kOrder)
    if (v >= IntMin(k) && v <= IntMax(k))
      return k;
  return IntKind::LongInt;
}

IntKind CommonIntKind(IntKind a, IntKind b) {
  const std::int64_t lo = std::min(IntMin(a), IntMin(b));
  const std::int64_t hi = std::max(IntMax(a), IntMax(b));
  for (IntKind k : kOrder)
    if (lo >= IntMin(k) && hi <= IntMax(k))
      return k;
  return IntKind::LongInt;
}

IntKind ArithIntKind(IntKind a, IntKind b) {
  IntKind c = CommonIntKind(a, b);
  if (c == IntKind::ShortInt || c == IntKind::Byte)
    return IntKind::Integer;
  return c;
}

IntKind IntKindOf(const Type *t) {
  if (!t)
    return IntKind::Integer;
  if (t->kind == TypeKind::Integer)
    return t->intKind;
  if (t->kind == TypeKind::Subrange)
    return StorageFor(t->lo, t->hi);
  return t->intKind;
}

bool SameSignature(const Type *a, const Type *b) {
  if (a->params.size() != b->params.size() || (a->result == nullptr) != (b->result == nullptr))
    return false;
  for (std::size_t i = 0; i < a->params.size(); ++i)
    if (a->params[i].mode != b->params[i].mode ||
        (a->params[i].type == nullptr) != (b->params[i].type == nullptr) ||
        (a->params[i].type && !SameType(a->params[i].type, b->params[i].type)))
      return false;
  return !a->result || SameType(a->result, b->result);
}

bool SameType(const Type *a, const Type *b) {
  if (a == b)
    return true;
  if (IsError(a) || IsError(b))
    return true;
  if (a->kind != b->kind)
    return false;
  // a type the runtime declares (PChar, TVarRec) is one type in every module
  if (!a->cppName.empty() && a->cppName == b->cppName)
    return true;
  switch (a->kind) {
  case TypeKind::Integer:
    return a->intKind == b->intKind;
  case TypeKind::Real:
    return a->realKind == b->realKind;
  case TypeKind::String:
    return a->maxLen == b->maxLen;
  case TypeKind::Boolean:
  case TypeKind::Char:
  case TypeKind::Text:
    return true;
  case TypeKind::Procedural:
    return SameSignature(a, b);
  case TypeKind::Array:
    return a->openArray && b->openArray && SameType(a->base, b->base);
  case TypeKind::File: // two `file of T` of the same T, or two untyped `file`s
    return a->base && b->base ? SameType(a->base, b->base) : !a->base && !b->base;
  case TypeKind::Pointer:
    // `pointer` is one type, also when each unit's table has its own (typed pointer types
    // are the same only when they are one declaration)
    return !a->base && !b->base;
  default:
    return false;
  }
}

bool IsObjectDescendant(const Type *d, const Type *a) {
  for (const Type *t = d; t && t->kind == TypeKind::Object && t->object; t = t->object->parent)
    if (t == a)
      return true;
  return false;
}

Conversion AssignConversion(const Type *to, const Type *from) {
  if (IsError(to) || IsError(from))
    return Conversion::None;
  if (to == from)
    return Conversion::None;
  if (IsOrdinal(to) && IsOrdinal(from) && SameOrdinalHost(to, from)) {
    if (IsIntegerLike(to) && IntKindOf(to) != IntKindOf(from))
      return Conversion::IntToInt;
    return Conversion::None;
  }
  if (IsReal(to)) {
    if (IsIntegerLike(from))
      return Conversion::IntToReal;
    if (IsReal(from))
      return to->realKind == from->realKind ? Conversion::None : Conversion::RealToReal;
    return Conversion::Incompatible;
  }
  if (to->kind == TypeKind::String) {
    if (IsCharLike(from))
      return Conversion::CharToString;
    if (from->kind == TypeKind::String)
      return to->maxLen == from->maxLen ? Conversion::None : Conversion::StringToString;
    // TP's packed string type (array[1..N] of Char, `packed` or not) is a string value of its
    // N characters
    if (IsPackedString(from))
      return Conversion::StringToString;
    return Conversion::Incompatible;
  }
  if (to->kind == TypeKind::Pointer) {
    if (from->kind == TypeKind::Nil)
      return Conversion::NilToPointer;
    // (the same base type: identical, or a predefined one such as char seen from two modules)
    if (from->kind == TypeKind::Pointer &&
        (to->base == nullptr || from->base == nullptr || to->base == from->base ||
         (!to->base->declared && !from->base->declared && SameType(to->base, from->base))))
      return Conversion::None;
    // a pointer to a descendant object type is assignable to a pointer to its ancestor
    if (from->kind == TypeKind::Pointer && to->base && from->base &&
        to->base->kind == TypeKind::Object && IsObjectDescendant(from->base, to->base))
      return Conversion::None;
    return Conversion::Incompatible;
  }
  if (to->kind == TypeKind::Procedural) {
    if (from->kind == TypeKind::Nil)
      return Conversion::NilToPointer;
    if (from->kind == TypeKind::Procedural && SameSignature(to, from))
      return Conversion::None;
    return Conversion::Incompatible;
  }
  if (to->kind == TypeKind::Set && from->kind == TypeKind::Set) {
    // the empty set [] has no element type
    if (!from->base || !to->base || SameOrdinalHost(to->base, from->base))
      return Conversion::None;
    return Conversion::Incompatible;
  }
  // an object takes the ancestor's part of a descendant (the fields they share)
  if (to->kind == TypeKind::Object && IsObjectDescendant(from, to))
    return Conversion::None;
  if (SameType(to, from))
    return Conversion::None;
  return Conversion::Incompatible;
}

bool Comparable(const Type *a, const Type *b) {
  if (IsError(a) || IsError(b))
    return true;
  if (IsNumeric(a) && IsNumeric(b))
    return true;
  if (IsOrdinal(a) && IsOrdinal(b))
    return SameOrdinalHost(a, b);
  if (IsStringLike(a) && IsStringLike(b))
    return true;
  // char arrays compare with each other (same length), with strings and chars
  if (IsCharArray(a) || IsCharArray(b)) {
    if (IsCharArray(a) && IsCharArray(b))
      return OrdCount(a->index) == OrdCount(b->index);
    return IsStringLike(IsCharArray(a) ? b : a);
  }
  if ((a->kind == TypeKind::Pointer || a->kind == TypeKind::Nil) &&
      (b->kind == TypeKind::Pointer || b->kind == TypeKind::Nil))
    return true;
  if ((a->kind == TypeKind::Procedural || a->kind == TypeKind::Nil) &&
      (b->kind == TypeKind::Procedural || b->kind == TypeKind::Nil))
    return true;
  if (a->kind == TypeKind::Set && b->kind == TypeKind::Set)
    return true;
  return SameType(a, b);
}

} // namespace roopc::sema
