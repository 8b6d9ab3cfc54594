// The BGI's meaning of the Graph unit's routines, called as a translated program calls them
// (graph::Name in runtime/include/roopl/units/graph.hpp): modes, viewports, the current
// pointer, write modes, colours and palettes, images, text placement, errors.
#include <gtest/gtest.h>

#include <roopl/units/graph.hpp>

#include <cstdlib>
#include <string>
#include <vector>

#include "device.hpp"

using namespace graph;

namespace {

std::string S(const pas::string &s) {
  return std::string(reinterpret_cast<const char *>(s.chars()), static_cast<std::size_t>(s.length()));
}

void Init(pas::integer driver = Detect, pas::integer mode = 0) {
  setenv("ROOPL_GRAPH", "none", 1);
  pas::integer d = driver, m = mode;
  InitGraph(d, m, "");
  ASSERT_EQ(GraphResult(), grOk);
}

// The bounding box of the pixels that are not 0 in [x1..x2] x [y1..y2].
struct Box {
  int x1 = 9999, y1 = 9999, x2 = -1, y2 = -1;
};
Box Ink(int x1, int y1, int x2, int y2) {
  Box b;
  for (int y = y1; y <= y2; ++y)
    for (int x = x1; x <= x2; ++x)
      if (GetPixel(static_cast<pas::integer>(x), static_cast<pas::integer>(y))) {
        b.x1 = std::min(b.x1, x);
        b.y1 = std::min(b.y1, y);
        b.x2 = std::max(b.x2, x);
        b.y2 = std::max(b.y2, y);
      }
  return b;
}

} // namespace

TEST(GraphDevice, DetectGivesVga640x480With16Colours) {
  pas::integer d = Detect, m = 0;
  setenv("ROOPL_GRAPH", "none", 1);
  InitGraph(d, m, "C:\\TP\\BGI");
  EXPECT_EQ(GraphResult(), grOk);
  EXPECT_EQ(d, VGA);
  EXPECT_EQ(m, VGAHi);
  EXPECT_EQ(GetMaxX(), 639);
  EXPECT_EQ(GetMaxY(), 479);
  EXPECT_EQ(GetMaxColor(), 15);
  EXPECT_EQ(GetColor(), 15);
  EXPECT_EQ(GetBkColor(), 0);
  EXPECT_EQ(S(GetDriverName()), "EGAVGA");
  EXPECT_EQ(S(GetModeName(VGAHi)), "640 x 480 VGA");
  EXPECT_EQ(GetMaxMode(), 2);
  EXPECT_EQ(GetGraphMode(), VGAHi);
  pas::word xa = 0, ya = 0;
  GetAspectRatio(xa, ya);
  EXPECT_EQ(xa, 10000);
  EXPECT_EQ(ya, 10000);
  CloseGraph();
}

TEST(GraphDevice, EveryDriversModesHaveTheirResolutionAndColours) {
  struct M {
    pas::integer d, m, maxx, maxy, maxc;
  };
  const M modes[] = {{CGA, CGAC0, 319, 199, 3},      {CGA, CGAHi, 639, 199, 1},
                     {MCGA, MCGAHi, 639, 479, 1},    {EGA, EGALo, 639, 199, 15},
                     {EGA, EGAHi, 639, 349, 15},     {EGA64, EGA64Hi, 639, 349, 3},
                     {EGAMono, EGAMonoHi, 639, 349, 1}, {IBM8514, IBM8514HI, 1023, 767, 255},
                     {HercMono, HercMonoHi, 719, 347, 1}, {ATT400, ATT400Hi, 639, 399, 1},
                     {VGA, VGALo, 639, 199, 15},     {VGA, VGAMed, 639, 349, 15},
                     {PC3270, PC3270Hi, 719, 349, 1}};
  for (const M &x : modes) {
    pas::integer d = x.d, m = x.m;
    setenv("ROOPL_GRAPH", "none", 1);
    InitGraph(d, m, "");
    ASSERT_EQ(GraphResult(), grOk) << x.d << " " << x.m;
    EXPECT_EQ(GetMaxX(), x.maxx);
    EXPECT_EQ(GetMaxY(), x.maxy);
    EXPECT_EQ(GetMaxColor(), x.maxc);
    CloseGraph();
  }
  pas::integer lo = 0, hi = 0;
  GetModeRange(CGA, lo, hi);
  EXPECT_EQ(lo, 0);
  EXPECT_EQ(hi, 4);
  GetModeRange(EGAMono, lo, hi);
  EXPECT_EQ(lo, 3);
  EXPECT_EQ(hi, 3);
  GetModeRange(42, lo, hi);
  EXPECT_EQ(lo, -1);
  EXPECT_EQ(hi, -1);
}

