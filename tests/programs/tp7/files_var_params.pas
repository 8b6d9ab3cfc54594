{ fpc: same }
{ File variables passed to routines as var parameters, the way file utilities shared their
  helpers: an untyped file (var F: file), a typed one (var F: FileOfInt) and a text file. }
program FilesVarParams;

type
  FileOfInt = file of Integer;

var
  Raw: file;
  Nums: FileOfInt;
  Txt: Text;
  I: Integer;

procedure OpenRaw(var F: file; const Name: string);
begin
  Assign(F, Name);
  Rewrite(F, 1);
end;

function RawSize(var F: file): Longint;
begin
  RawSize := FileSize(F);
end;

procedure WriteBytes(var F: file; N: Integer);
var
  B: Byte;
  K: Integer;
begin
  for K := 1 to N do
  begin
    B := K;
    BlockWrite(F, B, 1);
  end;
end;

function Sum(var F: FileOfInt): Longint;
var
  X: Integer;
  S: Longint;
begin
  S := 0;
  Reset(F);
  while not Eof(F) do
  begin
    Read(F, X);
    Inc(S, X);
  end;
  Sum := S;
end;

procedure Report(var T: Text; const Line: string);
begin
  Writeln(T, Line);
end;

begin
  OpenRaw(Raw, 'RAW.BIN');
  WriteBytes(Raw, 10);
  Writeln('raw bytes: ', RawSize(Raw));
  Close(Raw);
  Erase(Raw);
  Assign(Nums, 'NUMS.DAT');
  Rewrite(Nums);
  for I := 1 to 5 do
    Write(Nums, I);
  Writeln('sum: ', Sum(Nums));
  Close(Nums);
  Erase(Nums);
  Report(Output, 'written through a var text parameter');
end.
