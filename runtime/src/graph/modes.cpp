// The drivers and modes of the Graph unit and their colours (modes.hpp). Resolutions, colour
// counts and page counts are TP 7's (its Graph interface names them); mode names and aspect
// ratios are those TP 7's drivers report as Free Pascal's TP-compatible Graph unit records
// them where it has the mode, and derived from a 4:3 screen where it has not (docs/graph.md).
#include "modes.hpp"

namespace graph::detail {

namespace {

using CM = ColorModel;

// clang-format off
constexpr ModeInfo kModes[] = {
  // driver mode  w     h    col pages xasp   model      cga 200   name
  {1, 0,  320,  200,   4, 1,  8333, CM::Cga4,   0, false, "320 x 200 CGA C0"},
  {1, 1,  320,  200,   4, 1,  8333, CM::Cga4,   1, false, "320 x 200 CGA C1"},
  {1, 2,  320,  200,   4, 1,  8333, CM::Cga4,   2, false, "320 x 200 CGA C2"},
  {1, 3,  320,  200,   4, 1,  8333, CM::Cga4,   3, false, "320 x 200 CGA C3"},
  {1, 4,  640,  200,   2, 1,  4167, CM::Cga2,   0, false, "640 x 200 CGA"},
  {2, 0,  320,  200,   4, 1,  8333, CM::Cga4,   0, false, "320 x 200 CGA C0"},
  {2, 1,  320,  200,   4, 1,  8333, CM::Cga4,   1, false, "320 x 200 CGA C1"},
  {2, 2,  320,  200,   4, 1,  8333, CM::Cga4,   2, false, "320 x 200 CGA C2"},
  {2, 3,  320,  200,   4, 1,  8333, CM::Cga4,   3, false, "320 x 200 CGA C3"},
  {2, 4,  640,  200,   2, 1,  4167, CM::Cga2,   0, false, "640 x 200 CGA"},
  {2, 5,  640,  480,   2, 1, 10000, CM::Cga2,   0, false, "640 x 480 MCGA"},
  {3, 0,  640,  200,  16, 4,  4500, CM::Ega16,  0, true,  "640 x 200 EGA"},
  {3, 1,  640,  350,  16, 2,  7750, CM::Ega16,  0, false, "640 x 350 EGA"},
  {4, 0,  640,  200,  16, 1,  4500, CM::Ega16,  0, true,  "640 x 200 EGA"},
  {4, 1,  640,  350,   4, 1,  7750, CM::Ega4,   0, false, "640 x 350 EGA"},
  {5, 3,  640,  350,   2, 1,  7750, CM::Mono2,  0, false, "640 x 350 EGA"},
  {6, 0,  640,  480, 256, 1, 10000, CM::Dac256, 0, false, "640 x 480 IBM8514"},
  {6, 1, 1024,  768, 256, 1, 10000, CM::Dac256, 0, false, "1024 x 768 IBM8514"},
  {7, 0,  720,  348,   2, 2,  7500, CM::Mono2,  0, false, "720 x 348 HERCULES"},
  {8, 0,  320,  200,   4, 1,  8333, CM::Cga4,   0, false, "320 x 200 ATT C0"},
  {8, 1,  320,  200,   4, 1,  8333, CM::Cga4,   1, false, "320 x 200 ATT C1"},
  {8, 2,  320,  200,   4, 1,  8333, CM::Cga4,   2, false, "320 x 200 ATT C2"},
  {8, 3,  320,  200,   4, 1,  8333, CM::Cga4,   3, false, "320 x 200 ATT C3"},
  {8, 4,  640,  200,   2, 1,  4167, CM::Cga2,   0, false, "640 x 200 ATT"},
  {8, 5,  640,  400,   2, 1,  8333, CM::Cga2,   0, false, "640 x 400 ATT"},
  {9, 0,  640,  200,  16, 4,  4500, CM::Ega16,  0, true,  "640 x 200 EGA"},
  {9, 1,  640,  350,  16, 2,  7750, CM::Ega16,  0, false, "640 x 350 EGA"},
  {9, 2,  640,  480,  16, 1, 10000, CM::Ega16,  0, false, "640 x 480 VGA"},
  {10, 0, 720,  350,   2, 1,  7500, CM::Mono2,  0, false, "720 x 350 PC3270"},
  // SVGA256.BGI, the most used third-party driver, installed with InstallUserDriver
  {kSvga256, 0,  320, 200, 256, 1,  8333, CM::Dac256, 0, false, "320 x 200 x 256"},
  {kSvga256, 1,  640, 400, 256, 1,  8333, CM::Dac256, 0, false, "640 x 400 x 256"},
  {kSvga256, 2,  640, 480, 256, 1, 10000, CM::Dac256, 0, false, "640 x 480 x 256"},
  {kSvga256, 3,  800, 600, 256, 1, 10000, CM::Dac256, 0, false, "800 x 600 x 256"},
  {kSvga256, 4, 1024, 768, 256, 1, 10000, CM::Dac256, 0, false, "1024 x 768 x 256"},
};
// clang-format on

} // namespace

const ModeInfo *FindMode(int driver, int mode) {
  for (const ModeInfo &m : kModes)
    if (m.driver == driver && m.mode == mode)
      return &m;
  return nullptr;
}

bool ModeRange(int driver, int &lo, int &hi) {
  bool any = false;
  for (const ModeInfo &m : kModes) {
    if (m.driver != driver)
      continue;
    if (!any || m.mode < lo)
      lo = m.mode;
    if (!any || m.mode > hi)
      hi = m.mode;
    any = true;
  }
  return any;
}

const char *DriverName(int driver) {
  switch (driver) {
  case 1:
  case 2:
    return "CGA";
  case 3:
  case 4:
  case 5:
  case 9:
    return "EGAVGA";
  case 6:
    return "IBM8514";
  case 7:
    return "HERC";
  case 8:
    return "ATT";
  case 10:
    return "PC3270";
  case kSvga256:
    return "SVGA256";
  default:
    return "";
  }
}

bool HasDac(int driver) { return driver == 9 || driver == 6 || driver == kSvga256; }

int EmulatedUserDriver(const std::string &name) { return name == "SVGA256" ? kSvga256 : -1; }

Rgb EgaColor(int v) {
  auto c = [&](int hi, int lo) {
    return static_cast<std::uint8_t>(((v >> hi) & 1) * 0xAA + ((v >> lo) & 1) * 0x55);
  };
  return {c(2, 5), c(1, 4), c(0, 3)};
}

Rgb CgaColor(int v) {
  const int i = (v >> 3) & 1;
  auto c = [&](int bit) {
    return static_cast<std::uint8_t>(((v >> bit) & 1) * 0xAA + i * 0x55);
  };
  Rgb rgb{c(2), c(1), c(0)};
  if ((v & 15) == 6)
    rgb.g = 0x55; // the monitor shows dark yellow as brown
  return rgb;
}

Rgb Ega200Color(int v) { return CgaColor((v & 7) | ((v >> 1) & 8)); }

Rgb DacColor(std::uint8_t r6, std::uint8_t g6, std::uint8_t b6) {
  auto c = [](std::uint8_t v) {
    v &= 63;
    return static_cast<std::uint8_t>((v << 2) | (v >> 4));
  };
  return {c(r6), c(g6), c(b6)};
}

std::array<std::int8_t, 16> DefaultPalette(const ModeInfo &m) {
  std::array<std::int8_t, 16> p{};
  switch (m.model) {
  case ColorModel::Ega16:
  case ColorModel::Dac256:
    for (int i = 0; i < 16; ++i)
      p[i] = static_cast<std::int8_t>(m.line200 ? (i < 8 ? i : i + 8)
                                                : (i == 6 ? 20 : i < 8 ? i : i + 48));
    break;
  case ColorModel::Ega4: // like the CGA's palette 1: light cyan, light magenta, white
    p = {0, 59, 61, 63};
    break;
  case ColorModel::Cga4: {
    const std::array<int, 3> c = CgaPaletteColors(m.cgaPalette);
    p = {0, static_cast<std::int8_t>(c[0]), static_cast<std::int8_t>(c[1]),
         static_cast<std::int8_t>(c[2])};
    break;
  }
  case ColorModel::Cga2:
  case ColorModel::Mono2:
    p = {0, 15};
    break;
  }
  return p;
}

int PaletteSize(const ModeInfo &m) {
  switch (m.model) {
  case ColorModel::Ega16:
    return 16;
  case ColorModel::Ega4:
  case ColorModel::Cga4:
    return 4;
  case ColorModel::Cga2:
  case ColorModel::Mono2:
    return 2;
  case ColorModel::Dac256:
    return 256;
  }
  return 16;
}

std::array<int, 3> CgaPaletteColors(int palette) {
  switch (palette & 3) {
  case 0:
    return {10, 12, 14}; // LightGreen, LightRed, Yellow
  case 1:
    return {11, 13, 15}; // LightCyan, LightMagenta, White
  case 2:
    return {2, 4, 6}; // Green, Red, Brown
  default:
    return {3, 5, 7}; // Cyan, Magenta, LightGray
  }
}

} // namespace graph::detail