TEST(GraphDevice, ErrorsAreReportedOnceByGraphResult) {
  setenv("ROOPL_GRAPH", "none", 1);
  PutPixel(1, 1, 1); // before InitGraph
  EXPECT_EQ(GraphResult(), grNoInitGraph);
  EXPECT_EQ(GraphResult(), grOk);
  pas::integer d = VGA, m = 7;
  InitGraph(d, m, "");
  EXPECT_EQ(d, grInvalidMode);
  EXPECT_EQ(GraphResult(), grInvalidMode);
  EXPECT_EQ(S(GraphErrorMsg(grInvalidMode)), "Invalid graphics mode for selected driver");
  EXPECT_EQ(S(GraphErrorMsg(grNoInitGraph)), "(BGI) graphics not installed (use InitGraph)");
  EXPECT_EQ(S(GraphErrorMsg(grOk)), "No error");
  Init();
  SetLineStyle(7, 0, NormWidth);
  EXPECT_EQ(GraphResult(), grError);
  SetViewPort(10, 10, 700, 20, ClipOn);
  EXPECT_EQ(GraphResult(), grError);
  SetFillStyle(13, 1);
  EXPECT_EQ(GraphResult(), grError);
  SetTextJustify(3, 0);
  EXPECT_EQ(GraphResult(), grError);
}

TEST(GraphDevice, UserDriversAndFonts) {
  Init();
  const pas::integer drv = InstallUserDriver("VESA16", nullptr);
  EXPECT_EQ(drv, 11);
  EXPECT_EQ(InstallUserDriver("vesa16.bgi", nullptr), 11);
  pas::integer d = drv, m = 0;
  InitGraph(d, m, "");
  EXPECT_EQ(d, grFileNotFound);
  EXPECT_EQ(S(GraphErrorMsg(GraphResult())), "Device driver file not found (VESA16.BGI)");
  // SVGA256.BGI is emulated: its five 256-colour modes, under the number it was given
  const pas::integer svga = InstallUserDriver("C:\\BGI\\SVGA256.BGI", nullptr);
  EXPECT_EQ(svga, 12);
  d = svga;
  m = 3;
  InitGraph(d, m, "");
  EXPECT_EQ(GraphResult(), grOk);
  EXPECT_EQ(d, 12);
  EXPECT_EQ(GetMaxX(), 799);
  EXPECT_EQ(GetMaxColor(), 255);
  EXPECT_EQ(S(GetDriverName()), "SVGA256");
  pas::integer lo = 0, hi = 0;
  GetModeRange(svga, lo, hi);
  EXPECT_EQ(lo, 0);
  EXPECT_EQ(hi, 4);
  SetRGBPalette(200, 255, 0, 0);
  EXPECT_EQ(GraphResult(), grOk);
  Init();
  const pas::integer trip = InstallUserFont("TRIP.CHR");
  EXPECT_EQ(trip, 5);
  SetTextStyle(trip, HorizDir, 4);
  EXPECT_EQ(GraphResult(), grOk);
  TextSettingsType t{};
  GetTextSettings(t);
  EXPECT_EQ(t.Font, 5);
  EXPECT_EQ(TextHeight("X"), 32);
  const pas::integer foo = InstallUserFont("C:\\FONTS\\FOO.CHR");
  SetTextStyle(foo, HorizDir, 4);
  EXPECT_EQ(S(GraphErrorMsg(GraphResult())), "Font file not found (FOO.CHR)");
  GetTextSettings(t);
  EXPECT_EQ(t.Font, DefaultFont);
  SetTextStyle(20, HorizDir, 1);
  EXPECT_EQ(GraphResult(), grInvalidFontNum);
  EXPECT_GE(RegisterBGIdriver(nullptr), 0);
  EXPECT_GE(RegisterBGIfont(nullptr), 0);
}

