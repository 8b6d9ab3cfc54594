{ fpc: same }
{ XCOPY-LITE - copies files through a 4 KB buffer with BlockRead/BlockWrite and keeps the
  source's date, the way 1990s copy utilities did: GetFTime on the open source, SetFTime on
  the copy before closing it. An exit procedure closes whatever is still open, telling open
  files from closed ones by FileRec(F).Mode; the I/O errors are checked with IOResult. }
program XCopyLite;

uses Dos;

const
  BufSize = 4096;

var
  Source, Dest: file;
  Buffer: array[1..BufSize] of Byte;
  SaveExit: Pointer;
  Copied: Longint;
  Failures: Integer;

{$F+}
procedure CloseFiles;
begin
  ExitProc := SaveExit;
  if FileRec(Source).Mode <> fmClosed then
    Close(Source);
  if FileRec(Dest).Mode <> fmClosed then
    Close(Dest);
end;
{$F-}

procedure MakeTestFile(const Name: string; Size: Word; Year: Word);
var
  F: file;
  I: Word;
  DT: DateTime;
  Time: Longint;
begin
  Assign(F, Name);
  Rewrite(F, 1);
  for I := 1 to Size do
  begin
    Buffer[1] := Lo(I * 7);
    BlockWrite(F, Buffer, 1);
  end;
  DT.Year := Year; DT.Month := 3; DT.Day := 14;
  DT.Hour := 9; DT.Min := 26; DT.Sec := 52;
  PackTime(DT, Time);
  SetFTime(F, Time);
  Close(F);
end;

function CopyFile(const FromName, ToName: string): Boolean;
var
  Got, Put: Word;
  Time: Longint;
begin
  CopyFile := False;
  Assign(Source, FromName);
  {$I-}
  Reset(Source, 1);
  {$I+}
  if IOResult <> 0 then
  begin
    Writeln('  cannot open ', FromName);
    Exit;
  end;
  Assign(Dest, ToName);
  Rewrite(Dest, 1);
  Copied := 0;
  repeat
    BlockRead(Source, Buffer, SizeOf(Buffer), Got);
    BlockWrite(Dest, Buffer, Got, Put);
    Inc(Copied, Put);
  until (Got = 0) or (Put <> Got);
  GetFTime(Source, Time);
  SetFTime(Dest, Time);
  Close(Source);
  Close(Dest);
  CopyFile := Put = Got;
end;

procedure ShowFile(const Name: string);
var
  F: file;
  Time: Longint;
  DT: DateTime;
  Size: Longint;
begin
  Assign(F, Name);
  Reset(F, 1);
  Size := FileSize(F);
  GetFTime(F, Time);
  Close(F);
  UnpackTime(Time, DT);
  Writeln('  ', Name: 12, Size: 8, '  ', DT.Day: 2, '-', DT.Month: 2, '-', DT.Year, ' ',
    DT.Hour: 2, ':', DT.Min: 2);
end;

function SameContents(const A, B: string): Boolean;
var
  FA, FB: file;
  X, Y: Byte;
  Same: Boolean;
begin
  Assign(FA, A); Reset(FA, 1);
  Assign(FB, B); Reset(FB, 1);
  Same := FileSize(FA) = FileSize(FB);
  while Same and not Eof(FA) do
  begin
    BlockRead(FA, X, 1);
    BlockRead(FB, Y, 1);
    Same := X = Y;
  end;
  Close(FA);
  Close(FB);
  SameContents := Same;
end;

begin
  SaveExit := ExitProc;
  ExitProc := @CloseFiles;
  Failures := 0;
  MakeTestFile('REPORT.DAT', 10000, 1992);
  MakeTestFile('SMALL.DAT', 17, 1994);
  Writeln('Copying:');
  if CopyFile('REPORT.DAT', 'REPORT.BAK') then
    Writeln('  REPORT.DAT -> REPORT.BAK, ', Copied, ' bytes')
  else
    Inc(Failures);
  if CopyFile('SMALL.DAT', 'SMALL.BAK') then
    Writeln('  SMALL.DAT -> SMALL.BAK, ', Copied, ' bytes')
  else
    Inc(Failures);
  if not CopyFile('MISSING.DAT', 'MISSING.BAK') then
    Inc(Failures);
  Writeln('Files:');
  ShowFile('REPORT.DAT');
  ShowFile('REPORT.BAK');
  ShowFile('SMALL.DAT');
  ShowFile('SMALL.BAK');
  Writeln('REPORT.BAK identical: ', SameContents('REPORT.DAT', 'REPORT.BAK'));
  Writeln(Failures, ' failure(s)');
  { leave one file open on purpose: the exit procedure closes it }
  Assign(Source, 'SMALL.DAT');
  Reset(Source, 1);
  Writeln('Source open at the end: ', FileRec(Source).Mode = fmInOut);
end.
