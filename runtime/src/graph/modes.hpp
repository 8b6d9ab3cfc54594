// The drivers and modes of TP 7's Graph unit (CGA, MCGA, EGA, EGA64, EGAMono, IBM8514,
// HercMono, ATT400, VGA, PC3270), each with its resolution, colours, pages, aspect ratio,
// name and colour system, and the colour systems' palettes and RGB colours.
#pragma once

#include <array>
#include <cstdint>
#include <string>

namespace graph::detail {

/// How a mode turns pixel values into colours.
enum class ColorModel : std::uint8_t {
  Ega16, // 16 palette registers of 6-bit EGA colours (through the DAC on the VGA driver)
  Ega4,  // EGA64Hi: 4 palette registers of EGA colours
  Cga4,  // 320x200 CGA-style: 0 = the background colour (any of 16), 1..3 the mode's palette
  Cga2,  // 640x200 CGA-style, MCGAHi, ATT400: 0 black, 1 the colour SetBkColor chose
  Mono2, // monochrome monitors: 0 black, 1 white
  Dac256 // IBM8514: 256 DAC registers
};

struct ModeInfo {
  int driver, mode;
  int width, height;
  int colors; // GetMaxColor + 1
  int pages;
  int xasp; // GetAspectRatio's Xasp (Yasp is 10000)
  ColorModel model;
  int cgaPalette;   // Cga4: C0..C3
  bool line200;     // a 200-line 16-colour mode: colours decode as the CGA's (bit 4 intensity)
  const char *name; // GetModeName
};

/// The internal number of a user driver the unit emulates (InstallUserDriver), not one a
/// program sees: SVGA256.BGI's 256-colour modes 0..4 (320x200 .. 1024x768).
inline constexpr int kSvga256 = 100;
/// The emulated driver of a user driver's file name (upper case, no extension), or -1.
int EmulatedUserDriver(const std::string &name);

/// The mode of `driver` numbered `mode`, or null.
const ModeInfo *FindMode(int driver, int mode);
/// The modes a driver has (GetModeRange); false for no such driver.
bool ModeRange(int driver, int &lo, int &hi);
/// GetDriverName of a driver: the name of its .BGI file.
const char *DriverName(int driver);
/// Whether the driver has a DAC that SetRGBPalette loads (VGA, IBM8514).
bool HasDac(int driver);

struct Rgb {
  std::uint8_t r = 0, g = 0, b = 0;
  bool operator==(const Rgb &) const = default;
};
/// A 6-bit EGA colour (rgbRGB: bits 0-2 blue, green, red at 2/3, bits 3-5 at 1/3).
Rgb EgaColor(int value);
/// One of the 16 CGA colours (IRGB, bit 3 intensity; colour 6 is brown, not dark yellow).
Rgb CgaColor(int value);
/// A palette value of a 200-line EGA/VGA mode: the monitor reads bits 0-2 and 4 as IRGB.
Rgb Ega200Color(int value);
/// A 6-bit-per-component DAC register as 8-bit colour.
Rgb DacColor(std::uint8_t r6, std::uint8_t g6, std::uint8_t b6);

/// The default palette registers of a mode (GetDefaultPalette), entries beyond its size 0.
std::array<std::int8_t, 16> DefaultPalette(const ModeInfo &m);
/// The number of palette entries (GetPaletteSize).
int PaletteSize(const ModeInfo &m);
/// The fixed colours 1..3 of the Cga4 palettes C0..C3, as CGA colour numbers.
std::array<int, 3> CgaPaletteColors(int palette);

} // namespace graph::detail
