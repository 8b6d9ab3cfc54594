// String standard routines: Length, Copy, Pos, Concat, UpCase, Delete, Insert, Str, Val,
// ParamStr, and the memory routines FillChar and Move.
#pragma once

#include "loc.hpp"
#include "packed.hpp"
#include "string.hpp"
#include "types.hpp"
#include "untyped.hpp"

#include <cstring>
#include <type_traits>

namespace pas {

constexpr integer Length(StrArg s) { return static_cast<integer>(s.size()); }

/// Copy(s, index, count): at most `count` characters from position `index`; empty when
/// index is past the end or count <= 0. An index below 1 is taken as 1.
constexpr string Copy(StrArg s, long long index, long long count) {
  string r; // characters past the length are left unset, as in operator+
  if (std::is_constant_evaluated())
    for (Char &c : r.s)
      c = 0;
  if (index < 1)
    index = 1;
  long long n = 0;
  if (index <= s.size() && count > 0) {
    n = s.size() - index + 1;
    if (count < n)
      n = count;
  }
  s.copy_to(r.s + 1, static_cast<int>(index - 1), static_cast<int>(n));
  r.s[0] = static_cast<Char>(n);
  return r;
}

/// Pos(sub, s): the position of the first occurrence of sub in s, 0 if none (or sub empty).
constexpr integer Pos(StrArg sub, StrArg s) {
  if (sub.size() == 0)
    return 0;
  for (int i = 0; i + sub.size() <= s.size(); ++i) {
    int j = 0;
    while (j < sub.size() && s[i + j] == sub[j])
      ++j;
    if (j == sub.size())
      return static_cast<integer>(i + 1);
  }
  return 0;
}

/// Concat(s1, s2, ...): the concatenation truncated at 255 characters.
template <class... S> constexpr string Concat(const S &...parts) {
  string r{};
  r.s[0] = 0;
  (r.append(StrArg(parts)), ...); // in place: no 256-byte temporary per part
  return r;
}

/// UpCase(c): a..z to A..Z, anything else unchanged.
constexpr Char UpCase(Char c) { return c >= 'a' && c <= 'z' ? static_cast<Char>(c - 32) : c; }
constexpr Char UpCase(char c) { return UpCase(static_cast<Char>(c)); }

/// Delete(s, index, count): removes up to `count` characters from position `index`.
template <int N> constexpr void Delete(String<N> &s, long long index, long long count) {
  int len = s.length();
  if (index < 1 || index > len || count <= 0)
    return;
  if (count > len - index + 1)
    count = len - index + 1;
  for (long long i = index; i + count <= len; ++i)
    s.s[i] = s.s[i + count];
  s.s[0] = static_cast<Char>(len - count);
}

/// Insert(source, s, index): inserts source before position `index` (clamped to 1 and
/// length+1), truncating the result to N characters.
template <int N> constexpr void Insert(StrArg source, String<N> &s, long long index) {
  if (source.size() == 0)
    return;
  int len = s.length();
  if (index < 1)
    index = 1;
  if (index > len + 1)
    index = len + 1;
  string r = Copy(s, 1, index - 1) + source;
  r = r + Copy(s, index, len - index + 1);
  s = r;
}

/// ParamStr(i): the i-th command-line parameter, ParamStr(0) the program's path, empty
/// outside 0..ParamCount.
string ParamStr(long long i);

namespace detail {
string str_int(long long v, long long width);
/// The characters of str_int(v, width) written to `out`, at most `cap`; returns how many.
/// Str of an integer writes straight into its string (no 256-byte temporary to copy).
int str_int_to(long long v, long long width, Char *out, int cap);
string str_real(double v, long long width, long long decimals);
string str_ext(long double v, long long width, long long decimals);
/// Parses `s` as TP's Val does; returns 0 and sets *value or returns the error position.
integer val_int(StrArg s, long long &value, long long lo, long long hi);
integer val_real(StrArg s, long double &value);
} // namespace detail

/// Str(x, s), Str(x:w, s), Str(x:w:d, s): x as Write would format it, into s.
template <class T, int N>
  requires std::is_arithmetic_v<T>
void Str(T x, String<N> &s) {
  if constexpr (std::is_same_v<T, comp>)
    s = detail::str_ext(static_cast<long double>(x), detail::NoWidth, detail::NoDecimals);
  else if constexpr (std::is_same_v<T, double>)
    s = detail::str_real(x, detail::NoWidth, detail::NoDecimals);
  else if constexpr (std::is_floating_point_v<T>)
    s = detail::str_ext(x, detail::NoWidth, detail::NoDecimals);
  else
    s.set_length(detail::str_int_to(static_cast<long long>(x), 0, s.chars(), N));
}
template <class T, int N>
  requires std::is_arithmetic_v<T>
void Str(T x, long long width, String<N> &s) {
  if constexpr (std::is_same_v<T, comp>)
    s = detail::str_ext(static_cast<long double>(x), width, detail::NoDecimals);
  else if constexpr (std::is_same_v<T, double>)
    s = detail::str_real(x, width, detail::NoDecimals);
  else if constexpr (std::is_floating_point_v<T>)
    s = detail::str_ext(x, width, detail::NoDecimals);
  else
    s.set_length(detail::str_int_to(static_cast<long long>(x), width, s.chars(), N));
}
template <class T, int N>
  requires std::is_floating_point_v<T> || std::is_same_v<T, comp>
void Str(T x, long long width, long long decimals, String<N> &s) {
  if constexpr (std::is_same_v<T, comp>)
    s = detail::str_ext(static_cast<long double>(x), width, decimals);
  else if constexpr (std::is_same_v<T, double>)
    s = detail::str_real(x, width, decimals);
  else
    s = detail::str_ext(x, width, decimals);
}

// A variable's storage type (packed.hpp) is written as its value.
template <class S, int N>
  requires IsStorage<S>
void Str(const S &x, String<N> &s) {
  Str(Value(x), s);
}
template <class S, int N>
  requires IsStorage<S>
void Str(const S &x, long long width, String<N> &s) {
  Str(Value(x), width, s);
}
template <class S, int N>
  requires IsStorage<S>
void Str(const S &x, long long width, long long decimals, String<N> &s) {
  Str(Value(x), width, decimals, s);
}

/// Val(s, v, code): converts s (leading blanks allowed) to v's type; code is 0, or the
/// 1-based position of the first character that does not fit, v then being 0.
template <class T, class C>
  requires std::is_arithmetic_v<T> && std::is_integral_v<C>
void Val(StrArg s, T &v, C &code);
/// Val into variables held in storage types (packed.hpp): through their values.
template <class T, class C>
  requires(IsStorage<T> || IsStorage<C>) && std::is_arithmetic_v<ValueType<T>> &&
          std::is_integral_v<ValueType<C>>
void Val(StrArg s, T &v, C &code) {
  ValueType<T> x{};
  ValueType<C> c{};
  Val(s, x, c);
  v = x;
  code = c;
}
template <class T, class C>
  requires std::is_arithmetic_v<T> && std::is_integral_v<C>
void Val(StrArg s, T &v, C &code) {
  if constexpr (std::is_floating_point_v<T>) {
    long double r = 0;
    code = static_cast<C>(detail::val_real(s, r));
    v = code == 0 ? static_cast<T>(r) : T(0);
  } else {
    long long r = 0;
    code = static_cast<C>(
        detail::val_int(s, r, std::is_signed_v<T> ? -(1ll << 31) : 0,
                        std::is_signed_v<T> ? (1ll << 31) - 1 : (1ll << 32) - 1));
    v = code == 0 ? static_cast<T>(r) : T(0);
  }
}

/// FillChar(x, count, value): sets `count` bytes of x to value.
template <class T, class V> void FillChar(T &&x, long long count, V value) {
  if (count > 0)
    std::memset(address_of(x), static_cast<unsigned char>(value),
                static_cast<std::size_t>(count));
}
/// Move(source, dest, count): copies `count` bytes, overlapping or not.
template <class S, class D> void Move(const S &source, D &&dest, long long count) {
  if (count > 0)
    std::memmove(address_of(dest), address_of(source), static_cast<std::size_t>(count));
}

} // namespace pas