TEST(GraphDevice, ViewportCoordinatesAndClipping) {
  Init();
  SetViewPort(100, 100, 199, 149, ClipOn);
  PutPixel(0, 0, Red);
  PutPixel(150, 10, Red); // beyond the viewport's right edge: clipped
  ViewPortType v{};
  GetViewSettings(v);
  EXPECT_EQ(v.X1, 100);
  EXPECT_EQ(v.Y2, 149);
  EXPECT_TRUE(v.Clip);
  EXPECT_EQ(GetPixel(0, 0), Red); // GetPixel is viewport-relative too
  SetViewPort(100, 100, 199, 149, ClipOff);
  PutPixel(160, 10, Green); // no clipping: drawn
  SetViewPort(0, 0, GetMaxX(), GetMaxY(), ClipOn);
  EXPECT_EQ(GetPixel(100, 100), Red);
  EXPECT_EQ(GetPixel(250, 110), 0);
  EXPECT_EQ(GetPixel(260, 110), Green);
  SetViewPort(10, 10, 19, 19, ClipOn);
  SetFillStyle(SolidFill, Yellow);
  Bar(0, 0, 9, 9);
  ClearViewPort(); // the viewport only, with colour 0
  SetViewPort(0, 0, GetMaxX(), GetMaxY(), ClipOn);
  EXPECT_EQ(GetPixel(10, 10), 0);
  EXPECT_EQ(GetPixel(100, 100), Red);
}

TEST(GraphDevice, TheCurrentPointer) {
  Init();
  MoveTo(10, 10);
  LineTo(20, 10);
  EXPECT_EQ(GetX(), 20);
  LineRel(0, 5);
  EXPECT_EQ(GetY(), 15);
  Line(0, 0, 100, 100); // Line leaves it
  EXPECT_EQ(GetX(), 20);
  MoveRel(-5, -5);
  EXPECT_EQ(GetX(), 15);
  EXPECT_EQ(GetY(), 10);
  OutText("abc"); // horizontal, left-justified text moves it by its width
  EXPECT_EQ(GetX(), 39);
  SetTextJustify(CenterText, TopText);
  OutText("abc");
  EXPECT_EQ(GetX(), 39);
  SetTextJustify(LeftText, TopText);
  SetTextStyle(DefaultFont, VertDir, 1);
  OutText("abc");
  EXPECT_EQ(GetX(), 39);
  SetViewPort(5, 5, 50, 50, ClipOn); // a new viewport homes it
  EXPECT_EQ(GetX(), 0);
  EXPECT_EQ(GetY(), 0);
}

TEST(GraphDevice, XorRectanglesDrawEachCornerOnce) {
  Init();
  SetWriteMode(XORPut);
  Rectangle(10, 10, 30, 20);
  EXPECT_EQ(GetPixel(10, 10), 15);
  EXPECT_EQ(GetPixel(30, 20), 15);
  EXPECT_EQ(GetPixel(20, 10), 15);
  Rectangle(30, 20, 10, 10);
  EXPECT_EQ(Ink(0, 0, 40, 40).x2, -1);
  SetWriteMode(AndPut); // TP: AndPut draws lines with xor, OrPut and NotPut copy
  Line(0, 0, 5, 0);
  Line(0, 0, 5, 0);
  EXPECT_EQ(GetPixel(3, 0), 0);
  SetWriteMode(NotPut);
  Line(0, 0, 5, 0);
  Line(0, 0, 5, 0);
  EXPECT_EQ(GetPixel(3, 0), 15);
}

