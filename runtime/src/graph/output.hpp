// What becomes of the Graph unit's picture (ROOPL_GRAPH, docs/graph.md "Output"):
//   FILE.png  the visible page is written to FILE.png when the program leaves graphics mode
//             (CloseGraph, RestoreCrtMode, another InitGraph) or ends in it, and to
//             FILE-1.png, FILE-2.png, ... when it waits for the keyboard (ReadKey, Read,
//             Readln) after drawing something new;
//   window    a live window (SDL2, loaded only then); without a display or SDL2 one line on
//             standard error says so and the program goes on;
//   none      nothing;
//   unset     a window when there is a display and SDL2, else NAME.png in the current folder
//             (NAME: the program's executable), announced once on standard error.
#pragma once

#include <cstdint>
#include <memory>
#include <string>

#include "device.hpp"
#include "window.hpp"

namespace graph::detail {

class Output {
public:
  static Output &Instance();
  /// InitGraph or SetGraphMode entered graphics mode. The device's lock is held.
  void entered(Device &device);
  /// The program is about to wait for the keyboard. The device's lock is held.
  void waiting(Device &device);
  /// The program leaves graphics mode; `closing`: for good (CloseGraph). Lock held.
  void leaving(Device &device, bool closing);
  /// The program ends (std::exit, after the program's own exit procedures).
  void exiting();

  /// FILE.png -> FILE-n.png.
  static std::string Numbered(const std::string &path, int n);

private:
  Output() = default;
  enum class Kind { Unset, File, Window, None };
  void configure();
  void openWindow(Device &device);
  void save(const Device &device, const std::string &path);

  bool configured_ = false;
  Kind kind_ = Kind::Unset;
  bool automatic_ = false; // ROOPL_GRAPH unset
  bool announced_ = false;
  std::string path_;
  int waits_ = 0;
  std::uint64_t saved_ = ~0ull; // the device generation last written to a numbered file
  std::unique_ptr<Window> window_;
  int windowW_ = 0, windowH_ = 0;
};

} // namespace graph::detail
