// The Graph unit's state and the BGI's meaning of each of its routines: the driver and mode,
// the pages, the viewport and current pointer, colours and palette, line, fill and text
// settings, GraphResult's error code. Coordinates a program passes are viewport-relative;
// Device turns them into the rasteriser's absolute ones (raster.hpp, fonts.hpp). One
// instance per program (Graph is one global state in TP too); api.cpp calls it under its lock.
#pragma once

#include <array>
#include <cstdint>
#include <mutex>
#include <string>
#include <string_view>
#include <vector>

#include "fonts.hpp"
#include "modes.hpp"
#include "raster.hpp"
#include "surface.hpp"

namespace graph::detail {

/// What the screen shows: the visible page's pixels and the colour of every pixel value.
struct Frame {
  int width = 0, height = 0;
  std::vector<std::uint8_t> pixels;
  std::array<Rgb, 256> colors{};
  int colorCount = 16;
};

struct ArcCoords {
  int x = 0, y = 0, xStart = 0, yStart = 0, xEnd = 0, yEnd = 0;
};

class Device {
public:
  static Device &Instance();
  /// Held by every Graph routine, and by the window's thread while it copies a Frame.
  std::mutex &lock() { return mutex_; }

  // ---- errors ----
  int takeResult();
  void fail(int code) { result_ = code; }
  /// The text of an error code; file names of the last driver or font looked for.
  std::string errorMessage(int code) const;

  // ---- initialisation and modes ----
  bool initialised() const { return mode_ != nullptr; }
  /// In graphics mode: initialised and not between RestoreCrtMode and SetGraphMode.
  bool inGraphics() const { return mode_ != nullptr && graphics_; }
  void detect(int &driver, int &mode) const;
  /// InitGraph: false with the error code in `driver` when it fails.
  bool init(int &driver, int &mode);
  void close();
  bool setMode(int mode);
  void restoreCrt() { graphics_ = false; }
  void defaults();
  int driver() const { return driver_; }
  /// The driver number of the program's InitGraph (an installed driver's own number).
  int programDriver() const { return programDriver_; }
  /// The driver the unit draws with for a number a program gives (CurrentDriver, an
  /// installed user driver it emulates), -1 for none.
  int internalDriver(int driver) const;
  const ModeInfo *mode() const { return mode_; }
  int installUserDriver(std::string_view name);
  int installUserFont(std::string_view name);

  // ---- screen, viewport, pages ----
  int maxX() const { return mode_->width - 1; }
  int maxY() const { return mode_->height - 1; }
  void clearDevice();
  void setViewPort(int x1, int y1, int x2, int y2, bool clip);
  Rect viewPort() const { return view_; }
  bool clipping() const { return clip_; }
  void clearViewPort();
  void setActivePage(int page);
  void setVisualPage(int page);

  // ---- the current pointer ----
  Point cp() const { return cp_; }
  void moveTo(int x, int y) { cp_ = {x, y}; }

  // ---- points and lines ----
  void putPixel(int x, int y, int color);
  int getPixel(int x, int y) const;
  void line(int x1, int y1, int x2, int y2);
  void setWriteMode(int mode);
  bool setLineStyle(int style, int pattern, int thickness);
  void lineSettings(int &style, int &pattern, int &thickness) const;

  // ---- figures and fills ----
  void rectangle(int x1, int y1, int x2, int y2);
  void bar(int x1, int y1, int x2, int y2);
  void bar3d(int x1, int y1, int x2, int y2, int depth, bool top);
  void drawPoly(const std::vector<Point> &pts);
  void fillPoly(const std::vector<Point> &pts);
  bool setFillStyle(int style, int color);
  void setFillPattern(const std::array<std::uint8_t, 8> &pattern, int color);
  void fillSettings(int &style, int &color) const;
  std::array<std::uint8_t, 8> userPattern() const { return userFill_; }
  void floodFill(int x, int y, int border);

