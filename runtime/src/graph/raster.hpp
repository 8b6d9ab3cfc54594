// The Graph unit's rasteriser: which pixels a line, a filled area, a curve and a flood fill
// cover, on one Surface and inside one clipping rectangle, in absolute coordinates. It knows
// nothing of viewports, current pointers or settings (device.hpp turns the BGI's calls into
// these); every rule here is written down, with the reason, in docs/graph.md.
#pragma once

#include <array>
#include <cstdint>
#include <vector>

#include "surface.hpp"

namespace graph::detail {

/// How a new pixel value combines with the one on the page (SetWriteMode, PutImage).
enum class Op : std::uint8_t { Copy = 0, Xor = 1, Or = 2, And = 3, Not = 4 };

struct Point {
  int x = 0, y = 0;
  bool operator==(const Point &) const = default;
};

/// A line's look: colour, write operation, the 16-bit pattern whose bit 15 is the first pixel
/// (SolidLn = $FFFF), and normal (1 pixel) or thick (3 pixels) width.
struct Pen {
  std::uint8_t color = 15;
  Op op = Op::Copy;
  std::uint16_t pattern = 0xFFFF;
  bool thick = false;
};

/// An area's look: an 8x8 pattern tied to the screen (row y mod 8, bit 7 - x mod 8); a set
/// bit paints `color`, a clear bit paints 0, the background colour's number.
struct Brush {
  std::uint8_t color = 15;
  std::array<std::uint8_t, 8> pattern{0xFF, 0xFF, 0xFF, 0xFF, 0xFF, 0xFF, 0xFF, 0xFF};
  std::uint8_t at(int x, int y) const {
    return (pattern[static_cast<unsigned>(y) & 7] >> (7 - (static_cast<unsigned>(x) & 7))) & 1
               ? color
               : 0;
  }
};

/// An arc's angles in degrees, counter-clockwise from 3 o'clock: from `start` to `end`, where
/// start is in [0, 360) and end in [start, start + 360] (Normalize gives that form).
struct ArcRange {
  double start = 0, end = 360;
  /// The BGI's angles as a program gives them: StAngle to EndAngle counter-clockwise, going
  /// through 0 when EndAngle < StAngle; 0 to 360 (or any whole turn) is the full curve.
  static ArcRange Normalize(unsigned st, unsigned en);
  bool full() const { return end - start >= 360; }
  bool contains(double angle) const; // angle in [0, 360]
};

/// The pixels of one quadrant of an ellipse with radii rx, ry centred on (0, 0), as offsets
/// (dx, dy) >= 0 with dy pointing up, ordered from (rx, 0) to (0, ry): the midpoint algorithm,
/// exactly symmetric about the diagonal when rx = ry. Radius 0 in one axis gives a line.
std::vector<Point> EllipseQuadrant(int rx, int ry);

/// The angle, in degrees [0, 90], of quadrant offset (dx, dy) on the ellipse rx, ry: the
/// parameter t of (rx cos t, ry sin t), the angle the BGI's StAngle and EndAngle measure.
double OffsetAngle(Point d, int rx, int ry);

/// Draws on one page inside one clipping rectangle, colour numbers masked to the mode's.
class Raster {
public:
  Raster(Surface &page, Rect clip, std::uint8_t mask)
      : page_(page), clip_(clip.intersect(page.bounds())), mask_(mask) {}

  const Rect &clip() const { return clip_; }

  /// One pixel, if inside the clipping rectangle.
  void plot(int x, int y, std::uint8_t color, Op op = Op::Copy);
  /// Bresenham from a to b, both ends included; pixel i (from a) is drawn when bit
  /// 15 - (i mod 16) of the pattern is set; thick: also the pixels beside it across the
  /// line's major axis (above and below for a flat line, left and right for a steep one).
  void line(Point a, Point b, const Pen &pen);
  /// Pixels x1..x2 of row y with the brush (Copy).
  void span(int x1, int x2, int y, const Brush &brush);
  /// The rectangle's pixels, both corners included.
  void bar(Rect r, const Brush &brush);
  /// The inside of the closed polygon by the even-odd rule, at pixel centres: row y takes
  /// the pixels from ceil to floor of each pair of crossings of edges spanning [ymin, ymax).
  void polygon(const std::vector<Point> &pts, const Brush &brush);
  /// The 4-connected region around seed of pixels that are not `border`, painted with the
  /// brush; nothing if the seed is outside the clipping rectangle or is the border colour.
  void flood(Point seed, std::uint8_t border, const Brush &brush);

  /// The outline of the ellipse centred on c, within the angles; thick: also the ellipses
  /// one pixel inside and outside it.
  void ellipse(Point c, int rx, int ry, ArcRange range, std::uint8_t color, bool thick);
  /// The filled ellipse: each row from its leftmost to its rightmost outline pixel.
  void filledEllipse(Point c, int rx, int ry, const Brush &brush);
  /// The filled pie slice of the ellipse between the angles (centre, arc and both radii).
  void filledSector(Point c, int rx, int ry, ArcRange range, const Brush &brush);

private:
  Surface &page_;
  Rect clip_;
  std::uint8_t mask_;
};

} // namespace graph::detail
