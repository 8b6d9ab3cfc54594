// Turbo Pascal's Graph unit, the Borland Graphics Interface (`uses Graph` -> namespace graph).
//
// The declarations of runtime/units/graph.pas in C++: roopc reads that file for what the unit
// declares and includes this header instead of translating it. The bodies are in the Graph
// archive (libroopl_graph.a, runtime/src/graph/), which only programs using Graph link.
//
// Drawing goes into an indexed-colour framebuffer per page of the chosen driver and mode
// (Detect gives VGA 640x480, 16 colours); ROOPL_GRAPH says what becomes of the visible page:
// a PNG file (at CloseGraph, at the end of the program and at every wait for the keyboard) or
// a live window. The rules of what is drawn: docs/graph.md.
#pragma once

#include <roopl/rt/array.hpp>
#include <roopl/rt/packed.hpp>
#include <roopl/rt/string.hpp>
#include <roopl/rt/types.hpp>
#include <roopl/rt/untyped.hpp>

namespace graph {

// GraphResult's codes.
inline constexpr pas::integer grOk = 0, grNoInitGraph = -1, grNotDetected = -2,
                              grFileNotFound = -3, grInvalidDriver = -4, grNoLoadMem = -5,
                              grNoScanMem = -6, grNoFloodMem = -7, grFontNotFound = -8,
                              grNoFontMem = -9, grInvalidMode = -10, grError = -11,
                              grIOerror = -12, grInvalidFont = -13, grInvalidFontNum = -14;

// Drivers.
inline constexpr pas::integer CurrentDriver = -128, Detect = 0, CGA = 1, MCGA = 2, EGA = 3,
                              EGA64 = 4, EGAMono = 5, IBM8514 = 6, HercMono = 7, ATT400 = 8,
                              VGA = 9, PC3270 = 10;

// Modes of each driver.
inline constexpr pas::integer CGAC0 = 0, CGAC1 = 1, CGAC2 = 2, CGAC3 = 3, CGAHi = 4;
inline constexpr pas::integer MCGAC0 = 0, MCGAC1 = 1, MCGAC2 = 2, MCGAC3 = 3, MCGAMed = 4,
                              MCGAHi = 5;
inline constexpr pas::integer EGALo = 0, EGAHi = 1, EGA64Lo = 0, EGA64Hi = 1, EGAMonoHi = 3;
inline constexpr pas::integer HercMonoHi = 0;
inline constexpr pas::integer ATT400C0 = 0, ATT400C1 = 1, ATT400C2 = 2, ATT400C3 = 3,
                              ATT400Med = 4, ATT400Hi = 5;
inline constexpr pas::integer VGALo = 0, VGAMed = 1, VGAHi = 2;
inline constexpr pas::integer PC3270Hi = 0, IBM8514LO = 0, IBM8514HI = 1;

// Colours.
inline constexpr pas::integer Black = 0, Blue = 1, Green = 2, Cyan = 3, Red = 4, Magenta = 5,
                              Brown = 6, LightGray = 7, DarkGray = 8, LightBlue = 9,
                              LightGreen = 10, LightCyan = 11, LightRed = 12,
                              LightMagenta = 13, Yellow = 14, White = 15;
inline constexpr pas::integer EGABlack = 0, EGABlue = 1, EGAGreen = 2, EGACyan = 3, EGARed = 4,
                              EGAMagenta = 5, EGABrown = 20, EGALightgray = 7,
                              EGADarkgray = 56, EGALightblue = 57, EGALightgreen = 58,
                              EGALightcyan = 59, EGALightred = 60, EGALightmagenta = 61,
                              EGAYellow = 62, EGAWhite = 63;

// Lines.
inline constexpr pas::integer SolidLn = 0, DottedLn = 1, CenterLn = 2, DashedLn = 3,
                              UserBitLn = 4, NormWidth = 1, ThickWidth = 3;

// Text.
inline constexpr pas::integer DefaultFont = 0, TriplexFont = 1, SmallFont = 2,
                              SansSerifFont = 3, GothicFont = 4, HorizDir = 0, VertDir = 1,
                              UserCharSize = 0;
inline constexpr pas::integer LeftText = 0, CenterText = 1, RightText = 2, BottomText = 0,
                              TopText = 2;

inline constexpr bool ClipOn = true, ClipOff = false, TopOn = true, TopOff = false;

// Fill styles.
inline constexpr pas::integer EmptyFill = 0, SolidFill = 1, LineFill = 2, LtSlashFill = 3,
                              SlashFill = 4, BkSlashFill = 5, LtBkSlashFill = 6,
                              HatchFill = 7, XHatchFill = 8, InterleaveFill = 9,
                              WideDotFill = 10, CloseDotFill = 11, UserFill = 12;

// PutImage's operations and SetWriteMode's modes.
inline constexpr pas::integer NormalPut = 0, CopyPut = 0, XORPut = 1, OrPut = 2, AndPut = 3,
                              NotPut = 4;

inline constexpr pas::integer MaxColors = 15;

// The records have TP's packed layout, as roopc gives records a program declares
// (docs/codegen.md, "Data layout"): multi-byte fields are pas::Packed (alignment 1), so
// SizeOf is TP's (ViewPortType 9 bytes) and a field goes to a var parameter as any record's.
struct PaletteType {
  pas::byte Size;
  pas::Array<pas::shortint, 0, 15> Colors;
};
struct LineSettingsType {
  pas::Packed<pas::word> LineStyle;
  pas::Packed<pas::word> Pattern;
  pas::Packed<pas::word> Thickness;
};
struct TextSettingsType {
  pas::Packed<pas::word> Font;
  pas::Packed<pas::word> Direction;
  pas::Packed<pas::word> CharSize;
  pas::Packed<pas::word> Horiz;
  pas::Packed<pas::word> Vert;
};
struct FillSettingsType {
  pas::Packed<pas::word> Pattern;
  pas::Packed<pas::word> Color;
};
using FillPatternType = pas::Array<pas::byte, 1, 8>;
struct PointType {
  pas::Packed<pas::integer> X, Y;
};
struct ViewPortType {
  pas::Packed<pas::integer> X1, Y1, X2, Y2;
  bool Clip;
};
struct ArcCoordsType {
  pas::Packed<pas::integer> X, Y;
  pas::Packed<pas::integer> XStart, YStart;
  pas::Packed<pas::integer> XEnd, YEnd;
};

static_assert(sizeof(ViewPortType) == 9 && sizeof(PaletteType) == 17 &&
                  sizeof(ArcCoordsType) == 12 && sizeof(TextSettingsType) == 10,
              "the Graph unit's records have TP's sizes");

/// TP's heap hooks of the unit; kept for programs that set them, never called.
extern void *GraphGetMemPtr;
extern void *GraphFreeMemPtr;

// Errors.
pas::string GraphErrorMsg(pas::integer ErrorCode);
pas::integer GraphResult();

// Detection, initialisation, modes.
void DetectGraph(pas::integer &GraphDriver, pas::integer &GraphMode);
pas::string GetDriverName();
void InitGraph(pas::integer &GraphDriver, pas::integer &GraphMode, pas::StrArg PathToDriver);
pas::integer RegisterBGIfont(void *Font);
pas::integer RegisterBGIdriver(void *Driver);
pas::integer InstallUserDriver(pas::StrArg DriverFileName, void *AutoDetectPtr);
pas::integer InstallUserFont(pas::StrArg FontFileName);
void SetGraphBufSize(pas::word BufSize);
pas::integer GetMaxMode();
void GetModeRange(pas::integer GraphDriver, pas::integer &LoMode, pas::integer &HiMode);
pas::string GetModeName(pas::integer GraphMode);
void SetGraphMode(pas::integer Mode);
pas::integer GetGraphMode();
void GraphDefaults();
void RestoreCrtMode();
void CloseGraph();
pas::integer GetX();
pas::integer GetY();
pas::integer GetMaxX();
pas::integer GetMaxY();

// Screen, viewport, pages.
void ClearDevice();
void SetViewPort(pas::integer X1, pas::integer Y1, pas::integer X2, pas::integer Y2, bool Clip);
void GetViewSettings(ViewPortType &ViewPort);
void ClearViewPort();
void SetVisualPage(pas::word Page);
void SetActivePage(pas::word Page);

// Points.
void PutPixel(pas::integer X, pas::integer Y, pas::word Pixel);
pas::word GetPixel(pas::integer X, pas::integer Y);

// Lines and the current pointer.
void SetWriteMode(pas::integer WriteMode);
void LineTo(pas::integer X, pas::integer Y);
void LineRel(pas::integer Dx, pas::integer Dy);
void MoveTo(pas::integer X, pas::integer Y);
void MoveRel(pas::integer Dx, pas::integer Dy);
void Line(pas::integer X1, pas::integer Y1, pas::integer X2, pas::integer Y2);
void GetLineSettings(LineSettingsType &LineInfo);
void SetLineStyle(pas::word LineStyle, pas::word Pattern, pas::word Thickness);

// Polygons, fills, figures.
void Rectangle(pas::integer X1, pas::integer Y1, pas::integer X2, pas::integer Y2);
void Bar(pas::integer X1, pas::integer Y1, pas::integer X2, pas::integer Y2);
void Bar3D(pas::integer X1, pas::integer Y1, pas::integer X2, pas::integer Y2, pas::word Depth,
           bool Top);
void DrawPoly(pas::word NumPoints, pas::Untyped PolyPoints);
void FillPoly(pas::word NumPoints, pas::Untyped PolyPoints);
void GetFillSettings(FillSettingsType &FillInfo);
void GetFillPattern(FillPatternType &FillPattern);
void SetFillStyle(pas::word Pattern, pas::word Color);
void SetFillPattern(FillPatternType Pattern, pas::word Color);
void FloodFill(pas::integer X, pas::integer Y, pas::word Border);

// Arcs, circles, curves.
void Arc(pas::integer X, pas::integer Y, pas::word StAngle, pas::word EndAngle,
         pas::word Radius);
void GetArcCoords(ArcCoordsType &ArcCoords);
void Circle(pas::integer X, pas::integer Y, pas::word Radius);
void Ellipse(pas::integer X, pas::integer Y, pas::word StAngle, pas::word EndAngle,
             pas::word XRadius, pas::word YRadius);
void FillEllipse(pas::integer X, pas::integer Y, pas::word XRadius, pas::word YRadius);
void GetAspectRatio(pas::word &Xasp, pas::word &Yasp);
void SetAspectRatio(pas::word Xasp, pas::word Yasp);
void PieSlice(pas::integer X, pas::integer Y, pas::word StAngle, pas::word EndAngle,
              pas::word Radius);
void Sector(pas::integer X, pas::integer Y, pas::word StAngle, pas::word EndAngle,
            pas::word XRadius, pas::word YRadius);

// Colour and palette.
void SetBkColor(pas::word ColorNum);
void SetColor(pas::word Color);
pas::word GetBkColor();
pas::word GetColor();
void SetAllPalette(pas::Untyped Palette);
void SetPalette(pas::word ColorNum, pas::shortint Color);
void GetPalette(PaletteType &Palette);
pas::integer GetPaletteSize();
void GetDefaultPalette(PaletteType &Palette);
pas::word GetMaxColor();
void SetRGBPalette(pas::integer ColorNum, pas::integer RedValue, pas::integer GreenValue,
                   pas::integer BlueValue);

// Bit images.
pas::word ImageSize(pas::integer X1, pas::integer Y1, pas::integer X2, pas::integer Y2);
void GetImage(pas::integer X1, pas::integer Y1, pas::integer X2, pas::integer Y2,
              pas::Untyped BitMap);
void PutImage(pas::integer X, pas::integer Y, pas::Untyped BitMap, pas::word BitBlt);

// Text.
void GetTextSettings(TextSettingsType &TextInfo);
void OutText(pas::StrArg TextString);
void OutTextXY(pas::integer X, pas::integer Y, pas::StrArg TextString);
void SetTextJustify(pas::word Horiz, pas::word Vert);
void SetTextStyle(pas::word Font, pas::word Direction, pas::word CharSize);
void SetUserCharSize(pas::word MultX, pas::word DivX, pas::word MultY, pas::word DivY);
pas::word TextHeight(pas::StrArg TextString);
pas::word TextWidth(pas::StrArg TextString);

} // namespace graph
