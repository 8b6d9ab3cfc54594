{ fpc: differs - drive letters mapped to host folders (ROOPL_DRIVE_C); FPC on Unix has no drives }
{ A program that keeps its data on drive C:, spelled the DOS way: `C:\DATA\POINTS.TXT`. The
  test maps C: to a folder of its own (drive_mapped.env), whose host names are lower case and
  one of them long; the program reads the points, changes directory, lists the folder with
  FindFirst, expands names, and then tries every way out of the drive it knows ('..' chains,
  the root's parent, ChDir('\') at the root): each one stays on the drive. }
program DriveMapped;

uses Dos;

var
  F: Text;
  N, I, X, Y, SumX, SumY: Integer;
  S: string;
  SR: SearchRec;
  Code: Integer;

procedure Show(const What: string);
begin
  GetDir(0, S);
  Writeln(What: 28, ' -> ', S);
end;

procedure TryOpen(const Name: string);
begin
  Assign(F, Name);
  {$I-} Reset(F); {$I+}
  Code := IOResult;
  if Code = 0 then
  begin
    Readln(F, S);
    Close(F);
    Writeln('open ', Name, ': first line "', S, '"');
  end
  else
    Writeln('open ', Name, ': IOResult ', Code);
end;

begin
  Assign(F, 'C:\DATA\POINTS.TXT');
  Reset(F);
  Readln(F, N);
  SumX := 0;
  SumY := 0;
  for I := 1 to N do
  begin
    Readln(F, X, Y);
    Inc(SumX, X);
    Inc(SumY, Y);
  end;
  Close(F);
  Writeln(N, ' points, centre ', SumX div N, ',', SumY div N);
  Show('start');
  ChDir('C:\DATA');
  Show('ChDir(''C:\DATA'')');
  TryOpen('points.txt');
  FindFirst('*.*', AnyFile, SR);
  while DosError = 0 do
  begin
    Writeln('  ', SR.Name: 12, SR.Size: 5, ' attr ', SR.Attr);
    FindNext(SR);
  end;
  TryOpen('SURVEY~1.TXT');
  Writeln('FExpand(''..\TOOLS\README'') = ', FExpand('..\TOOLS\README'));
  ChDir('..');
  Show('ChDir(''..'')');
  ChDir('..');
  Show('ChDir(''..'') at the root');
  ChDir('\');
  Show('ChDir(''\'')');
  ChDir('TOOLS\..\..\..\DATA');
  Show('ChDir(''TOOLS\..\..\..\DATA'')');
  ChDir('C:\..\..\..\..\..\..');
  Show('ChDir(''C:\..\..\..\..\..\..'')');
  { the test's own source lies just outside the drive's folder }
  TryOpen('C:\..\DRIVE_MAPPED.PAS');
  TryOpen('..\..\..\DRIVE_MAPPED.PAS');
  TryOpen('C:\DATA\..\..\DRIVE_MAPPED.ENV');
  FindFirst('C:\..\..\*.*', AnyFile, SR);
  Write('C:\..\..\*.* lists the drive''s root:');
  while DosError = 0 do
  begin
    Write(' ', SR.Name);
    FindNext(SR);
  end;
  Writeln;
  Writeln('D: is not mapped: DiskFree(4) = ', DiskFree(4));
  {$I-} ChDir('D:\'); {$I+}
  Writeln('ChDir(''D:\''): IOResult ', IOResult);
  Writeln('C: has room: ', DiskSize(3) > 0);
end.
