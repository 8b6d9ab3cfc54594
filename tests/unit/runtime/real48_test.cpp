// TP's 6-byte real (rt/real48.hpp) and the storage types of TP's data layout (rt/packed.hpp):
// the bytes of known values as Turbo Pascal writes them (1.0 = 81 00 00 00 00 00, 0.1 =
// 7D CD CC CC CC 4C, Pi = 82 21 A2 DA 0F 49, ...), rounding to nearest on the 39-bit
// fraction, underflow to 0, exact loads, and the alignment-1 layout of records of them.
// tests/layout/ checks the same encoder against an independent one written in Pascal.
#include <roopl/pascal.hpp>

#include <cmath>
#include <cstring>
#include <limits>
#include <random>
#include <string>

#include <gtest/gtest.h>

namespace {

std::string Hex(const pas::Real48 &r) {
  std::string s;
  char buf[4];
  for (unsigned char c : r.b) {
    std::snprintf(buf, sizeof buf, "%02X", c);
    s += s.empty() ? "" : " ";
    s += buf;
  }
  return s;
}

TEST(Real48, KnownBytePatterns) {
  EXPECT_EQ(Hex(1.0), "81 00 00 00 00 00");
  EXPECT_EQ(Hex(-1.0), "81 00 00 00 00 80");
  EXPECT_EQ(Hex(0.5), "80 00 00 00 00 00");
  EXPECT_EQ(Hex(2.0), "82 00 00 00 00 00");
  EXPECT_EQ(Hex(0.1), "7D CD CC CC CC 4C");
  EXPECT_EQ(Hex(3.141592653589793), "82 21 A2 DA 0F 49");
  EXPECT_EQ(Hex(2.0 / 3.0), "80 AB AA AA AA 2A");
  EXPECT_EQ(Hex(-123.456), "87 FE D4 78 E9 F6");
  EXPECT_EQ(Hex(65535.0), "90 00 00 00 FF 7F");
  EXPECT_EQ(Hex(1e38), "FF B5 50 99 76 16");
  EXPECT_EQ(Hex(1e-38), "02 54 ED DC C7 59");
  EXPECT_EQ(Hex(std::ldexp(1.0, -128)), "01 00 00 00 00 00"); // the smallest normal
  EXPECT_EQ(Hex(0.0), "00 00 00 00 00 00");
  EXPECT_EQ(Hex(-0.0), "00 00 00 00 00 00");
}

TEST(Real48, TheLargestValue) {
  const double max = std::ldexp(2.0 - std::ldexp(1.0, -39), 126); // 1.7014118346e38
  EXPECT_EQ(Hex(max), "FF FF FF FF FF 7F");
  EXPECT_EQ(double(pas::Real48(max)), max);
  EXPECT_EQ(Hex(-max), "FF FF FF FF FF FF");
}

TEST(Real48, UnderflowGivesZero) {
  EXPECT_EQ(double(pas::Real48(std::ldexp(1.0, -129))), 0.0);
  EXPECT_EQ(double(pas::Real48(1e-300)), 0.0);
  EXPECT_EQ(double(pas::Real48(-1e-45)), 0.0);
  EXPECT_EQ(double(pas::Real48(std::numeric_limits<double>::denorm_min())), 0.0);
  // just below the smallest normal, it rounds up to it
  EXPECT_EQ(double(pas::Real48(std::ldexp(1.0 - std::ldexp(1.0, -45), -128))),
            std::ldexp(1.0, -128));
}

TEST(Real48, RoundsToNearestTiesToEven) {
  const double one = 1.0, ulp = std::ldexp(1.0, -39);
  EXPECT_EQ(double(pas::Real48(one + ulp * 0.49)), one);
  EXPECT_EQ(double(pas::Real48(one + ulp * 0.51)), one + ulp);
  EXPECT_EQ(double(pas::Real48(one + ulp * 0.5)), one);              // tie, even stays
  EXPECT_EQ(double(pas::Real48(one + ulp * 1.5)), one + 2 * ulp);    // tie, odd goes up
  EXPECT_EQ(double(pas::Real48(2.0 - ulp * 0.5)), 2.0);              // carry into the exponent
  EXPECT_EQ(pas::RoundToReal48(1.0 / 3.0), double(pas::Real48(1.0 / 3.0)));
}

TEST(Real48, LoadsAreExactAndStoresIdempotent) {
  std::mt19937_64 rng(1992);
  std::uniform_real_distribution<double> mant(-1.0, 1.0);
  std::uniform_int_distribution<int> exp(-100, 100);
  for (int n = 0; n < 100000; ++n) {
    const double x = std::ldexp(mant(rng), exp(rng));
    const pas::Real48 r = x;
    const double v = r;
    ASSERT_LE(std::abs(v - x), std::abs(x) * std::ldexp(1.0, -40)) << x;
    ASSERT_EQ(pas::Real48(v).bits(), r.bits()) << x; // a stored value stores unchanged
  }
}

TEST(Real48, FromBits) {
  EXPECT_EQ(double(pas::Real48::FromBits(0x81)), 1.0);
  EXPECT_EQ(pas::Real48::FromBits(0x4CCCCCCCCD7D).bits(), pas::Real48(0.1).bits());
  static_assert(pas::Real48(1.0).bits() == 0x81, "the encoder is constexpr");
}

TEST(Real48, OverflowIsRunTimeError205) {
  EXPECT_EXIT(
      {
        volatile double big = 1e39;
        pas::Real48 r = big;
        (void)r;
      },
      ::testing::ExitedWithCode(205), ""); // (the message goes to standard output)
}

// Records of storage types have TP's packed layout: no padding, alignment 1.
struct Part {
  pas::Packed<pas::integer> Id;
  pas::String<10> Name;
  pas::Real48 Weight;
  pas::byte Flags;
  pas::Packed<pas::longint> Count;
  pas::Packed<pas::double_> D;
  pas::Packed<pas::extended> E;
};
static_assert(sizeof(Part) == 2 + 11 + 6 + 1 + 4 + 8 + 10);
static_assert(alignof(Part) == 1);
static_assert(sizeof(pas::Array<Part, 1, 3>) == 3 * sizeof(Part));

TEST(Packed, ValuesAndBytes) {
  Part p{};
  p.Id = -2;
  p.Count = 70000;
  p.D = 0.1;
  p.E = 1.5L;
  EXPECT_EQ(p.Id, -2);
  EXPECT_EQ(p.Count + 1, 70001);
  EXPECT_EQ(p.D, 0.1);
  EXPECT_EQ(static_cast<pas::extended>(p.E), 1.5L);
  unsigned char raw[sizeof(Part)];
  std::memcpy(raw, &p, sizeof p);
  EXPECT_EQ(raw[0], 0xFE);
  EXPECT_EQ(raw[1], 0xFF);
  // longint 70000 = $00011170 little-endian at offset 20
  EXPECT_EQ(raw[20], 0x70);
  EXPECT_EQ(raw[21], 0x11);
  EXPECT_EQ(raw[22], 0x01);
  EXPECT_EQ(raw[23], 0x00);
  // extended 1.5: 80-bit, exponent 3FFF, mantissa C000000000000000
  EXPECT_EQ(raw[32 + 7], 0xC0);
  EXPECT_EQ(raw[32 + 8], 0xFF);
  EXPECT_EQ(raw[32 + 9], 0x3F);
}

TEST(Packed, RuntimeRoutinesTakeTheirValues) {
  pas::Packed<pas::integer> i = 7;
  pas::Inc(i, 3);
  EXPECT_EQ(i, 10);
  pas::Dec(i);
  EXPECT_EQ(pas::Ord(i), 9);
  EXPECT_TRUE(pas::Odd(i));
  EXPECT_EQ(pas::Div(i, 2), 4);
  EXPECT_EQ(pas::Mod(i, pas::Packed<pas::integer>(4)), 1);
  EXPECT_EQ(pas::Sqr(i), 81);
  EXPECT_EQ(pas::Abs(pas::Packed<pas::integer>(-5)), 5);
  pas::Real48 r = 2.25;
  EXPECT_EQ(pas::Sqrt(r), 1.5);
  EXPECT_EQ(pas::Round(r), 2);
  pas::string s;
  pas::Str(i, 4, s);
  EXPECT_EQ(std::string(reinterpret_cast<const char *>(s.chars()), s.length()), "   9");
  pas::Str(r, 0, 2, s);
  EXPECT_EQ(std::string(reinterpret_cast<const char *>(s.chars()), s.length()), "2.25");
  pas::Packed<pas::integer> code = 0;
  pas::Real48 v = 0;
  pas::Val("0.1", v, code);
  EXPECT_EQ(code, 0);
  EXPECT_EQ(Hex(v), "7D CD CC CC CC 4C");
}

} // namespace
