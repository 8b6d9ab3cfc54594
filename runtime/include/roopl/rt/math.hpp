// Arithmetic standard functions: Abs, Sqr, Sqrt, Sin, Cos, ArcTan, Exp, Ln, Int, Frac, Trunc,
// Round, Pi, Random and Randomize.
//
// Abs and Sqr keep their argument's type (integer arithmetic wraps in it); the others compute
// in real (double), or in extended when given a long double. Invalid arguments raise TP's
// run-time errors: Sqrt of a negative and Ln of a non-positive number are error 207, a
// Trunc or Round result outside longint is error 207, an Exp overflow is error 205.
#pragma once

#include "loc.hpp"
#include "packed.hpp"
#include "types.hpp"

#include <cmath>
#include <type_traits>

namespace pas {

inline constexpr real Pi = 3.141592653589793238462643383279502884;

template <class T>
  requires std::is_arithmetic_v<T>
constexpr T Abs(T x) {
  if constexpr (std::is_integral_v<T> && std::is_signed_v<T>)
    return x < 0 ? static_cast<T>(std::make_unsigned_t<T>(0) - static_cast<std::make_unsigned_t<T>>(x)) : x;
  else if constexpr (std::is_integral_v<T>)
    return x;
  else
    return x < 0 ? -x : (x == 0 ? T(0) : x);
}

template <class T>
  requires std::is_arithmetic_v<T>
constexpr T Sqr(T x) {
  if constexpr (std::is_integral_v<T>) {
    using U = std::make_unsigned_t<decltype(x * x)>;
    return static_cast<T>(static_cast<U>(x) * static_cast<U>(x));
  } else {
    return x * x;
  }
}

/// Inline: out of line it was a call in the inner loop of the n-body benchmark (bench/NOTES.md).
inline real Sqrt(real x, Loc loc = Loc::current()) {
  if (x < 0) [[unlikely]]
    RunError(207, loc);
  return std::sqrt(x);
}
real Ln(real x, Loc loc = Loc::current());
/// Exp beyond the 6-byte real's range (1.7e38) is run-time error 205 (floating overflow).
real Exp(real x, Loc loc = Loc::current());
real Sin(real x);
real Cos(real x);
real ArcTan(real x);
real Int(real x);
real Frac(real x);
extended Sqrt(extended x, Loc loc = Loc::current());
extended Ln(extended x, Loc loc = Loc::current());
extended Exp(extended x, Loc loc = Loc::current());
extended Sin(extended x);
extended Cos(extended x);
extended ArcTan(extended x);
extended Int(extended x);
extended Frac(extended x);

/// Trunc(x): toward zero. Round(x): to the nearest integer, halves away from zero.
longint Trunc(extended x, Loc loc = Loc::current());
longint Round(extended x, Loc loc = Loc::current());

/// Integer arguments of the real functions are reals (Sqrt(2) is Sqrt(2.0)).
template <class T>
  requires std::is_integral_v<T>
real Sqrt(T x, Loc loc = Loc::current()) {
  return Sqrt(static_cast<real>(x), loc);
}
template <class T>
  requires std::is_integral_v<T>
real Ln(T x, Loc loc = Loc::current()) {
  return Ln(static_cast<real>(x), loc);
}
template <class T>
  requires std::is_integral_v<T> || std::is_same_v<T, float>
real Exp(T x, Loc loc = Loc::current()) {
  return Exp(static_cast<real>(x), loc);
}
template <class T>
  requires std::is_integral_v<T> || std::is_same_v<T, float>
real Sin(T x) {
  return Sin(static_cast<real>(x));
}
template <class T>
  requires std::is_integral_v<T> || std::is_same_v<T, float>
real Cos(T x) {
  return Cos(static_cast<real>(x));
}
template <class T>
  requires std::is_integral_v<T> || std::is_same_v<T, float>
real ArcTan(T x) {
  return ArcTan(static_cast<real>(x));
}

// A variable's storage type (packed.hpp) is taken as its value.
template <class S>
  requires IsStorage<S>
constexpr ValueType<S> Abs(const S &x) {
  return Abs(Value(x));
}
template <class S>
  requires IsStorage<S>
constexpr ValueType<S> Sqr(const S &x) {
  return Sqr(Value(x));
}
template <class S>
  requires IsStorage<S>
auto Sqrt(const S &x, Loc loc = Loc::current()) {
  return Sqrt(Value(x), loc);
}
template <class S>
  requires IsStorage<S>
auto Ln(const S &x, Loc loc = Loc::current()) {
  return Ln(Value(x), loc);
}
template <class S>
  requires IsStorage<S>
auto Exp(const S &x, Loc loc = Loc::current()) {
  return Exp(Value(x), loc);
}
template <class S>
  requires IsStorage<S>
auto Sin(const S &x) {
  return Sin(Value(x));
}
template <class S>
  requires IsStorage<S>
auto Cos(const S &x) {
  return Cos(Value(x));
}
template <class S>
  requires IsStorage<S>
auto ArcTan(const S &x) {
  return ArcTan(Value(x));
}
template <class S>
  requires IsStorage<S>
auto Int(const S &x) {
  return Int(Value(x));
}
template <class S>
  requires IsStorage<S>
auto Frac(const S &x) {
  return Frac(Value(x));
}

/// Random(n): 0 <= result < n (0 when n is 0); Random: 0 <= result < 1. The generator is
/// TP 7's linear congruential one on RandSeed (runtime/README.md, "Differences").
word Random(word n);
real Random();
/// Seeds the generator from the clock.
void Randomize();
/// TP's RandSeed variable.
longint &RandSeed();

} // namespace pas
