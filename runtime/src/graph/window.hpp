// The live window of ROOPL_GRAPH=window: SDL2, loaded with dlopen only when a program asks
// for it (no link-time dependency), run by a thread of its own that shows the visible page
// whenever a drawing routine changed it.
#pragma once

#include <memory>
#include <string>

namespace graph::detail {

class Device;

class Window {
public:
  /// Opens a window showing the device's visible page of width x height pixels; null with
  /// the reason in `error` when there is no display or no SDL2 library. The caller must not
  /// hold the device's lock (the window's thread takes it to read pictures).
  static std::unique_ptr<Window> Open(Device &device, const std::string &title, int width,
                                      int height, std::string &error);
  virtual ~Window() = default;
  /// Shows the latest picture at once (a wait for the keyboard).
  virtual void refresh() = 0;
};

} // namespace graph::detail
