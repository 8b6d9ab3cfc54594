// The motion side of the roopl unit: InitRobot, AttractPumaTool, GetSensorData, Grasp, Release
// and QuitRobot through the controller link (runtime/src/link, val2/PROTOCOL.md).
//
// State: a program has one link to one controller, as the 1992 library had one serial port.
// It lives in RobotLink::Instance(), a function-local static (the only mutable global of the
// unit's C++ side): the Ctrl-C interrupt, which must be one per process because it owns the
// SIGINT handler, the open Session, and the tool the controller was given. It is created on
// the first robot call, so a program that only does frame algebra never opens a link, and
// destroyed at exit (Halt and the end of the program run std::exit), which ends the session
// cleanly and lets the built-in simulator write ROOPL_TRACE / ROOPL_PLOT.
#include "roopl_rt.hpp"

#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <memory>
#include <string>

#include <Eigen/Dense>

#include "roopl/link/interrupt.hpp"
#include "roopl/link/session.hpp"
#if ROOPL_HAVE_SIMULATOR
#include "roopl/link/simulator.hpp"
#endif

namespace roopl::rt {
namespace {

namespace lk = roopl::link;
using RowMajor4 = Eigen::Matrix<double, 4, 4, Eigen::RowMajor>;

template <class M> lk::Pose ToPose(const M *m) {
  lk::Pose p;
  for (int i = 0; i < 4; ++i)
    for (int j = 0; j < 4; ++j)
      p.m[static_cast<std::size_t>(i)][static_cast<std::size_t>(j)] = (*m)[i + 1][j + 1];
  return p;
}

RowMajor4 ToEigen(const lk::Pose &p) {
  RowMajor4 e;
  for (int i = 0; i < 4; ++i)
    for (int j = 0; j < 4; ++j)
      e(i, j) = p.m[static_cast<std::size_t>(i)][static_cast<std::size_t>(j)];
  return e;
}

lk::Pose FromEigen(const RowMajor4 &e) {
  lk::Pose p;
  for (int i = 0; i < 4; ++i)
    for (int j = 0; j < 4; ++j)
      p.m[static_cast<std::size_t>(i)][static_cast<std::size_t>(j)] = e(i, j);
  return p;
}

pas::byte Code(lk::ErrorCode e) { return static_cast<pas::byte>(e); }

class RobotLink {
public:
  static RobotLink &Instance() {
    static RobotLink link;
    return link;
  }

  ~RobotLink() { Close(); }

  lk::ErrorCode Init(const lk::Pose &tool) {
    if (!session_ && !Open())
      return lk::ErrorCode::LinkOpen;
    tool_ = tool;
    return session_->Init(tool);
  }

  lk::ErrorCode Quit() {
    if (!session_)
      return lk::ErrorCode::NotInitialised;
    const lk::ErrorCode e = session_->Quit();
    Close();
    return e;
  }

  lk::Reply Move(lk::Motion kind, const lk::Pose &target, const lk::Pose &tool, int lsb) {
    if (!session_)
      return lk::Reply{lk::ErrorCode::NotInitialised};
    return session_->Move(kind, ForControllerTool(target, tool), lsb);
  }

  lk::Reply Sensor(int lsb) {
    if (!session_)
      return lk::Reply{lk::ErrorCode::NotInitialised};
    return session_->GetSensorData(lsb);
  }

  lk::ErrorCode Grasp() { return session_ ? session_->Grasp() : lk::ErrorCode::NotInitialised; }
  lk::ErrorCode Release() { return session_ ? session_->Release() : lk::ErrorCode::NotInitialised; }

private:
  RobotLink() = default;

  bool Open() {
    lk::Config config;
    std::string message;
    if (!lk::ConfigFromEnvironment(config, message)) {
      std::fprintf(stderr, "roopl: %s\n", message.c_str());
      return false;
    }
#if ROOPL_HAVE_SIMULATOR
    config.simulator = lk::SimulatorFactory();
#endif
    interrupt_.Install();
    session_ = lk::OpenSession(config, &interrupt_, message); // writes its own stderr line
    if (!session_)
      return false;
    session_->SetExitHook([] {
      std::fflush(nullptr); // what the program wrote so far, as TP's Output would be
      std::_Exit(130);
    });
    interrupt_.Watch(session_->busy(), [s = session_.get()] { s->HandleInterrupt(); });
    return true;
  }

