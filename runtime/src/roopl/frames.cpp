// The frame algebra of the roopl unit on Eigen. The Pascal `matrix` holds TP's 6-byte reals
// (pas::Real48, row-major), which Eigen cannot map: every routine loads the sixteen elements
// into an Eigen::Matrix4d (exact: a 6-byte real is a double), computes in double and stores
// the result back, each element rounded to the 6-byte real as a Pascal assignment would
// round it. So what a program writes into `location^[i, j]` is exactly what these routines
// compute with, and their results are what it reads back (README.md: the cost). A program
// that never sees a matrix's bytes holds it as doubles rounded to the 6-byte real
// (HeldMatrix: loaded as they are, stored rounded); one in the native layout has plain double
// matrices (NativeMatrix). The same algorithms serve all three.
#include "roopl_rt.hpp"

#include <cmath>
#include <cstring>
#include <type_traits>
#include <numbers>

#include <Eigen/Geometry>

namespace roopl::rt {
namespace {

using RowMajor4 = Eigen::Matrix<double, 4, 4, Eigen::RowMajor>;

// Below this, sin(theta) counts as 0 in ToEuler: far above the rounding noise of a frame built
// with theta = 0 or pi (about 1e-16) and far below any orientation a program means.
constexpr double kSingular = 1e-10;
// Equal's tolerance (SPEC section 4) and WriteLocation's zero: SPEC's 0.00005, and the values
// a hair above it too, which TP's 6-byte real (and so the runtime's Write) rounds to 0.0000;
// either way WriteLocation never shows -0.0000.
constexpr double kEqualTolerance = 1e-6;
constexpr double kPrintZero = 0.00005 * (1 + 1e-9);

template <class M> RowMajor4 Load(const M *m) {
  RowMajor4 r;
  for (int i = 0; i < 4; ++i)
    for (int j = 0; j < 4; ++j)
      r(i, j) = (*m)[i + 1][j + 1];
  return r;
}

template <class M> void Store(M *m, const RowMajor4 &r) {
  for (int i = 0; i < 4; ++i)
    for (int j = 0; j < 4; ++j)
      (*m)[i + 1][j + 1] = r(i, j);
}

// The held matrix (a program that never sees its bytes): sixteen doubles in a row, loaded as
// they are, and stored rounded to the 6-byte real together, as sixteen Pascal assignments
// would round them (Veltkamp's split, 0 below the smallest 6-byte real, error 205 above the
// largest), in Eigen's packets with one overflow test for the lot.
static_assert(sizeof(HeldMatrix) == 16 * sizeof(double) &&
              std::is_trivially_copyable_v<HeldMatrix>);

RowMajor4 Load(const HeldMatrix *m) {
  RowMajor4 r;
  std::memcpy(r.data(), m, sizeof(HeldMatrix));
  return r;
}

void Store(HeldMatrix *m, const RowMajor4 &r) {
  using Flat = Eigen::Array<double, 16, 1>;
  const Flat x = Eigen::Map<const Flat>(r.data());
  const Flat c = x * 8193.0;
  const Flat q = c - (c - x);
  const Flat a = q.abs();
  if (!(a <= pas::detail::kReal48Max).all()) [[unlikely]] // (NaNs too)
    pas::detail::real_overflow(pas::Loc::current());
  const Flat out = (a < pas::detail::kReal48Min).select(Flat::Zero(), q);
  std::memcpy(static_cast<void *>(m), out.data(), sizeof(HeldMatrix));
}

template <class M> void SetEulerOf(M *out, double px, double py, double pz, double fi,
                                   double theta, double psi) {
  const Eigen::Affine3d t = Eigen::Translation3d(px, py, pz) *
                            Eigen::AngleAxisd(fi, Eigen::Vector3d::UnitZ()) *
                            Eigen::AngleAxisd(theta, Eigen::Vector3d::UnitY()) *
                            Eigen::AngleAxisd(psi, Eigen::Vector3d::UnitZ());
  RowMajor4 m = t.matrix();
  m.row(3) << 0, 0, 0, 1; // exact, whatever the rounding of the product above
  Store(out, m);
}

template <class M>
void ToEulerOf(const M *in, double &px, double &py, double &pz, double &fi, double &theta,
               double &psi) {
  const RowMajor4 m = Load(in);
  px = m(0, 3);
  py = m(1, 3);
  pz = m(2, 3);
  // R = Rz(fi) Ry(theta) Rz(psi): third column (cf st, sf st, ct), third row (-st cp, st sp, ct).
  const double st = std::hypot(m(0, 2), m(1, 2));
  if (st < kSingular) {
    // theta = 0: R = Rz(fi + psi); theta = pi: R = Rz(fi) diag(-1, 1, -1) Rz(psi), whose
    // (2,1) and (2,2) are sin and cos of psi - fi. With fi = 0 both give psi from them.
    fi = 0;
    theta = m(2, 2) > 0 ? 0.0 : std::numbers::pi;
    psi = std::atan2(m(1, 0), m(1, 1));
    return;
  }
  theta = std::atan2(st, m(2, 2));
  fi = std::atan2(m(1, 2), m(0, 2));
  psi = std::atan2(m(2, 1), -m(2, 0));
}

template <class M> void InvertOf(M *M_) {
  RowMajor4 m = Load(M_);
  const Eigen::Matrix3d rt = m.topLeftCorner<3, 3>().transpose();
  const Eigen::Vector3d p = -(rt * m.topRightCorner<3, 1>());
  m.topLeftCorner<3, 3>() = rt;
  m.topRightCorner<3, 1>() = p;
  m.row(3) << 0, 0, 0, 1;
  Store(M_, m);
}

template <class M> bool EqualOf(const M *a, const M *b) {
  return ((Load(a) - Load(b)).cwiseAbs().array() <= kEqualTolerance).all();
}

template <class M> void WriteLocationOf(pas::Text &f, const M *in) {
  const RowMajor4 m = Load(in);
  for (int i = 0; i < 4; ++i) {
    for (int j = 0; j < 4; ++j) {
      const double v = std::abs(m(i, j)) < kPrintZero ? 0.0 : m(i, j);
      pas::Write(f, pas::Fmt(v, 10, 4));
    }
    pas::Writeln(f);
  }
}

} // namespace

void NewMatrix(Matrix *&M) { M = new Matrix; }
void NewMatrix(NativeMatrix *&M) { M = new NativeMatrix; }
void NewMatrix(HeldMatrix *&M) { M = new HeldMatrix; }

void SetEuler(Matrix *M, pas::real px, pas::real py, pas::real pz, pas::real fi,
              pas::real theta, pas::real psi) {
  SetEulerOf(M, px, py, pz, fi, theta, psi);
}
void SetEuler(NativeMatrix *M, pas::real px, pas::real py, pas::real pz, pas::real fi,
              pas::real theta, pas::real psi) {
  SetEulerOf(M, px, py, pz, fi, theta, psi);
}
void SetEuler(HeldMatrix *M, pas::real px, pas::real py, pas::real pz, pas::real fi,
              pas::real theta, pas::real psi) {
  SetEulerOf(M, px, py, pz, fi, theta, psi);
}

void ToEuler(Matrix *M, pas::real &px, pas::real &py, pas::real &pz, pas::real &fi,
             pas::real &theta, pas::real &psi) {
  ToEulerOf(M, px, py, pz, fi, theta, psi);
}
void ToEuler(NativeMatrix *M, pas::real &px, pas::real &py, pas::real &pz, pas::real &fi,
             pas::real &theta, pas::real &psi) {
  ToEulerOf(M, px, py, pz, fi, theta, psi);
}
void ToEuler(HeldMatrix *M, pas::real &px, pas::real &py, pas::real &pz, pas::real &fi,
             pas::real &theta, pas::real &psi) {
  ToEulerOf(M, px, py, pz, fi, theta, psi);
}

void Invert(Matrix *M) { InvertOf(M); }
void Invert(NativeMatrix *M) { InvertOf(M); }
// The held matrix's elements are 6-byte reals already: the transposed rotation moves as it
// is, and only the new translation is rounded (three stores instead of sixteen).
void Invert(HeldMatrix *M) {
  const RowMajor4 m = Load(M);
  const Eigen::Matrix3d rt = m.topLeftCorner<3, 3>().transpose();
  const Eigen::Vector3d p = -(rt * m.topRightCorner<3, 1>());
  for (int i = 0; i < 3; ++i) {
    for (int j = 0; j < 3; ++j)
      (*M)[i + 1][j + 1].v = rt(i, j);
    (*M)[i + 1][4] = p(i); // (rounded)
  }
  for (int j = 1; j <= 4; ++j)
    (*M)[4][j].v = j == 4 ? 1.0 : 0.0;
}

// (Load evaluates the product into a temporary: F may be M itself)
void LeftMultiply(Matrix *M, Matrix *F) { Store(M, Load(F) * Load(M)); }
void LeftMultiply(NativeMatrix *M, NativeMatrix *F) { Store(M, Load(F) * Load(M)); }
void LeftMultiply(HeldMatrix *M, HeldMatrix *F) { Store(M, Load(F) * Load(M)); }

void RightMultiply(Matrix *M, Matrix *F) { Store(M, Load(M) * Load(F)); }
void RightMultiply(NativeMatrix *M, NativeMatrix *F) { Store(M, Load(M) * Load(F)); }
void RightMultiply(HeldMatrix *M, HeldMatrix *F) { Store(M, Load(M) * Load(F)); }

bool Equal(Matrix *A, Matrix *B) { return EqualOf(A, B); }
bool Equal(NativeMatrix *A, NativeMatrix *B) { return EqualOf(A, B); }
bool Equal(HeldMatrix *A, HeldMatrix *B) { return EqualOf(A, B); }

void WriteLocation(pas::Text &f, Matrix *M) { WriteLocationOf(f, M); }
void WriteLocation(pas::Text &f, NativeMatrix *M) { WriteLocationOf(f, M); }
void WriteLocation(pas::Text &f, HeldMatrix *M) { WriteLocationOf(f, M); }

} // namespace roopl::rt
