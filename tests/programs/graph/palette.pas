{ fpc: differs - Free Pascal's Graph unit needs a display and has no EGA palette registers; the picture is compared with palette.png }
program Palette;
{ The 16 colours as bars, then the palette changed under them: SetBkColor recolours colour 0,
  SetPalette gives colour 1 another EGA colour, SetAllPalette swaps two and keeps the rest
  (-1), and SetRGBPalette loads a DAC register of the VGA, which every palette entry pointing
  at it shows: the pixels keep their colour numbers, GetPixel still says 1. }
uses Graph;

var
  Gd, Gm, I: Integer;
  Pal: PaletteType;

begin
  Gd := Detect;
  InitGraph(Gd, Gm, '');
  for I := 0 to 15 do
  begin
    SetFillStyle(SolidFill, I);
    Bar(I * 40, 100, I * 40 + 39, 380);
  end;
  SetBkColor(Blue);
  SetPalette(1, EGALightred);
  GetPalette(Pal);
  for I := 0 to 15 do
    Pal.Colors[I] := -1;
  Pal.Colors[2] := EGAYellow;
  Pal.Colors[14] := EGAGreen;
  SetAllPalette(Pal);
  SetRGBPalette(EGAMagenta, 255, 128, 0);
  GetPalette(Pal);
  Write('palette:');
  for I := 0 to Pal.Size - 1 do
    Write(' ', Pal.Colors[I]);
  Writeln;
  Writeln('GetBkColor ', GetBkColor, ', GetPixel in bar 1: ', GetPixel(60, 200));
  CloseGraph;
end.
