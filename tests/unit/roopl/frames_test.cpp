// The roopl unit's frame algebra (runtime/src/roopl/frames.cpp) on Pascal matrices: Z-Y-Z
// Euler round trips, the singular orientations, known numbers, multiplication order, the
// rigid inverse, Equal's tolerance and WriteLocation's text, as SPEC section 4 fixes them.
#include "roopl_rt.hpp"

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <numbers>
#include <random>
#include <sstream>
#include <string>

#include <unistd.h>

#include <gtest/gtest.h>

namespace {

using roopl::rt::Matrix;
constexpr double kPi = std::numbers::pi;

double Deg(double d) { return d * kPi / 180.0; }

Matrix Frame(double px, double py, double pz, double fi, double theta, double psi) {
  Matrix m{};
  roopl::rt::SetEuler(&m, px, py, pz, fi, theta, psi);
  return m;
}

double MaxDiff(const Matrix &a, const Matrix &b) {
  double d = 0;
  for (int i = 1; i <= 4; ++i)
    for (int j = 1; j <= 4; ++j)
      d = std::max(d, std::abs(a[i][j] - b[i][j]));
  return d;
}

// The difference of two angles, modulo 2 pi.
double AngleDiff(double a, double b) { return std::abs(std::remainder(a - b, 2 * kPi)); }

// (the matrix holds 6-byte reals, as in the Pascal unit)
struct Euler {
  double px, py, pz, fi, theta, psi;
};

Euler Back(Matrix m) {
  Euler e{};
  roopl::rt::ToEuler(&m, e.px, e.py, e.pz, e.fi, e.theta, e.psi);
  return e;
}

TEST(Frames, RandomRoundTripsAreExact) {
  std::mt19937_64 rng(19920305);
  std::uniform_real_distribution<double> pos(-1500.0, 1500.0), ang(-kPi, kPi), tilt(0.0, kPi);
  double worst_angle = 0, worst_pos = 0, worst_matrix = 0;
  for (int n = 0; n < 100000; ++n) {
    const Euler in{pos(rng), pos(rng), pos(rng), ang(rng), tilt(rng), ang(rng)};
    const Matrix m = Frame(in.px, in.py, in.pz, in.fi, in.theta, in.psi);
    const Euler out = Back(m);
    ASSERT_GE(out.theta, 0.0);
    ASSERT_LE(out.theta, kPi);
    worst_pos = std::max(
        {worst_pos, std::abs(out.px - in.px), std::abs(out.py - in.py), std::abs(out.pz - in.pz)});
    worst_angle = std::max({worst_angle, AngleDiff(out.fi, in.fi), AngleDiff(out.theta, in.theta),
                            AngleDiff(out.psi, in.psi)});
    worst_matrix = std::max(worst_matrix,
                            MaxDiff(m, Frame(out.px, out.py, out.pz, out.fi, out.theta, out.psi)));
  }
  // 6-byte reals: 39 fraction bits, 2.7e-9 mm at 1500 mm, 6e-12 rad at pi
  EXPECT_LT(worst_pos, 2e-8);
  EXPECT_LT(worst_angle, 1e-9);
  EXPECT_LT(worst_matrix, 2e-8);
  std::printf("100000 round trips: max error %.3g rad, %.3g mm, %.3g in the matrix\n", worst_angle,
              worst_pos, worst_matrix);
}

TEST(Frames, ThetaZeroGivesFiZero) {
  const Matrix m = Frame(1, 2, 3, 0.3, 0.0, 0.5);
  const Euler e = Back(m);
  EXPECT_EQ(e.fi, 0.0);
  EXPECT_EQ(e.theta, 0.0);
  EXPECT_NEAR(e.psi, 0.8, 1e-12); // Rz(fi) Rz(psi) = Rz(fi + psi)
  EXPECT_LT(MaxDiff(m, Frame(1, 2, 3, e.fi, e.theta, e.psi)), 1e-12);
}

TEST(Frames, ThetaPiGivesFiZero) {
  const Matrix m = Frame(-4, 5, -6, 0.3, kPi, 0.5);
  const Euler e = Back(m);
  EXPECT_EQ(e.fi, 0.0);
  EXPECT_EQ(e.theta, kPi);
  EXPECT_NEAR(e.psi, 0.2, 1e-12); // Rz(fi) Ry(pi) Rz(psi) = Ry(pi) Rz(psi - fi)
  EXPECT_LT(MaxDiff(m, Frame(-4, 5, -6, e.fi, e.theta, e.psi)), 1e-12);
  // -pi lands on the same frame and so on theta = pi as well.
  EXPECT_EQ(Back(Frame(0, 0, 0, 0, -kPi, 0)).theta, kPi);
}

TEST(Frames, NegativeThetaComesBackInZeroToPi) {
  const Euler e = Back(Frame(0, 0, 0, 0.25, -0.5, 0.75));
  EXPECT_NEAR(e.theta, 0.5, 1e-12);
  EXPECT_NEAR(AngleDiff(e.fi, 0.25 + kPi), 0.0, 1e-12);
  EXPECT_NEAR(AngleDiff(e.psi, 0.75 + kPi), 0.0, 1e-12);
}

TEST(Frames, ZYZ10_20_30HasTheKnownMatrix) {
  const Matrix m = Frame(10, 20, 30, Deg(10), Deg(20), Deg(30));
  EXPECT_NEAR(m[1][1], 0.7146, 5e-5);
  EXPECT_NEAR(m[1][2], -0.6131, 5e-5);
  EXPECT_NEAR(m[1][3], 0.3368, 5e-5);
  // Exact but for the 6-byte real's rounding (half a unit of 2^-40 below 1): cf ct cp - sf sp,
  // -cf ct sp - sf cp, cf st; and the third row -st cp, st sp, ct.
  const double cf = std::cos(Deg(10)), sf = std::sin(Deg(10)), ct = std::cos(Deg(20)),
               st = std::sin(Deg(20)), cp = std::cos(Deg(30)), sp = std::sin(Deg(30));
  EXPECT_NEAR(m[1][1], cf * ct * cp - sf * sp, 5e-13);
  EXPECT_NEAR(m[1][2], -cf * ct * sp - sf * cp, 5e-13);
  EXPECT_NEAR(m[2][3], sf * st, 5e-13);
  EXPECT_NEAR(m[3][1], -st * cp, 5e-13);
  EXPECT_NEAR(m[3][2], st * sp, 5e-13);
  EXPECT_NEAR(m[3][3], ct, 5e-13);
  EXPECT_EQ(m[1][4], 10);
  EXPECT_EQ(m[2][4], 20);
  EXPECT_EQ(m[3][4], 30);
  EXPECT_EQ(m[4][1], 0);
  EXPECT_EQ(m[4][2], 0);
  EXPECT_EQ(m[4][3], 0);
  EXPECT_EQ(m[4][4], 1);
}

TEST(Frames, MultiplicationOrder) {
  const Matrix shift = Frame(100, 0, 0, 0, 0, 0);
  const Matrix turn = Frame(0, 0, 0, kPi / 2, 0, 0); // Rz(90 deg)
  Matrix right = shift, left = shift, t = turn;
  roopl::rt::RightMultiply(&right, &t); // shift * turn: turn about the shifted origin
  roopl::rt::LeftMultiply(&left, &t);   // turn * shift: the origin turns to the y axis
  EXPECT_NEAR(right[1][4], 100, 1e-12);
  EXPECT_NEAR(right[2][4], 0, 1e-12);
  EXPECT_NEAR(left[1][4], 0, 1e-12);
  EXPECT_NEAR(left[2][4], 100, 1e-12);
  EXPECT_NEAR(right[2][1], 1, 1e-12);
  EXPECT_NEAR(left[2][1], 1, 1e-12);
  // A general pair: RightMultiply(B) on A is A*B, LeftMultiply(B) on A is B*A.
  const Matrix a = Frame(10, 20, 30, 0.1, 0.2, 0.3), b = Frame(-5, 7, 2, 1.1, 0.9, -0.4);
  Matrix ab = a, ba = a, bb = b;
  roopl::rt::RightMultiply(&ab, &bb);
  roopl::rt::LeftMultiply(&ba, &bb);
  for (int i = 1; i <= 4; ++i)
    for (int j = 1; j <= 4; ++j) {
      double sab = 0, sba = 0;
      for (int k = 1; k <= 4; ++k) {
        sab += a[i][k] * b[k][j];
        sba += b[i][k] * a[k][j];
      }
      EXPECT_NEAR(ab[i][j], sab, 3e-11); // half a unit of the 6-byte real at 50
      EXPECT_NEAR(ba[i][j], sba, 3e-11);
    }
  EXPECT_GT(MaxDiff(ab, ba), 1.0);
}

TEST(Frames, MultiplyingByItself) {
  Matrix m = Frame(10, 0, 0, kPi / 2, 0, 0), l = m;
  roopl::rt::RightMultiply(&m, &m);
  roopl::rt::LeftMultiply(&l, &l);
  EXPECT_LT(MaxDiff(m, Frame(10, 10, 0, kPi, 0, 0)), 1e-12);
  EXPECT_LT(MaxDiff(l, m), 1e-12);
}

TEST(Frames, RigidInverseTimesFrameIsIdentity) {
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<double> pos(-1000.0, 1000.0), ang(-kPi, kPi);
  const Matrix identity = Frame(0, 0, 0, 0, 0, 0);
  for (int n = 0; n < 1000; ++n) {
    Matrix m = Frame(pos(rng), pos(rng), pos(rng), ang(rng), ang(rng), ang(rng));
    Matrix inv = m, left = m;
    roopl::rt::Invert(&inv);
    roopl::rt::LeftMultiply(&left, &inv);
    roopl::rt::RightMultiply(&m, &inv);
    // the inverse is stored in 6-byte reals: 1000 mm carry 2^-31 of rounding
    ASSERT_LT(MaxDiff(left, identity), 2e-9);
    ASSERT_LT(MaxDiff(m, identity), 2e-9);
  }
  Matrix tool = Frame(0, 0, 120, 0, 0, 0);
  roopl::rt::Invert(&tool);
  EXPECT_EQ(tool[3][4], -120);
  EXPECT_EQ(tool[4][4], 1);
}

TEST(Frames, InvertTwiceGivesTheFrameBack) {
  const Matrix m = Frame(300, -200, 150, 0.7, 1.2, -2.1);
  Matrix twice = m;
  roopl::rt::Invert(&twice);
  roopl::rt::Invert(&twice);
  EXPECT_LT(MaxDiff(twice, m), 1e-9);
}

TEST(Frames, EqualAtTheToleranceBoundary) {
  Matrix a = Frame(0, 0, 0, 0, 0, 0), b = a;
  EXPECT_TRUE(roopl::rt::Equal(&a, &b));
  // the largest 6-byte real within the tolerance is equal, the next one above is not
  pas::Real48 at = 1e-6;
  if (double(at) > 1e-6)
    at = pas::Real48::FromBits(at.bits() - 0x100); // one unit of the 39-bit fraction less
  b[2][4] = at;
  EXPECT_TRUE(roopl::rt::Equal(&a, &b));
  EXPECT_TRUE(roopl::rt::Equal(&b, &a));
  b[2][4] = pas::Real48::FromBits(at.bits() + 0x100); // just above: not equal
  EXPECT_FALSE(roopl::rt::Equal(&a, &b));
  b = a;
  b[4][4] = 1 - 2e-6;
  EXPECT_FALSE(roopl::rt::Equal(&a, &b));
  b = a;
  b[1][1] = 1e30; // (a 6-byte real holds no NaN: storing one is run-time error 205)
  EXPECT_FALSE(roopl::rt::Equal(&a, &b));
}

std::string Written(Matrix m) {
  const std::filesystem::path path =
      std::filesystem::temp_directory_path() / ("roopl_frames_test_" + std::to_string(::getpid()));
  const std::string name = path.string();
  pas::Text f;
  pas::Assign(f, pas::string(pas::StrArg(reinterpret_cast<const pas::Char *>(name.data()),
                                         static_cast<int>(name.size()))));
  pas::Rewrite(f);
  roopl::rt::WriteLocation(f, &m);
  pas::Close(f);
  std::ifstream in(path, std::ios::binary);
  std::stringstream s;
  s << in.rdbuf();
  std::filesystem::remove(path);
  return s.str();
}

TEST(Frames, WriteLocationText) {
  Matrix m = Frame(100, -2.5, 0.00004, 0, 0, 0);
  m[2][1] = -0.00004;   // would print as -0.0000: shown as 0
  m[3][2] = -0.00005;   // TP's real rounds this one to -0.0000: shown as 0 as well
  m[3][4] = -0.0000501; // above the zero: rounds away from zero
  m[1][2] = 123456.789; // wider than 10: the field grows
  m[3][3] = -0.123456;
  EXPECT_EQ(Written(m), "    1.0000123456.7890    0.0000  100.0000\n"
                        "    0.0000    1.0000    0.0000   -2.5000\n"
                        "    0.0000    0.0000   -0.1235   -0.0001\n"
                        "    0.0000    0.0000    0.0000    1.0000\n");
  EXPECT_EQ(Written(Frame(0, 0, 0, Deg(10), Deg(20), Deg(30))),
            "    0.7146   -0.6131    0.3368    0.0000\n"
            "    0.6337    0.7713    0.0594    0.0000\n"
            "   -0.2962    0.1710    0.9397    0.0000\n"
            "    0.0000    0.0000    0.0000    1.0000\n");
}

} // namespace
