// TypeTable construction, the predicates over TP types and their Pascal spelling for messages.
#include "sema/types.hpp"

#include <cassert>

namespace roopc::sema {

namespace {

Type *MakeInt(std::pmr::deque<Type> &types, IntKind k) {
  Type &t = types.emplace_back();
  t.kind = TypeKind::Integer;
  t.intKind = k;
  t.name = IntName(k);
  t.lo = IntMin(k);
  t.hi = IntMax(k);
  return &t;
}

} // namespace

TypeTable::TypeTable(std::shared_ptr<std::pmr::memory_resource> memory)
    : memory_(std::move(memory)),
      types_(memory_ ? memory_.get() : std::pmr::new_delete_resource()),
      objects_(memory_ ? memory_.get() : std::pmr::new_delete_resource()) {
  auto simple = [this](TypeKind kind, const char *name) {
    Type *t = make(kind);
    t->name = name;
    return t;
  };
  error_ = simple(TypeKind::Error, "<error>");
  void_ = simple(TypeKind::Void, "<no value>");
  for (int k = 0; k < 5; ++k)
    ints_[k] = MakeInt(types_, static_cast<IntKind>(k));
  Type *b = simple(TypeKind::Boolean, "boolean");
  b->lo = 0;
  b->hi = 1;
  b->intKind = IntKind::Byte;
  boolean_ = b;
  Type *c = simple(TypeKind::Char, "char");
  c->lo = 0;
  c->hi = 255;
  c->intKind = IntKind::Byte;
  char_ = c;
  const char *realNames[] = {"real", "single", "double", "extended", "comp"};
  for (int k = 0; k < 5; ++k) {
    Type *r = simple(TypeKind::Real, realNames[k]);
    r->realKind = static_cast<RealKind>(k);
    reals_[k] = r;
  }
  Type *s = simple(TypeKind::String, "string");
  s->maxLen = 255;
  string_ = s;
  text_ = simple(TypeKind::Text, "text");
  nil_ = simple(TypeKind::Nil, "nil");
  Type *p = simple(TypeKind::Pointer, "pointer");
  pointer_ = p;
}

Type *TypeTable::make(TypeKind kind) {
  Type &t = types_.emplace_back();
  t.kind = kind;
  return &t;
}

Type *TypeTable::makeObject() {
  Type *t = make(TypeKind::Object);
  t->object = &objects_.emplace_back();
  return t;
}

const Type *TypeTable::stringOf(int maxLen) {
  if (maxLen == 255)
    return string_;
  Type *t = make(TypeKind::String);
  t->maxLen = maxLen;
  return t;
}

bool IsError(const Type *t) { return t == nullptr || t->kind == TypeKind::Error; }

bool IsCharArray(const Type *t) {
  return t && t->kind == TypeKind::Array && !t->openArray && t->base && IsCharLike(t->base) &&
         t->index && OrdCount(t->index) <= 255;
}

const Type *OrdinalBase(const Type *t) {
  while (t && t->kind == TypeKind::Subrange)
    t = t->base;
  return t;
}

bool IsOrdinal(const Type *t) {
  if (!t)
    return false;
  switch (t->kind) {
  case TypeKind::Integer:
  case TypeKind::Boolean:
  case TypeKind::Char:
  case TypeKind::Enum:
  case TypeKind::Subrange:
    return true;
  default:
    return false;
  }
}

bool IsIntegerLike(const Type *t) {
  const Type *b = OrdinalBase(t);
  return b && b->kind == TypeKind::Integer;
}

bool IsReal(const Type *t) { return t && t->kind == TypeKind::Real; }
bool IsNumeric(const Type *t) { return IsIntegerLike(t) || IsReal(t); }

bool IsCharLike(const Type *t) {
  const Type *b = OrdinalBase(t);
  return b && b->kind == TypeKind::Char;
}

bool IsBooleanLike(const Type *t) {
  const Type *b = OrdinalBase(t);
  return b && b->kind == TypeKind::Boolean;
}

bool IsStringLike(const Type *t) {
  return t && (t->kind == TypeKind::String || IsCharLike(t));
}

bool IsPackedString(const Type *t) {
  return IsCharArray(t) && OrdLow(t->index) == 1 && OrdCount(t->index) <= 255;
}

bool IsStringValue(const Type *t) { return IsStringLike(t) || IsPackedString(t); }

std::int64_t OrdLow(const Type *t) { return t ? t->lo : 0; }
std::int64_t OrdHigh(const Type *t) { return t ? t->hi : 0; }
std::int64_t OrdCount(const Type *t) { return OrdHigh(t) - OrdLow(t) + 1; }

std::int64_t IntMin(IntKind k) {
  switch (k) {
  case IntKind::ShortInt:
    return -128;
  case IntKind::Byte:
  case IntKind::Word:
    return 0;
  case IntKind::Integer:
    return -32768;
  case IntKind::LongInt:
    return -2147483648LL;
  }
  return 0;
}

std::int64_t IntMax(IntKind k) {
  switch (k) {
  case IntKind::ShortInt:
    return 127;
  case IntKind::Byte:
    return 255;
  case IntKind::Integer:
    return 32767;
  case IntKind::Word:
    return 65535;
  case IntKind::LongInt:
    return 2147483647LL;
  }
  return 0;
}

const char *IntName(IntKind k) {
  switch (k) {
  case IntKind::ShortInt:
    return "shortint";
  case IntKind::Byte:
    return "byte";
  case IntKind::Integer:
    return "integer";
  case IntKind::Word:
    return "word";
  case IntKind::LongInt:
    return "longint";
  }
  return "integer";
}

int IntBits(IntKind k) {
  switch (k) {
  case IntKind::ShortInt:
  case IntKind::Byte:
    return 8;
  case IntKind::Integer:
  case IntKind::Word:
    return 16;
  case IntKind::LongInt:
    return 32;
  }
  return 16;
}

bool IntSigned(IntKind k) { return IntMin(k) < 0; }

IntKind StorageFor(std::int64_t lo, std::int64_t hi) {
  for (IntKind k : {IntKind::ShortInt, IntKind::Byte, IntKind::Integer, IntKind::Word})
    if (lo >= IntMin(k) && hi <= IntMax(k))
      return k;
  return IntKind::LongInt;
}

std::int64_t WrapTo(IntKind k, std::int64_t v) {
  const int bits = IntBits(k);
  const std::uint64_t mask = (std::uint64_t{1} << bits) - 1;
  std::uint64_t u = static_cast<std::uint64_t>(v) & mask;
  if (IntSigned(k) && (u >> (bits - 1)) != 0)
    return static_cast<std::int64_t>(u) - static_cast<std::int64_t>(std::uint64_t{1} << bits);
  return static_cast<std::int64_t>(u);
}

namespace {

std::string OrdinalValueName(const Type *t, std::int64_t v) {
  const Type *b = OrdinalBase(t);
  if (b && b->kind == TypeKind::Char) {
    if (v >= 32 && v < 127)
      return std::string("'") + static_cast<char>(v) + "'";
    return "#" + std::to_string(v);
  }
  if (b && b->kind == TypeKind::Enum && v >= 0 &&
      v < static_cast<std::int64_t>(b->enumerators.size()))
    return b->enumerators[static_cast<std::size_t>(v)];
  if (b && b->kind == TypeKind::Boolean)
    return v ? "true" : "false";
  return std::to_string(v);
}

} // namespace

std::string PascalName(const Type *t) {
  if (!t)
    return "<error>";
  if (!t->name.empty())
    return t->name;
  switch (t->kind) {
  case TypeKind::String:
    return "string[" + std::to_string(t->maxLen) + "]";
  case TypeKind::Subrange:
    return OrdinalValueName(t, t->lo) + ".." + OrdinalValueName(t, t->hi);
  case TypeKind::Enum: {
    std::string s = "(";
    for (std::size_t i = 0; i < t->enumerators.size(); ++i)
      s += (i ? ", " : "") + t->enumerators[i];
    return s + ")";
  }
  case TypeKind::Array:
    return "array[" + PascalName(t->index) + "] of " + PascalName(t->base);
  case TypeKind::Record:
    return "record";
  case TypeKind::Object:
    return "object";
  case TypeKind::Pointer:
    return "^" + PascalName(t->base);
  case TypeKind::Set:
    return "set of " + PascalName(t->base);
  case TypeKind::File:
    return t->base ? "file of " + PascalName(t->base) : "file";
  case TypeKind::Procedural:
    return t->result ? "function" : "procedure";
  default:
    return "<type>";
  }
}

} // namespace roopc::sema
