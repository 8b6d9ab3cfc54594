// The Graph unit's pixels: one indexed-colour page (Surface) and the rectangle drawing is
// limited to (Rect). Pixel values are colour numbers (0 .. GetMaxColor); what colour a number
// shows is the palette's business (palette.hpp). Everything here is plain data: the drawing
// rules are in raster.hpp.
#pragma once

#include <cstdint>
#include <vector>

namespace graph::detail {

/// An inclusive rectangle of absolute screen coordinates (x1 <= x2, y1 <= y2 when not empty).
struct Rect {
  int x1 = 0, y1 = 0, x2 = -1, y2 = -1;
  bool contains(int x, int y) const { return x >= x1 && x <= x2 && y >= y1 && y <= y2; }
  bool empty() const { return x1 > x2 || y1 > y2; }
  /// The part of this rectangle that lies in `o`.
  Rect intersect(const Rect &o) const {
    return {x1 > o.x1 ? x1 : o.x1, y1 > o.y1 ? y1 : o.y1, x2 < o.x2 ? x2 : o.x2,
            y2 < o.y2 ? y2 : o.y2};
  }
};

/// One page of the screen: width x height pixel values, row by row from the top left.
class Surface {
public:
  Surface() = default;
  Surface(int width, int height)
      : w_(width), h_(height), pix_(static_cast<std::size_t>(width) * height, 0) {}

  int width() const { return w_; }
  int height() const { return h_; }
  Rect bounds() const { return {0, 0, w_ - 1, h_ - 1}; }
  bool inside(int x, int y) const { return x >= 0 && y >= 0 && x < w_ && y < h_; }

  /// The pixel at (x, y); 0 outside the page (as reading past the screen gives nothing).
  std::uint8_t get(int x, int y) const { return inside(x, y) ? pix_[index(x, y)] : 0; }
  /// Sets a pixel that must be inside the page.
  void set(int x, int y, std::uint8_t v) { pix_[index(x, y)] = v; }
  std::uint8_t *row(int y) { return pix_.data() + static_cast<std::size_t>(y) * w_; }
  const std::uint8_t *row(int y) const { return pix_.data() + static_cast<std::size_t>(y) * w_; }
  const std::vector<std::uint8_t> &pixels() const { return pix_; }
  void fill(std::uint8_t v) { pix_.assign(pix_.size(), v); }

private:
  std::size_t index(int x, int y) const { return static_cast<std::size_t>(y) * w_ + x; }
  int w_ = 0, h_ = 0;
  std::vector<std::uint8_t> pix_;
};

} // namespace graph::detail
