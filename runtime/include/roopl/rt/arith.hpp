// Turbo Pascal's integer and real operators where C++'s differ: div, mod, real division,
// shl and shr, and {$Q+} overflow-checked arithmetic.
//
// Operands arrive with their C++ promoted types; the emitter narrows results to TP's type
// where TP computes in 16 bits (docs/codegen.md, "Expressions and TP's arithmetic").
#pragma once

#include "loc.hpp"
#include "packed.hpp"
#include "types.hpp"

#include <concepts>
#include <limits>
#include <type_traits>

namespace pas {

namespace detail {
template <class T>
concept Integral = std::integral<T> || std::is_enum_v<T>;

/// The type TP computes `shl`/`shr` in: integer for 8- and 16-bit signed operands, word
/// for word, 32 bits otherwise.
template <class T>
using ShiftType = std::conditional_t<
    (sizeof(T) <= 2),
    std::conditional_t<std::is_same_v<T, word>, word, integer>,
    std::conditional_t<std::is_signed_v<T>, longint, std::uint32_t>>;
} // namespace detail

/// `a div b`: truncating division; a zero divisor is run-time error 200.
template <std::integral A, std::integral B>
constexpr auto Div(A a, B b, Loc loc = Loc::current()) {
  using R = decltype(a / b);
  if (b == 0)
    RunError(200, loc);
  if constexpr (std::is_signed_v<R>) {
    if (static_cast<R>(b) == -1) // the one quotient that overflows wraps, as on TP's CPU
      return static_cast<R>(std::make_unsigned_t<R>(0) - static_cast<std::make_unsigned_t<R>>(a));
  }
  return static_cast<R>(a / b);
}

/// `a mod b`: the remainder has the sign of `a`; a zero divisor is run-time error 200.
template <std::integral A, std::integral B>
constexpr auto Mod(A a, B b, Loc loc = Loc::current()) {
  using R = decltype(a % b);
  if (b == 0)
    RunError(200, loc);
  if constexpr (std::is_signed_v<R>) {
    if (static_cast<R>(b) == -1)
      return R(0);
  }
  return static_cast<R>(a % b);
}

/// Real `a / b`; a zero divisor is run-time error 200. The result is extended when either
/// operand is, real otherwise.
template <class A, class B>
  requires std::is_arithmetic_v<A> && std::is_arithmetic_v<B>
constexpr auto Divide(A a, B b, Loc loc = Loc::current()) {
  using R = std::conditional_t<std::is_same_v<A, long double> || std::is_same_v<B, long double>,
                               long double, double>;
  if (b == 0)
    RunError(200, loc);
  return static_cast<R>(a) / static_cast<R>(b);
}

/// `a shl n` in the width of a's TP type. The count is taken mod 32 (as the 80286 and later
/// do), so a 16-bit value shifted by 16..31 gives 0.
template <std::integral A, std::integral N> constexpr auto Shl(A a, N n) {
  using R = detail::ShiftType<A>;
  using U = std::make_unsigned_t<R>;
  unsigned c = static_cast<unsigned>(n) & 31u;
  if (c >= sizeof(R) * 8)
    return R(0);
  return static_cast<R>(static_cast<U>(static_cast<U>(static_cast<R>(a)) << c));
}

/// `a shr n`: a logical shift in the width of a's TP type.
template <std::integral A, std::integral N> constexpr auto Shr(A a, N n) {
  using R = detail::ShiftType<A>;
  using U = std::make_unsigned_t<R>;
  unsigned c = static_cast<unsigned>(n) & 31u;
  if (c >= sizeof(R) * 8)
    return R(0);
  return static_cast<R>(static_cast<U>(static_cast<U>(static_cast<R>(a)) >> c));
}

/// {$Q+}: `a + b`, `a - b`, `a * b` computed in T (the expression's TP type); a result
/// outside T is run-time error 215.
template <std::integral T, std::integral A, std::integral B>
constexpr T CheckedAdd(A a, B b, Loc loc = Loc::current()) {
  long long r = static_cast<long long>(a) + static_cast<long long>(b);
  if (r < std::numeric_limits<T>::min() || r > std::numeric_limits<T>::max())
    RunError(215, loc);
  return static_cast<T>(r);
}
template <std::integral T, std::integral A, std::integral B>
constexpr T CheckedSub(A a, B b, Loc loc = Loc::current()) {
  long long r = static_cast<long long>(a) - static_cast<long long>(b);
  if (r < std::numeric_limits<T>::min() || r > std::numeric_limits<T>::max())
    RunError(215, loc);
  return static_cast<T>(r);
}
template <std::integral T, std::integral A, std::integral B>
constexpr T CheckedMul(A a, B b, Loc loc = Loc::current()) {
  long long r = static_cast<long long>(a) * static_cast<long long>(b);
  if (r < std::numeric_limits<T>::min() || r > std::numeric_limits<T>::max())
    RunError(215, loc);
  return static_cast<T>(r);
}

/// {$R+}: `v` assigned to a variable of range lo..hi; outside it is run-time error 201.
template <class V>
constexpr V RangeCheck(V v, long long lo, long long hi, Loc loc = Loc::current()) {
  if (static_cast<long long>(v) < lo || static_cast<long long>(v) > hi)
    RunError(201, loc);
  return v;
}

// Operands held in a variable's storage type (packed.hpp) are taken as their values.
namespace detail {
template <class A, class B>
concept AnyStorage = IsStorage<A> || IsStorage<B>;
} // namespace detail

template <class A, class B>
  requires detail::AnyStorage<A, B>
constexpr auto Div(const A &a, const B &b, Loc loc = Loc::current()) {
  return Div(Value(a), Value(b), loc);
}
template <class A, class B>
  requires detail::AnyStorage<A, B>
constexpr auto Mod(const A &a, const B &b, Loc loc = Loc::current()) {
  return Mod(Value(a), Value(b), loc);
}
template <class A, class B>
  requires detail::AnyStorage<A, B>
constexpr auto Divide(const A &a, const B &b, Loc loc = Loc::current()) {
  return Divide(Value(a), Value(b), loc);
}
template <class A, class N>
  requires detail::AnyStorage<A, N>
constexpr auto Shl(const A &a, const N &n) {
  return Shl(Value(a), Value(n));
}
template <class A, class N>
  requires detail::AnyStorage<A, N>
constexpr auto Shr(const A &a, const N &n) {
  return Shr(Value(a), Value(n));
}
template <std::integral T, class A, class B>
  requires detail::AnyStorage<A, B>
constexpr T CheckedAdd(const A &a, const B &b, Loc loc = Loc::current()) {
  return CheckedAdd<T>(Value(a), Value(b), loc);
}
template <std::integral T, class A, class B>
  requires detail::AnyStorage<A, B>
constexpr T CheckedSub(const A &a, const B &b, Loc loc = Loc::current()) {
  return CheckedSub<T>(Value(a), Value(b), loc);
}
template <std::integral T, class A, class B>
  requires detail::AnyStorage<A, B>
constexpr T CheckedMul(const A &a, const B &b, Loc loc = Loc::current()) {
  return CheckedMul<T>(Value(a), Value(b), loc);
}

} // namespace pas
