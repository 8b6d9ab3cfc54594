// The BGI's meaning of the Graph unit's routines on the Device's state (device.hpp). Where
// Borland's manuals leave a detail open, the choice is the one docs/graph.md gives with its
// reason (mostly: what Free Pascal's Graph unit, tested against TP 7's drivers, does).
#include "device.hpp"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <numbers>

namespace graph::detail {

namespace {

// The fill styles' patterns (SetFillStyle 0..11; 12 is the user's), BGI's bit patterns.
constexpr std::array<std::array<std::uint8_t, 8>, 12> kFills = {{
    {0x00, 0x00, 0x00, 0x00, 0x00, 0x00, 0x00, 0x00}, // EmptyFill: the background
    {0xFF, 0xFF, 0xFF, 0xFF, 0xFF, 0xFF, 0xFF, 0xFF}, // SolidFill
    {0xFF, 0xFF, 0x00, 0x00, 0xFF, 0xFF, 0x00, 0x00}, // LineFill
    {0x01, 0x02, 0x04, 0x08, 0x10, 0x20, 0x40, 0x80}, // LtSlashFill
    {0x07, 0x0E, 0x1C, 0x38, 0x70, 0xE0, 0xC1, 0x83}, // SlashFill
    {0x07, 0x83, 0xC1, 0xE0, 0x70, 0x38, 0x1C, 0x0E}, // BkSlashFill
    {0x5A, 0x2D, 0x96, 0x4B, 0xA5, 0xD2, 0x69, 0xB4}, // LtBkSlashFill
    {0xFF, 0x88, 0x88, 0x88, 0xFF, 0x88, 0x88, 0x88}, // HatchFill
    {0x18, 0x24, 0x42, 0x81, 0x81, 0x42, 0x24, 0x18}, // XHatchFill
    {0xCC, 0x33, 0xCC, 0x33, 0xCC, 0x33, 0xCC, 0x33}, // InterleaveFill
    {0x80, 0x00, 0x08, 0x00, 0x80, 0x00, 0x08, 0x00}, // WideDotFill
    {0x88, 0x00, 0x22, 0x00, 0x88, 0x00, 0x22, 0x00}, // CloseDotFill
}};

// The line styles' patterns (SolidLn, DottedLn, CenterLn, DashedLn).
constexpr std::uint16_t kLinePatterns[4] = {0xFFFF, 0xCCCC, 0xFC78, 0xF8F8};

constexpr int kMaxRadius = 32767;

int Round(double v) { return static_cast<int>(std::floor(v + 0.5)); }

std::string Upper(std::string_view s) {
  std::string u(s);
  for (char &c : u)
    c = static_cast<char>(std::toupper(static_cast<unsigned char>(c)));
  return u;
}

// A file name as the BGI looks it up: no folder, no extension, upper case.
std::string BaseName(std::string_view name) {
  std::string s = Upper(name);
  const std::size_t slash = s.find_last_of("\\/:");
  if (slash != std::string::npos)
    s = s.substr(slash + 1);
  const std::size_t dot = s.find('.');
  if (dot != std::string::npos)
    s = s.substr(0, dot);
  return s;
}

// The EGA colour value of the standard colour c in a mode's default palette.
int StandardValue(const ModeInfo &m, int c) {
  c &= 15;
  if (m.line200)
    return c < 8 ? c : c + 8;
  return c == 6 ? 20 : c < 8 ? c : c + 48;
}

std::array<std::uint8_t, 3> Six(Rgb c) {
  return {static_cast<std::uint8_t>(c.r >> 2), static_cast<std::uint8_t>(c.g >> 2),
          static_cast<std::uint8_t>(c.b >> 2)};
}

// The polygons DrawPoly and FillPoly see in one list of points: a polygon is closed by a
// point equal to its first, and the edge after a closing point is not drawn (BGI's rule).
std::vector<std::vector<Point>> Rings(const std::vector<Point> &pts) {
  std::vector<std::vector<Point>> rings;
  std::size_t start = 0;
  for (std::size_t i = 0; i < pts.size(); ++i) {
    if (i > start && pts[i] == pts[start] && !(pts[i] == pts[i - 1])) {
      rings.emplace_back(pts.begin() + static_cast<long>(start),
                         pts.begin() + static_cast<long>(i) + 1);
      start = i + 1;
    }
  }
  if (start < pts.size())
    rings.emplace_back(pts.begin() + static_cast<long>(start), pts.end());
  return rings;
}

} // namespace

Device &Device::Instance() {
  static Device d;
  return d;
}

int Device::takeResult() {
  const int r = result_;
  result_ = 0;
  return r;
}

std::string Device::errorMessage(int code) const {
  switch (code) {
  case 0:
    return "No error";
  case -1:
    return "(BGI) graphics not installed (use InitGraph)";
  case -2:
    return "Graphics hardware not detected";
  case -3:
    return "Device driver file not found (" + driverFile_ + ")";
  case -4:
    return "Invalid device driver file (" + driverFile_ + ")";
  case -5:
    return "Not enough memory to load driver";
  case -6:
    return "Out of memory in scan fill";
  case -7:
    return "Out of memory in flood fill";
  case -8:
    return "Font file not found (" + fontFile_ + ")";
  case -9:
    return "Not enough memory to load font";
  case -10:
    return "Invalid graphics mode for selected driver";
  case -11:
    return "Graphics error";
  case -12:
    return "Graphics I/O error";
  case -13:
    return "Invalid font file (" + fontFile_ + ")";
  case -14:
    return "Invalid font number";
  case -15:
    return "Invalid device number";
  case -18:
    return "Invalid version number";
  default:
    return "Graphics error #" + std::to_string(code);
  }
}

// ---- initialisation and modes ----

void Device::detect(int &driver, int &mode) const {
  driver = 9; // VGA
  mode = 2;   // VGAHi
}

bool Device::init(int &driver, int &mode) {
  int d = driver, m = mode;
  if (d == 0)
    detect(d, m);
  int program = d; // the number the program knows the driver by
  if (d > 10 && static_cast<std::size_t>(d - 11) < userDrivers_.size()) {
    const std::string &name = userDrivers_[static_cast<std::size_t>(d - 11)];
    d = EmulatedUserDriver(name);
    if (d < 0) {
      driverFile_ = name + ".BGI";
      result_ = driver = -3; // grFileNotFound: there are no .BGI files here
      return false;
    }
  }
  int lo = 0, hi = 0;
  if (!ModeRange(d, lo, hi)) {
    driverFile_.clear();
    result_ = driver = -4; // grInvalidDriver
    return false;
  }
  const ModeInfo *info = FindMode(d, m);
  if (!info) {
    result_ = driver = -10; // grInvalidMode
    return false;
  }
  driver = program;
  mode = m;
  driver_ = d;
  programDriver_ = program;
  mode_ = info;
  result_ = 0;
  setMode(m);
  return true;
}

void Device::close() {
  mode_ = nullptr;
  graphics_ = false;
  pages_.clear();
}

bool Device::setMode(int m) {
  const ModeInfo *info = FindMode(driver_, m);
  if (!info) {
    result_ = -10;
    return false;
  }
  mode_ = info;
  pages_.assign(static_cast<std::size_t>(info->pages), Surface(info->width, info->height));
  active_ = visual_ = 0;
  graphics_ = true;
  xasp_ = info->xasp;
  yasp_ = 10000;
  defaults();
  touch();
  return true;
}

void Device::resetPalette() {
  palette_ = DefaultPalette(*mode_);
  cgaForeground_ = 15;
  for (int i = 0; i < 256; ++i) {
    if (mode_->model == ColorModel::Dac256) {
      if (i < 16) {
        dac_[static_cast<std::size_t>(i)] = Six(EgaColor(palette_[static_cast<std::size_t>(i)]));
      } else if (i < 32) {
        const auto v = static_cast<std::uint8_t>((i - 16) * 63 / 15);
        dac_[static_cast<std::size_t>(i)] = {v, v, v};
      } else if (i < 248) {
        const int k = i - 32;
        auto c = [](int n) { return static_cast<std::uint8_t>(n * 63 / 5); };
        dac_[static_cast<std::size_t>(i)] = {c(k / 36), c(k / 6 % 6), c(k % 6)};
      } else {
        dac_[static_cast<std::size_t>(i)] = {0, 0, 0};
      }
    } else {
      dac_[static_cast<std::size_t>(i)] =
          Six(mode_->line200 ? Ega200Color(i & 63) : EgaColor(i & 63));
    }
  }
}

void Device::defaults() {
  view_ = page().bounds();
  clip_ = true;
  cp_ = {0, 0};
  resetPalette();
  bkColor_ = 0;
  color_ = maxColor();
  lineStyle_ = 0;
  linePattern_ = 0xFFFF;
  thickness_ = 1;
  writeMode_ = Op::Copy;
  fillStyle_ = 1;
  fillColor_ = maxColor();
  userFill_.fill(0xFF);
  text_ = TextStyle{};
  reportedFont_ = 0;
}

int Device::internalDriver(int driver) const {
  if (driver == -128) // CurrentDriver
    return driver_;
  if (driver > 10 && static_cast<std::size_t>(driver - 11) < userDrivers_.size())
    return EmulatedUserDriver(userDrivers_[static_cast<std::size_t>(driver - 11)]);
  return driver;
}

int Device::installUserDriver(std::string_view name) {
  const std::string base = BaseName(name);
  for (std::size_t i = 0; i < userDrivers_.size(); ++i)
    if (userDrivers_[i] == base)
      return static_cast<int>(i) + 11;
  if (userDrivers_.size() >= 10)
    return -11; // grError: the BGI's table has room for ten
  userDrivers_.push_back(base);
  return static_cast<int>(userDrivers_.size()) + 10;
}

int Device::installUserFont(std::string_view name) {
  const std::string base = BaseName(name);
  for (std::size_t i = 0; i < userFonts_.size(); ++i)
    if (userFonts_[i].first == base)
      return static_cast<int>(i) + 5;
  if (userFonts_.size() >= 16)
    return -11;
  // The font files of TP 7 and Borland C++ map onto the built-in designs; another name has
  // no font behind it, which SetTextStyle reports as grFontNotFound.
  static const std::pair<const char *, int> known[] = {
      {"TRIP", 1}, {"LITT", 2}, {"SANS", 3}, {"GOTH", 4}, {"BOLD", 1},
      {"LCOM", 1}, {"EURO", 3}, {"SIMP", 3}, {"SCRI", 4}, {"TSCR", 4}};
  int design = -1;
  for (const auto &[n, f] : known)
    if (base == n)
      design = f;
  userFonts_.push_back({base, design});
  return static_cast<int>(userFonts_.size()) + 4;
}

// ---- screen, viewport, pages ----

Raster Device::painter() { return Raster(page(), clip_ ? view_ : page().bounds(), mask()); }

void Device::clearDevice() {
  page().fill(0);
  cp_ = {0, 0};
}

void Device::setViewPort(int x1, int y1, int x2, int y2, bool clip) {
  if (x1 < 0 || y1 < 0 || x2 > maxX() || y2 > maxY() || x1 > x2 || y1 > y2) {
    result_ = -11; // grError
    return;
  }
  view_ = {x1, y1, x2, y2};
  clip_ = clip;
  cp_ = {0, 0};
}

void Device::clearViewPort() {
  Raster(page(), view_, mask()).bar(view_, Brush{0, {}});
  cp_ = {0, 0};
}

void Device::setActivePage(int p) {
  if (p >= 0 && p < mode_->pages)
    active_ = p;
}

void Device::setVisualPage(int p) {
  if (p >= 0 && p < mode_->pages)
    visual_ = p;
}

// ---- points and lines ----

void Device::putPixel(int x, int y, int color) {
  const Point p = abs(x, y);
  painter().plot(p.x, p.y, static_cast<std::uint8_t>(color & mask()));
}

int Device::getPixel(int x, int y) const {
  const Point p = abs(x, y);
  return page().get(p.x, p.y);
}

Pen Device::pen(bool forceCopy) const {
  return Pen{static_cast<std::uint8_t>(color_ & mask()), forceCopy ? Op::Copy : writeMode_,
             linePattern_, thickness_ == 3};
}

Brush Device::brush() const {
  Brush b;
  b.color = static_cast<std::uint8_t>(fillColor_ & mask());
  b.pattern = fillStyle_ == 12 ? userFill_ : kFills[static_cast<std::size_t>(fillStyle_)];
  return b;
}

void Device::line(int x1, int y1, int x2, int y2) {
  painter().line(abs(x1, y1), abs(x2, y2), pen());
}

void Device::setWriteMode(int m) {
  // TP 7's rule: XORPut and AndPut draw with xor; CopyPut, OrPut and NotPut copy
  if (m == 1 || m == 3)
    writeMode_ = Op::Xor;
  else if (m == 0 || m == 2 || m == 4)
    writeMode_ = Op::Copy;
}

bool Device::setLineStyle(int style, int pattern, int thickness) {
  if (style < 0 || style > 4 || (thickness != 1 && thickness != 3)) {
    result_ = -11;
    return false;
  }
  lineStyle_ = style;
  linePattern_ = style == 4 ? static_cast<std::uint16_t>(pattern) : kLinePatterns[style];
  thickness_ = thickness;
  return true;
}

void Device::lineSettings(int &style, int &pattern, int &thickness) const {
  style = lineStyle_;
  pattern = linePattern_;
  thickness = thickness_;
}

// ---- figures and fills ----

void Device::rectangle(int x1, int y1, int x2, int y2) {
  if (x1 > x2)
    std::swap(x1, x2);
  if (y1 > y2)
    std::swap(y1, y2);
  Raster r = painter();
  const Pen p = pen();
  if (x1 == x2 || y1 == y2) {
    r.line(abs(x1, y1), abs(x2, y2), p);
    return;
  }
  // each corner once, so that a rectangle drawn twice with xor leaves nothing
  r.line(abs(x1, y1), abs(x2 - 1, y1), p);
  r.line(abs(x1, y1 + 1), abs(x1, y2), p);
  r.line(abs(x2, y1), abs(x2, y2 - 1), p);
  r.line(abs(x1 + 1, y2), abs(x2, y2), p);
}

void Device::bar(int x1, int y1, int x2, int y2) {
  const Point a = abs(x1, y1), b = abs(x2, y2);
  painter().bar({a.x, a.y, b.x, b.y}, brush());
}

void Device::bar3d(int x1, int y1, int x2, int y2, int depth, bool top) {
  if (x1 > x2)
    std::swap(x1, x2);
  if (y1 > y2)
    std::swap(y1, y2);
  const Op saved = writeMode_;
  writeMode_ = Op::Copy;
  bar(x1, y1, x2, y2);
  rectangle(x1, y1, x2, y2);
  Raster r = painter();
  const Pen p = pen(true);
  // the back edges, depth pixels to the right and depth pixels up
  if (top) {
    r.line(abs(x1, y1), abs(x1 + depth, y1 - depth), p);
    r.line(abs(x1 + depth, y1 - depth), abs(x2 + depth, y1 - depth), p);
    r.line(abs(x2 + depth, y1 - depth), abs(x2, y1), p);
  }
  if (depth != 0) {
    r.line(abs(x2 + depth, y1 - depth), abs(x2 + depth, y2 - depth), p);
    r.line(abs(x2 + depth, y2 - depth), abs(x2, y2), p);
  }
  writeMode_ = saved;
}

void Device::drawPoly(const std::vector<Point> &pts) {
  Raster r = painter();
  const Pen p = pen();
  for (const std::vector<Point> &ring : Rings(pts))
    for (std::size_t i = 0; i + 1 < ring.size(); ++i)
      r.line(abs(ring[i].x, ring[i].y), abs(ring[i + 1].x, ring[i + 1].y), p);
}

void Device::fillPoly(const std::vector<Point> &pts) {
  if (pts.size() < 2)
    return;
  // the rings' insides by the even-odd rule (a ring inside another is a hole), then their
  // outlines, each closed
  std::vector<std::vector<Point>> rings = Rings(pts);
  for (std::vector<Point> &ring : rings)
    if (!(ring.back() == ring.front()))
      ring.push_back(ring.front());
  // Raster::polygon takes one closed list: the rings are joined through the first ring's
  // first point, each joining edge passing twice over the same line, which adds nothing to
  // the even-odd count
  std::vector<Point> joined;
  const Point home = abs(rings.front().front().x, rings.front().front().y);
  for (const std::vector<Point> &ring : rings) {
    for (const Point &q : ring)
      joined.push_back(abs(q.x, q.y));
    joined.push_back(home);
  }
  Raster r = painter();
  r.polygon(joined, brush());
  const Pen p = pen();
  for (const std::vector<Point> &ring : rings)
    for (std::size_t i = 0; i + 1 < ring.size(); ++i)
      r.line(abs(ring[i].x, ring[i].y), abs(ring[i + 1].x, ring[i + 1].y), p);
}

bool Device::setFillStyle(int style, int color) {
  if (style < 0 || style > 12) {
    result_ = -11;
    return false;
  }
  fillStyle_ = style;
  fillColor_ = color;
  return true;
}

void Device::setFillPattern(const std::array<std::uint8_t, 8> &pattern, int color) {
  userFill_ = pattern;
  fillStyle_ = 12;
  fillColor_ = color;
}

void Device::fillSettings(int &style, int &color) const {
  style = fillStyle_;
  color = fillColor_;
}

void Device::floodFill(int x, int y, int border) {
  painter().flood(abs(x, y), static_cast<std::uint8_t>(border & mask()), brush());
}

// ---- curves ----

int Device::yRadius(int r) const {
  return yasp_ == 0 ? r : static_cast<int>(static_cast<long long>(r) * xasp_ / yasp_);
}

void Device::setArcCoords(int x, int y, unsigned st, unsigned en, int rx, int ry) {
  const double a = st * std::numbers::pi / 180, b = en * std::numbers::pi / 180;
  arc_ = {x,
          y,
          x + Round(rx * std::cos(a)),
          y - Round(ry * std::sin(a)),
          x + Round(rx * std::cos(b)),
          y - Round(ry * std::sin(b))};
}

void Device::arc(int x, int y, unsigned st, unsigned en, int radius) {
  ellipse(x, y, st, en, radius, yRadius(std::min(radius, kMaxRadius)));
}

void Device::circle(int x, int y, int radius) {
  radius = std::min(radius, kMaxRadius);
  painter().ellipse(abs(x, y), radius, yRadius(radius), ArcRange{},
                    static_cast<std::uint8_t>(color_ & mask()), thickness_ == 3);
}

void Device::ellipse(int x, int y, unsigned st, unsigned en, int rx, int ry) {
  rx = std::min(rx, kMaxRadius);
  ry = std::min(ry, kMaxRadius);
  painter().ellipse(abs(x, y), rx, ry, ArcRange::Normalize(st, en),
                    static_cast<std::uint8_t>(color_ & mask()), thickness_ == 3);
  setArcCoords(x, y, st, en, rx, ry);
}

void Device::fillEllipse(int x, int y, int rx, int ry) {
  rx = std::min(rx, kMaxRadius);
  ry = std::min(ry, kMaxRadius);
  painter().filledEllipse(abs(x, y), rx, ry, brush());
  ellipse(x, y, 0, 360, rx, ry);
}

void Device::pieSlice(int x, int y, unsigned st, unsigned en, int radius) {
  radius = std::min(radius, kMaxRadius);
  sector(x, y, st, en, radius, yRadius(radius));
}

void Device::sector(int x, int y, unsigned st, unsigned en, int rx, int ry) {
  rx = std::min(rx, kMaxRadius);
  ry = std::min(ry, kMaxRadius);
  const ArcRange range = ArcRange::Normalize(st, en);
  Raster r = painter();
  r.filledSector(abs(x, y), rx, ry, range, brush());
  outline(x, y, st, en, rx, ry, !range.full());
}

// The outline of a filled curve: the arc, and (for a slice) both radii, in the drawing
// colour with the line thickness but no pattern or write mode.
void Device::outline(int x, int y, unsigned st, unsigned en, int rx, int ry, bool radii) {
  ellipse(x, y, st, en, rx, ry);
  if (!radii)
    return;
  Pen p = pen(true);
  p.pattern = 0xFFFF;
  Raster r = painter();
  r.line(abs(x, y), abs(arc_.xStart, arc_.yStart), p);
  r.line(abs(x, y), abs(arc_.xEnd, arc_.yEnd), p);
}

void Device::aspectRatio(int &xasp, int &yasp) const {
  xasp = xasp_;
  yasp = yasp_;
}

void Device::setAspectRatio(int xasp, int yasp) {
  xasp_ = xasp;
  yasp_ = yasp;
}

// ---- colours and palette ----

void Device::setBkColor(int c) {
  switch (mode_->model) {
  case ColorModel::Ega16:
  case ColorModel::Ega4:
    if (c < 0 || c > 15)
      return;
    bkColor_ = c; // entry 0 shows the default colour of the colour number given
    palette_[0] = static_cast<std::int8_t>(StandardValue(*mode_, c));
    break;
  case ColorModel::Dac256:
    if (c < 0 || c > 255)
      return;
    bkColor_ = c;
    dac_[0] = c < 16 ? Six(EgaColor(StandardValue(*mode_, c))) : dac_[static_cast<std::size_t>(c)];
    break;
  case ColorModel::Cga4:
    if (c < 0 || c > 15)
      return;
    bkColor_ = c;
    palette_[0] = static_cast<std::int8_t>(c);
    break;
  case ColorModel::Cga2:
    // 640-dot CGA modes have a black background; the colour register sets the foreground
    if (c < 0 || c > 15)
      return;
    bkColor_ = c;
    if (c != 0)
      cgaForeground_ = c;
    break;
  case ColorModel::Mono2:
    bkColor_ = c;
    break;
  }
}

bool Device::setPalette(int index, int value) {
  const int size = PaletteSize(*mode_);
  bool ok = index >= 0 && index < size;
  switch (mode_->model) {
  case ColorModel::Ega16:
  case ColorModel::Ega4:
    if (ok)
      palette_[static_cast<std::size_t>(index)] = static_cast<std::int8_t>(value & 63);
    break;
  case ColorModel::Dac256:
    if (ok)
      dac_[static_cast<std::size_t>(index)] = Six(EgaColor(value & 63));
    break;
  case ColorModel::Cga4:
    ok = index == 0; // only the background can be chosen; 1..3 are the mode's
    if (ok)
      palette_[0] = static_cast<std::int8_t>(value & 15);
    break;
  case ColorModel::Cga2:
    ok = index == 1;
    if (ok)
      cgaForeground_ = value & 15;
    break;
  case ColorModel::Mono2:
    ok = false;
    break;
  }
  if (!ok)
    result_ = -11;
  return ok;
}

bool Device::setRGBPalette(int index, int r, int g, int b) {
  if (!HasDac(driver_) || index < 0 || index > 255) {
    result_ = -11;
    return false;
  }
  // the DAC takes the six most significant bits of each value's low byte
  dac_[static_cast<std::size_t>(index)] = {static_cast<std::uint8_t>((r & 0xFF) >> 2),
                                           static_cast<std::uint8_t>((g & 0xFF) >> 2),
                                           static_cast<std::uint8_t>((b & 0xFF) >> 2)};
  return true;
}

Frame Device::frame() const {
  Frame f;
  const Surface &s = pages_[static_cast<std::size_t>(visual_)];
  f.width = s.width();
  f.height = s.height();
  f.pixels = s.pixels();
  f.colorCount = mode_->colors;
  for (int v = 0; v < mode_->colors; ++v) {
    Rgb c;
    const auto idx = static_cast<std::size_t>(v & 15);
    switch (mode_->model) {
    case ColorModel::Ega16:
      if (HasDac(driver_)) {
        const auto &d = dac_[static_cast<std::size_t>(palette_[idx] & 63)];
        c = DacColor(d[0], d[1], d[2]);
      } else {
        c = mode_->line200 ? Ega200Color(palette_[idx]) : EgaColor(palette_[idx]);
      }
      break;
    case ColorModel::Ega4:
      c = EgaColor(palette_[idx]);
      break;
    case ColorModel::Cga4:
      c = v == 0 ? CgaColor(palette_[0])
                 : CgaColor(CgaPaletteColors(mode_->cgaPalette)[static_cast<std::size_t>(v - 1)]);
      break;
    case ColorModel::Cga2:
      c = v == 0 ? Rgb{} : CgaColor(cgaForeground_);
      break;
    case ColorModel::Mono2:
      c = v == 0 ? Rgb{} : Rgb{0xFF, 0xFF, 0xFF};
      break;
    case ColorModel::Dac256: {
      const auto &d = dac_[static_cast<std::size_t>(v)];
      c = DacColor(d[0], d[1], d[2]);
      break;
    }
    }
    f.colors[static_cast<std::size_t>(v)] = c;
  }
  return f;
}

// ---- images ----
// An image is TP's header (width - 1 and height - 1 as words) and the rows: for 16 colours
// four bit planes of (width + 7) div 8 bytes each (plane 0 first, bit 7 leftmost), for 4
// colours two bits a pixel, for 2 colours one, for 256 one byte; then a reserved word.

namespace {

int RowBytes(int colors, int w) {
  switch (colors) {
  case 16:
    return 4 * ((w + 7) / 8);
  case 4:
    return (w + 3) / 4;
  case 2:
    return (w + 7) / 8;
  default:
    return w;
  }
}

} // namespace

long Device::imageSize(int x1, int y1, int x2, int y2) const {
  const int w = std::abs(x2 - x1) + 1, h = std::abs(y2 - y1) + 1;
  return 6 + static_cast<long>(RowBytes(mode_->colors, w)) * h;
}

void Device::getImage(int x1, int y1, int x2, int y2, std::uint8_t *buf) const {
  if (x1 > x2)
    std::swap(x1, x2);
  if (y1 > y2)
    std::swap(y1, y2);
  const int w = x2 - x1 + 1, h = y2 - y1 + 1, colors = mode_->colors;
  buf[0] = static_cast<std::uint8_t>((w - 1) & 0xFF);
  buf[1] = static_cast<std::uint8_t>((w - 1) >> 8);
  buf[2] = static_cast<std::uint8_t>((h - 1) & 0xFF);
  buf[3] = static_cast<std::uint8_t>((h - 1) >> 8);
  const int rb = RowBytes(colors, w);
  std::uint8_t *out = buf + 4;
  for (int j = 0; j < h; ++j, out += rb) {
    std::fill(out, out + rb, 0);
    for (int i = 0; i < w; ++i) {
      const Point p = abs(x1 + i, y1 + j);
      const int v = page().get(p.x, p.y);
      switch (colors) {
      case 16: {
        const int plane = (w + 7) / 8;
        for (int k = 0; k < 4; ++k)
          if (v & (1 << k))
            out[k * plane + i / 8] |= static_cast<std::uint8_t>(0x80 >> (i % 8));
        break;
      }
      case 4:
        out[i / 4] |= static_cast<std::uint8_t>((v & 3) << (6 - 2 * (i % 4)));
        break;
      case 2:
        if (v & 1)
          out[i / 8] |= static_cast<std::uint8_t>(0x80 >> (i % 8));
        break;
      default:
        out[i] = static_cast<std::uint8_t>(v);
      }
    }
  }
  out[0] = out[1] = 0;
}

void Device::putImage(int x, int y, const std::uint8_t *buf, int op) {
  const int w = (buf[0] | buf[1] << 8) + 1, h = (buf[2] | buf[3] << 8) + 1;
  const int colors = mode_->colors, rb = RowBytes(colors, w);
  const Op o = op >= 0 && op <= 4 ? static_cast<Op>(op) : Op::Copy;
  Raster r = painter();
  // only the rows and columns that can land in the clipping rectangle are read
  const Point at = abs(x, y);
  const Rect &c = r.clip();
  const int j0 = std::max(0, c.y1 - at.y), j1 = std::min(h - 1, c.y2 - at.y);
  const int i0 = std::max(0, c.x1 - at.x), i1 = std::min(w - 1, c.x2 - at.x);
  const std::uint8_t *in = buf + 4 + static_cast<long>(rb) * std::max(j0, 0);
  for (int j = j0; j <= j1; ++j, in += rb)
    for (int i = i0; i <= i1; ++i) {
      int v = 0;
      switch (colors) {
      case 16: {
        const int plane = (w + 7) / 8;
        for (int k = 0; k < 4; ++k)
          if (in[k * plane + i / 8] & (0x80 >> (i % 8)))
            v |= 1 << k;
        break;
      }
      case 4:
        v = (in[i / 4] >> (6 - 2 * (i % 4))) & 3;
        break;
      case 2:
        v = (in[i / 8] >> (7 - i % 8)) & 1;
        break;
      default:
        v = in[i];
      }
      const Point p = abs(x + i, y + j);
      r.plot(p.x, p.y, static_cast<std::uint8_t>(v), o);
    }
}

// ---- text ----

bool Device::setTextJustify(int horiz, int vert) {
  if (horiz < 0 || horiz > 2 || vert < 0 || vert > 2) {
    result_ = -11;
    return false;
  }
  text_.horiz = horiz;
  text_.vert = vert;
  return true;
}

int Device::fontOf(int font) const {
  if (font >= 0 && font <= 4)
    return font;
  const int i = font - 5;
  if (i >= 0 && static_cast<std::size_t>(i) < userFonts_.size())
    return userFonts_[static_cast<std::size_t>(i)].second;
  return -2;
}

int Device::setTextStyle(int font, int direction, int size) {
  const int design = fontOf(font);
  if (design == -2) {
    result_ = -14; // grInvalidFontNum
    return result_;
  }
  text_.vertical = direction == 1;
  text_.size = font == 0 ? std::clamp(size, 1, 10) : std::min(size, 10);
  if (design == -1) {
    fontFile_ = userFonts_[static_cast<std::size_t>(font - 5)].first + ".CHR";
    text_.font = 0; // the font file is not there: the default font stays
    text_.size = std::clamp(size, 1, 10);
    reportedFont_ = 0;
    result_ = -8; // grFontNotFound
    return result_;
  }
  text_.font = design;
  reportedFont_ = font;
  return 0;
}

void Device::setUserCharSize(int mx, int dx, int my, int dy) {
  text_.multX = mx;
  text_.divX = dx;
  text_.multY = my;
  text_.divY = dy;
  if (text_.font != 0)
    text_.size = 0; // UserCharSize
}

int Device::textWidth(std::string_view s) const { return TextWidthOf(text_, s); }
int Device::textHeight() const { return TextHeightOf(text_); }

void Device::outTextXY(int x, int y, std::string_view s) {
  Raster r = painter();
  DrawText(r, abs(x, y), text_, s, static_cast<std::uint8_t>(color_ & mask()));
}

void Device::outText(std::string_view s) {
  outTextXY(cp_.x, cp_.y, s);
  // only horizontal, left-justified text moves the current pointer
  if (!text_.vertical && text_.horiz == 0)
    cp_.x += textWidth(s);
}

} // namespace graph::detail