TEST(GraphDevice, CirclesFollowTheAspectRatio) {
  Init(EGA, EGAHi);
  pas::word xa = 0, ya = 0;
  GetAspectRatio(xa, ya);
  EXPECT_EQ(xa, 7750);
  Circle(320, 175, 100);
  EXPECT_EQ(GetPixel(420, 175), 15);
  EXPECT_EQ(GetPixel(220, 175), 15);
  EXPECT_EQ(GetPixel(320, 175 - 77), 15); // 100 * 7750 / 10000
  EXPECT_EQ(GetPixel(320, 175 + 77), 15);
  EXPECT_EQ(Ink(0, 0, 639, 349).y1, 98);
  SetAspectRatio(10000, 10000);
  ClearDevice();
  Circle(320, 175, 50);
  EXPECT_EQ(Ink(0, 0, 639, 349).y1, 125);
}

TEST(GraphDevice, ArcsRecordTheirEnds) {
  Init();
  Arc(100, 100, 0, 90, 50);
  ArcCoordsType a{};
  GetArcCoords(a);
  EXPECT_EQ(a.X, 100);
  EXPECT_EQ(a.XStart, 150);
  EXPECT_EQ(a.YStart, 100);
  EXPECT_EQ(a.XEnd, 100);
  EXPECT_EQ(a.YEnd, 50);
  EXPECT_EQ(GetPixel(150, 100), 15);
  EXPECT_EQ(GetPixel(100, 50), 15);
  EXPECT_EQ(GetPixel(50, 100), 0);
  PieSlice(300, 300, 90, 180, 40); // a filled quarter, outlined with its radii
  EXPECT_EQ(GetPixel(280, 280), 15);
  EXPECT_EQ(GetPixel(320, 280), 0);
  EXPECT_EQ(GetPixel(300, 262), 15); // the vertical radius
}

TEST(GraphDevice, FillsUseTheStyleAndColour) {
  Init();
  SetFillStyle(SolidFill, Blue);
  Bar(10, 10, 20, 20);
  EXPECT_EQ(GetPixel(10, 10), Blue);
  EXPECT_EQ(GetPixel(20, 20), Blue);
  EXPECT_EQ(GetPixel(21, 21), 0);
  SetFillStyle(EmptyFill, Red);
  Bar(12, 12, 14, 14);
  EXPECT_EQ(GetPixel(13, 13), 0);
  FillPatternType p{};
  for (int i = 1; i <= 8; ++i)
    p[i] = 0xF0;
  SetFillPattern(p, Cyan);
  FillSettingsType fs{};
  GetFillSettings(fs);
  EXPECT_EQ(fs.Pattern, UserFill);
  EXPECT_EQ(fs.Color, Cyan);
  Bar(40, 0, 47, 0);
  EXPECT_EQ(GetPixel(40, 0), Cyan);
  EXPECT_EQ(GetPixel(44, 0), 0);
  FillPatternType back{};
  GetFillPattern(back);
  EXPECT_EQ(back[3], 0xF0);
  SetColor(Yellow);
  Rectangle(100, 100, 140, 130);
  SetFillStyle(SolidFill, LightRed);
  FloodFill(120, 115, Yellow);
  EXPECT_EQ(GetPixel(101, 101), LightRed);
  EXPECT_EQ(GetPixel(100, 100), Yellow);
  EXPECT_EQ(GetPixel(99, 99), 0);
}

TEST(GraphDevice, PolygonsAndTheClosingRule) {
  Init();
  // a triangle closed by its first point, then two more points: the edge from the closing
  // point to the next one is not drawn
  const PointType pts[] = {{10, 10}, {30, 10}, {20, 30}, {10, 10}, {50, 10}, {60, 20}};
  DrawPoly(6, const_cast<PointType &>(pts[0]));
  EXPECT_EQ(GetPixel(20, 10), 15);
  EXPECT_EQ(GetPixel(40, 10), 0);
  EXPECT_EQ(GetPixel(55, 15), 15);
  ClearDevice();
  SetFillStyle(SolidFill, Green);
  const PointType tri[] = {{100, 100}, {200, 100}, {150, 180}};
  FillPoly(3, const_cast<PointType &>(tri[0]));
  EXPECT_EQ(GetPixel(150, 140), Green);
  EXPECT_EQ(GetPixel(150, 180), 15); // the closed outline
  EXPECT_EQ(GetPixel(100, 100), 15);
}

