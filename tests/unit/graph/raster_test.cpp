// The rasteriser's rules (runtime/src/graph/raster.hpp, docs/graph.md): which pixels lines,
// bars, polygons, flood fills and curves cover, on a small page.
#include <gtest/gtest.h>

#include <set>
#include <string>
#include <vector>

#include "raster.hpp"

using namespace graph::detail;

namespace {

// The page as text, one line per row: '.' for 0, a hex digit for other values.
std::string Show(const Surface &s) {
  std::string out;
  for (int y = 0; y < s.height(); ++y) {
    for (int x = 0; x < s.width(); ++x) {
      const int v = s.get(x, y);
      out += v == 0 ? '.' : "0123456789ABCDEF"[v & 15];
    }
    out += '\n';
  }
  return out;
}

std::set<std::pair<int, int>> Set(const Surface &s) {
  std::set<std::pair<int, int>> p;
  for (int y = 0; y < s.height(); ++y)
    for (int x = 0; x < s.width(); ++x)
      if (s.get(x, y))
        p.insert({x, y});
  return p;
}

struct Page {
  Surface s;
  Raster r;
  Page(int w, int h) : s(w, h), r(s, s.bounds(), 15) {}
};

} // namespace

TEST(GraphRaster, LineIncludesBothEndsAndStepsLikeBresenham) {
  Page p(12, 5);
  p.r.line({0, 0}, {10, 3}, Pen{});
  // y = 0.3 x: the tie at x = 5 (y = 1.5) goes to row 2
  EXPECT_EQ(Show(p.s), "FF..........\n"
                       "..FFF.......\n"
                       ".....FFFF...\n"
                       ".........FF.\n"
                       "............\n");
}

TEST(GraphRaster, SteepLineHasOnePixelPerRow) {
  Page p(4, 6);
  p.r.line({0, 0}, {2, 5}, Pen{});
  EXPECT_EQ(Show(p.s), "F...\nF...\n.F..\n.F..\n..F.\n..F.\n");
}

TEST(GraphRaster, SinglePointLine) {
  Page p(3, 3);
  p.r.line({1, 1}, {1, 1}, Pen{});
  EXPECT_EQ(Set(p.s), (std::set<std::pair<int, int>>{{1, 1}}));
}

TEST(GraphRaster, PatternStartsAtTheFirstPointBit15First) {
  Page p(20, 1);
  p.r.line({0, 0}, {19, 0}, Pen{15, Op::Copy, 0xCCCC, false}); // DottedLn
  EXPECT_EQ(Show(p.s), "FF..FF..FF..FF..FF..\n");
  Page q(20, 1);
  q.r.line({19, 0}, {0, 0}, Pen{15, Op::Copy, 0xF8F8, false}); // DashedLn, from the right
  // from the right: pixels 19..15 set, 14..12 clear, 11..7 set, 6..4 clear, 3..0 set
  EXPECT_EQ(Show(q.s), "FFFF...FFFFF...FFFFF\n");
}

TEST(GraphRaster, ThickLinesSpreadAcrossTheMajorAxis) {
  Page flat(6, 5);
  flat.r.line({1, 2}, {4, 2}, Pen{15, Op::Copy, 0xFFFF, true});
  EXPECT_EQ(Show(flat.s), "......\n.FFFF.\n.FFFF.\n.FFFF.\n......\n");
  Page steep(5, 6);
  steep.r.line({2, 1}, {2, 4}, Pen{15, Op::Copy, 0xFFFF, true});
  EXPECT_EQ(Show(steep.s), ".....\n.FFF.\n.FFF.\n.FFF.\n.FFF.\n.....\n");
}

TEST(GraphRaster, XorTwiceLeavesNothing) {
  Page p(16, 16);
  p.r.bar({2, 2, 9, 9}, Brush{3, {}}); // a background of pattern-off pixels (0) ...
  p.r.bar({4, 4, 12, 12}, Brush{});    // ... and a solid square
  const std::string before = Show(p.s);
  const Pen x{6, Op::Xor, 0xFFFF, true};
  p.r.line({0, 15}, {15, 0}, x);
  EXPECT_NE(Show(p.s), before);
  p.r.line({0, 15}, {15, 0}, x);
  EXPECT_EQ(Show(p.s), before);
}

TEST(GraphRaster, ClippingKeepsThePatternPhase) {
  Surface s(10, 1);
  Raster r(s, {3, 0, 9, 0}, 15);
  r.line({0, 0}, {9, 0}, Pen{15, Op::Copy, 0xCCCC, false});
  EXPECT_EQ(Show(s), "....FF..FF\n");
}

