// The standard-routine table built from builtins.def and the per-shape argument rules.
#include "sema/builtins.hpp"

#include <array>
#include <cctype>

#include "sema/type_rules.hpp"

namespace roopc::sema {

namespace {

#define FUNC true
#define PROC false
constexpr BuiltinInfo kBuiltins[] = {
#define BUILTIN(id, name, kind, minArgs, maxArgs, shape, cppName)                                  \
  {Builtin::id, name, kind, minArgs, maxArgs, BuiltinShape::shape, cppName},
#include "sema/builtins.def"
};
#undef FUNC
#undef PROC

bool EqualsNoCase(std::string_view a, std::string_view b) {
  if (a.size() != b.size())
    return false;
  for (std::size_t i = 0; i < a.size(); ++i)
    if (std::tolower(static_cast<unsigned char>(a[i])) !=
        std::tolower(static_cast<unsigned char>(b[i])))
      return false;
  return true;
}

std::string Quote(const Type *t) { return "'" + PascalName(t) + "'"; }

BuiltinCheck Mismatch(int arg, const std::string &expected, const Type *got, TypeTable &types) {
  BuiltinCheck c;
  c.result = types.error();
  c.badArg = arg;
  c.message = "type mismatch: expected " + expected + ", got " + Quote(got);
  return c;
}

BuiltinCheck Ok(const Type *t) {
  BuiltinCheck c;
  c.result = t;
  return c;
}

bool Writable(const Type *t) {
  if (IsError(t))
    return true;
  const Type *b = OrdinalBase(t);
  if (b && b->kind == TypeKind::Enum)
    return false; // TP cannot write enumeration values
  return IsOrdinal(t) || IsReal(t) || t->kind == TypeKind::String || IsCharArray(t);
}

bool Readable(const Type *t) {
  if (IsError(t))
    return true;
  return IsIntegerLike(t) || IsReal(t) || IsCharLike(t) || t->kind == TypeKind::String;
}

} // namespace

std::span<const BuiltinInfo> AllBuiltins() { return kBuiltins; }

const BuiltinInfo *LookupBuiltin(std::string_view name) {
  for (const BuiltinInfo &b : kBuiltins)
    if (EqualsNoCase(b.name, name))
      return &b;
  return nullptr;
}

const BuiltinInfo &InfoOf(Builtin id) { return kBuiltins[static_cast<int>(id)]; }

bool BuiltinArgIsVar(const BuiltinInfo &info, int index) {
  switch (info.shape) {
  case BuiltinShape::IncDec:
  case BuiltinShape::DeleteProc:
  case BuiltinShape::SetElement:
  case BuiltinShape::AssignProc:
  case BuiltinShape::FileProc:
    return index == 0;
  case BuiltinShape::NewDispose:
    return index == 0;
  case BuiltinShape::GetMemShape:
  case BuiltinShape::FillCharShape:
  case BuiltinShape::SeekShape:
  case BuiltinShape::FilePosShape:
    return index == 0;
  case BuiltinShape::MoveShape:
  case BuiltinShape::GetDirShape:
    return index == 1;
  case BuiltinShape::BlockShape:
    return index != 2;
  case BuiltinShape::SetTextBufShape:
    return index <= 1;
  case BuiltinShape::StrProc:
  case BuiltinShape::InsertProc:
    return index == 1;
  case BuiltinShape::ValProc:
    return index >= 1;
  case BuiltinShape::ReadArgs:
    return true;
  default:
    return false;
  }
}

BuiltinCheck CheckBuiltinCall(const BuiltinInfo &info, std::span<const Type *const> args,
                              TypeTable &types) {
  const int n = static_cast<int>(args.size());
  if (n < info.minArgs || (info.maxArgs >= 0 && n > info.maxArgs)) {
    BuiltinCheck c;
    c.result = types.error();
    if (info.maxArgs == 0)
      c.message = std::string("'") + info.name + "' takes no arguments";
    else if (info.minArgs == info.maxArgs)
      c.message = std::string("'") + info.name + "' expects " + std::to_string(info.minArgs) +
                  (info.minArgs == 1 ? " argument" : " arguments") + ", got " +
                  std::to_string(n);
    else
      c.message = std::string("wrong number of arguments to '") + info.name + "'";
    return c;
  }
  const Type *voidT = types.voidType();
  const Type *realT = types.real(RealKind::Real);
  const Type *longT = types.integer(IntKind::LongInt);
  switch (info.shape) {
  case BuiltinShape::NumericSame: {
    const Type *a = args[0];
    if (IsError(a))
      return Ok(types.error());
    if (IsReal(a))
      return Ok(a);
    if (IsIntegerLike(a))
      return Ok(types.integer(IntKindOf(a)));
    return Mismatch(0, "a number", a, types);
  }
  case BuiltinShape::RealOfNumeric:
  case BuiltinShape::LongintOfReal:
    if (!IsError(args[0]) && !IsNumeric(args[0]))
      return Mismatch(0, "'real'", args[0], types);
    return Ok(info.shape == BuiltinShape::RealOfNumeric ? realT : longT);
  case BuiltinShape::RealNoArgs:
    return Ok(realT);
  case BuiltinShape::BooleanOfInteger:
    if (!IsError(args[0]) && !IsIntegerLike(args[0]))
      return Mismatch(0, "an integer", args[0], types);
    return Ok(types.boolean());
  case BuiltinShape::LongintOfOrdinal:
    if (!IsError(args[0]) && !IsOrdinal(args[0]))
      return Mismatch(0, "an ordinal value", args[0], types);
    return Ok(longT);
  case BuiltinShape::CharOfInteger:
    if (!IsError(args[0]) && !IsIntegerLike(args[0]))
      return Mismatch(0, "an integer", args[0], types);
    return Ok(types.charType());
  case BuiltinShape::OrdinalSame:
    if (IsError(args[0]))
      return Ok(types.error());
    if (!IsOrdinal(args[0]))
      return Mismatch(0, "an ordinal value", args[0], types);
    return Ok(IsIntegerLike(args[0]) ? types.integer(IntKindOf(args[0])) : OrdinalBase(args[0]));
  case BuiltinShape::IncDec:
    if (!IsError(args[0]) && !IsOrdinal(args[0]))
      return Mismatch(0, "an ordinal variable", args[0], types);
    if (n == 2 && !IsError(args[1]) && !IsIntegerLike(args[1]))
      return Mismatch(1, "an integer", args[1], types);
    return Ok(voidT);
  case BuiltinShape::IntegerOfString:
    if (!IsError(args[0]) && !IsStringLike(args[0]))
      return Mismatch(0, "'string'", args[0], types);
    return Ok(types.integer(IntKind::Integer));
  case BuiltinShape::StringOfStringIntInt:
    if (!IsError(args[0]) && !IsStringValue(args[0]))
      return Mismatch(0, "'string'", args[0], types);
    for (int i = 1; i < 3; ++i)
      if (!IsError(args[i]) && !IsIntegerLike(args[i]))
        return Mismatch(i, "'integer'", args[i], types);
    return Ok(types.string255());
  case BuiltinShape::ByteOfStringString:
    for (int i = 0; i < 2; ++i)
      if (!IsError(args[i]) && !IsStringValue(args[i]))
        return Mismatch(i, "'string'", args[i], types);
    return Ok(types.integer(IntKind::Byte));
  case BuiltinShape::StringOfStrings:
    for (int i = 0; i < n; ++i)
      if (!IsError(args[i]) && !IsStringValue(args[i]))
        return Mismatch(i, "'string'", args[i], types);
    return Ok(types.string255());
  case BuiltinShape::CharOfChar:
    if (!IsError(args[0]) && !IsCharLike(args[0]))
      return Mismatch(0, "'char'", args[0], types);
    return Ok(types.charType());
  case BuiltinShape::WriteArgs:
  case BuiltinShape::ReadArgs: {
    const bool write = info.shape == BuiltinShape::WriteArgs;
    for (int i = 0; i < n; ++i) {
      const Type *a = args[i];
      if (i == 0 && a && a->kind == TypeKind::Text)
        continue;
      if (i == 0 && a && a->kind == TypeKind::File) {
        // a typed file: every item is a value (Write) or variable (Read) of its element type
        bool ok = a->base != nullptr;
        for (int j = 1; ok && j < n; ++j)
          ok = IsError(args[j]) ||
               (write ? AssignConversion(a->base, args[j]) != Conversion::Incompatible
                      : SameType(a->base, args[j]));
        if (!ok) {
          BuiltinCheck c;
          c.result = types.error();
          c.badArg = 0;
          c.message = std::string("cannot ") + (write ? "write" : "read") +
                      " these values with " + Quote(a);
          return c;
        }
        return Ok(voidT);
      }
      if (write ? !Writable(a) : !Readable(a)) {
        BuiltinCheck c;
        c.result = types.error();
        c.badArg = i;
        c.message = std::string("cannot ") + (write ? "write" : "read") + " a value of type " +
                    Quote(a);
        return c;
      }
    }
    return Ok(voidT);
  }
  case BuiltinShape::NoArgs:
  case BuiltinShape::ExitShape:
  case BuiltinShape::LoopControl:
    return Ok(voidT);
  case BuiltinShape::StrProc:
    if (!IsError(args[0]) && !IsNumeric(args[0]))
      return Mismatch(0, "a number", args[0], types);
    if (!IsError(args[1]) && args[1]->kind != TypeKind::String)
      return Mismatch(1, "a string variable", args[1], types);
    return Ok(voidT);
  case BuiltinShape::ValProc:
    if (!IsError(args[0]) && !IsStringLike(args[0]))
      return Mismatch(0, "'string'", args[0], types);
    if (!IsError(args[1]) && !IsNumeric(args[1]))
      return Mismatch(1, "a number variable", args[1], types);
    if (!IsError(args[2]) && !IsIntegerLike(args[2]))
      return Mismatch(2, "an integer variable", args[2], types);
    return Ok(voidT);
  case BuiltinShape::DeleteProc:
  case BuiltinShape::InsertProc: {
    const int strVar = info.shape == BuiltinShape::DeleteProc ? 0 : 1;
    if (!IsError(args[strVar]) && args[strVar]->kind != TypeKind::String)
      return Mismatch(strVar, "a string variable", args[strVar], types);
    if (strVar == 1 && !IsError(args[0]) && !IsStringLike(args[0]))
      return Mismatch(0, "'string'", args[0], types);
    for (int i = strVar == 0 ? 1 : 2; i < 3; ++i)
      if (!IsError(args[i]) && !IsIntegerLike(args[i]))
        return Mismatch(i, "'integer'", args[i], types);
    return Ok(voidT);
  }
  case BuiltinShape::RandomShape:
    if (n == 0)
      return Ok(realT);
    if (!IsError(args[0]) && !IsIntegerLike(args[0]))
      return Mismatch(0, "'word'", args[0], types);
    return Ok(types.integer(IntKind::Word));
  case BuiltinShape::HighLow:
    return Ok(types.error()); // computed by the checker, which sees type names
  case BuiltinShape::SetElement:
    if (!IsError(args[0]) && args[0]->kind != TypeKind::Set)
      return Mismatch(0, "a set variable", args[0], types);
    if (!IsError(args[0]) && !IsError(args[1]) && args[0]->base &&
        AssignConversion(args[0]->base, args[1]) == Conversion::Incompatible)
      return Mismatch(1, Quote(args[0]->base), args[1], types);
    return Ok(voidT);
  case BuiltinShape::AssignProc:
    if (!IsError(args[0]) && args[0]->kind != TypeKind::Text && args[0]->kind != TypeKind::File)
      return Mismatch(0, "a file variable", args[0], types);
    if (!IsError(args[1]) && !IsStringLike(args[1]))
      return Mismatch(1, "'string'", args[1], types);
    return Ok(voidT);
  case BuiltinShape::FileProc:
    if (!IsError(args[0]) && args[0]->kind != TypeKind::Text && args[0]->kind != TypeKind::File)
      return Mismatch(0, "a file variable", args[0], types);
    if (n == 2 && !IsError(args[0]) && (args[0]->kind != TypeKind::File || args[0]->base))
      return Mismatch(0, "an untyped file (a record size is given)", args[0], types);
    if (n == 2 && !IsError(args[1]) && !IsIntegerLike(args[1]))
      return Mismatch(1, "'word'", args[1], types);
    return Ok(voidT);
  case BuiltinShape::SizeOfShape:
  case BuiltinShape::AddrShape:
  case BuiltinShape::Unsupported:
  case BuiltinShape::MachineShape:
    return Ok(types.error()); // computed by the checker, which sees type names
  case BuiltinShape::GetMemShape:
    if (!IsError(args[0]) && args[0]->kind != TypeKind::Pointer)
      return Mismatch(0, "a pointer variable", args[0], types);
    if (!IsError(args[1]) && !IsIntegerLike(args[1]))
      return Mismatch(1, "'word'", args[1], types);
    return Ok(voidT);
  case BuiltinShape::LongintNoArgs:
    return Ok(longT);
  case BuiltinShape::AssignedShape:
    if (!IsError(args[0]) && args[0]->kind != TypeKind::Pointer &&
        args[0]->kind != TypeKind::Procedural && args[0]->kind != TypeKind::Nil)
      return Mismatch(0, "a pointer or procedural value", args[0], types);
    return Ok(types.boolean());
  case BuiltinShape::FillCharShape:
    if (!IsError(args[1]) && !IsIntegerLike(args[1]))
      return Mismatch(1, "'word'", args[1], types);
    if (!IsError(args[2]) && !IsOrdinal(args[2]))
      return Mismatch(2, "a byte or a char", args[2], types);
    return Ok(voidT);
  case BuiltinShape::MoveShape:
    if (!IsError(args[2]) && !IsIntegerLike(args[2]))
      return Mismatch(2, "'word'", args[2], types);
    return Ok(voidT);
  case BuiltinShape::SeekShape:
    if (!IsError(args[0]) && args[0]->kind != TypeKind::File)
      return Mismatch(0, "a typed or untyped file", args[0], types);
    if (!IsError(args[1]) && !IsIntegerLike(args[1]))
      return Mismatch(1, "'longint'", args[1], types);
    return Ok(voidT);
  case BuiltinShape::FilePosShape:
    if (!IsError(args[0]) && args[0]->kind != TypeKind::File)
      return Mismatch(0, "a typed or untyped file", args[0], types);
    return Ok(longT);
  case BuiltinShape::BlockShape:
    if (!IsError(args[0]) && (args[0]->kind != TypeKind::File || args[0]->base))
      return Mismatch(0, "an untyped file", args[0], types);
    if (!IsError(args[2]) && !IsIntegerLike(args[2]))
      return Mismatch(2, "'word'", args[2], types);
    if (n == 4 && !IsError(args[3]) && !IsIntegerLike(args[3]))
      return Mismatch(3, "an integer variable", args[3], types);
    return Ok(voidT);
  case BuiltinShape::StringArgProc:
    if (!IsError(args[0]) && !IsStringLike(args[0]))
      return Mismatch(0, "'string'", args[0], types);
    return Ok(voidT);
  case BuiltinShape::GetDirShape:
    if (!IsError(args[0]) && !IsIntegerLike(args[0]))
      return Mismatch(0, "'byte'", args[0], types);
    if (!IsError(args[1]) && args[1]->kind != TypeKind::String)
      return Mismatch(1, "a string variable", args[1], types);
    return Ok(voidT);
  case BuiltinShape::SetTextBufShape:
    if (!IsError(args[0]) && args[0]->kind != TypeKind::Text)
      return Mismatch(0, "a text file variable", args[0], types);
    if (n == 3 && !IsError(args[2]) && !IsIntegerLike(args[2]))
      return Mismatch(2, "'word'", args[2], types);
    return Ok(voidT);
  case BuiltinShape::EofShape:
    if (n == 1 && !IsError(args[0]) && args[0]->kind != TypeKind::Text &&
        args[0]->kind != TypeKind::File)
      return Mismatch(0, "a file variable", args[0], types);
    return Ok(types.boolean());
  case BuiltinShape::IntegerNoArgs:
    return Ok(types.integer(IntKind::Integer));
  case BuiltinShape::ByteOfInteger:
  case BuiltinShape::IntegerSame:
    if (IsError(args[0]))
      return Ok(types.error());
    if (!IsIntegerLike(args[0]))
      return Mismatch(0, "an integer", args[0], types);
    return Ok(info.shape == BuiltinShape::ByteOfInteger ? types.integer(IntKind::Byte)
                                                         : types.integer(IntKindOf(args[0])));
  case BuiltinShape::TypeOfShape:
    return Ok(types.untypedPointer());
  case BuiltinShape::NewDispose:
    if (!IsError(args[0]) && (args[0]->kind != TypeKind::Pointer || !args[0]->base))
      return Mismatch(0, "a typed pointer variable", args[0], types);
    return Ok(voidT);
  case BuiltinShape::StringOfInteger:
    if (!IsError(args[0]) && !IsIntegerLike(args[0]))
      return Mismatch(0, "'integer'", args[0], types);
    return Ok(types.string255());
  case BuiltinShape::OptionalInteger:
    if (n == 1 && !IsError(args[0]) && !IsIntegerLike(args[0]))
      return Mismatch(0, "'word'", args[0], types);
    return Ok(voidT);
  }
  return Ok(types.error());
}

} // namespace roopc::sema
