// Turbo Pascal's data layout: where a multi-byte scalar lives in memory (docs/codegen.md,
// "Data layout").
//
// TP packs records and arrays without padding, so an integer may sit at an odd address. A C++
// reference to a misaligned std::int16_t would be undefined behaviour, so every Pascal variable
// of a multi-byte scalar type (integer, word, longint, single, double, extended, comp, an
// enumeration of more than 256 values, a subrange of them) is a pas::Packed<T>: T's bytes with
// alignment 1, converting to and from T. Records of them are then TP's layout with no
// attribute, var parameters are `pas::Packed<T> &`, and every access is a plain (unaligned)
// load or store. `real` has its own storage type, pas::Real48 (real48.hpp). Values
// (expressions, function results, constants) stay the plain C++ types.
//
// pas::Value(x) and pas::ValueType<T> give the value of a variable of any type and its type:
// the runtime's templates use them so that a Packed argument is taken as its value.
#pragma once

#include "real48.hpp"

#include <bit>
#include <cstddef>
#include <type_traits>

namespace pas {

namespace storage {
struct RoundedReal;
}
using storage::RoundedReal;

namespace detail {
template <class T> struct ValueTypeOf {
  using type = T;
};
template <class T> struct ValueTypeOf<Packed<T>> {
  using type = T;
};
template <> struct ValueTypeOf<Real48> {
  using type = double;
};
template <> struct ValueTypeOf<RoundedReal> {
  using type = double;
};
} // namespace detail

/// The C++ value type of a Pascal variable's storage type (Packed<T> -> T, Real48 -> double).
template <class T> using ValueType = typename detail::ValueTypeOf<std::remove_cvref_t<T>>::type;

/// Whether T is a storage type (Packed or Real48).
template <class T>
inline constexpr bool IsStorage = !std::is_same_v<ValueType<T>, std::remove_cvref_t<T>>;

namespace storage {
template <class T> struct Packed {
  static_assert(std::is_arithmetic_v<T> || std::is_enum_v<T>, "Packed holds a scalar");
  using value_type = T;
  // extended: the 80-bit value, without the padding of C++'s 16-byte long double
  static constexpr std::size_t kBytes = std::is_same_v<T, long double> ? 10 : sizeof(T);

  unsigned char b[kBytes];

  Packed() = default;
  constexpr Packed(T v) : b{} { set(v); }
  /// From another variable's storage (`l := i` for a longint l and an integer i).
  template <class S>
    requires(IsStorage<S> && !std::is_same_v<S, Packed>)
  constexpr Packed(const S &s) : b{} {
    set(static_cast<T>(static_cast<ValueType<S>>(s)));
  }
  constexpr operator T() const { return get(); }
  /// Explicit conversions (typecasts such as Room(i), static_cast<long long>(i)).
  template <class U>
    requires((std::is_enum_v<U> || std::is_arithmetic_v<U>) && !std::is_same_v<U, T>)
  constexpr explicit operator U() const {
    return static_cast<U>(get());
  }

  constexpr T get() const {
    if (std::is_constant_evaluated()) {
      struct Raw {
        unsigned char c[sizeof(T)];
      } r{};
      for (std::size_t i = 0; i < kBytes; ++i)
        r.c[i] = b[i];
      return std::bit_cast<T>(r);
    }
    T v{}; // one (unaligned) load: what g++ makes of a memcpy of the whole value
    __builtin_memcpy(&v, b, kBytes);
    return v;
  }
  constexpr void set(T v) {
    if (std::is_constant_evaluated()) {
      struct Raw {
        unsigned char c[sizeof(T)];
      };
      const Raw r = std::bit_cast<Raw>(v);
      for (std::size_t i = 0; i < kBytes; ++i)
        b[i] = r.c[i];
      return;
    }
    __builtin_memcpy(b, &v, kBytes);
  }
  // for C++ code working on Pascal data (external routines)
  constexpr Packed &operator+=(T x)
    requires std::is_arithmetic_v<T>
  {
    set(static_cast<T>(get() + x));
    return *this;
  }
  constexpr Packed &operator-=(T x)
    requires std::is_arithmetic_v<T>
  {
    set(static_cast<T>(get() - x));
    return *this;
  }
  // for (i = a; i <= b; ++i) over a variable (ordinal types only)
  constexpr Packed &operator++()
    requires std::is_integral_v<T>
  {
    set(static_cast<T>(get() + 1));
    return *this;
  }
  constexpr Packed &operator--()
    requires std::is_integral_v<T>
  {
    set(static_cast<T>(get() - 1));
    return *this;
  }
};

/// A `real` variable whose bytes nothing sees (a local, a value parameter, a function's
/// result: roopc knows from sema that no var argument, @, typecast or Move reaches it): a
/// double in a register, rounded to the 6-byte real on every store, so it holds exactly what
/// a Real48 would, without the six-byte loads and stores (bench/NOTES.md).
struct RoundedReal {
  double v;
  using storage_type = Real48; // its bytes in a typed file

  RoundedReal() = default;
  constexpr RoundedReal(double x, Loc loc = Loc::current()) : v(RoundToReal48(x, loc)) {}
  constexpr RoundedReal(const Real48 &r) : v(r) {} // exact
  template <class S>
    requires(IsStorage<S> && !std::is_same_v<S, RoundedReal> && !std::is_same_v<S, Real48>)
  constexpr RoundedReal(const S &s, Loc loc = Loc::current())
      : RoundedReal(static_cast<double>(static_cast<ValueType<S>>(s)), loc) {}
  constexpr operator double() const { return v; }
};

} // namespace storage

namespace storage {
constexpr Real48::Real48(const RoundedReal &x) : b{} {
  set(detail::real48_bits_of_rounded(x.v));
}
} // namespace storage

/// The value of x: x itself, or what a Packed or Real48 holds.
template <class T> constexpr decltype(auto) Value(const T &x) {
  if constexpr (IsStorage<T>)
    return static_cast<ValueType<T>>(x);
  else
    return (x);
}

/// A var argument of an external routine (whose C++ takes a plain `T &`) that is held in a
/// storage type: `Name(pas::InOut(x))` passes a copy of x's value and stores it back when the
/// call returns (the end of the full expression).
template <class S> class InOut {
public:
  constexpr explicit InOut(S &s) : s_(s), v_(s) {}
  InOut(const InOut &) = delete;
  InOut &operator=(const InOut &) = delete;
  ~InOut() { s_ = v_; }
  constexpr operator ValueType<S> &() { return v_; }

private:
  S &s_;
  ValueType<S> v_;
};

} // namespace pas