TEST(GraphRaster, WriteOpsAndTheColourMask) {
  Surface s(1, 1);
  Raster r(s, s.bounds(), 3);
  r.plot(0, 0, 6); // masked to 2
  EXPECT_EQ(s.get(0, 0), 2);
  r.plot(0, 0, 3, Op::Xor);
  EXPECT_EQ(s.get(0, 0), 1);
  r.plot(0, 0, 2, Op::Or);
  EXPECT_EQ(s.get(0, 0), 3);
  r.plot(0, 0, 1, Op::And);
  EXPECT_EQ(s.get(0, 0), 1);
  r.plot(0, 0, 1, Op::Not);
  EXPECT_EQ(s.get(0, 0), 2);
}

TEST(GraphRaster, BarCoversBothCornersAndTheFillPatternIsTiedToTheScreen) {
  Page p(10, 4);
  Brush b{5, {0xAA, 0x55, 0xAA, 0x55, 0xAA, 0x55, 0xAA, 0x55}};
  p.r.bar({7, 3, 1, 0}, b); // corners in any order
  EXPECT_EQ(Show(p.s), "..5.5.5...\n"
                       ".5.5.5.5..\n"
                       "..5.5.5...\n"
                       ".5.5.5.5..\n");
}

TEST(GraphRaster, PolygonFillsPixelCentresInsideByEvenOdd) {
  Page p(8, 6);
  p.r.polygon({{1, 1}, {6, 1}, {6, 4}, {1, 4}}, Brush{});
  // rows 1..3 (the bottom edge's row is the outline's), columns 1..6
  EXPECT_EQ(Show(p.s), "........\n.FFFFFF.\n.FFFFFF.\n.FFFFFF.\n........\n........\n");
  Page star(11, 11); // a pentagram: even-odd leaves its centre empty
  star.r.polygon({{5, 0}, {8, 10}, {0, 4}, {10, 4}, {2, 10}}, Brush{});
  EXPECT_EQ(star.s.get(5, 6), 0);
  EXPECT_NE(star.s.get(5, 2), 0);
}

TEST(GraphRaster, FloodFillStopsAtTheBorderColourOnly) {
  Page p(9, 7);
  const Pen border{4};
  p.r.line({0, 0}, {8, 0}, border);
  p.r.line({8, 0}, {8, 6}, border);
  p.r.line({8, 6}, {0, 6}, border);
  p.r.line({0, 6}, {0, 0}, border);
  p.r.plot(3, 3, 2); // another colour inside is filled over
  p.r.flood({4, 4}, 4, Brush{1, {}});
  EXPECT_EQ(Show(p.s), "444444444\n"
                       "4.......4\n"
                       "4.......4\n"
                       "4.......4\n"
                       "4.......4\n"
                       "4.......4\n"
                       "444444444\n"); // Brush{1, {}}: an all-clear pattern paints 0
  p.r.flood({4, 4}, 4, Brush{1});
  EXPECT_EQ(p.s.get(3, 3), 1);
  EXPECT_EQ(p.s.get(1, 1), 1);
  EXPECT_EQ(p.s.get(0, 0), 4);
  p.r.flood({0, 0}, 4, Brush{7}); // the seed on the border: nothing
  EXPECT_EQ(p.s.get(0, 0), 4);
}

TEST(GraphRaster, FloodFillIsFourConnected) {
  Page p(8, 8);
  p.r.line({0, 7}, {7, 0}, Pen{4}); // a diagonal border: 8-connected, no 4-connected gap
  p.r.flood({0, 0}, 4, Brush{2});
  EXPECT_EQ(p.s.get(7, 7), 0);
  EXPECT_EQ(p.s.get(6, 0), 2);
  EXPECT_EQ(p.s.get(0, 6), 2);
}

TEST(GraphRaster, FloodFillStaysInTheClip) {
  Surface s(10, 10);
  Raster r(s, {2, 2, 6, 6}, 15);
  r.flood({3, 3}, 15, Brush{9});
  int n = 0;
  for (const auto &[x, y] : Set(s)) {
    EXPECT_TRUE(x >= 2 && x <= 6 && y >= 2 && y <= 6);
    ++n;
  }
  EXPECT_EQ(n, 25);
}

TEST(GraphCurves, CircleIsSymmetricAndTouchesItsAxes) {
  for (int radius : {1, 2, 5, 17, 60}) {
    const std::vector<Point> q = EllipseQuadrant(radius, radius);
    ASSERT_FALSE(q.empty());
    EXPECT_EQ(q.front(), (Point{radius, 0}));
    EXPECT_EQ(q.back(), (Point{0, radius}));
    std::set<std::pair<int, int>> pts;
    for (const Point &d : q)
      pts.insert({d.x, d.y});
    for (const auto &[x, y] : pts)
      EXPECT_TRUE(pts.count({y, x})) << radius << ": " << x << "," << y;
    // 8-connected, no pixel twice
    for (std::size_t i = 1; i < q.size(); ++i) {
      EXPECT_LE(std::abs(q[i].x - q[i - 1].x), 1);
      EXPECT_LE(std::abs(q[i].y - q[i - 1].y), 1);
      EXPECT_FALSE(q[i] == q[i - 1]);
    }
  }
}

