{ fpc: differs - Free Pascal's Graph unit needs a display and draws with its own rules; the picture is compared with primitives.png }
program Primitives;
{ Every drawing routine of the Graph unit once, laid out on one VGA screen the way a
  BGIDEMO-style program of the time would: lines in every style, the fill patterns, curves,
  3-D bars, polygons, a flood fill, xor lines, bit images, clipping and text in every font. }
uses Graph;

const
  Star: array[1..5] of PointType =
    ((X: 520; Y: 262), (X: 556; Y: 362), (X: 468; Y: 300), (X: 572; Y: 300), (X: 484; Y: 362));
  Pentagon: array[1..6] of PointType =
    ((X: 400; Y: 265), (X: 440; Y: 292), (X: 425; Y: 340), (X: 375; Y: 340), (X: 360; Y: 292),
     (X: 400; Y: 265));
  Checker: FillPatternType = ($F0, $F0, $F0, $F0, $0F, $0F, $0F, $0F);

var
  GraphDriver, GraphMode, ErrorCode: Integer;
  I, X, MaxX, MaxY: Integer;
  Size: Word;
  Image: Pointer;

procedure Caption(X, Y: Integer; S: string);
begin
  SetColor(LightGray);
  OutTextXY(X, Y, S);
end;

begin
  GraphDriver := Detect;
  InitGraph(GraphDriver, GraphMode, '');
  ErrorCode := GraphResult;
  if ErrorCode <> grOk then
  begin
    Writeln('Graphics error: ', GraphErrorMsg(ErrorCode));
    Halt(1);
  end;

  SetColor(White);
  Rectangle(0, 0, GetMaxX, GetMaxY);

  { the line styles, normal and thick }
  for I := SolidLn to UserBitLn do
  begin
    SetColor(LightCyan);
    SetLineStyle(I, $E4E4, NormWidth);
    Line(10, 12 + I * 9, 150, 12 + I * 9);
    SetLineStyle(I, $E4E4, ThickWidth);
    Line(170, 12 + I * 9, 310, 12 + I * 9);
  end;
  SetLineStyle(SolidLn, 0, NormWidth);
  Caption(10, 60, 'SetLineStyle');

  { the fill styles with Bar, each outlined }
  for I := EmptyFill to UserFill do
  begin
    X := 10 + I * 48;
    if I = UserFill then
      SetFillPattern(Checker, Yellow)
    else
      SetFillStyle(I, I + 1);
    Bar(X, 75, X + 39, 114);
    SetColor(White);
    Rectangle(X, 75, X + 39, 114);
  end;
  Caption(10, 118, 'SetFillStyle 0..12');

  { curves }
  SetColor(Yellow);
  Circle(60, 185, 45);
  SetColor(LightRed);
  Arc(170, 185, 30, 300, 45);
  SetLineStyle(SolidLn, 0, ThickWidth);
  SetColor(LightGreen);
  Arc(170, 185, 300, 30, 30);
  SetLineStyle(SolidLn, 0, NormWidth);
  SetColor(LightMagenta);
  Ellipse(290, 185, 0, 360, 55, 30);
  Ellipse(290, 185, 180, 360, 35, 18);
  SetColor(White);
  SetFillStyle(HatchFill, Cyan);
  FillEllipse(410, 185, 45, 28);
  SetFillStyle(SlashFill, LightBlue);
  PieSlice(520, 185, 45, 315, 42);
  SetFillStyle(SolidFill, Brown);
  Sector(600, 185, 90, 270, 30, 40);
  Caption(10, 236, 'Circle Arc Ellipse FillEllipse PieSlice Sector');

  { 3-D bars, polygons, a flood fill }
  SetColor(White);
  SetFillStyle(InterleaveFill, Green);
  Bar3D(20, 280, 70, 360, 15, TopOn);
  SetFillStyle(SolidFill, Red);
  Bar3D(95, 310, 135, 360, 15, TopOff);
  Bar3D(95, 290, 135, 310, 15, TopOn);
  SetColor(Yellow);
  DrawPoly(6, Pentagon);
  SetColor(LightCyan);
  SetFillStyle(SolidFill, Blue);
  FillPoly(5, Star);
  { a flood fill stopped by the yellow outline only }
  SetColor(Yellow);
  Rectangle(170, 265, 330, 365);
  SetColor(LightRed);
  Line(170, 265, 330, 365);
  Circle(250, 315, 30);
  SetFillStyle(CloseDotFill, LightGreen);
  FloodFill(300, 290, Yellow);
  Caption(10, 372, 'Bar3D FillPoly DrawPoly FloodFill');

  { xor lines over a bar: drawn twice they leave the bar as it was }
  SetFillStyle(SolidFill, Magenta);
  Bar(590, 262, 630, 362);
  SetWriteMode(XORPut);
  SetColor(White);
  for I := 0 to 9 do
    Line(582, 262 + I * 10, 638, 262 + I * 10);
  Line(582, 262, 638, 362);
  Line(582, 262, 638, 362);
  SetWriteMode(CopyPut);

  { bit images: the first circle copied with each operation }
  Size := ImageSize(15, 140, 105, 230);
  GetMem(Image, Size);
  GetImage(15, 140, 105, 230, Image^);
  PutImage(350, 385, Image^, NormalPut);
  PutImage(400, 385, Image^, XORPut);
  PutImage(450, 385, Image^, OrPut);
  PutImage(500, 385, Image^, NotPut);
  FreeMem(Image, Size);

  { a viewport clips what is drawn in it }
  SetViewPort(560, 390, 630, 470, ClipOn);
  SetColor(LightCyan);
  Circle(35, 40, 50);
  Line(-20, -20, 100, 100);
  SetViewPort(0, 0, GetMaxX, GetMaxY, ClipOn);
  SetColor(DarkGray);
  Rectangle(559, 389, 631, 471);

  { text in every font and direction }
  SetColor(White);
  OutTextXY(10, 390, 'DefaultFont 8x8: ' + #1#3#14#176#177#178#219#196#205#201#187);
  SetTextStyle(DefaultFont, HorizDir, 2);
  OutTextXY(10, 402, 'Size 2');
  SetTextStyle(TriplexFont, HorizDir, 2);
  SetColor(Yellow);
  OutTextXY(10, 420, 'Triplex');
  SetTextStyle(SansSerifFont, HorizDir, 2);
  SetColor(LightGreen);
  OutTextXY(100, 420, 'SansSerif');
  SetTextStyle(GothicFont, HorizDir, 2);
  SetColor(LightRed);
  OutTextXY(210, 420, 'Gothic');
  SetTextStyle(SmallFont, HorizDir, 5);
  SetColor(LightCyan);
  OutTextXY(10, 452, 'SmallFont at size 5: 0123456789');
  SetTextStyle(DefaultFont, VertDir, 1);
  SetColor(White);
  OutTextXY(325, 390, 'VertDir');
  SetTextStyle(TriplexFont, VertDir, 1);
  OutTextXY(335, 385, 'Up');

  { the current pointer moves with OutText }
  SetTextStyle(DefaultFont, HorizDir, 1);
  MoveTo(170, 60);
  OutText('OutText ');
  OutText('moves CP');
  LineRel(20, 0);
  MoveRel(-20, 4);
  LineTo(GetX + 20, GetY);

  MaxX := GetMaxX;
  MaxY := GetMaxY;
  CloseGraph;
  Writeln('Primitives drawn on ', MaxX + 1, ' x ', MaxY + 1, ' pixels');
end.
