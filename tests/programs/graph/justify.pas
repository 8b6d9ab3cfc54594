{ fpc: differs - Free Pascal's Graph unit needs a display and places text by its own rules; the picture is compared with justify.png }
program Justify;
{ Where text lands for each SetTextJustify: a cross marks each reference point, and the
  text is drawn there with every horizontal and vertical justification, in the default font
  and a stroked font, horizontally and vertically. }
uses Graph;

const
  Names: array[0..2] of string[6] = ('Left', 'Center', 'Right');
  VNames: array[0..2] of string[6] = ('Bottom', 'Center', 'Top');

var
  Gd, Gm, H, V: Integer;

procedure Cross(X, Y: Integer);
begin
  SetColor(LightRed);
  Line(X - 6, Y, X + 6, Y);
  Line(X, Y - 6, X, Y + 6);
end;

procedure Grid(Font, Direction, Size, X0, Y0, DX, DY: Integer);
var
  H, V, X, Y: Integer;
begin
  for H := LeftText to RightText do
    for V := BottomText to TopText do
    begin
      X := X0 + H * DX;
      Y := Y0 + (2 - V) * DY;
      Cross(X, Y);
      SetColor(White);
      SetTextStyle(Font, Direction, Size);
      SetTextJustify(H, V);
      OutTextXY(X, Y, 'Hg');
    end;
end;

begin
  Gd := Detect;
  InitGraph(Gd, Gm, '');
  Grid(DefaultFont, HorizDir, 2, 40, 40, 90, 50);
  Grid(SansSerifFont, HorizDir, 4, 360, 40, 110, 60);
  Grid(DefaultFont, VertDir, 2, 40, 270, 90, 70);
  Grid(TriplexFont, VertDir, 2, 360, 270, 110, 70);
  SetTextJustify(LeftText, TopText);
  SetTextStyle(DefaultFont, HorizDir, 1);
  for H := LeftText to RightText do
    for V := BottomText to TopText do
      Writeln(Names[H], '/', VNames[V]);
  CloseGraph;
end.
