// TP 7's null-terminated strings (the Language Guide's "Using null-terminated strings"): the
// predicates sema and the emitter share. The rules themselves are in check_pchar.cpp.
#pragma once

#include "sema/types.hpp"

namespace roopc::sema {

// A character pointer: System's PChar (= ^Char) or any other pointer type to Char.
bool IsCharPointer(const Type *t);
// A zero-based character array `array[0..N] of Char` (not an open array): with {$X+} it
// stands for a PChar and holds a null-terminated string.
bool IsZeroBasedCharArray(const Type *t);
// Either of the two: a null-terminated string.
inline bool IsNullTerminated(const Type *t) {
  return IsCharPointer(t) || IsZeroBasedCharArray(t);
}

} // namespace roopc::sema