TEST(GraphCurves, EllipseQuadrantIsConnectedAndStaysNearTheCurve) {
  for (auto [rx, ry] : {std::pair{30, 10}, {7, 40}, {1, 9}, {100, 3}}) {
    const std::vector<Point> q = EllipseQuadrant(rx, ry);
    EXPECT_EQ(q.front(), (Point{rx, 0}));
    EXPECT_EQ(q.back(), (Point{0, ry}));
    for (std::size_t i = 1; i < q.size(); ++i) {
      EXPECT_LE(std::abs(q[i].x - q[i - 1].x), 1);
      EXPECT_LE(std::abs(q[i].y - q[i - 1].y), 1);
    }
    for (const Point &d : q) {
      const double e = double(d.x) * d.x / (double(rx) * rx) + double(d.y) * d.y / (double(ry) * ry);
      EXPECT_NEAR(e, 1.0, 2.0 / std::min(rx, ry) + 0.05) << rx << "x" << ry;
    }
  }
}

TEST(GraphCurves, ZeroRadiusIsAPointOrALine) {
  EXPECT_EQ(EllipseQuadrant(0, 0), (std::vector<Point>{{0, 0}}));
  EXPECT_EQ(EllipseQuadrant(2, 0), (std::vector<Point>{{2, 0}, {1, 0}, {0, 0}}));
  EXPECT_EQ(EllipseQuadrant(0, 1), (std::vector<Point>{{0, 0}, {0, 1}}));
}

TEST(GraphCurves, ArcAnglesAreCounterClockwiseFromThreeOClock) {
  Page p(21, 21);
  p.r.ellipse({10, 10}, 8, 8, ArcRange::Normalize(0, 90), 15, false);
  for (const auto &[x, y] : Set(p.s)) {
    EXPECT_GE(x, 10);
    EXPECT_LE(y, 10);
  }
  EXPECT_TRUE(p.s.get(18, 10));
  EXPECT_TRUE(p.s.get(10, 2));
  Page w(21, 21); // 270 to 90 goes through 0: the right half
  w.r.ellipse({10, 10}, 8, 8, ArcRange::Normalize(270, 90), 15, false);
  for (const auto &[x, y] : Set(w.s))
    EXPECT_GE(x, 10);
  EXPECT_TRUE(w.s.get(10, 18));
  EXPECT_TRUE(w.s.get(10, 2));
}

TEST(GraphCurves, NormalizeKeepsTheBgiMeaning) {
  EXPECT_TRUE(ArcRange::Normalize(0, 360).full());
  EXPECT_TRUE(ArcRange::Normalize(45, 405).full());
  const ArcRange r = ArcRange::Normalize(350, 10);
  EXPECT_DOUBLE_EQ(r.start, 350);
  EXPECT_DOUBLE_EQ(r.end, 370);
  EXPECT_TRUE(r.contains(0));
  EXPECT_TRUE(r.contains(5));
  EXPECT_FALSE(r.contains(180));
  const ArcRange pt = ArcRange::Normalize(90, 90);
  EXPECT_TRUE(pt.contains(90));
  EXPECT_FALSE(pt.contains(91));
}

TEST(GraphCurves, FilledEllipseSpansFromOutlineToOutline) {
  Page fill(41, 25), ring(41, 25);
  fill.r.filledEllipse({20, 12}, 18, 10, Brush{});
  ring.r.ellipse({20, 12}, 18, 10, ArcRange{}, 15, false);
  for (int y = 0; y < 25; ++y) {
    int lo = 99, hi = -1;
    for (int x = 0; x < 41; ++x)
      if (ring.s.get(x, y)) {
        lo = std::min(lo, x);
        hi = std::max(hi, x);
      }
    for (int x = 0; x < 41; ++x)
      EXPECT_EQ(fill.s.get(x, y) != 0, x >= lo && x <= hi) << x << "," << y;
  }
}

TEST(GraphCurves, SectorFillsBetweenItsRadii) {
  Page p(41, 41);
  p.r.filledSector({20, 20}, 15, 15, ArcRange::Normalize(0, 90), Brush{});
  EXPECT_TRUE(p.s.get(25, 15));   // inside the upper right quarter
  EXPECT_FALSE(p.s.get(15, 15));  // upper left
  EXPECT_FALSE(p.s.get(25, 25));  // lower right
  EXPECT_TRUE(p.s.get(34, 19));   // just inside the arc near 0
  EXPECT_FALSE(p.s.get(34, 20));  // the radius' own row is the outline's, as with polygons
}