  void Close() {
    if (!session_)
      return;
    interrupt_.Unwatch();
    session_.reset();
  }

  // The controller moves the tool it was given at InitRobot. AttractPumaTool names its own
  // A6T; when it is another one, the flange must end where `target * A6T^-1` puts it, so the
  // controller's tool is sent to target * A6T^-1 * tool_.
  lk::Pose ForControllerTool(const lk::Pose &target, const lk::Pose &tool) const {
    const RowMajor4 given = ToEigen(tool), set = ToEigen(tool_);
    if (((given - set).cwiseAbs().array() <= 1e-9).all())
      return target;
    Eigen::Isometry3d a6t;
    a6t.matrix() = given;
    return FromEigen(ToEigen(target) * a6t.inverse(Eigen::Isometry).matrix() * set);
  }

  lk::Interrupt interrupt_;
  std::unique_ptr<lk::Session> session_;
  lk::Pose tool_;
};


template <class M>
void AttractOf(M *target, M *A6T, pas::byte motion, pas::byte sensor_lsb, pas::byte &err,
               pas::integer &reading) {
  if (motion > 7) {
    err = Code(lk::ErrorCode::Controller);
    return;
  }
  const lk::Reply r = RobotLink::Instance().Move(static_cast<lk::Motion>(motion), ToPose(target),
                                                 ToPose(A6T), sensor_lsb);
  err = Code(r.error);
  if (r.error == lk::ErrorCode::None && r.has_sensor)
    reading = r.sensor_byte;
}

} // namespace

// (each in TP's layout and in the native one: roopl_rt.hpp)
void InitRobot(Matrix *A6T, pas::byte &err) { err = Code(RobotLink::Instance().Init(ToPose(A6T))); }
void InitRobot(NativeMatrix *A6T, pas::byte &err) {
  err = Code(RobotLink::Instance().Init(ToPose(A6T)));
}
void InitRobot(HeldMatrix *A6T, pas::byte &err) {
  err = Code(RobotLink::Instance().Init(ToPose(A6T)));
}

void QuitRobot(Matrix * /*A6T*/, pas::byte &err) { err = Code(RobotLink::Instance().Quit()); }
void QuitRobot(NativeMatrix * /*A6T*/, pas::byte &err) {
  err = Code(RobotLink::Instance().Quit());
}
void QuitRobot(HeldMatrix * /*A6T*/, pas::byte &err) {
  err = Code(RobotLink::Instance().Quit());
}

void AttractPumaTool(Matrix *target, Matrix *A6T, pas::byte motion, pas::byte sensor_lsb,
                     pas::byte &err, pas::integer &reading) {
  AttractOf(target, A6T, motion, sensor_lsb, err, reading);
}
void AttractPumaTool(NativeMatrix *target, NativeMatrix *A6T, pas::byte motion,
                     pas::byte sensor_lsb, pas::byte &err, pas::integer &reading) {
  AttractOf(target, A6T, motion, sensor_lsb, err, reading);
}
void AttractPumaTool(HeldMatrix *target, HeldMatrix *A6T, pas::byte motion,
                     pas::byte sensor_lsb, pas::byte &err, pas::integer &reading) {
  AttractOf(target, A6T, motion, sensor_lsb, err, reading);
}

pas::byte GetSensorData(pas::byte sensor_lsb, pas::byte &err) {
  const lk::Reply r = RobotLink::Instance().Sensor(sensor_lsb);
  err = Code(r.error);
  return r.error == lk::ErrorCode::None ? r.sensor_byte : 0;
}

void Grasp(pas::byte &err) { err = Code(RobotLink::Instance().Grasp()); }

void Release(pas::byte &err) { err = Code(RobotLink::Instance().Release()); }

pas::string ErrorText(pas::byte code) {
  const char *text = code <= 7 ? lk::ErrorText(static_cast<lk::ErrorCode>(code)) : "unknown error";
  return pas::string(
      pas::StrArg(reinterpret_cast<const pas::Char *>(text), static_cast<int>(std::strlen(text))));
}

} // namespace roopl::rt
