{ fpc: differs - Free Pascal has no SVGA256.BGI and its Graph unit needs a display; the picture is compared with svga256.png }
program Svga256;
{ The 256-colour driver most programs of the time installed: SVGA256.BGI, mode 2 for
  640 x 480. A grey ramp in the DAC (SetRGBPalette) shades a sphere-like disc. }
uses Graph;

{$F+}
function DetectVGA256: Integer;
begin
  DetectVGA256 := 2; { the mode to use when InitGraph detects }
end;
{$F-}

var
  Gd, Gm, I, R: Integer;

begin
  Gd := InstallUserDriver('SVGA256', @DetectVGA256);
  if Gd = grError then
    Halt(1);
  Gm := 2;
  InitGraph(Gd, Gm, '');
  if GraphResult <> grOk then
  begin
    Writeln('no SVGA256: ', GraphErrorMsg(GraphResult));
    Halt(2);
  end;
  Writeln(GetDriverName, ' ', GetModeName(Gm), ': ', GetMaxX + 1, ' x ', GetMaxY + 1, ', ',
    GetMaxColor + 1, ' colours');
  for I := 0 to 63 do
    SetRGBPalette(64 + I, I * 4, I * 4, I * 4 + 3);
  for R := 63 downto 0 do
  begin
    SetColor(127 - R);
    SetFillStyle(SolidFill, 127 - R);
    FillEllipse(320 - R, 240 - R, R * 3, R * 3);
  end;
  for I := 0 to 255 do
  begin
    SetFillStyle(SolidFill, I);
    Bar(I * 2 + 64, 450, I * 2 + 65, 470);
  end;
  CloseGraph;
end.
