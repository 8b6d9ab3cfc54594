{ fpc: differs - Free Pascal's Graph unit needs a display; the modes are TP 7's (docs/graph.md) }
program Modes;
{ Every driver and mode of TP 7's Graph unit: what GetModeName, GetMaxX, GetMaxY,
  GetMaxColor, GetPaletteSize and GetAspectRatio say of each, and the errors of a mode or
  driver that is not there. }
uses Graph;

var
  Driver, Mode, Lo, Hi, M, Err: Integer;
  Xasp, Yasp: Word;
  Pal: PaletteType;

begin
  for Driver := CGA to PC3270 do
  begin
    GetModeRange(Driver, Lo, Hi);
    for M := Lo to Hi do
    begin
      Mode := M;
      Err := Driver;
      InitGraph(Err, Mode, '');
      if GraphResult <> grOk then
        Writeln('driver ', Driver, ' mode ', M, ': ', GraphErrorMsg(Err))
      else
      begin
        GetAspectRatio(Xasp, Yasp);
        GetDefaultPalette(Pal);
        Writeln(GetDriverName:8, ' ', M, ' ', GetModeName(M):19, ' ', GetMaxX + 1:5, ' x', GetMaxY + 1:4,
          ' ', GetMaxColor + 1:4, ' colours, palette ', GetPaletteSize:3, ' (', Pal.Size,
          '), aspect ', Xasp, '/', Yasp, ', modes ', Lo, '..', GetMaxMode);
        CloseGraph;
      end;
    end;
  end;
  Driver := VGA;
  Mode := 5;
  InitGraph(Driver, Mode, '');
  Err := GraphResult;
  Writeln('VGA mode 5: driver := ', Driver, ', GraphResult ', Err, ': ', GraphErrorMsg(Err));
  Driver := 42;
  Mode := 0;
  InitGraph(Driver, Mode, '');
  Err := GraphResult;
  Writeln('driver 42: ', Driver, ': ', GraphErrorMsg(Err));
  Driver := InstallUserDriver('VESA16', nil);
  Mode := 0;
  Writeln('InstallUserDriver: ', Driver);
  InitGraph(Driver, Mode, 'C:\BGI');
  Writeln('InitGraph with it: ', Driver, ': ', GraphErrorMsg(GraphResult));
  DetectGraph(Driver, Mode);
  Writeln('DetectGraph: ', Driver, ' ', Mode);
  for Err := grInvalidFontNum to grOk do
    Writeln(Err:4, ' ', GraphErrorMsg(Err));
  Writeln(GraphErrorMsg(-99));
end.
