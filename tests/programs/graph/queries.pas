{ fpc: differs - Free Pascal's Graph unit needs a display; expected values reasoned from the BGI's rules (docs/graph.md) }
program Queries;
{ Asks the Graph unit what it drew: GetPixel on lines, circles, fills and text, and the
  sizes TextWidth, TextHeight, GetMaxX, GetMaxY and GetMaxColor report, the way a program
  checks a picture before it trusts it. }
uses Graph;

var
  Gd, Gm: Integer;

procedure Show(Name: string; X, Y: Integer);
begin
  Writeln(Name, ' (', X, ',', Y, ') = ', GetPixel(X, Y));
end;

begin
  Gd := Detect;
  InitGraph(Gd, Gm, '');
  Writeln('driver ', Gd, ' mode ', Gm, ': ', GetMaxX, ' x ', GetMaxY, ', colours 0..', GetMaxColor);
  Writeln('TextWidth(''Hello'') = ', TextWidth('Hello'), ', TextHeight = ', TextHeight('Hello'));

  { a line includes both ends; Bresenham's steps }
  SetColor(Yellow);
  Line(10, 10, 20, 13);
  Show('line start', 10, 10);
  Show('line end', 20, 13);
  Show('line step', 15, 12);
  Show('beside it', 15, 11);

  { a dotted line: two on, two off, from its first point }
  SetColor(LightCyan);
  SetLineStyle(DottedLn, 0, NormWidth);
  Line(10, 20, 30, 20);
  Show('dot 1', 10, 20);
  Show('dot 2', 11, 20);
  Show('gap', 12, 20);
  Show('dot 3', 14, 20);
  SetLineStyle(SolidLn, 0, ThickWidth);
  Line(10, 30, 30, 30);
  Show('thick above', 20, 29);
  Show('thick below', 20, 31);
  SetLineStyle(SolidLn, 0, NormWidth);

  { a circle touches its axes at the radius (VGA: square pixels) }
  SetColor(LightRed);
  Circle(100, 100, 40);
  Show('circle right', 140, 100);
  Show('circle top', 100, 60);
  Show('circle inside', 139, 100);
  Show('circle centre', 100, 100);

  { a bar covers both corners; the background colour number is 0 }
  SetFillStyle(SolidFill, Blue);
  Bar(200, 50, 260, 90);
  Show('bar corner', 200, 50);
  Show('bar corner', 260, 90);
  Show('past it', 261, 90);
  SetFillStyle(LtSlashFill, Green);
  Bar(300, 50, 307, 57);
  { row y mod 8 = r has the pixel x mod 8 = 7 - r: 303 mod 8 = 7, 301 mod 8 = 5 }
  Show('slash row 0', 303, 56);
  Show('slash row 2', 301, 50);
  Show('between', 302, 50);

  { flood fill stops at the border colour, and fills over other colours }
  SetColor(White);
  Rectangle(400, 40, 480, 100);
  SetColor(Magenta);
  Line(400, 40, 480, 100);
  SetFillStyle(SolidFill, Brown);
  FloodFill(470, 50, White);
  Show('filled', 470, 50);
  Show('over the line', 440, 70);
  Show('the border', 400, 70);
  Show('outside', 399, 70);

  { text: the 8x8 font's 'H' from its top left at (x, y) }
  SetColor(LightGreen);
  OutTextXY(500, 200, 'H');
  Show('H top left', 500, 200);
  Show('H bar', 503, 203);
  Show('H hollow', 503, 201);
  Show('H past', 507, 200);
  SetTextJustify(RightText, BottomText);
  OutTextXY(600, 300, 'H');
  Show('right/bottom H', 592, 292);
  Show('right/bottom H', 598, 298);
  SetTextJustify(LeftText, TopText);
  SetTextStyle(TriplexFont, HorizDir, 4);
  Writeln('Triplex at 4: TextWidth(''Hello'') = ', TextWidth('Hello'), ', TextHeight = ', TextHeight('Hello'));
  SetTextStyle(SmallFont, HorizDir, 4);
  Writeln('Small at 4: TextWidth(''Hello'') = ', TextWidth('Hello'), ', TextHeight = ', TextHeight('Hello'));
  SetTextStyle(DefaultFont, HorizDir, 3);
  Writeln('Default at 3: TextWidth(''Hello'') = ', TextWidth('Hello'), ', TextHeight = ', TextHeight('Hello'));

  { the viewport: coordinates are relative to it, and it clips }
  SetViewPort(50, 300, 149, 399, ClipOn);
  PutPixel(0, 0, White);
  PutPixel(100, 0, White);
  Show('viewport (0,0)', 0, 0);
  SetViewPort(0, 0, GetMaxX, GetMaxY, ClipOn);
  Show('screen (50,300)', 50, 300);
  Show('clipped (150,300)', 150, 300);
  CloseGraph;
end.
