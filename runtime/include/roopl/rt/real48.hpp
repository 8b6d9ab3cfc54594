// Turbo Pascal's 6-byte `real` (the 48-bit software real) as it lies in memory and in files.
//
// Byte 0 is the exponent biased by 129 (0 means the value 0); bytes 1..5 hold a 39-bit
// fraction, least significant byte first, with an implicit leading 1; bit 7 of byte 5 is the
// sign: value = (-1)^s * 2^(e-129) * 1.f. 1.0 is 81 00 00 00 00 00, 0.1 is 7D CD CC CC CC 4C.
// The range is 2.9e-39 .. 1.7e38; there are no denormals, infinities or NaNs.
//
// Programs compute in double (docs/codegen.md, "Reals"); a pas::Real48 is where a `real`
// lives (record fields, array elements, variables, parameters): storing a double rounds it to
// nearest on the 39-bit fraction (ties to even), a magnitude that rounds below the smallest
// normal 2^-128 becomes 0 (TP's underflow), one above the largest is run-time error 205
// (floating point overflow), as TP's real arithmetic reports it. Loading is exact.
#pragma once

#include "loc.hpp"

#include <bit>
#include <cstdint>
#include <type_traits>

namespace pas {

// The storage types live in a namespace of their own, without functions: argument-dependent
// lookup on a Pascal variable then finds no runtime routine (a program's own Move(a, b, r)
// must not meet pas::Move).
namespace storage {
template <class T> struct Packed; // packed.hpp
struct Real48;
struct RoundedReal; // packed.hpp
} // namespace storage
using storage::Packed;
using storage::Real48;

namespace detail {
[[noreturn]] void real_overflow(Loc loc);

inline constexpr std::uint64_t kReal48Frac = (std::uint64_t{1} << 39) - 1;
// The largest 6-byte real, (2 - 2^-39) * 2^126, and the smallest, 2^-128.
inline constexpr double kReal48Max = 0x1.fffffffffep+126;
inline constexpr double kReal48Min = 0x1p-128;

constexpr double abs_of(double x) { return __builtin_fabs(x); }

/// x rounded to 40 significant bits, to nearest, ties to even: Veltkamp's split (x * (2^13 + 1)
/// - (x * (2^13 + 1) - x)) in double arithmetic, 3 operations.
constexpr double round40(double x) {
  const double c = x * 8193.0;
  return c - (c - x);
}

inline constexpr std::uint64_t kReal48MinBits = std::bit_cast<std::uint64_t>(kReal48Min);
inline constexpr std::uint64_t kReal48MaxBits = std::bit_cast<std::uint64_t>(kReal48Max);

/// round_real48 of r = round40(x) outside the 6-byte real's range: 0 (zero or underflow), or
/// error 205 (overflow, infinities and NaNs).
[[gnu::noinline]] constexpr double round_real48_edge(double r, Loc loc) {
  if (!(abs_of(r) <= kReal48Max))
    real_overflow(loc);
  return 0.0;
}

/// x rounded to the 6-byte real: 0 below its smallest value, error 205 above its largest.
/// The range test is one unsigned comparison on the bits of |r| (kept off the floating-point
/// path: every store of a real goes through here).
constexpr double round_real48(double x, Loc loc) {
  const double r = round40(x);
  const std::uint64_t a = std::bit_cast<std::uint64_t>(r) & ~(std::uint64_t{1} << 63);
  if (a - kReal48MinBits > kReal48MaxBits - kReal48MinBits) [[unlikely]]
    return round_real48_edge(r, loc);
  return r;
}

/// The 48 bits of a double that is a 6-byte real already (round_real48's result): exponent in
/// bits 0..7, fraction in 8..46, sign in 47.
constexpr std::uint64_t real48_bits_of_rounded(double r) {
  const std::uint64_t u = std::bit_cast<std::uint64_t>(r);
  const std::uint64_t w = (u >> 63) << 47 | ((u >> 13) & kReal48Frac) << 8 | ((u >> 52 & 0x7FF) - 894);
  return r == 0 ? 0 : w;
}

/// The 48 bits of x rounded to a 6-byte real.
constexpr std::uint64_t real48_bits(double x, Loc loc) {
  return real48_bits_of_rounded(round_real48(x, loc));
}

/// The double a 6-byte real's 48 bits stand for (exact).
constexpr double real48_value(std::uint64_t w) {
  const std::uint64_t e = w & 0xFF;
  const std::uint64_t u = (w >> 47 & 1) << 63 | (e + 1023 - 129) << 52 | (w >> 8 & kReal48Frac) << 13;
  return e == 0 ? 0.0 : std::bit_cast<double>(u);
}
} // namespace detail

/// x rounded to the nearest 6-byte real (0 on underflow, error 205 on overflow).
constexpr double RoundToReal48(double x, Loc loc = Loc::current()) {
  return detail::round_real48(x, loc);
}

namespace storage {
/// A `real` in memory: TP's six bytes, alignment 1 (so records holding it pack as TP's do).
struct Real48 {
  unsigned char b[6];

  Real48() = default;
  /// From a real held as a value (exact: it is rounded already).
  constexpr Real48(const RoundedReal &x);
  /// From a multi-byte number's storage (`r := i`), through its value.
  template <class T>
  constexpr Real48(const Packed<T> &x, Loc loc = Loc::current())
      : Real48(static_cast<double>(static_cast<T>(x)), loc) {}
  /// Stores x rounded to the 6-byte real (every assignment to a real goes through here).
  constexpr Real48(double x, Loc loc = Loc::current()) : b{} { set(detail::real48_bits(x, loc)); }
  constexpr operator double() const { return detail::real48_value(bits()); }
  // for C++ code working on Pascal data (external routines); each stores rounded
  constexpr Real48 &operator+=(double x) { return *this = Real48(double(*this) + x); }
  constexpr Real48 &operator-=(double x) { return *this = Real48(double(*this) - x); }
  constexpr Real48 &operator*=(double x) { return *this = Real48(double(*this) * x); }
  constexpr Real48 &operator/=(double x) { return *this = Real48(double(*this) / x); }

  /// The 48 bits, byte 0 lowest.
  constexpr std::uint64_t bits() const {
    if (std::is_constant_evaluated()) {
      std::uint64_t w = 0;
      for (int i = 5; i >= 0; --i)
        w = w << 8 | b[i];
      return w;
    }
    std::uint32_t lo;
    std::uint16_t hi;
    __builtin_memcpy(&lo, b, 4);
    __builtin_memcpy(&hi, b + 4, 2);
    return lo | std::uint64_t{hi} << 32;
  }
  constexpr void set(std::uint64_t w) {
    if (std::is_constant_evaluated()) {
      for (int i = 0; i < 6; ++i)
        b[i] = static_cast<unsigned char>(w >> (8 * i));
      return;
    }
    const auto lo = static_cast<std::uint32_t>(w);
    const auto hi = static_cast<std::uint16_t>(w >> 32);
    __builtin_memcpy(b, &lo, 4);
    __builtin_memcpy(b + 4, &hi, 2);
  }
  /// Real48::FromBits(0x4CCCCCCCCD7D) is 0.1 (tests, typed constants from bytes).
  static constexpr Real48 FromBits(std::uint64_t w) {
    Real48 r{};
    r.set(w);
    return r;
  }
};
static_assert(sizeof(Real48) == 6 && alignof(Real48) == 1);
} // namespace storage

} // namespace pas
