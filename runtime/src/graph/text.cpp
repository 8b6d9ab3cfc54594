// Measuring and drawing text in the Graph unit (fonts.hpp): the bitmap DefaultFont scaled by
// whole multiples and clipped a whole character at a time, the stroked fonts scaled by the
// BGI's factors for CharSize 1..10 (or SetUserCharSize) and clipped pixel by pixel, both in
// either direction, placed by SetTextJustify as docs/graph.md says.
#include <algorithm>
#include <cmath>

#include "fonts.hpp"

namespace graph::detail {

namespace {

// The BGI's scale of a stroked font for CharSize 1..10: 4 is the font's own size.
constexpr double kStrokeScale[11] = {1, 0.55, 0.65, 0.75, 1.0, 1.3, 1.65, 2.0, 2.5, 3.0, 4.0};

int BitmapSize(const TextStyle &s) { return std::clamp(s.size, 1, 10); }

double RatioX(const TextStyle &s) {
  const double r = s.size == 0 ? static_cast<double>(s.multX) / std::max(s.divX, 1)
                               : kStrokeScale[std::clamp(s.size, 1, 10)];
  return r * StrokeStyleOf(s.font).scale;
}
double RatioY(const TextStyle &s) {
  const double r = s.size == 0 ? static_cast<double>(s.multY) / std::max(s.divY, 1)
                               : kStrokeScale[std::clamp(s.size, 1, 10)];
  return r * StrokeStyleOf(s.font).scale;
}

int Round(double v) { return static_cast<int>(std::floor(v + 0.5)); }

void DrawBitmap(Raster &r, Point at, const TextStyle &s, std::string_view text,
                std::uint8_t color) {
  const int k = BitmapSize(s), cell = 8 * k;
  const int w = static_cast<int>(text.size()) * cell, h = cell;
  const Rect &clip = r.clip();
  for (std::size_t i = 0; i < text.size(); ++i) {
    const std::uint8_t *glyph = &kFont8x8[static_cast<unsigned char>(text[i]) * 8u];
    // the character's cell; a character that does not fit in the clip whole is not drawn
    int cx, cy;
    if (!s.vertical) {
      const int x0 = at.x - (s.horiz == 1 ? w / 2 : s.horiz == 2 ? w : 0);
      const int y0 = at.y - (s.vert == 1 ? h / 2 : s.vert == 0 ? h : 0);
      cx = x0 + static_cast<int>(i) * cell;
      cy = y0;
    } else {
      const int x0 = at.x - (s.horiz == 1 ? h / 2 : s.horiz == 2 ? h : 0);
      const int yb = at.y + (s.vert == 2 ? w : s.vert == 1 ? w / 2 : 0);
      cx = x0;
      cy = yb - static_cast<int>(i + 1) * cell;
    }
    if (!clip.contains(cx, cy) || !clip.contains(cx + cell - 1, cy + cell - 1))
      continue;
    for (int row = 0; row < 8; ++row)
      for (int col = 0; col < 8; ++col) {
        if (!(glyph[row] & (0x80 >> col)))
          continue;
        // horizontal: row down, column right; vertical (a quarter turn counter-clockwise):
        // row right, column up from the cell's bottom
        const int px = s.vertical ? cx + row * k : cx + col * k;
        const int py = s.vertical ? cy + cell - 1 - col * k - (k - 1) : cy + row * k;
        for (int dy = 0; dy < k; ++dy)
          for (int dx = 0; dx < k; ++dx)
            r.plot(px + dx, py + dy, color);
      }
  }
}

void DrawStroked(Raster &r, Point at, const TextStyle &s, std::string_view text,
                 std::uint8_t color) {
  const StrokeStyle &style = StrokeStyleOf(s.font);
  const StrokeFont &f = style.serifs ? SerifStrokeFont() : SharedStrokeFont();
  const double rx = RatioX(s), ry = RatioY(s);
  const int w = TextWidthOf(s, text), h = TextHeightOf(s);
  const int capPx = Round(f.cap * ry);
  double ox, oy; // the first character's origin (on the baseline)
  if (!s.vertical) {
    ox = at.x - (s.horiz == 1 ? w / 2 : s.horiz == 2 ? w : 0);
    oy = s.vert == 0 ? at.y : s.vert == 2 ? at.y + capPx : at.y - h / 2 + capPx;
  } else {
    ox = s.horiz == 0 ? at.x + capPx : s.horiz == 1 ? at.x - h / 2 + capPx : at.x - h + capPx;
    oy = at.y + (s.vert == 2 ? w : s.vert == 1 ? w / 2 : 0);
  }
  const Pen pen{color, Op::Copy, 0xFFFF, false};
  for (char ch : text) {
    const StrokeFont::Glyph &g = f.glyphs[static_cast<unsigned char>(ch)];
    auto place = [&](const StrokeFont::PointF &p) {
      return s.vertical ? Point{Round(ox - p.y * ry), Round(oy - p.x * rx)}
                        : Point{Round(ox + p.x * rx), Round(oy - p.y * ry)};
    };
    for (const auto &line : g.strokes)
      for (std::size_t i = 0; i + 1 < line.size(); ++i) {
        const Point a = place(line[i]), b = place(line[i + 1]);
        for (const Point &d : style.passes)
          r.line({a.x + d.x, a.y + d.y}, {b.x + d.x, b.y + d.y}, pen);
      }
    (s.vertical ? oy : ox) += (s.vertical ? -1 : 1) * g.advance * rx;
  }
}

} // namespace

int TextWidthOf(const TextStyle &s, std::string_view text) {
  if (s.font == 0)
    return static_cast<int>(text.size()) * 8 * BitmapSize(s);
  const StrokeFont &f = SharedStrokeFont();
  double units = 0;
  for (char ch : text)
    units += f.glyphs[static_cast<unsigned char>(ch)].advance;
  return Round(units * RatioX(s));
}

int TextHeightOf(const TextStyle &s) {
  if (s.font == 0)
    return 8 * BitmapSize(s);
  const StrokeFont &f = SharedStrokeFont();
  return static_cast<int>((f.cap - f.descent) * RatioY(s));
}

void DrawText(Raster &raster, Point at, const TextStyle &style, std::string_view text,
              std::uint8_t color) {
  if (style.font == 0)
    DrawBitmap(raster, at, style, text, color);
  else
    DrawStroked(raster, at, style, text, color);
}

} // namespace graph::detail
