{ fpc: differs - Free Pascal's Graph unit needs a display; the picture is compared with cga.png }
program CgaPlot;
{ A bar chart in CGA's 320x200 mode with palette C1 (light cyan, light magenta, white) on a
  blue background: four colours, pixels twice as tall as wide (aspect 8333/10000), so the
  circle is 5/6 as high as it is wide in pixels. }
uses Graph;

const
  Sales: array[1..6] of Integer = (40, 65, 30, 80, 55, 70);

var
  Gd, Gm, I: Integer;
  S: string[3];

begin
  Gd := CGA;
  Gm := CGAC1;
  InitGraph(Gd, Gm, '');
  if GraphResult <> grOk then
    Halt(1);
  SetBkColor(Blue);
  SetColor(3);
  Rectangle(0, 0, GetMaxX, GetMaxY);
  OutTextXY(8, 6, 'SALES 1991');
  Line(20, 180, 300, 180);
  Line(20, 180, 20, 30);
  for I := 1 to 6 do
  begin
    SetFillStyle(I mod 3 + 1, I mod 3 + 1);
    Bar(I * 44 - 14, 180 - Sales[I] * 2, I * 44 + 14, 179);
    Str(Sales[I], S);
    SetColor(3);
    OutTextXY(I * 44 - 8, 184, S);
  end;
  SetColor(2);
  Circle(270, 50, 24);
  CloseGraph;
  Writeln('done');
end.
