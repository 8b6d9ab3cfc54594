// The Graph unit's fonts (runtime/src/graph/fonts.hpp): the 8x8 CP437 bitmap font is
// complete and its box-drawing characters join at the cell edges; the stroke design covers
// printable ASCII inside its metrics.
#include <gtest/gtest.h>

#include <set>
#include <string>

#include "fonts.hpp"

using namespace graph::detail;

namespace {

bool Pixel(int code, int x, int y) { return kFont8x8[code * 8 + y] & (0x80 >> x); }

std::string Glyph(int code) {
  return std::string(reinterpret_cast<const char *>(&kFont8x8[code * 8]), 8);
}

} // namespace

TEST(GraphFont8x8, EveryCharacterButTheBlanksHasPixelsAndIsItsOwn) {
  std::set<std::string> seen;
  for (int c = 0; c < 256; ++c) {
    const bool blank = c == 0 || c == 32 || c == 255;
    EXPECT_EQ(Glyph(c) == std::string(8, '\0'), blank) << c;
    if (!blank) {
      EXPECT_TRUE(seen.insert(Glyph(c)).second) << "character " << c << " repeats another";
    }
  }
}

TEST(GraphFont8x8, LettersKeepTheirCellsLayout) {
  for (int c = 'A'; c <= 'Z'; ++c)
    for (int x = 0; x < 8; ++x)
      EXPECT_FALSE(Pixel(c, x, 7)) << char(c) << ": capitals leave the descender row free";
  for (int c : {'a', 'c', 'e', 'm', 'n', 'o', 'r', 's', 'u', 'v', 'w', 'x', 'z'})
    for (int x = 0; x < 8; ++x) {
      EXPECT_FALSE(Pixel(c, x, 0)) << char(c);
      EXPECT_FALSE(Pixel(c, x, 1)) << char(c) << ": x-height from row 2";
    }
  for (int c : {'g', 'j', 'p', 'q', 'y'}) {
    bool descends = false;
    for (int x = 0; x < 8; ++x)
      descends = descends || Pixel(c, x, 7);
    EXPECT_TRUE(descends) << char(c);
  }
}

TEST(GraphFont8x8, BoxDrawingArmsReachTheirEdges) {
  // (code, up, down, left, right): 0 none, 1 single (2 pixels wide), 2 double
  const int box[][5] = {{179, 1, 1, 0, 0}, {186, 2, 2, 0, 0}, {196, 0, 0, 1, 1},
                        {205, 0, 0, 2, 2}, {197, 1, 1, 1, 1}, {206, 2, 2, 2, 2},
                        {201, 0, 2, 0, 2}, {188, 2, 0, 2, 0}, {216, 1, 1, 2, 2},
                        {215, 2, 2, 1, 1}, {213, 0, 1, 0, 2}, {183, 0, 2, 1, 0}};
  for (const auto &b : box) {
    auto arm = [&](int style, bool vertical, int edge) {
      const std::vector<int> at = style == 1 ? std::vector<int>{3, 4} : std::vector<int>{2, 5};
      for (int i = 0; i < 8; ++i) {
        const bool want = style != 0 && (i == at[0] || i == at[1]);
        const bool got = vertical ? Pixel(b[0], i, edge) : Pixel(b[0], edge, i);
        EXPECT_EQ(got, want) << "character " << b[0] << " at " << i << " of edge " << edge;
      }
    };
    arm(b[1], true, 0);
    arm(b[2], true, 7);
    arm(b[3], false, 0);
    arm(b[4], false, 7);
  }
}

TEST(GraphStrokeFont, PrintableAsciiIsDrawnInsideTheMetrics) {
  const StrokeFont &f = SharedStrokeFont();
  EXPECT_EQ(f.cap, 24);
  EXPECT_EQ(f.descent, -8);
  for (int c = 32; c < 127; ++c) {
    const StrokeFont::Glyph &g = f.glyphs[static_cast<std::size_t>(c)];
    EXPECT_GT(g.advance, 0) << char(c);
    EXPECT_EQ(g.strokes.empty(), c == ' ') << char(c);
    for (const auto &line : g.strokes)
      for (const auto &p : line) {
        EXPECT_GE(p.y, f.descent - 0.5) << char(c);
        EXPECT_LE(p.y, f.cap + 3.5) << char(c);
        EXPECT_GE(p.x, -1) << char(c);
        EXPECT_LE(p.x, g.advance) << char(c);
      }
  }
  for (int c : {0, 31, 127, 128, 200, 255})
    EXPECT_TRUE(f.glyphs[static_cast<std::size_t>(c)].strokes.empty());
}

TEST(GraphText, BitmapFontMetrics) {
  TextStyle s;
  EXPECT_EQ(TextWidthOf(s, "Hello"), 40);
  EXPECT_EQ(TextHeightOf(s), 8);
  s.size = 3;
  EXPECT_EQ(TextWidthOf(s, "Hello"), 120);
  EXPECT_EQ(TextHeightOf(s), 24);
  s.size = 12; // more than 10 counts as 10
  EXPECT_EQ(TextHeightOf(s), 80);
}

TEST(GraphText, StrokedFontMetricsFollowTheBgiScale) {
  TextStyle s;
  s.font = 3; // SansSerif, CharSize 4: the design's own size
  s.size = 4;
  EXPECT_EQ(TextHeightOf(s), 32);
  EXPECT_EQ(TextWidthOf(s, "I"), 7); // the stroke at 4, the advance 3 further
  s.size = 1;
  EXPECT_EQ(TextHeightOf(s), 17); // 32 * 0.55, truncated
  s.font = 2;                     // Small: a third of the design
  s.size = 4;
  EXPECT_EQ(TextHeightOf(s), 10);
  s.font = 1;
  s.size = 0; // UserCharSize
  s.multX = 2;
  s.divX = 1;
  s.multY = 1;
  s.divY = 2;
  EXPECT_EQ(TextHeightOf(s), 16);
  EXPECT_EQ(TextWidthOf(s, "I"), 14);
}
