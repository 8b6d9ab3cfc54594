// bench/frames: the roopl unit's frame operations (Create, RightMultiply, Invert,
// Homogeneous_to_Euler) through the unit as a program calls them (roopl::frame and
// roopl::segment, translated by roopc from runtime/units/roopl.pas), against the same
// operations written directly on Eigen::Matrix4d, in the same run. Create allocates the
// matrix in both (New in the unit, new Eigen::Matrix4d raw); SetLocation is the same without
// the allocation. bench/frames/run.sh adds the algorithm in Pascal compiled by fpc -O2.
#include "roopl.hpp"

#include <cmath>

#include <Eigen/Geometry>
#include <benchmark/benchmark.h>

namespace {

// Arguments that change each iteration, so nothing is computed once and reused.
struct Angles {
  double a = 0.1;
  double Next() {
    a += 1e-7;
    return a;
  }
};

Eigen::Matrix4d MakeEigen(double px, double py, double pz, double fi, double th, double ps) {
  return (Eigen::Translation3d(px, py, pz) * Eigen::AngleAxisd(fi, Eigen::Vector3d::UnitZ()) *
          Eigen::AngleAxisd(th, Eigen::Vector3d::UnitY()) *
          Eigen::AngleAxisd(ps, Eigen::Vector3d::UnitZ()))
      .matrix();
}

void BM_Create_Unit(benchmark::State &state) {
  roopl::frame f{};
  Angles g;
  for (auto _ : state) {
    const double a = g.Next();
    f.Create(100, 200, 300, a, 0.5, -a);
    benchmark::DoNotOptimize(*f.location);
    f.Destroy();
  }
}
BENCHMARK(BM_Create_Unit);

void BM_Create_Eigen(benchmark::State &state) {
  Angles g;
  for (auto _ : state) {
    const double a = g.Next();
    auto *m = new Eigen::Matrix4d(MakeEigen(100, 200, 300, a, 0.5, -a));
    benchmark::DoNotOptimize(*m);
    delete m;
  }
}
BENCHMARK(BM_Create_Eigen);

void BM_SetLocation_Unit(benchmark::State &state) {
  roopl::segment s{};
  s.Create(0, 0, 0, 0, 0, 0, roopl::PTP_Cartesian_NoSensors, 1);
  Angles g;
  for (auto _ : state) {
    const double a = g.Next();
    s.SetLocation(100, 200, 300, a, 0.5, -a);
    benchmark::DoNotOptimize(*s.location);
  }
  s.Destroy();
}
BENCHMARK(BM_SetLocation_Unit);

void BM_SetLocation_Eigen(benchmark::State &state) {
  Eigen::Matrix4d m;
  Angles g;
  for (auto _ : state) {
    const double a = g.Next();
    m = MakeEigen(100, 200, 300, a, 0.5, -a);
    benchmark::DoNotOptimize(m);
  }
}
BENCHMARK(BM_SetLocation_Eigen);

void BM_RightMultiply_Unit(benchmark::State &state) {
  roopl::frame m{}, f{};
  m.Create(10, 20, 30, 0.1, 0.2, 0.3);
  f.Create(1, -2, 3, 0.7, 0.1, -0.4);
  for (auto _ : state) {
    m.RightMultiply(f);
    benchmark::DoNotOptimize(*m.location);
  }
  m.Destroy();
  f.Destroy();
}
BENCHMARK(BM_RightMultiply_Unit);

void BM_RightMultiply_Eigen(benchmark::State &state) {
  Eigen::Matrix4d m = MakeEigen(10, 20, 30, 0.1, 0.2, 0.3), f = MakeEigen(1, -2, 3, 0.7, 0.1, -0.4);
  for (auto _ : state) {
    m = m * f;
    benchmark::DoNotOptimize(m);
  }
}
BENCHMARK(BM_RightMultiply_Eigen);

void BM_Invert_Unit(benchmark::State &state) {
  roopl::frame m{};
  m.Create(10, 20, 30, 0.1, 0.2, 0.3);
  for (auto _ : state) {
    m.Invert();
    benchmark::DoNotOptimize(*m.location);
  }
  m.Destroy();
}
BENCHMARK(BM_Invert_Unit);

void BM_Invert_Eigen(benchmark::State &state) {
  Eigen::Matrix4d m = MakeEigen(10, 20, 30, 0.1, 0.2, 0.3);
  for (auto _ : state) {
    const Eigen::Matrix3d rt = m.topLeftCorner<3, 3>().transpose();
    const Eigen::Vector3d p = -(rt * m.topRightCorner<3, 1>());
    m.topLeftCorner<3, 3>() = rt;
    m.topRightCorner<3, 1>() = p;
    benchmark::DoNotOptimize(m);
  }
}
BENCHMARK(BM_Invert_Eigen);

void BM_ToEuler_Unit(benchmark::State &state) {
  roopl::segment s{};
  s.Create(10, 20, 30, 0.1, 0.2, 0.3, roopl::PTP_Cartesian_NoSensors, 1);
  pas::Real48 px, py, pz, fi, th, ps; // var parameters of type real
  for (auto _ : state) {
    benchmark::DoNotOptimize(*s.location);
    s.Homogeneous_to_Euler(px, py, pz, fi, th, ps);
    benchmark::DoNotOptimize(fi);
    benchmark::DoNotOptimize(th);
    benchmark::DoNotOptimize(ps);
  }
  s.Destroy();
}
BENCHMARK(BM_ToEuler_Unit);

void BM_ToEuler_Eigen(benchmark::State &state) {
  Eigen::Matrix4d m = MakeEigen(10, 20, 30, 0.1, 0.2, 0.3);
  double px, py, pz, fi, th, ps;
  for (auto _ : state) {
    benchmark::DoNotOptimize(m);
    px = m(0, 3);
    py = m(1, 3);
    pz = m(2, 3);
    const double st = std::hypot(m(0, 2), m(1, 2));
    th = std::atan2(st, m(2, 2));
    fi = std::atan2(m(1, 2), m(0, 2));
    ps = std::atan2(m(2, 1), -m(2, 0));
    benchmark::DoNotOptimize(px);
    benchmark::DoNotOptimize(py);
    benchmark::DoNotOptimize(pz);
    benchmark::DoNotOptimize(fi);
    benchmark::DoNotOptimize(th);
    benchmark::DoNotOptimize(ps);
  }
}
BENCHMARK(BM_ToEuler_Eigen);

} // namespace

BENCHMARK_MAIN();