TEST(GraphDevice, Bar3DHasItsDepthAndTop) {
  Init();
  SetFillStyle(SolidFill, Blue);
  Bar3D(100, 100, 150, 200, 20, TopOn);
  EXPECT_EQ(GetPixel(125, 150), Blue);
  EXPECT_EQ(GetPixel(100, 100), 15);
  EXPECT_EQ(GetPixel(170, 80), 15); // the back top corner: depth right and up
  EXPECT_EQ(GetPixel(130, 80), 15);
  EXPECT_EQ(GetPixel(170, 150), 15);
  ClearDevice();
  Bar3D(100, 100, 150, 200, 20, TopOff);
  EXPECT_EQ(GetPixel(130, 80), 0);
  EXPECT_EQ(GetPixel(170, 150), 15);
}

TEST(GraphDevice, BackgroundAndPalette) {
  Init();
  PaletteType p{};
  GetPalette(p);
  EXPECT_EQ(p.Size, 16);
  EXPECT_EQ(p.Colors[6], 20); // brown
  EXPECT_EQ(p.Colors[15], 63);
  EXPECT_EQ(GetPaletteSize(), 16);
  SetBkColor(Brown);
  EXPECT_EQ(GetBkColor(), Brown);
  GetPalette(p);
  EXPECT_EQ(p.Colors[0], 20);
  graph::detail::Frame f = graph::detail::Device::Instance().frame();
  EXPECT_EQ(f.colors[0], (graph::detail::Rgb{0xAA, 0x55, 0x00}));
  EXPECT_EQ(GetPixel(0, 0), 0); // the pixels keep their value; entry 0 changed colour
  SetPalette(Blue, 63);
  f = graph::detail::Device::Instance().frame();
  EXPECT_EQ(f.colors[1], (graph::detail::Rgb{0xFF, 0xFF, 0xFF}));
  // the VGA's DAC: SetRGBPalette(63, ..) recolours every entry showing EGA colour 63
  SetRGBPalette(63, 255, 0, 0);
  f = graph::detail::Device::Instance().frame();
  EXPECT_EQ(f.colors[1], (graph::detail::Rgb{0xFF, 0, 0}));
  EXPECT_EQ(f.colors[15], (graph::detail::Rgb{0xFF, 0, 0}));
  PaletteType all{};
  all.Size = 16;
  for (int i = 0; i < 16; ++i)
    all.Colors[i] = -1;
  all.Colors[2] = 4;
  SetAllPalette(all);
  GetPalette(p);
  EXPECT_EQ(p.Colors[2], 4);
  EXPECT_EQ(p.Colors[1], 63);
  GraphDefaults();
  GetPalette(p);
  EXPECT_EQ(p.Colors[1], 1);
  EXPECT_EQ(p.Colors[0], 0);
}

TEST(GraphDevice, CgaPalettes) {
  Init(CGA, CGAC1);
  PaletteType p{};
  GetPalette(p);
  EXPECT_EQ(p.Size, 4);
  SetBkColor(Blue);
  graph::detail::Frame f = graph::detail::Device::Instance().frame();
  EXPECT_EQ(f.colors[0], (graph::detail::Rgb{0, 0, 0xAA}));
  EXPECT_EQ(f.colors[3], (graph::detail::Rgb{0xFF, 0xFF, 0xFF})); // C1: white
  SetPalette(2, 4);
  EXPECT_EQ(GraphResult(), grError);
  Init(CGA, CGAHi);
  SetBkColor(LightGreen); // 640-dot CGA: the foreground's colour
  f = graph::detail::Device::Instance().frame();
  EXPECT_EQ(f.colors[0], (graph::detail::Rgb{0, 0, 0}));
  EXPECT_EQ(f.colors[1], (graph::detail::Rgb{0x55, 0xFF, 0x55}));
}

