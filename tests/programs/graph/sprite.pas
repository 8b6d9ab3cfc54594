{ fpc: differs - Free Pascal's Graph unit needs a display; the picture is compared with sprite.png }
program Sprite;
{ A ship moved across a starfield with GetImage and XorPut: put twice, the sprite leaves the
  background as it was, so only the last position shows; ImageSize says what to allocate. }
uses Crt, Graph;

var
  Gd, Gm, X, I: Integer;
  Size: Word;
  Ship: Pointer;
  Before, After: Word;

begin
  Gd := Detect;
  InitGraph(Gd, Gm, '');
  RandSeed := 1992;
  for I := 1 to 300 do
    PutPixel(Random(640), Random(480), Random(15) + 1);
  { draw the ship once, keep it, erase it }
  SetColor(LightCyan);
  SetFillStyle(SolidFill, Blue);
  FillEllipse(20, 20, 18, 8);
  SetColor(Yellow);
  Line(2, 20, 38, 20);
  Size := ImageSize(0, 10, 40, 30);
  Writeln('ImageSize of 41 x 21 pixels: ', Size);
  GetMem(Ship, Size);
  GetImage(0, 10, 40, 30, Ship^);
  SetFillStyle(EmptyFill, 0);
  Bar(0, 10, 40, 30);
  Before := GetPixel(300, 240);
  X := 0;
  while X < 560 do
  begin
    PutImage(X, 230, Ship^, XORPut);
    Delay(1);
    PutImage(X, 230, Ship^, XORPut);
    Inc(X, 8);
  end;
  After := GetPixel(300, 240);
  Writeln('the starfield is as it was: ', Before = After);
  PutImage(X, 230, Ship^, XORPut);
  FreeMem(Ship, Size);
  CloseGraph;
end.
