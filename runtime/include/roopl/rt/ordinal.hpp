// Ordinal standard routines: Ord, Chr, Succ, Pred, Inc, Dec, Odd, and the for-loop helpers.
//
// Inc/Dec/Succ/Pred wrap in the variable's own type (as TP does under {$R-} {$Q-}); they work
// on integers, Char, bool and enumerations.
#pragma once

#include "packed.hpp"
#include "types.hpp"

#include <type_traits>

namespace pas {

namespace detail {
template <class T> constexpr long long ordinal(T v) {
  if constexpr (IsStorage<T>)
    return ordinal(Value(v));
  else if constexpr (std::is_enum_v<T>)
    return static_cast<long long>(static_cast<std::underlying_type_t<T>>(v));
  else
    return static_cast<long long>(v);
}
template <class T> constexpr T from_ordinal(long long v) {
  if constexpr (IsStorage<T>)
    return T(from_ordinal<ValueType<T>>(v));
  else if constexpr (std::is_enum_v<T>)
    return static_cast<T>(static_cast<std::underlying_type_t<T>>(v));
  else if constexpr (std::is_same_v<T, bool>)
    return static_cast<T>(v & 1);
  else
    return static_cast<T>(v);
}
} // namespace detail

/// Ord(x): the ordinal number as a longint (TP 7's result type).
template <class T>
  requires std::is_integral_v<T> || std::is_enum_v<T>
constexpr longint Ord(T x) {
  return static_cast<longint>(detail::ordinal(x));
}

/// Chr(n): the character with code n (mod 256).
constexpr Char Chr(long long n) { return static_cast<Char>(n); }

/// Odd(n).
template <class T>
  requires std::is_integral_v<T>
constexpr bool Odd(T n) {
  return (n & 1) != 0;
}

template <class T>
  requires std::is_integral_v<T> || std::is_enum_v<T>
constexpr T Succ(T x) {
  return detail::from_ordinal<T>(detail::ordinal(x) + 1);
}
template <class T>
  requires std::is_integral_v<T> || std::is_enum_v<T>
constexpr T Pred(T x) {
  return detail::from_ordinal<T>(detail::ordinal(x) - 1);
}

/// Inc(x), Inc(x, n): x := x + n wrapped in x's type.
template <class T, class N = int>
  requires(std::is_integral_v<ValueType<T>> || std::is_enum_v<ValueType<T>>) &&
          std::is_integral_v<ValueType<N>>
constexpr void Inc(T &x, N n = 1) {
  x = detail::from_ordinal<T>(detail::ordinal(x) + static_cast<long long>(Value(n)));
}
/// Dec(x), Dec(x, n).
template <class T, class N = int>
  requires(std::is_integral_v<ValueType<T>> || std::is_enum_v<ValueType<T>>) &&
          std::is_integral_v<ValueType<N>>
constexpr void Dec(T &x, N n = 1) {
  x = detail::from_ordinal<T>(detail::ordinal(x) - static_cast<long long>(Value(n)));
}

// A variable's storage type (packed.hpp) is taken as its value.
template <class S>
  requires IsStorage<S>
constexpr longint Ord(const S &x) {
  return Ord(Value(x));
}
template <class S>
  requires IsStorage<S>
constexpr bool Odd(const S &x) {
  return Odd(Value(x));
}
template <class S>
  requires IsStorage<S>
constexpr ValueType<S> Succ(const S &x) {
  return Succ(Value(x));
}
template <class S>
  requires IsStorage<S>
constexpr ValueType<S> Pred(const S &x) {
  return Pred(Value(x));
}

/// `for v := first to last do`: `for (pas::ForRange r(v, first, last); r; r.next())`.
/// Evaluates both bounds once, runs no iteration when first > last, never steps past `last`
/// (so a loop up to the type's maximum ends).
template <class T> class ForRange {
public:
  constexpr ForRange(T &v, long long first, long long last)
      : v_(v), last_(last), more_(first <= last) {
    if (more_)
      v_ = detail::from_ordinal<T>(first);
  }
  constexpr explicit operator bool() const { return more_; }
  constexpr void next() {
    if (detail::ordinal(v_) >= last_)
      more_ = false;
    else
      v_ = detail::from_ordinal<T>(detail::ordinal(v_) + 1);
  }

private:
  T &v_;
  long long last_;
  bool more_;
};
template <class T, class A, class B> ForRange(T &, A, B) -> ForRange<T>;

/// `for v := first downto last do`: `for (pas::ForDownRange r(v, first, last); r; r.next())`.
template <class T> class ForDownRange {
public:
  constexpr ForDownRange(T &v, long long first, long long last)
      : v_(v), last_(last), more_(first >= last) {
    if (more_)
      v_ = detail::from_ordinal<T>(first);
  }
  constexpr explicit operator bool() const { return more_; }
  constexpr void next() {
    if (detail::ordinal(v_) <= last_)
      more_ = false;
    else
      v_ = detail::from_ordinal<T>(detail::ordinal(v_) - 1);
  }

private:
  T &v_;
  long long last_;
  bool more_;
};
template <class T, class A, class B> ForDownRange(T &, A, B) -> ForDownRange<T>;

} // namespace pas