TEST(GraphDevice, ImagesRoundTripWithEveryOperation) {
  Init();
  for (int i = 0; i < 10; ++i)
    PutPixel(i, i, static_cast<pas::word>(i + 1));
  const pas::word size = ImageSize(0, 0, 9, 9);
  EXPECT_EQ(size, 6 + 4 * 2 * 10);
  std::vector<std::uint8_t> buf(size);
  GetImage(0, 0, 9, 9, buf[0]);
  EXPECT_EQ(buf[0] | buf[1] << 8, 9); // width - 1
  EXPECT_EQ(buf[2] | buf[3] << 8, 9); // height - 1
  PutImage(100, 100, buf[0], NormalPut);
  for (int i = 0; i < 10; ++i)
    EXPECT_EQ(GetPixel(100 + i, 100 + i), i + 1);
  PutImage(100, 100, buf[0], XORPut);
  EXPECT_EQ(Ink(100, 100, 109, 109).x2, -1);
  PutPixel(200, 200, 12);
  PutImage(200, 200, buf[0], OrPut);
  EXPECT_EQ(GetPixel(200, 200), 12 | 1);
  PutImage(200, 200, buf[0], AndPut);
  EXPECT_EQ(GetPixel(200, 200), (12 | 1) & 1);
  PutImage(200, 200, buf[0], NotPut);
  EXPECT_EQ(GetPixel(200, 200), 14);
  EXPECT_EQ(ImageSize(0, 0, 639, 479), 0); // 64 KB or more
  EXPECT_EQ(GraphResult(), grError);
}

TEST(GraphDevice, TextLandsWhereItsJustificationSays) {
  Init();
  // 'H' fills its cell's columns 0-6 and rows 0-6
  OutTextXY(100, 100, "H");
  Box b = Ink(80, 80, 120, 120);
  EXPECT_EQ(b.x1, 100);
  EXPECT_EQ(b.y1, 100);
  EXPECT_EQ(b.x2, 106);
  EXPECT_EQ(b.y2, 106);
  ClearDevice();
  SetTextJustify(RightText, BottomText);
  OutTextXY(100, 100, "H");
  b = Ink(80, 80, 120, 120);
  EXPECT_EQ(b.x1, 92);
  EXPECT_EQ(b.y1, 92);
  ClearDevice();
  SetTextJustify(CenterText, CenterText);
  OutTextXY(100, 100, "HH");
  b = Ink(80, 80, 120, 120);
  EXPECT_EQ(b.x1, 92);
  EXPECT_EQ(b.y1, 96);
  ClearDevice();
  SetTextJustify(LeftText, BottomText);
  SetTextStyle(DefaultFont, VertDir, 2); // read upwards, glyph tops to the left
  OutTextXY(100, 100, "H");
  b = Ink(80, 60, 140, 120);
  EXPECT_EQ(b.x1, 100);
  EXPECT_EQ(b.y2, 99);
  EXPECT_EQ(b.x2, 113);
  EXPECT_EQ(b.y1, 86);
}

TEST(GraphDevice, DefaultFontIsClippedByWholeCharacters) {
  Init();
  SetViewPort(0, 0, 103, 100, ClipOn);
  OutTextXY(92, 0, "HH"); // the second H's cell, 100..107, does not fit
  SetViewPort(0, 0, GetMaxX(), GetMaxY(), ClipOn);
  const Box b = Ink(80, 0, 120, 10);
  EXPECT_EQ(b.x1, 92);
  EXPECT_EQ(b.x2, 98);
  SetTextStyle(SansSerifFont, HorizDir, 4); // stroked text is clipped pixel by pixel
  SetViewPort(0, 0, 103, 100, ClipOn);
  OutTextXY(92, 50, "HH");
  SetViewPort(0, 0, GetMaxX(), GetMaxY(), ClipOn);
  EXPECT_EQ(Ink(80, 20, 120, 80).x2, 103);
}

TEST(GraphDevice, PagesAreDrawnAndShownApart) {
  Init(VGA, VGAMed);
  SetActivePage(1);
  PutPixel(5, 5, White);
  EXPECT_EQ(GetPixel(5, 5), White);
  SetActivePage(0);
  EXPECT_EQ(GetPixel(5, 5), 0);
  EXPECT_EQ(graph::detail::Device::Instance().frame().pixels[5 * 640 + 5], 0);
  SetVisualPage(1);
  EXPECT_EQ(graph::detail::Device::Instance().frame().pixels[5 * 640 + 5], 15);
  SetActivePage(3); // VGAMed has two pages: ignored
  EXPECT_EQ(GetPixel(5, 5), 0);
}