  // ---- curves ----
  void arc(int x, int y, unsigned st, unsigned en, int radius);
  void circle(int x, int y, int radius);
  void ellipse(int x, int y, unsigned st, unsigned en, int rx, int ry);
  void fillEllipse(int x, int y, int rx, int ry);
  void pieSlice(int x, int y, unsigned st, unsigned en, int radius);
  void sector(int x, int y, unsigned st, unsigned en, int rx, int ry);
  ArcCoords arcCoords() const { return arc_; }
  void aspectRatio(int &xasp, int &yasp) const;
  void setAspectRatio(int xasp, int yasp);

  // ---- colours and palette ----
  void setColor(int c) { color_ = c; }
  int color() const { return color_; }
  void setBkColor(int c);
  int bkColor() const { return bkColor_; }
  int maxColor() const { return mode_->colors - 1; }
  bool setPalette(int index, int value);
  std::array<std::int8_t, 16> palette() const { return palette_; }
  bool setRGBPalette(int index, int r, int g, int b);

  // ---- images ----
  long imageSize(int x1, int y1, int x2, int y2) const;
  void getImage(int x1, int y1, int x2, int y2, std::uint8_t *buf) const;
  void putImage(int x, int y, const std::uint8_t *buf, int op);

  // ---- text ----
  const TextStyle &textStyle() const { return text_; }
  /// The font number GetTextSettings reports (a user font's own number, not its design).
  int reportedFont() const { return reportedFont_; }
  bool setTextJustify(int horiz, int vert);
  /// false (grInvalidFontNum / grFontNotFound) when the font is not there.
  int setTextStyle(int font, int direction, int size);
  void setUserCharSize(int mx, int dx, int my, int dy);
  int textWidth(std::string_view s) const;
  int textHeight() const;
  void outTextXY(int x, int y, std::string_view s);
  void outText(std::string_view s);

  // ---- what is shown ----
  Frame frame() const;
  /// Changes whenever what the visible page shows may have changed (the window redraws).
  std::uint64_t generation() const { return generation_; }
  void touch() { ++generation_; }

private:
  Device() = default;
  Surface &page() { return pages_[static_cast<std::size_t>(active_)]; }
  const Surface &page() const { return pages_[static_cast<std::size_t>(active_)]; }
  std::uint8_t mask() const { return static_cast<std::uint8_t>(mode_->colors - 1); }
  Raster painter();
  Point abs(int x, int y) const { return {view_.x1 + x, view_.y1 + y}; }
  Pen pen(bool forceCopy = false) const;
  Brush brush() const;
  int yRadius(int r) const;
  void setArcCoords(int x, int y, unsigned st, unsigned en, int rx, int ry);
  void outline(int x, int y, unsigned st, unsigned en, int rx, int ry, bool radii);
  void resetPalette();
  int fontOf(int font) const;

  std::mutex mutex_;
  int result_ = 0;
  std::string driverFile_, fontFile_; // the last .BGI and .CHR file looked for
  int driver_ = 0, programDriver_ = 0;
  const ModeInfo *mode_ = nullptr;
  bool graphics_ = false;
  std::vector<Surface> pages_;
  int active_ = 0, visual_ = 0;
  Rect view_;
  bool clip_ = true;
  Point cp_;
  int color_ = 15, bkColor_ = 0;
  int lineStyle_ = 0, thickness_ = 1;
  std::uint16_t linePattern_ = 0xFFFF;
  Op writeMode_ = Op::Copy;
  int fillStyle_ = 1, fillColor_ = 15;
  std::array<std::uint8_t, 8> userFill_{0xFF, 0xFF, 0xFF, 0xFF, 0xFF, 0xFF, 0xFF, 0xFF};
  TextStyle text_;
  int reportedFont_ = 0;
  int xasp_ = 10000, yasp_ = 10000;
  ArcCoords arc_;
  std::array<std::int8_t, 16> palette_{};
  std::array<std::array<std::uint8_t, 3>, 256> dac_{};
  int cgaForeground_ = 15;
  std::vector<std::string> userDrivers_;
  std::vector<std::pair<std::string, int>> userFonts_; // name, the built-in design it uses
  std::uint64_t generation_ = 0;
};

} // namespace graph::detail
