// The Graph unit's routines as roopc calls them (runtime/include/roopl/units/graph.hpp): each
// takes the Device's lock, turns Pascal's types into plain ones and asks the Device
// (device.hpp) to do it; a drawing routine called outside graphics mode sets grNoInitGraph
// and draws nothing, as TP's unit reports it. Entering and leaving graphics mode and waiting
// for the keyboard are told to Output (output.hpp), which keeps or shows the picture.
#include <roopl/units/graph.hpp>

#include <algorithm>
#include <mutex>
#include <string>
#include <vector>

#include "device.hpp"
#include "output.hpp"

namespace graph {

void *GraphGetMemPtr = nullptr;
void *GraphFreeMemPtr = nullptr;

namespace {

using detail::Device;
using detail::Output;

struct Locked {
  Device &d = Device::Instance();
  std::lock_guard<std::mutex> guard{d.lock()};
};

// The device if a drawing routine may run: initialised (TP reports grNoInitGraph otherwise).
Device *Ready(Locked &l) {
  if (!l.d.initialised()) {
    l.d.fail(grNoInitGraph);
    return nullptr;
  }
  return &l.d;
}

std::string Str(pas::StrArg s) {
  std::string r(static_cast<std::size_t>(s.size()), '\0');
  for (int i = 0; i < s.size(); ++i)
    r[static_cast<std::size_t>(i)] = static_cast<char>(s[i]);
  return r;
}

pas::string PasStr(const std::string &s) {
  return pas::string(pas::StrArg(reinterpret_cast<const pas::Char *>(s.data()),
                                 static_cast<int>(std::min<std::size_t>(s.size(), 255))));
}

std::vector<detail::Point> Points(pas::word n, pas::Untyped pts) {
  const auto *p = static_cast<const PointType *>(pts.p);
  std::vector<detail::Point> v;
  v.reserve(n);
  for (pas::word i = 0; i < n; ++i)
    v.push_back({p[i].X, p[i].Y});
  return v;
}

} // namespace

// ---- errors ----

pas::string GraphErrorMsg(pas::integer ErrorCode) {
  Locked l;
  return PasStr(l.d.errorMessage(ErrorCode));
}

pas::integer GraphResult() {
  Locked l;
  return static_cast<pas::integer>(l.d.takeResult());
}

// ---- detection, initialisation, modes ----

void DetectGraph(pas::integer &GraphDriver, pas::integer &GraphMode) {
  Locked l;
  int d = 0, m = 0;
  l.d.detect(d, m);
  GraphDriver = static_cast<pas::integer>(d);
  GraphMode = static_cast<pas::integer>(m);
}

pas::string GetDriverName() {
  Locked l;
  return PasStr(l.d.initialised() ? detail::DriverName(l.d.driver()) : "");
}

void InitGraph(pas::integer &GraphDriver, pas::integer &GraphMode, pas::StrArg) {
  Locked l;
  if (l.d.inGraphics())
    Output::Instance().leaving(l.d, false);
  int d = GraphDriver, m = GraphMode;
  const bool ok = l.d.init(d, m);
  GraphDriver = static_cast<pas::integer>(d);
  if (ok) {
    GraphMode = static_cast<pas::integer>(m);
    Output::Instance().entered(l.d);
  }
}

pas::integer RegisterBGIfont(void *) { return TriplexFont; } // every font is built in
pas::integer RegisterBGIdriver(void *) { return Detect; }    // and every driver

pas::integer InstallUserDriver(pas::StrArg DriverFileName, void *) {
  Locked l;
  return static_cast<pas::integer>(l.d.installUserDriver(Str(DriverFileName)));
}

pas::integer InstallUserFont(pas::StrArg FontFileName) {
  Locked l;
  return static_cast<pas::integer>(l.d.installUserFont(Str(FontFileName)));
}

void SetGraphBufSize(pas::word) {} // the fills need no buffer of the program's

pas::integer GetMaxMode() {
  Locked l;
  Device *d = Ready(l);
  int lo = 0, hi = 0;
  if (d)
    detail::ModeRange(d->driver(), lo, hi);
  return static_cast<pas::integer>(hi);
}

void GetModeRange(pas::integer GraphDriver, pas::integer &LoMode, pas::integer &HiMode) {
  Locked l;
  const int driver = l.d.internalDriver(GraphDriver);
  int lo = -1, hi = -1;
  if (!detail::ModeRange(driver, lo, hi))
    lo = hi = -1;
  LoMode = static_cast<pas::integer>(lo);
  HiMode = static_cast<pas::integer>(hi);
}

pas::string GetModeName(pas::integer GraphMode) {
  Locked l;
  Device *d = Ready(l);
  const detail::ModeInfo *m = d ? detail::FindMode(d->driver(), GraphMode) : nullptr;
  return PasStr(m ? m->name : "");
}

void SetGraphMode(pas::integer Mode) {
  Locked l;
  if (Device *d = Ready(l))
    if (d->setMode(Mode))
      Output::Instance().entered(*d);
}

pas::integer GetGraphMode() {
  Locked l;
  Device *d = Ready(l);
  return static_cast<pas::integer>(d ? d->mode()->mode : -1);
}

void GraphDefaults() {
  Locked l;
  if (Device *d = Ready(l)) {
    d->defaults();
    d->touch();
  }
}

void RestoreCrtMode() {
  Locked l;
  if (Device *d = Ready(l)) {
    if (d->inGraphics())
      Output::Instance().leaving(*d, false);
    d->restoreCrt();
  }
}

void CloseGraph() {
  Locked l;
  if (!l.d.initialised())
    return;
  Output::Instance().leaving(l.d, true);
  l.d.close();
}

pas::integer GetX() {
  Locked l;
  Device *d = Ready(l);
  return static_cast<pas::integer>(d ? d->cp().x : 0);
}

pas::integer GetY() {
  Locked l;
  Device *d = Ready(l);
  return static_cast<pas::integer>(d ? d->cp().y : 0);
}

pas::integer GetMaxX() {
  Locked l;
  Device *d = Ready(l);
  return static_cast<pas::integer>(d ? d->maxX() : 0);
}

pas::integer GetMaxY() {
  Locked l;
  Device *d = Ready(l);
  return static_cast<pas::integer>(d ? d->maxY() : 0);
}

// ---- screen, viewport, pages ----

void ClearDevice() {
  Locked l;
  if (Device *d = Ready(l)) {
    d->clearDevice();
    d->touch();
  }
}

void SetViewPort(pas::integer X1, pas::integer Y1, pas::integer X2, pas::integer Y2, bool Clip) {
  Locked l;
  if (Device *d = Ready(l))
    d->setViewPort(X1, Y1, X2, Y2, Clip);
}

void GetViewSettings(ViewPortType &ViewPort) {
  Locked l;
  if (Device *d = Ready(l)) {
    const detail::Rect v = d->viewPort();
    ViewPort = {static_cast<pas::integer>(v.x1), static_cast<pas::integer>(v.y1),
                static_cast<pas::integer>(v.x2), static_cast<pas::integer>(v.y2), d->clipping()};
  }
}

void ClearViewPort() {
  Locked l;
  if (Device *d = Ready(l)) {
    d->clearViewPort();
    d->touch();
  }
}

void SetVisualPage(pas::word Page) {
  Locked l;
  if (Device *d = Ready(l)) {
    d->setVisualPage(Page);
    d->touch();
  }
}

void SetActivePage(pas::word Page) {
  Locked l;
  if (Device *d = Ready(l))
    d->setActivePage(Page);
}

// ---- points ----

void PutPixel(pas::integer X, pas::integer Y, pas::word Pixel) {
  Locked l;
  if (Device *d = Ready(l)) {
    d->putPixel(X, Y, Pixel);
    d->touch();
  }
}

pas::word GetPixel(pas::integer X, pas::integer Y) {
  Locked l;
  Device *d = Ready(l);
  return static_cast<pas::word>(d ? d->getPixel(X, Y) : 0);
}

// ---- lines and the current pointer ----

void SetWriteMode(pas::integer WriteMode) {
  Locked l;
  if (Device *d = Ready(l))
    d->setWriteMode(WriteMode);
}

void LineTo(pas::integer X, pas::integer Y) {
  Locked l;
  if (Device *d = Ready(l)) {
    const detail::Point c = d->cp();
    d->line(c.x, c.y, X, Y);
    d->moveTo(X, Y);
    d->touch();
  }
}

void LineRel(pas::integer Dx, pas::integer Dy) {
  Locked l;
  if (Device *d = Ready(l)) {
    const detail::Point c = d->cp();
    d->line(c.x, c.y, c.x + Dx, c.y + Dy);
    d->moveTo(c.x + Dx, c.y + Dy);
    d->touch();
  }
}

void MoveTo(pas::integer X, pas::integer Y) {
  Locked l;
  if (Device *d = Ready(l))
    d->moveTo(X, Y);
}

void MoveRel(pas::integer Dx, pas::integer Dy) {
  Locked l;
  if (Device *d = Ready(l))
    d->moveTo(d->cp().x + Dx, d->cp().y + Dy);
}

void Line(pas::integer X1, pas::integer Y1, pas::integer X2, pas::integer Y2) {
  Locked l;
  if (Device *d = Ready(l)) {
    d->line(X1, Y1, X2, Y2);
    d->touch();
  }
}

void GetLineSettings(LineSettingsType &LineInfo) {
  Locked l;
  if (Device *d = Ready(l)) {
    int s = 0, p = 0, t = 0;
    d->lineSettings(s, p, t);
    LineInfo = {static_cast<pas::word>(s), static_cast<pas::word>(p), static_cast<pas::word>(t)};
  }
}

void SetLineStyle(pas::word LineStyle, pas::word Pattern, pas::word Thickness) {
  Locked l;
  if (Device *d = Ready(l))
    d->setLineStyle(LineStyle, Pattern, Thickness);
}

// ---- polygons, fills, figures ----

void Rectangle(pas::integer X1, pas::integer Y1, pas::integer X2, pas::integer Y2) {
  Locked l;
  if (Device *d = Ready(l)) {
    d->rectangle(X1, Y1, X2, Y2);
    d->touch();
  }
}

void Bar(pas::integer X1, pas::integer Y1, pas::integer X2, pas::integer Y2) {
  Locked l;
  if (Device *d = Ready(l)) {
    d->bar(X1, Y1, X2, Y2);
    d->touch();
  }
}

void Bar3D(pas::integer X1, pas::integer Y1, pas::integer X2, pas::integer Y2, pas::word Depth,
           bool Top) {
  Locked l;
  if (Device *d = Ready(l)) {
    d->bar3d(X1, Y1, X2, Y2, Depth, Top);
    d->touch();
  }
}

void DrawPoly(pas::word NumPoints, pas::Untyped PolyPoints) {
  Locked l;
  if (Device *d = Ready(l)) {
    d->drawPoly(Points(NumPoints, PolyPoints));
    d->touch();
  }
}

void FillPoly(pas::word NumPoints, pas::Untyped PolyPoints) {
  Locked l;
  if (Device *d = Ready(l)) {
    d->fillPoly(Points(NumPoints, PolyPoints));
    d->touch();
  }
}

void GetFillSettings(FillSettingsType &FillInfo) {
  Locked l;
  if (Device *d = Ready(l)) {
    int s = 0, c = 0;
    d->fillSettings(s, c);
    FillInfo = {static_cast<pas::word>(s), static_cast<pas::word>(c)};
  }
}

void GetFillPattern(FillPatternType &FillPattern) {
  Locked l;
  if (Device *d = Ready(l)) {
    const std::array<std::uint8_t, 8> p = d->userPattern();
    std::copy(p.begin(), p.end(), FillPattern.begin());
  }
}

void SetFillStyle(pas::word Pattern, pas::word Color) {
  Locked l;
  if (Device *d = Ready(l))
    d->setFillStyle(Pattern, Color);
}

void SetFillPattern(FillPatternType Pattern, pas::word Color) {
  Locked l;
  if (Device *d = Ready(l)) {
    std::array<std::uint8_t, 8> p{};
    std::copy(Pattern.begin(), Pattern.end(), p.begin());
    d->setFillPattern(p, Color);
  }
}

void FloodFill(pas::integer X, pas::integer Y, pas::word Border) {
  Locked l;
  if (Device *d = Ready(l)) {
    d->floodFill(X, Y, Border);
    d->touch();
  }
}

// ---- arcs, circles, curves ----

void Arc(pas::integer X, pas::integer Y, pas::word StAngle, pas::word EndAngle,
         pas::word Radius) {
  Locked l;
  if (Device *d = Ready(l)) {
    d->arc(X, Y, StAngle, EndAngle, Radius);
    d->touch();
  }
}

void GetArcCoords(ArcCoordsType &ArcCoords) {
  Locked l;
  const detail::ArcCoords a = l.d.arcCoords();
  ArcCoords = {static_cast<pas::integer>(a.x),      static_cast<pas::integer>(a.y),
               static_cast<pas::integer>(a.xStart), static_cast<pas::integer>(a.yStart),
               static_cast<pas::integer>(a.xEnd),   static_cast<pas::integer>(a.yEnd)};
}

void Circle(pas::integer X, pas::integer Y, pas::word Radius) {
  Locked l;
  if (Device *d = Ready(l)) {
    d->circle(X, Y, Radius);
    d->touch();
  }
}

void Ellipse(pas::integer X, pas::integer Y, pas::word StAngle, pas::word EndAngle,
             pas::word XRadius, pas::word YRadius) {
  Locked l;
  if (Device *d = Ready(l)) {
    d->ellipse(X, Y, StAngle, EndAngle, XRadius, YRadius);
    d->touch();
  }
}

void FillEllipse(pas::integer X, pas::integer Y, pas::word XRadius, pas::word YRadius) {
  Locked l;
  if (Device *d = Ready(l)) {
    d->fillEllipse(X, Y, XRadius, YRadius);
    d->touch();
  }
}

void GetAspectRatio(pas::word &Xasp, pas::word &Yasp) {
  Locked l;
  int x = 0, y = 0;
  l.d.aspectRatio(x, y);
  Xasp = static_cast<pas::word>(x);
  Yasp = static_cast<pas::word>(y);
}

void SetAspectRatio(pas::word Xasp, pas::word Yasp) {
  Locked l;
  l.d.setAspectRatio(Xasp, Yasp);
}

void PieSlice(pas::integer X, pas::integer Y, pas::word StAngle, pas::word EndAngle,
              pas::word Radius) {
  Locked l;
  if (Device *d = Ready(l)) {
    d->pieSlice(X, Y, StAngle, EndAngle, Radius);
    d->touch();
  }
}

void Sector(pas::integer X, pas::integer Y, pas::word StAngle, pas::word EndAngle,
            pas::word XRadius, pas::word YRadius) {
  Locked l;
  if (Device *d = Ready(l)) {
    d->sector(X, Y, StAngle, EndAngle, XRadius, YRadius);
    d->touch();
  }
}

// ---- colour and palette ----

void SetBkColor(pas::word ColorNum) {
  Locked l;
  if (Device *d = Ready(l)) {
    d->setBkColor(ColorNum);
    d->touch();
  }
}

void SetColor(pas::word Color) {
  Locked l;
  if (Device *d = Ready(l))
    d->setColor(Color);
}

pas::word GetBkColor() {
  Locked l;
  Device *d = Ready(l);
  return static_cast<pas::word>(d ? d->bkColor() : 0);
}

pas::word GetColor() {
  Locked l;
  Device *d = Ready(l);
  return static_cast<pas::word>(d ? d->color() : 0);
}

void SetAllPalette(pas::Untyped Palette) {
  Locked l;
  if (Device *d = Ready(l)) {
    // PaletteType's layout: the size, then that many colours; -1 leaves an entry as it is
    const auto *b = static_cast<const std::uint8_t *>(Palette.p);
    const int n = std::min<int>(b[0], std::min(detail::PaletteSize(*d->mode()), 16));
    for (int i = 0; i < n; ++i)
      if (static_cast<std::int8_t>(b[1 + i]) != -1)
        d->setPalette(i, static_cast<std::int8_t>(b[1 + i]));
    d->touch();
  }
}

void SetPalette(pas::word ColorNum, pas::shortint Color) {
  Locked l;
  if (Device *d = Ready(l)) {
    d->setPalette(ColorNum, Color);
    d->touch();
  }
}

namespace {

void FillPalette(PaletteType &p, const detail::ModeInfo &m,
                 const std::array<std::int8_t, 16> &colors) {
  const int n = std::min(detail::PaletteSize(m), 16);
  p.Size = static_cast<pas::byte>(n);
  for (int i = 0; i < 16; ++i)
    p.Colors[i] = static_cast<pas::shortint>(i < n ? colors[static_cast<std::size_t>(i)] : 0);
}

} // namespace

void GetPalette(PaletteType &Palette) {
  Locked l;
  if (Device *d = Ready(l))
    FillPalette(Palette, *d->mode(), d->palette());
}

pas::integer GetPaletteSize() {
  Locked l;
  Device *d = Ready(l);
  return static_cast<pas::integer>(d ? detail::PaletteSize(*d->mode()) : 0);
}

void GetDefaultPalette(PaletteType &Palette) {
  Locked l;
  if (Device *d = Ready(l))
    FillPalette(Palette, *d->mode(), detail::DefaultPalette(*d->mode()));
}

pas::word GetMaxColor() {
  Locked l;
  Device *d = Ready(l);
  return static_cast<pas::word>(d ? d->maxColor() : 0);
}

void SetRGBPalette(pas::integer ColorNum, pas::integer RedValue, pas::integer GreenValue,
                   pas::integer BlueValue) {
  Locked l;
  if (Device *d = Ready(l)) {
    d->setRGBPalette(ColorNum, RedValue, GreenValue, BlueValue);
    d->touch();
  }
}

// ---- bit images ----

pas::word ImageSize(pas::integer X1, pas::integer Y1, pas::integer X2, pas::integer Y2) {
  Locked l;
  Device *d = Ready(l);
  if (!d)
    return 0;
  const long size = d->imageSize(X1, Y1, X2, Y2);
  if (size > 0xFFFF) {
    d->fail(grError); // TP: 64 KB or more cannot be one image
    return 0;
  }
  return static_cast<pas::word>(size);
}

void GetImage(pas::integer X1, pas::integer Y1, pas::integer X2, pas::integer Y2,
              pas::Untyped BitMap) {
  Locked l;
  if (Device *d = Ready(l))
    d->getImage(X1, Y1, X2, Y2, static_cast<std::uint8_t *>(BitMap.p));
}

void PutImage(pas::integer X, pas::integer Y, pas::Untyped BitMap, pas::word BitBlt) {
  Locked l;
  if (Device *d = Ready(l)) {
    d->putImage(X, Y, static_cast<const std::uint8_t *>(BitMap.p), BitBlt);
    d->touch();
  }
}

// ---- text ----

void GetTextSettings(TextSettingsType &TextInfo) {
  Locked l;
  const detail::TextStyle &t = l.d.textStyle();
  TextInfo = {static_cast<pas::word>(l.d.reportedFont()), static_cast<pas::word>(t.vertical),
              static_cast<pas::word>(t.size), static_cast<pas::word>(t.horiz),
              static_cast<pas::word>(t.vert)};
}

void OutText(pas::StrArg TextString) {
  Locked l;
  if (Device *d = Ready(l)) {
    d->outText(Str(TextString));
    d->touch();
  }
}

void OutTextXY(pas::integer X, pas::integer Y, pas::StrArg TextString) {
  Locked l;
  if (Device *d = Ready(l)) {
    d->outTextXY(X, Y, Str(TextString));
    d->touch();
  }
}

void SetTextJustify(pas::word Horiz, pas::word Vert) {
  Locked l;
  if (Device *d = Ready(l))
    d->setTextJustify(Horiz, Vert);
}

void SetTextStyle(pas::word Font, pas::word Direction, pas::word CharSize) {
  Locked l;
  if (Device *d = Ready(l))
    d->setTextStyle(Font, Direction, CharSize);
}

void SetUserCharSize(pas::word MultX, pas::word DivX, pas::word MultY, pas::word DivY) {
  Locked l;
  if (Device *d = Ready(l))
    d->setUserCharSize(MultX, DivX, MultY, DivY);
}

pas::word TextHeight(pas::StrArg) {
  Locked l;
  return static_cast<pas::word>(l.d.textHeight());
}

pas::word TextWidth(pas::StrArg TextString) {
  Locked l;
  return static_cast<pas::word>(l.d.textWidth(Str(TextString)));
}

} // namespace graph
