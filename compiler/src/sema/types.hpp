// The Turbo Pascal type representation used by semantic analysis and the emitter: one Type
// node per distinct TP type, owned by a TypeTable, compared by identity (TP's name
// equivalence), with the predefined types created once per table.
#pragma once

#include <cstdint>
#include <deque>
#include <memory>
#include <memory_resource>
#include <string>
#include <vector>

namespace roopc::sema {

enum class TypeKind {
  Error,      // the type of an erroneous expression; compatible with everything (no cascades)
  Void,       // the "result" of a procedure call
  Integer,    // shortint, byte, integer, word, longint, comp is a real in TP
  Boolean,
  Char,
  Enum,
  Subrange,   // lo..hi of a host ordinal type
  Real,       // real, single, double, extended, comp
  String,     // string[N], string = string[255]
  Array,
  Record,
  Pointer,
  Set,
  File,       // file of T (elem set) or untyped file (elem null)
  Text,
  Procedural,
  Object,
  Nil,        // the type of the literal nil
};

// The five predefined integer types, in TP's order of range size for the common-type rule.
enum class IntKind { ShortInt, Byte, Integer, Word, LongInt };
enum class RealKind { Real, Single, Double, Extended, Comp };

struct Type;
struct Routine;
struct Symbol;

struct Field {
  std::string name; // spelling of the declaration
  const Type *type = nullptr;
  // Variant records: the variant of each enclosing variant part, outermost first ({} for the
  // fixed part, {1} for the second variant, {1, 0} for the first variant nested in it).
  std::vector<int> variant;
};

struct Param {
  enum class Mode { Value, Var, Const };
  std::string name;
  const Type *type = nullptr; // null for an untyped var/const parameter
  Mode mode = Mode::Value;
};

// A method of an object type (sema/check_object.cpp fills these in).
struct Method {
  enum class Kind { Procedure, Function, Constructor, Destructor };
  std::string name;            // spelling of the declaration
  Kind kind = Kind::Procedure;
  bool isVirtual = false;
  bool isPrivate = false;
  Routine *routine = nullptr;  // parameters, result, the body's scope
  const Type *owner = nullptr; // the object type declaring it
  const Method *overrides = nullptr; // the ancestor's virtual method this one redefines
  std::uint32_t declOffset = 0;
  bool defined = false;        // its implementation has been seen
};

// What an object type adds to a Type: its ancestor and methods, its members as symbols.
struct ObjectInfo {
  const Type *parent = nullptr;
  std::deque<Method> methods;            // own methods, in declaration order
  std::vector<bool> fieldPrivate;        // per own field (Type::fields)
  std::vector<Symbol *> fieldSymbols;    // per own field
  std::vector<Symbol *> methodSymbols;   // per own method
  bool hasVmt = false;                   // it or an ancestor declares a virtual method
  // Its root is the Objects unit's TObject, whose Init zero-fills every field of the object
  // after the VMT link, whatever its type (check_code_address.cpp, emit_code_address.cpp).
  bool zeroInit = false;
  std::uint32_t declOffset = 0;
};

struct Type {
  TypeKind kind = TypeKind::Error;
  std::string name;              // declared name ("" for anonymous types)
  IntKind intKind = IntKind::Integer; // Integer: which one; Subrange/Enum: the storage type
  RealKind realKind = RealKind::Real;
  std::int64_t lo = 0, hi = 0;   // ordinal range (every ordinal kind)
  const Type *base = nullptr;    // Subrange host, Array/Set/File/Pointer element/target
  const Type *index = nullptr;   // Array index type (an ordinal type)
  int maxLen = 255;              // String
  // The integer constants the source named (`1..MaxParts`, `string[MaxName]`), so the C++
  // names them too: Subrange bounds; String: hiConst is the length. Null for literals and
  // other expressions.
  const Symbol *loConst = nullptr, *hiConst = nullptr;
  bool openArray = false;        // Array: `array of T` (a parameter; index is 0..0, not used)
  bool arrayOfConst = false;     // Array: `array of const` (an open array of TVarRec)
  // A type the runtime declares (System's TVarRec): its C++ spelling, never emitted.
  std::string cppName;
  std::vector<std::string> enumerators; // Enum
  std::vector<Field> fields;     // Record/Object, in declaration order
  std::vector<Param> params;     // Procedural
  const Type *result = nullptr;  // Procedural: function result, null for a procedure
  // `name` was given by a type declaration (the emitter declares it and refers to it by name);
  // false for predefined and anonymous types.
  bool declared = false;
  int declLevel = 0; // routine nesting level of that declaration (0 = program level)
  std::string unit;  // the unit declaring it ("" for the program): its C++ namespace
  ObjectInfo *object = nullptr; // Object: ancestor, methods (owned by the TypeTable)
};

// Owns every type of one compilation; pointers it hands out stay valid for its lifetime.
class TypeTable {
public:
  // The types live in `memory` (sema::Check passes the module's arena; null: the heap).
  explicit TypeTable(std::shared_ptr<std::pmr::memory_resource> memory = nullptr);
  TypeTable(const TypeTable &) = delete;
  TypeTable &operator=(const TypeTable &) = delete;

