// ROOPL_GRAPH: the Graph unit's PNG files and window (output.hpp). Installed at the first
// InitGraph: the keyboard-wait hook of the core runtime (input_wait.hpp) and an exit handler
// for a program that ends in graphics mode.
#include "output.hpp"

#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <mutex>
#include <system_error>

#include "../input_wait.hpp"
#include "png.hpp"

namespace graph::detail {

namespace {

bool EndsWithPng(const std::string &s) {
  if (s.size() < 4)
    return false;
  std::string e = s.substr(s.size() - 4);
  for (char &c : e)
    c = static_cast<char>(c >= 'A' && c <= 'Z' ? c - 'A' + 'a' : c);
  return e == ".png";
}

std::string ProgramName() {
  std::error_code ec;
  const std::filesystem::path exe = std::filesystem::read_symlink("/proc/self/exe", ec);
  return ec || exe.empty() ? std::string("graph") : exe.filename().string();
}

std::string Absolute(const std::string &path) {
  std::error_code ec;
  const std::filesystem::path p = std::filesystem::absolute(path, ec);
  return ec ? path : p.string();
}

void WaitHook() {
  Device &d = Device::Instance();
  std::lock_guard<std::mutex> g(d.lock());
  Output::Instance().waiting(d);
}

void ExitHook() { Output::Instance().exiting(); }

} // namespace

Output &Output::Instance() {
  static Output o;
  return o;
}

std::string Output::Numbered(const std::string &path, int n) {
  const std::string ext = EndsWithPng(path) ? path.substr(path.size() - 4) : ".png";
  const std::string base = EndsWithPng(path) ? path.substr(0, path.size() - 4) : path;
  return base + "-" + std::to_string(n) + ext;
}

void Output::configure() {
  configured_ = true;
  const char *env = std::getenv("ROOPL_GRAPH");
  const std::string v = env ? env : "";
  if (v.empty()) {
    automatic_ = true;
    kind_ = Kind::Window;
  } else if (v == "window") {
    kind_ = Kind::Window;
  } else if (v == "none") {
    kind_ = Kind::None;
  } else if (EndsWithPng(v)) {
    kind_ = Kind::File;
    path_ = Absolute(v); // where the program started, whatever ChDir does later
  } else {
    std::fprintf(stderr,
                 "Graph: ROOPL_GRAPH=%s: expected FILE.png, window or none; the picture is "
                 "not kept\n",
                 v.c_str());
    kind_ = Kind::None;
  }
  Device::Instance(); // constructed before the exit handler is registered, so it outlives it
  pas::detail::set_input_wait_hook(&WaitHook);
  std::atexit(&ExitHook);
}

void Output::openWindow(Device &d) {
  const int w = d.mode()->width, h = d.mode()->height;
  if (window_ && w == windowW_ && h == windowH_)
    return;
  window_.reset();
  std::string error;
  window_ = Window::Open(d, ProgramName() + " (Graph)", w, h, error);
  if (window_) {
    windowW_ = w;
    windowH_ = h;
    return;
  }
  if (automatic_) {
    // no window to show it in: the picture goes to a file instead
    const char *x = std::getenv("DISPLAY"), *wl = std::getenv("WAYLAND_DISPLAY");
    if ((x && *x) || (wl && *wl))
      std::fprintf(stderr, "Graph: %s\n", error.c_str());
    kind_ = Kind::File;
    path_ = Absolute(ProgramName() + ".png");
  } else {
    std::fprintf(stderr, "Graph: ROOPL_GRAPH=window: %s; the program goes on without it\n",
                 error.c_str());
    kind_ = Kind::None;
  }
}

void Output::entered(Device &d) {
  if (!configured_)
    configure();
  if (kind_ == Kind::Window)
    openWindow(d);
}

void Output::save(const Device &d, const std::string &path) {
  std::string error;
  if (!WritePng(path, d.frame(), error)) {
    std::fprintf(stderr, "Graph: %s\n", error.c_str());
    return;
  }
  if (automatic_ && !announced_) {
    announced_ = true;
    std::fprintf(stderr,
                 "Graph: the picture is in %s (ROOPL_GRAPH chooses another FILE.png, window "
                 "or none)\n",
                 std::filesystem::path(path).filename().c_str());
  }
}

void Output::waiting(Device &d) {
  if (!d.inGraphics())
    return;
  if (kind_ == Kind::Window && window_) {
    window_->refresh();
  } else if (kind_ == Kind::File && d.generation() != saved_) {
    saved_ = d.generation();
    save(d, Numbered(path_, ++waits_));
  }
}

void Output::leaving(Device &d, bool closing) {
  if (d.inGraphics() && kind_ == Kind::File)
    save(d, path_);
  if (closing)
    window_.reset();
}

void Output::exiting() {
  Device &d = Device::Instance();
  std::lock_guard<std::mutex> g(d.lock());
  leaving(d, true);
}

} // namespace graph::detail
