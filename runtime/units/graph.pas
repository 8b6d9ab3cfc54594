{ The Graph unit's interface for roopc: what `uses Graph` declares, Turbo Pascal 7's Borland
  Graphics Interface. Its C++ is in the Graph archive of the runtime
  (runtime/include/roopl/units/graph.hpp, runtime/src/graph/, namespace graph), so roopc reads
  this file for the declarations and includes that header instead of translating it; only a
  program that uses Graph links the archive (libroopl_graph.a). What is drawn and how it is
  saved or shown (ROOPL_GRAPH): docs/graph.md. }
unit Graph;

interface

const
  { GraphResult error return codes }
  grOk = 0;
  grNoInitGraph = -1;
  grNotDetected = -2;
  grFileNotFound = -3;
  grInvalidDriver = -4;
  grNoLoadMem = -5;
  grNoScanMem = -6;
  grNoFloodMem = -7;
  grFontNotFound = -8;
  grNoFontMem = -9;
  grInvalidMode = -10;
  grError = -11;
  grIOerror = -12;
  grInvalidFont = -13;
  grInvalidFontNum = -14;

  { graphics drivers }
  CurrentDriver = -128;
  Detect = 0;
  CGA = 1;
  MCGA = 2;
  EGA = 3;
  EGA64 = 4;
  EGAMono = 5;
  IBM8514 = 6;
  HercMono = 7;
  ATT400 = 8;
  VGA = 9;
  PC3270 = 10;

  { graphics modes of each driver }
  CGAC0 = 0; CGAC1 = 1; CGAC2 = 2; CGAC3 = 3; CGAHi = 4;
  MCGAC0 = 0; MCGAC1 = 1; MCGAC2 = 2; MCGAC3 = 3; MCGAMed = 4; MCGAHi = 5;
  EGALo = 0; EGAHi = 1;
  EGA64Lo = 0; EGA64Hi = 1;
  EGAMonoHi = 3;
  HercMonoHi = 0;
  ATT400C0 = 0; ATT400C1 = 1; ATT400C2 = 2; ATT400C3 = 3; ATT400Med = 4; ATT400Hi = 5;
  VGALo = 0; VGAMed = 1; VGAHi = 2;
  PC3270Hi = 0;
  IBM8514LO = 0; IBM8514HI = 1;

  { colours for SetPalette and SetAllPalette }
  Black = 0; Blue = 1; Green = 2; Cyan = 3; Red = 4; Magenta = 5; Brown = 6;
  LightGray = 7; DarkGray = 8; LightBlue = 9; LightGreen = 10; LightCyan = 11;
  LightRed = 12; LightMagenta = 13; Yellow = 14; White = 15;

  { the EGA colours (the default palette's values) for SetPalette on the IBM 8514 }
  EGABlack = 0; EGABlue = 1; EGAGreen = 2; EGACyan = 3; EGARed = 4; EGAMagenta = 5;
  EGABrown = 20; EGALightgray = 7; EGADarkgray = 56; EGALightblue = 57;
  EGALightgreen = 58; EGALightcyan = 59; EGALightred = 60; EGALightmagenta = 61;
  EGAYellow = 62; EGAWhite = 63;

  { line styles and widths for SetLineStyle and GetLineSettings }
  SolidLn = 0; DottedLn = 1; CenterLn = 2; DashedLn = 3; UserBitLn = 4;
  NormWidth = 1; ThickWidth = 3;

  { fonts, directions and sizes for SetTextStyle and GetTextSettings }
  DefaultFont = 0; TriplexFont = 1; SmallFont = 2; SansSerifFont = 3; GothicFont = 4;
  HorizDir = 0; VertDir = 1;
  UserCharSize = 0;

  { clipping for SetViewPort }
  ClipOn = True; ClipOff = False;

  { Bar3D's top }
  TopOn = True; TopOff = False;

  { fill styles for SetFillStyle and GetFillSettings }
  EmptyFill = 0; SolidFill = 1; LineFill = 2; LtSlashFill = 3; SlashFill = 4;
  BkSlashFill = 5; LtBkSlashFill = 6; HatchFill = 7; XHatchFill = 8;
  InterleaveFill = 9; WideDotFill = 10; CloseDotFill = 11; UserFill = 12;

  { PutImage's operations and SetWriteMode's modes }
  NormalPut = 0; CopyPut = 0; XORPut = 1; OrPut = 2; AndPut = 3; NotPut = 4;

  { text justification for SetTextJustify }
  LeftText = 0; CenterText = 1; RightText = 2;
  BottomText = 0; TopText = 2;

  MaxColors = 15;

type
  PaletteType = record
    Size: Byte;
    Colors: array[0..MaxColors] of ShortInt;
  end;

  LineSettingsType = record
    LineStyle: Word;
    Pattern: Word;
    Thickness: Word;
  end;

  TextSettingsType = record
    Font: Word;
    Direction: Word;
    CharSize: Word;
    Horiz: Word;
    Vert: Word;
  end;

  FillSettingsType = record
    Pattern: Word;
    Color: Word;
  end;

  FillPatternType = array[1..8] of Byte;

  PointType = record
    X, Y: Integer;
  end;

  ViewPortType = record
    X1, Y1, X2, Y2: Integer;
    Clip: Boolean;
  end;

  ArcCoordsType = record
    X, Y: Integer;
    XStart, YStart: Integer;
    XEnd, YEnd: Integer;
  end;

var
  { TP's hooks for the unit's own heap use; the C++ heap is used, these are never called }
  GraphGetMemPtr: Pointer;
  GraphFreeMemPtr: Pointer;

{ errors }
function GraphErrorMsg(ErrorCode: Integer): String; external 'graph::GraphErrorMsg';
function GraphResult: Integer; external 'graph::GraphResult';

{ detection, initialisation and modes }
procedure DetectGraph(var GraphDriver, GraphMode: Integer); external 'graph::DetectGraph';
function GetDriverName: String; external 'graph::GetDriverName';
procedure InitGraph(var GraphDriver: Integer; var GraphMode: Integer; PathToDriver: String);
  external 'graph::InitGraph';
function RegisterBGIfont(Font: Pointer): Integer; external 'graph::RegisterBGIfont';
function RegisterBGIdriver(Driver: Pointer): Integer; external 'graph::RegisterBGIdriver';
function InstallUserDriver(DriverFileName: String; AutoDetectPtr: Pointer): Integer;
  external 'graph::InstallUserDriver';
function InstallUserFont(FontFileName: String): Integer; external 'graph::InstallUserFont';
procedure SetGraphBufSize(BufSize: Word); external 'graph::SetGraphBufSize';
function GetMaxMode: Integer; external 'graph::GetMaxMode';
procedure GetModeRange(GraphDriver: Integer; var LoMode, HiMode: Integer);
  external 'graph::GetModeRange';
function GetModeName(GraphMode: Integer): String; external 'graph::GetModeName';
procedure SetGraphMode(Mode: Integer); external 'graph::SetGraphMode';
function GetGraphMode: Integer; external 'graph::GetGraphMode';
procedure GraphDefaults; external 'graph::GraphDefaults';
procedure RestoreCrtMode; external 'graph::RestoreCrtMode';
procedure CloseGraph; external 'graph::CloseGraph';
function GetX: Integer; external 'graph::GetX';
function GetY: Integer; external 'graph::GetY';
function GetMaxX: Integer; external 'graph::GetMaxX';
function GetMaxY: Integer; external 'graph::GetMaxY';

{ screen, viewport, pages }
procedure ClearDevice; external 'graph::ClearDevice';
procedure SetViewPort(X1, Y1, X2, Y2: Integer; Clip: Boolean); external 'graph::SetViewPort';
procedure GetViewSettings(var ViewPort: ViewPortType); external 'graph::GetViewSettings';
procedure ClearViewPort; external 'graph::ClearViewPort';
procedure SetVisualPage(Page: Word); external 'graph::SetVisualPage';
procedure SetActivePage(Page: Word); external 'graph::SetActivePage';

{ points }
procedure PutPixel(X, Y: Integer; Pixel: Word); external 'graph::PutPixel';
function GetPixel(X, Y: Integer): Word; external 'graph::GetPixel';

{ lines and the current pointer }
procedure SetWriteMode(WriteMode: Integer); external 'graph::SetWriteMode';
procedure LineTo(X, Y: Integer); external 'graph::LineTo';
procedure LineRel(Dx, Dy: Integer); external 'graph::LineRel';
procedure MoveTo(X, Y: Integer); external 'graph::MoveTo';
procedure MoveRel(Dx, Dy: Integer); external 'graph::MoveRel';
procedure Line(X1, Y1, X2, Y2: Integer); external 'graph::Line';
procedure GetLineSettings(var LineInfo: LineSettingsType); external 'graph::GetLineSettings';
procedure SetLineStyle(LineStyle: Word; Pattern: Word; Thickness: Word);
  external 'graph::SetLineStyle';

{ polygons, fills and figures }
procedure Rectangle(X1, Y1, X2, Y2: Integer); external 'graph::Rectangle';
procedure Bar(X1, Y1, X2, Y2: Integer); external 'graph::Bar';
procedure Bar3D(X1, Y1, X2, Y2: Integer; Depth: Word; Top: Boolean); external 'graph::Bar3D';
procedure DrawPoly(NumPoints: Word; var PolyPoints); external 'graph::DrawPoly';
procedure FillPoly(NumPoints: Word; var PolyPoints); external 'graph::FillPoly';
procedure GetFillSettings(var FillInfo: FillSettingsType); external 'graph::GetFillSettings';
procedure GetFillPattern(var FillPattern: FillPatternType); external 'graph::GetFillPattern';
procedure SetFillStyle(Pattern: Word; Color: Word); external 'graph::SetFillStyle';
procedure SetFillPattern(Pattern: FillPatternType; Color: Word); external 'graph::SetFillPattern';
procedure FloodFill(X, Y: Integer; Border: Word); external 'graph::FloodFill';

{ arcs, circles and other curves }
procedure Arc(X, Y: Integer; StAngle, EndAngle, Radius: Word); external 'graph::Arc';
procedure GetArcCoords(var ArcCoords: ArcCoordsType); external 'graph::GetArcCoords';
procedure Circle(X, Y: Integer; Radius: Word); external 'graph::Circle';
procedure Ellipse(X, Y: Integer; StAngle, EndAngle: Word; XRadius, YRadius: Word);
  external 'graph::Ellipse';
procedure FillEllipse(X, Y: Integer; XRadius, YRadius: Word); external 'graph::FillEllipse';
procedure GetAspectRatio(var Xasp, Yasp: Word); external 'graph::GetAspectRatio';
procedure SetAspectRatio(Xasp, Yasp: Word); external 'graph::SetAspectRatio';
procedure PieSlice(X, Y: Integer; StAngle, EndAngle, Radius: Word); external 'graph::PieSlice';
procedure Sector(X, Y: Integer; StAngle, EndAngle, XRadius, YRadius: Word);
  external 'graph::Sector';

{ colour and palette }
procedure SetBkColor(ColorNum: Word); external 'graph::SetBkColor';
procedure SetColor(Color: Word); external 'graph::SetColor';
function GetBkColor: Word; external 'graph::GetBkColor';
function GetColor: Word; external 'graph::GetColor';
procedure SetAllPalette(var Palette); external 'graph::SetAllPalette';
procedure SetPalette(ColorNum: Word; Color: ShortInt); external 'graph::SetPalette';
procedure GetPalette(var Palette: PaletteType); external 'graph::GetPalette';
function GetPaletteSize: Integer; external 'graph::GetPaletteSize';
procedure GetDefaultPalette(var Palette: PaletteType); external 'graph::GetDefaultPalette';
function GetMaxColor: Word; external 'graph::GetMaxColor';
procedure SetRGBPalette(ColorNum, RedValue, GreenValue, BlueValue: Integer);
  external 'graph::SetRGBPalette';

{ bit images }
function ImageSize(X1, Y1, X2, Y2: Integer): Word; external 'graph::ImageSize';
procedure GetImage(X1, Y1, X2, Y2: Integer; var BitMap); external 'graph::GetImage';
procedure PutImage(X, Y: Integer; var BitMap; BitBlt: Word); external 'graph::PutImage';

{ text }
procedure GetTextSettings(var TextInfo: TextSettingsType); external 'graph::GetTextSettings';
procedure OutText(TextString: String); external 'graph::OutText';
procedure OutTextXY(X, Y: Integer; TextString: String); external 'graph::OutTextXY';
procedure SetTextJustify(Horiz, Vert: Word); external 'graph::SetTextJustify';
procedure SetTextStyle(Font, Direction: Word; CharSize: Word); external 'graph::SetTextStyle';
procedure SetUserCharSize(MultX, DivX, MultY, DivY: Word); external 'graph::SetUserCharSize';
function TextHeight(TextString: String): Word; external 'graph::TextHeight';
function TextWidth(TextString: String): Word; external 'graph::TextWidth';

implementation

end.
