{ fpc: differs - Free Pascal for Linux has no WinDos unit, and its file names take the DOS path separator '\' as a character }
{ BAKPAS - backs up the Pascal sources of a project directory the way a 1993 utility written
  with WinDos did: PChar paths built with StrCopy/StrCat, FindFirst over PROJECT\*.PAS with
  TSearchRec's null-terminated names, FileSplit to turn MAIN.PAS into BAK\MAIN.BAK, a copy
  only when the source is newer than its backup (GetFTime, the DOS time stamps compared as
  numbers, as they sort by date), SetFTime to keep the source's date, and a report with the
  dates unpacked into TDateTime. The second run finds everything up to date but one file. }
program BakPas;

uses WinDos, Strings;

const
  MaxFiles = 20;

type
  TPath = array[0..fsPathName] of Char;

var
  Names: array[1..MaxFiles] of array[0..12] of Char;
  Count: Integer;

procedure MakeSource(Name: PChar; const Contents: string; Day: Word);
var
  F: Text;
  T: Longint;
  DT: TDateTime;
begin
  Assign(F, Name);
  Rewrite(F);
  Writeln(F, Contents);
  Close(F);
  DT.Year := 1993; DT.Month := 9; DT.Day := Day;
  DT.Hour := 17; DT.Min := 0; DT.Sec := 0;
  PackTime(DT, T);
  Reset(F);
  SetFTime(F, T);
  Close(F);
end;

procedure Collect;
var
  SR: TSearchRec;
  I, J: Integer;
  Tmp: array[0..12] of Char;
begin
  Count := 0;
  FindFirst('PROJECT\*.PAS', faArchive, SR);
  while (DosError = 0) and (Count < MaxFiles) do
  begin
    Inc(Count);
    StrCopy(Names[Count], SR.Name);
    FindNext(SR);
  end;
  { directory order is the disk's: sort the names }
  for I := 1 to Count - 1 do
    for J := I + 1 to Count do
      if StrComp(Names[I], Names[J]) > 0 then
      begin
        StrCopy(Tmp, Names[I]);
        StrCopy(Names[I], Names[J]);
        StrCopy(Names[J], Tmp);
      end;
end;

function FileTime(Path: PChar): Longint;
var
  F: file;
  T: Longint;
begin
  Assign(F, Path);
  {$I-}
  Reset(F, 1);
  {$I+}
  if IOResult <> 0 then
    FileTime := -1
  else
  begin
    GetFTime(F, T);
    Close(F);
    FileTime := T;
  end;
end;

procedure CopyFile(FromPath, ToPath: PChar);
var
  Src, Dst: file;
  Buf: array[1..1024] of Byte;
  Got: Word;
  T: Longint;
begin
  Assign(Src, FromPath);
  Reset(Src, 1);
  Assign(Dst, ToPath);
  Rewrite(Dst, 1);
  repeat
    BlockRead(Src, Buf, SizeOf(Buf), Got);
    BlockWrite(Dst, Buf, Got);
  until Got = 0;
  GetFTime(Src, T);
  SetFTime(Dst, T);
  Close(Src);
  Close(Dst);
end;

procedure Backup;
var
  I, Done: Integer;
  Src, Dst: TPath;
  Name: array[0..fsFileName] of Char;
  Ext: array[0..fsExtension] of Char;
  SrcTime: Longint;
  DT: TDateTime;
begin
  Collect;
  Done := 0;
  for I := 1 to Count do
  begin
    StrCat(StrCopy(Src, 'PROJECT\'), Names[I]);
    FileSplit(Names[I], nil, Name, Ext);
    StrCat(StrCat(StrCopy(Dst, 'BAK\'), Name), '.BAK');
    SrcTime := FileTime(Src);
    UnpackTime(SrcTime, DT);
    Write('  ', Names[I], '': 13 - StrLen(Names[I]), DT.Day: 2, '.', DT.Month, '.', DT.Year, '  ');
    if FileTime(Dst) >= SrcTime then
      Writeln('up to date')
    else
    begin
      CopyFile(Src, Dst);
      Inc(Done);
      Writeln('-> ', Dst);
    end;
  end;
  Writeln('  ', Done, ' of ', Count, ' files copied');
end;

begin
  CreateDir('PROJECT');
  MakeSource('PROJECT\MAIN.PAS', 'program Main; begin end.', 3);
  MakeSource('PROJECT\SCREEN.PAS', 'unit Screen; interface implementation end.', 1);
  MakeSource('PROJECT\PARSER.PAS', 'unit Parser; interface implementation end.', 7);
  MakeSource('PROJECT\README.TXT', 'not a Pascal source', 2);
  CreateDir('BAK');
  Writeln('first run (BAK created: ', DosError = 0, '):');
  Backup;
  MakeSource('PROJECT\PARSER.PAS', 'unit Parser; { fixed } interface implementation end.', 9);
  CreateDir('BAK');
  Writeln('second run (BAK already there: ', DosError <> 0, '):');
  Backup;
end.
