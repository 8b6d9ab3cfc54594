// The roopl unit as programs get it: runtime/units/roopl.pas translated by roopc (this test's
// CMakeLists runs it) and compiled with the test, its objects used from C++ as a translated
// program uses them. The matrix a program writes is the one the methods compute with; the
// motion methods report SPEC section 4 errors without a link and work against the built-in
// simulator, with the sensor byte from a scripted input.
#include "roopl.hpp"

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <numbers>
#include <string>

#include <unistd.h>

#include <gtest/gtest.h>

namespace {

constexpr double kPi = std::numbers::pi;

// What `body` writes on Pascal's Output.
template <class F> std::string Captured(F body) {
  testing::internal::CaptureStdout();
  body();
  pas::Flush(pas::Output);
  std::fflush(stdout);
  return testing::internal::GetCapturedStdout();
}

struct Env {
  Env(const char *name, const char *value) : name_(name) {
    const char *old = std::getenv(name);
    had_ = old != nullptr;
    if (had_)
      old_ = old;
    if (value)
      setenv(name, value, 1);
    else
      unsetenv(name);
  }
  ~Env() {
    if (had_)
      setenv(name_.c_str(), old_.c_str(), 1);
    else
      unsetenv(name_.c_str());
  }
  std::string name_, old_;
  bool had_ = false;
};

TEST(Unit, LocationIsTheMatrixTheMethodsUse) {
  roopl::frame f{};
  f.Create(0, 0, 0, 0, 0, 0);
  (*f.location)[1][4] = 10; // F.location^[1,4] := 10
  f.Invert();
  EXPECT_EQ((*f.location)[1][4], -10);
  roopl::frame g{};
  g.Create(0, 0, 0, kPi / 2, 0, 0);
  f.RightMultiply(g);
  EXPECT_NEAR((*f.location)[2][1], 1, 1e-15);
  EXPECT_EQ((*f.location)[1][4], -10);
  f.Destroy();
  g.Destroy();
  EXPECT_EQ(f.location, nullptr);
}

TEST(Unit, SegmentEulerRoundTripAndFields) {
  roopl::segment s{};
  s.Create(1, 2, 3, 0.1, 0.2, 0.3, roopl::CP_Cartesian_WithSensors, 9);
  EXPECT_EQ(s.SegmentType(), roopl::CP_Cartesian_WithSensors);
  EXPECT_EQ(s.SensorNumber(), 9);
  EXPECT_EQ(s.Error, 0);
  EXPECT_FALSE(s.ErrorOccurred());
  s.SetLocation(100, 200, 300, -1.0, 2.0, 3.0);
  pas::Real48 px, py, pz, fi, th, ps; // var parameters of type real: 6-byte reals
  s.Homogeneous_to_Euler(px, py, pz, fi, th, ps);
  EXPECT_NEAR(px, 100, 1e-9);
  EXPECT_NEAR(pz, 300, 1e-9);
  EXPECT_NEAR(fi, -1.0, 1e-11);
  EXPECT_NEAR(th, 2.0, 1e-11);
  EXPECT_NEAR(ps, 3.0, 1e-11);
  roopl::segment t{};
  t.Create(0, 0, 0, 0, 0, 0, roopl::PTP_JointInterpolated_NoSensors, 1);
  t.Copy(s);
  EXPECT_TRUE(t.Equal(s));
  EXPECT_NE(t.location, s.location); // a copy of the matrix, not of the pointer
  EXPECT_EQ(t.SegmentType(), roopl::CP_Cartesian_WithSensors);
  EXPECT_EQ(t.SensorNumber(), 9);
  s.Destroy();
  t.Destroy();
}

TEST(Unit, WriteLocationGoesToOutput) {
  roopl::frame f{};
  f.Create(1.5, -2, 1e-6, 0, 0, 0);
  EXPECT_EQ(Captured([&] { f.WriteLocation(); }), "    1.0000    0.0000    0.0000    1.5000\n"
                                                  "    0.0000    1.0000    0.0000   -2.0000\n"
                                                  "    0.0000    0.0000    1.0000    0.0000\n"
                                                  "    0.0000    0.0000    0.0000    1.0000\n");
  f.Destroy();
}

TEST(Unit, MotionsWithoutInitRobotAreError5) {
  roopl::frame a6t{};
  a6t.Create(0, 0, 100, 0, 0, 0);
  roopl::segment s{};
  s.Create(400, -150, 300, 0, kPi, 0, roopl::PTP_JointInterpolated_NoSensors, 1);
  s.AttractPumaTool(a6t);
  EXPECT_EQ(s.Error, 5);
  EXPECT_TRUE(s.ErrorOccurred());
  EXPECT_EQ(Captured([&] { s.WriteError(); }), "Error 5: robot not initialised\n");
  EXPECT_EQ(s.GetSensorData(), 0);
  EXPECT_EQ(s.Error, 5);
  pas::byte err = 0;
  roopl::Grasp(err);
  EXPECT_EQ(err, 5);
  roopl::Release(err);
  EXPECT_EQ(err, 5);
  s.QuitRobot(a6t);
  EXPECT_EQ(s.Error, 5);
  s.Destroy();
  a6t.Destroy();
}

TEST(Unit, ALinkThatCannotOpenIsError7) {
  roopl::frame a6t{};
  a6t.Create(0, 0, 100, 0, 0, 0);
  roopl::segment s{};
  s.Create(400, -150, 300, 0, kPi, 0, roopl::PTP_JointInterpolated_NoSensors, 1);
  {
    Env port("ROOPL_PORT", "tcp:127.0.0.1:1"); // nobody listens on port 1
    s.InitRobot(a6t);
    EXPECT_EQ(s.Error, 7);
    EXPECT_EQ(Captured([&] { s.WriteError(); }),
              "Error 7: the link to the controller could not be opened\n");
  }
  {
    Env port("ROOPL_PORT", "sim");
    Env timeout("ROOPL_TIMEOUT_MS", "soon");
    s.InitRobot(a6t);
    EXPECT_EQ(s.Error, 7);
  }
  {
    Env port("ROOPL_PORT", "COM1");
    s.InitRobot(a6t);
    EXPECT_EQ(s.Error, 7);
  }
  s.AttractPumaTool(a6t);
  EXPECT_EQ(s.Error, 5);
  s.Destroy();
  a6t.Destroy();
}

TEST(Unit, EveryMotionAgainstTheBuiltInSimulator) {
  const std::filesystem::path inputs =
      std::filesystem::temp_directory_path() / ("roopl_unit_inputs_" + std::to_string(getpid()));
  {
    std::ofstream(inputs) << "t=0 1003..1010=165\n"; // inputs 3..10 from the start: 1010 0101
  }
  const std::filesystem::path trace =
      std::filesystem::temp_directory_path() / ("roopl_unit_trace_" + std::to_string(getpid()));
  Env port("ROOPL_PORT", "sim");
  Env script("ROOPL_INPUTS", inputs.c_str());
  Env record("ROOPL_TRACE", trace.c_str());
  roopl::frame a6t{}, other_tool{};
  a6t.Create(0, 0, 100, 0, 0, 0);
  other_tool.Create(0, 0, 150, 0, 0, 0);
  roopl::segment s{};
  s.Create(400, -150, 300, 0, kPi, 0, roopl::PTP_JointInterpolated_NoSensors, 3);
  s.InitRobot(a6t);
  ASSERT_EQ(s.Error, 0);
  for (int m = 0; m <= 7; ++m) {
    s.SetSegmentType(static_cast<roopl::MotionType>(m));
    s.SetLocation(400 + 10 * m, -150, 300 - 5 * m, 0, kPi, 0);
    s.Sensor_reading = 0;
    s.AttractPumaTool(a6t);
    EXPECT_EQ(s.Error, 0) << "motion " << m;
    const bool sensors = (m & 2) != 0;
    EXPECT_EQ(s.SensorData(), sensors ? 165 : 0) << "motion " << m;
  }
  EXPECT_EQ(s.GetSensorData(), 165);
  s.SetSensorNumber(4);
  EXPECT_EQ(s.GetSensorData(), 165 >> 1);
  EXPECT_EQ(s.Sensor_reading, 165 >> 1);
  s.SetSensorNumber(0);
  s.GetSensorData();
  EXPECT_EQ(s.Error, 6); // there is no input 0
  pas::byte err = 9;
  roopl::Grasp(err);
  EXPECT_EQ(err, 0);
  roopl::Release(err);
  EXPECT_EQ(err, 0);
  s.SetSegmentType(roopl::PTP_Cartesian_NoSensors);
  s.SetLocation(5000, 0, 0, 0, kPi, 0);
  s.AttractPumaTool(a6t);
  EXPECT_EQ(s.Error, 3);
  s.SetLocation(420, -150, 300, 0, kPi, 0);
  s.AttractPumaTool(other_tool); // another tool than InitRobot's: the flange goes 50 mm higher
  EXPECT_EQ(s.Error, 0);
  s.QuitRobot(a6t); // ends the session: the simulator writes the trace
  EXPECT_EQ(s.Error, 0);
  s.AttractPumaTool(a6t);
  EXPECT_EQ(s.Error, 5);
  // The trace's last row is the final state; x, y, z (columns 8..10) are the controller's tool,
  // InitRobot's A6T: 100 mm below the flange, which other_tool put 150 mm above the target.
  std::ifstream in(trace);
  std::string line, last;
  while (std::getline(in, line))
    if (!line.empty())
      last = line;
  double v[10] = {};
  ASSERT_EQ(std::sscanf(last.c_str(), "%lf,%lf,%lf,%lf,%lf,%lf,%lf,%lf,%lf,%lf", &v[0], &v[1],
                        &v[2], &v[3], &v[4], &v[5], &v[6], &v[7], &v[8], &v[9]),
            10)
      << last;
  EXPECT_NEAR(v[7], 420, 0.05);
  EXPECT_NEAR(v[8], -150, 0.05);
  EXPECT_NEAR(v[9], 350, 0.05);
  s.Destroy();
  a6t.Destroy();
  other_tool.Destroy();
  std::filesystem::remove(inputs);
  std::filesystem::remove(trace);
}

} // namespace
