// The arithmetic standard functions whose definitions need <cmath> or the runtime state:
// Sqrt, Ln, Exp, Sin, Cos, ArcTan, Int, Frac, Trunc, Round, Random, Randomize.
#include "state.hpp"

#include <roopl/rt/math.hpp>

#include <chrono>
#include <cmath>

namespace pas {

real Ln(real x, Loc loc) {
  if (!(x > 0))
    RunError(207, loc);
  return std::log(x);
}
real Exp(real x, Loc loc) {
  real r = std::exp(x);
  if (r > 1.7014118346046923e38) // the largest 6-byte real
    RunError(205, loc);
  return r;
}
real Sin(real x) { return std::sin(x); }
real Cos(real x) { return std::cos(x); }
real ArcTan(real x) { return std::atan(x); }
real Int(real x) { return std::trunc(x); }
real Frac(real x) { return x - std::trunc(x); }

extended Sqrt(extended x, Loc loc) {
  if (x < 0)
    RunError(207, loc);
  return std::sqrt(x);
}
extended Ln(extended x, Loc loc) {
  if (!(x > 0))
    RunError(207, loc);
  return std::log(x);
}
extended Exp(extended x, Loc loc) {
  extended r = std::exp(x);
  if (std::isinf(r))
    RunError(205, loc);
  return r;
}
extended Sin(extended x) { return std::sin(x); }
extended Cos(extended x) { return std::cos(x); }
extended ArcTan(extended x) { return std::atan(x); }
extended Int(extended x) { return std::trunc(x); }
extended Frac(extended x) { return x - std::trunc(x); }

longint Trunc(extended x, Loc loc) {
  extended t = std::trunc(x);
  if (!(t >= -2147483648.0L && t <= 2147483647.0L))
    RunError(207, loc);
  return static_cast<longint>(t);
}

longint Round(extended x, Loc loc) {
  extended r = std::round(x); // halves away from zero, as TP's Round
  if (!(r >= -2147483648.0L && r <= 2147483647.0L))
    RunError(207, loc);
  return static_cast<longint>(r);
}

namespace {
// TP's generator: RandSeed := RandSeed * 134775813 + 1 (mod 2^32).
std::uint32_t next_seed() {
  auto &seed = detail::system_state().rand_seed;
  std::uint32_t s = static_cast<std::uint32_t>(seed) * 134775813u + 1u;
  seed = static_cast<std::int32_t>(s);
  return s;
}
} // namespace

word Random(word n) {
  std::uint32_t s = next_seed();
  return static_cast<word>((static_cast<std::uint64_t>(s) * n) >> 32);
}

real Random() { return static_cast<real>(next_seed()) / 4294967296.0; }

void Randomize() {
  auto now = std::chrono::system_clock::now().time_since_epoch();
  detail::system_state().rand_seed = static_cast<std::int32_t>(
      std::chrono::duration_cast<std::chrono::microseconds>(now).count());
}

longint &RandSeed() { return detail::system_state().rand_seed; }

} // namespace pas

namespace pas::detail {
// A value stored into a 6-byte real beyond its range (real48.hpp): TP's floating point
// overflow.
void real_overflow(Loc loc) { RunError(205, loc); }
} // namespace pas::detail
