// TP 7's null-terminated strings under {$X+} (docs/codegen.md, "PChar"): `PChar` is
// `pas::Char *`; a zero-based character array `array[0..N] of Char` stands for a PChar where
// one is wanted (its first element's address) and for a string in Write/Writeln, Val, Assign
// and Rename (its characters up to the first #0); a string constant assigned to a PChar is a
// null-terminated copy with static storage that the program may write into, as in TP.
#pragma once

#include "array.hpp"
#include "string.hpp"
#include "strings.hpp"
#include "types.hpp"

#include <cstddef>
#include <cstring>

namespace pas {

/// The characters of a string constant and its #0, as a class template argument:
/// `pas::PCharLit<"Hello">()`.
template <std::size_t N> struct LiteralChars {
  Char c[N];
  constexpr LiteralChars(const char (&s)[N]) {
    for (std::size_t i = 0; i < N; ++i)
      c[i] = static_cast<Char>(s[i]);
  }
};

/// `P := 'text'`: a PChar to a writable null-terminated copy of the constant (one per
/// distinct constant in the program).
template <LiteralChars S> PChar PCharLit() {
  static auto chars = S;
  return chars.c;
}

/// `P := A` for a zero-based character array A: the address of A[0] (also of a const
/// parameter's array: TP does not stop a routine from writing through the pointer).
template <long long Hi> constexpr PChar PCharOf(const Array<Char, 0, Hi> &a) {
  return const_cast<PChar>(a.e);
}

/// A null-terminated string as a string value (Write, Val, Assign, Rename): the characters
/// up to the #0; nil is the empty string.
inline StrArg ZStr(const Char *p) {
  return p ? StrArg(p, static_cast<int>(std::strlen(reinterpret_cast<const char *>(p))))
           : StrArg(static_cast<const Char *>(nullptr), 0);
}
/// A zero-based character array: up to its first #0, or all of it when it holds none.
template <long long Hi> StrArg ZStr(const Array<Char, 0, Hi> &a) {
  const void *z = std::memchr(a.e, 0, static_cast<std::size_t>(Hi + 1));
  return StrArg(a.e, z ? static_cast<int>(static_cast<const Char *>(z) - a.e)
                       : static_cast<int>(Hi + 1));
}

/// A zero-based character array from a shorter string constant: the rest is #0 (TP's
/// `const Buf: array[0..79] of Char = 'TEST.PAS'`, and `Buf := 'TEST.PAS'` under {$X+}).
template <class A, std::size_t M> constexpr A FromCharsPadded(const char (&s)[M]) {
  static_assert(A::count >= static_cast<long long>(M - 1),
                "the string constant is longer than the character array");
  A a{};
  for (std::size_t i = 0; i + 1 < M; ++i)
    a.e[i] = static_cast<Char>(s[i]);
  return a;
}

/// Inc(P), Dec(P, n) of a PChar: P moves n characters.
template <class N = int>
  requires std::is_integral_v<N>
constexpr void Inc(PChar &p, N n = 1) {
  p += static_cast<std::ptrdiff_t>(n);
}
template <class N = int>
  requires std::is_integral_v<N>
constexpr void Dec(PChar &p, N n = 1) {
  p -= static_cast<std::ptrdiff_t>(n);
}

/// Str(x, A), Str(x:w, A), Str(x:w:d, A) into a zero-based character array: at most High(A)
/// characters, then #0.
namespace detail {
template <long long Hi> void store_z(Array<Char, 0, Hi> &a, const string &s) {
  const long long n = s.length() < Hi ? s.length() : Hi;
  for (long long i = 0; i < n; ++i)
    a.e[i] = s.chars()[i];
  a.e[n] = 0;
}
} // namespace detail
template <class T, long long Hi>
  requires std::is_arithmetic_v<T>
void Str(T x, Array<Char, 0, Hi> &a) {
  string s;
  Str(x, s);
  detail::store_z(a, s);
}
template <class T, long long Hi>
  requires std::is_arithmetic_v<T>
void Str(T x, long long width, Array<Char, 0, Hi> &a) {
  string s;
  Str(x, width, s);
  detail::store_z(a, s);
}
template <class T, long long Hi>
  requires std::is_floating_point_v<T> || std::is_same_v<T, comp>
void Str(T x, long long width, long long decimals, Array<Char, 0, Hi> &a) {
  string s;
  Str(x, width, decimals, s);
  detail::store_z(a, s);
}

// A number held in a storage type (packed.hpp: a 6-byte real, a packed or rounded field)
template <class S, long long Hi>
  requires IsStorage<S>
void Str(const S &x, Array<Char, 0, Hi> &a) {
  Str(Value(x), a);
}
template <class S, long long Hi>
  requires IsStorage<S>
void Str(const S &x, long long width, Array<Char, 0, Hi> &a) {
  Str(Value(x), width, a);
}
template <class S, long long Hi>
  requires IsStorage<S>
void Str(const S &x, long long width, long long decimals, Array<Char, 0, Hi> &a) {
  Str(Value(x), width, decimals, a);
}

/// P - Q: the number of characters between them, a Word in TP.
constexpr word PCharDiff(const Char *p, const Char *q) { return static_cast<word>(p - q); }

} // namespace pas
