// Turbo Pascal's typing rules: the type of integer constants, the common type of mixed integer
// operands, the precision TP computes in, and assignment compatibility with the implicit
// conversions it allows.
#pragma once

#include "sema/types.hpp"

namespace roopc::sema {

// The type TP gives an integer constant: the first of shortint, byte, integer, word, longint
// whose range holds the value.
IntKind ConstantIntKind(std::int64_t v);

// The smallest predefined integer type whose range includes both (TP's "common type"):
// integer and byte -> integer, integer and word -> longint.
IntKind CommonIntKind(IntKind a, IntKind b);

// The type a binary + - * div mod and or xor yields for integer operands of kinds a and b: the
// common type, computed in at least 16 bits as the 8086 code TP emits does (byte+byte is an
// integer-sized operation).
IntKind ArithIntKind(IntKind a, IntKind b);

// The integer kind that holds values of an integer-like type (its storage for subranges).
IntKind IntKindOf(const Type *t);

// What assigning a value of type `from` to a variable (or value parameter) of type `to` needs.
enum class Conversion {
  None,        // same representation
  IntToInt,    // between integer kinds (TP truncates to the target's bits)
  IntToReal,   // integer -> real
  RealToReal,  // between real kinds
  CharToString,
  StringToString, // between string lengths (truncating)
  NilToPointer,
  StringToCharArray, // a string constant of exactly the array's length (checked by sema);
                     // under {$X+} a shorter one for a zero-based array (the rest #0)
  // {$X+}'s null-terminated strings (sema/check_pchar.cpp):
  StringToPChar,     // a string or char constant as a PChar: a null-terminated copy
  CharArrayToPChar,  // a zero-based character array as a PChar: its first element's address
  PCharToString,     // a PChar or zero-based array as a string argument (Write, Val, Assign)
  // A string variable passed for a var parameter of another maximum length ({$V-}, or a
  // routine of a built-in unit): the callee works on a proxy of the parameter's type,
  // written back to the variable (truncated to its size) when the call's statement ends.
  VarStringProxy,
  Incompatible,
};
Conversion AssignConversion(const Type *to, const Type *from);

// Whether two types may be compared with = <> < ... (TP's compatible types), and operands of
// the same operator.
bool Comparable(const Type *a, const Type *b);

// Identical types for var parameters: TP requires the same type (same declaration), with the
// predefined types and string types matching structurally.
bool SameType(const Type *a, const Type *b);
// Procedural types: the same parameters (modes and types) and result.
bool SameSignature(const Type *a, const Type *b);

// Whether object type d is a (or the same as) descendant of object type a.
bool IsObjectDescendant(const Type *d, const Type *a);

} // namespace roopc::sema