  const Type *error() const { return error_; }
  const Type *voidType() const { return void_; }
  const Type *integer(IntKind k) const { return ints_[static_cast<int>(k)]; }
  const Type *boolean() const { return boolean_; }
  const Type *charType() const { return char_; }
  const Type *real(RealKind k) const { return reals_[static_cast<int>(k)]; }
  const Type *string255() const { return string_; }
  const Type *text() const { return text_; }
  const Type *nil() const { return nil_; }
  const Type *untypedPointer() const { return pointer_; }

  const Type *stringOf(int maxLen);
  // Appends a new type and returns it for the caller to fill in before others see it.
  Type *make(TypeKind kind);
  // A new object type with its (empty) ObjectInfo.
  Type *makeObject();

private:
  std::shared_ptr<std::pmr::memory_resource> memory_; // kept alive while the types are
  std::pmr::deque<Type> types_;
  std::pmr::deque<ObjectInfo> objects_;
  const Type *error_, *void_, *boolean_, *char_, *string_, *text_, *nil_, *pointer_;
  const Type *ints_[5];
  const Type *reals_[5];
};

// TP's ordinal types: integer kinds, boolean, char, enumerations and subranges of them.
bool IsOrdinal(const Type *t);
bool IsIntegerLike(const Type *t); // integer kinds and subranges of them
bool IsReal(const Type *t);
bool IsNumeric(const Type *t);
bool IsCharLike(const Type *t);    // char and subranges of char
bool IsBooleanLike(const Type *t);
bool IsStringLike(const Type *t);  // string[N], char, packed array of char counts separately
bool IsError(const Type *t);
// array[lo..hi] of char (not open): compared and written like a string, as TP does.
bool IsCharArray(const Type *t);
// TP's packed string type: array[1..N] of Char (`packed` or not), N <= 255: a string value of
// its N characters for string operands and value parameters.
bool IsPackedString(const Type *t);
// A string, a char or a packed string: what `+`, Pos, Copy and Concat take.
bool IsStringValue(const Type *t);
// Strips subranges: the host type whose operations apply.
const Type *OrdinalBase(const Type *t);
// The value range of an ordinal type.
std::int64_t OrdLow(const Type *t);
std::int64_t OrdHigh(const Type *t);
// Number of elements of an ordinal type (hi - lo + 1).
std::int64_t OrdCount(const Type *t);

// The type as a Pascal programmer writes it, for diagnostics: 'integer', 'string[20]',
// 'array[1..10] of real'.
std::string PascalName(const Type *t);

// Range of a predefined integer type.
std::int64_t IntMin(IntKind k);
std::int64_t IntMax(IntKind k);
const char *IntName(IntKind k);
int IntBits(IntKind k);
bool IntSigned(IntKind k);
// The storage TP gives a subrange lo..hi: the first of shortint, byte, integer, word, longint
// that holds it.
IntKind StorageFor(std::int64_t lo, std::int64_t hi);
// Wraps v to the bits of k (TP's modular integer arithmetic).
std::int64_t WrapTo(IntKind k, std::int64_t v);

} // namespace roopc::sema
