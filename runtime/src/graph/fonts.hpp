// The Graph unit's fonts: the 8x8 bitmap DefaultFont (font8x8.cpp) and the stroked fonts
// (stroke_font.cpp), and how text is measured and drawn with them (text.cpp). The layout
// rules (where text lands for each justification, how it is clipped) are in docs/graph.md.
#pragma once

#include <array>
#include <cstdint>
#include <string_view>
#include <vector>

#include "raster.hpp"

namespace graph::detail {

/// DefaultFont: code page 437, 8 bytes per character, row 0 first, bit 7 the leftmost pixel.
extern const std::array<std::uint8_t, 256 * 8> kFont8x8;

/// A stroked font in its design units: baseline at y = 0, y up, x right from the origin.
struct StrokeFont {
  struct PointF {
    double x, y;
  };
  struct Glyph {
    double advance = 0;                       // where the next character's origin is
    std::vector<std::vector<PointF>> strokes; // polylines
  };
  int cap = 0;     // the capitals' height above the baseline
  int descent = 0; // how far the deepest descender goes below it (negative)
  std::array<Glyph, 256> glyphs;
};

/// The one stroke design (printable ASCII 32..126; other characters are empty, of no width)
/// that all four BGI stroked fonts share.
const StrokeFont &SharedStrokeFont();

/// The shared design with serifs: a short cross stroke at each end of a stroke that meets
/// the baseline, the x-height, the capitals' height or the descender line steeply.
const StrokeFont &SerifStrokeFont();

/// How a BGI font draws the shared design: a factor on its units, the pen's passes (each an
/// offset in pixels at which every stroke is drawn again) and whether it has serifs
/// (docs/graph.md, "Text").
struct StrokeStyle {
  double scale = 1;
  std::vector<Point> passes{{0, 0}};
  bool serifs = false;
};
/// Triplex (1), Small (2), SansSerif (3), Gothic (4).
const StrokeStyle &StrokeStyleOf(int font);

/// The text settings as they bear on measuring and drawing.
struct TextStyle {
  int font = 0;          // 0 the bitmap DefaultFont, 1..4 a stroked font
  bool vertical = false; // VertDir: rotated a quarter turn counter-clockwise, read upwards
  int size = 1;          // CharSize (1..10); 0 = UserCharSize for stroked fonts
  int horiz = 0, vert = 2; // LeftText/CenterText/RightText, BottomText/CenterText/TopText
  int multX = 1, divX = 1, multY = 1, divY = 1; // SetUserCharSize
};

/// TextWidth and TextHeight: the size of the text along and across its direction.
int TextWidthOf(const TextStyle &style, std::string_view text);
int TextHeightOf(const TextStyle &style);
/// Draws the text at (x, y), absolute, placed by the justification, in `color` (Copy).
void DrawText(Raster &raster, Point at, const TextStyle &style, std::string_view text,
              std::uint8_t color);

} // namespace graph::detail
