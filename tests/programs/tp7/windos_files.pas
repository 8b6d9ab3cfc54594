{ fpc: differs - Free Pascal has no WinDos unit for Linux }
{ WinDos, TP 7's Dos unit with null-terminated names: CreateDir/RemoveDir reporting in
  DosError, FindFirst/FindNext with a PChar path and TSearchRec's array name, FileSplit's
  parts and flags, GetFAttr/SetFTime/GetFTime through TFileRec-compatible file variables,
  PackTime/UnpackTime with TDateTime, GetArgCount/GetArgStr and GetEnvVar. }
program WinDosFiles;

uses WinDos, Strings;

var
  SR: TSearchRec;
  Dir: array[0..fsDirectory] of Char;
  Name: array[0..fsFileName] of Char;
  Ext: array[0..fsExtension] of Char;
  Path: array[0..fsPathName] of Char;
  F: Text;
  Attr, Flags: Word;
  DT: TDateTime;
  T: Longint;
  Count: Integer;

procedure MakeFile(FileName: PChar; const Line: string);
begin
  Assign(F, FileName);
  Rewrite(F);
  Writeln(F, Line);
  Close(F);
end;

procedure Split(P: PChar);
begin
  Flags := FileSplit(P, Dir, Name, Ext);
  Write(P, ' -> [', Dir, '] [', Name, '] [', Ext, ']');
  if Flags and fcDirectory <> 0 then Write(' dir');
  if Flags and fcFileName <> 0 then Write(' name');
  if Flags and fcExtension <> 0 then Write(' ext');
  if Flags and fcWildcards <> 0 then Write(' wildcards');
  Writeln;
end;

begin
  CreateDir('WDTEST');
  Writeln('CreateDir: DosError ', DosError);
  CreateDir('WDTEST');
  Writeln('CreateDir again: DosError ', DosError);
  MakeFile('WDTEST\ONE.TXT', 'one');
  MakeFile('WDTEST\TWO.PAS', 'two');
  MakeFile('WDTEST\THREE.PAS', 'three');

  Count := 0;
  FindFirst('WDTEST\*.PAS', faAnyFile, SR);
  while DosError = 0 do
  begin
    Writeln('  found ', SR.Name, ' (', StrLen(SR.Name), ' characters)');
    Inc(Count);
    FindNext(SR);
  end;
  Writeln(Count, ' Pascal files, then DosError ', DosError);
  FindFirst('WDTEST\*.*', faDirectory, SR);
  Writeln('first entry: ', SR.Name, ', a directory: ', SR.Attr and faDirectory <> 0, ', size ', SR.Size);

  Split('C:\TP\BIN\TURBO.EXE');
  Split('README');
  Split('*.PAS');
  Split('A:\DATA\');
  Split('VERYLONGNAME.TEXT');

  Assign(F, 'WDTEST\ONE.TXT');
  GetFAttr(F, Attr);
  Writeln('ONE.TXT: archive ', Attr and faArchive <> 0, ', DosError ', DosError);
  DT.Year := 1994; DT.Month := 5; DT.Day := 17;
  DT.Hour := 8; DT.Min := 30; DT.Sec := 0;
  PackTime(DT, T);
  Reset(F);
  SetFTime(F, T);
  Close(F);
  Reset(F);
  GetFTime(F, T);
  Close(F);
  UnpackTime(T, DT);
  Writeln('ONE.TXT dated ', DT.Day, '.', DT.Month, '.', DT.Year, ' ', DT.Hour, ':', DT.Min);
  SetFTime(F, T);
  Writeln('SetFTime of a closed file: DosError ', DosError);

  Erase(F);
  Assign(F, 'WDTEST\TWO.PAS'); Erase(F);
  Assign(F, 'WDTEST\THREE.PAS'); Erase(F);
  RemoveDir('WDTEST');
  Writeln('RemoveDir: DosError ', DosError);
  RemoveDir('WDTEST');
  Writeln('RemoveDir again: DosError ', DosError);

  Writeln('arguments: ', GetArgCount, ', program name given: ', StrLen(GetArgStr(Path, 0, fsPathName)) > 0);
  Writeln('unset variable: ', GetEnvVar('WINDOS_TEST_UNSET') = nil);
  Writeln('current directory known: ', StrLen(GetCurDir(Dir, 0)) > 0);
end.
