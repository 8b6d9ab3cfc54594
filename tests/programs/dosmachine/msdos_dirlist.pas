{ fpc: differs - int $21 through MsDos and the DOS machine's drives; FPC on Unix has no DOS }
{ A directory lister written against DOS itself, as programs did before (or instead of) the
  Dos unit's FindFirst: it makes a folder of its own with MkDir, files in it by handle (int $21
  function $3C create, $40 write, $3E close), then lists it with functions $1A (set the disk
  transfer area to a record of its own), $4E and $4F (find first and next), printing names,
  sizes, attributes and whether the dates are this year's. The disk transfer area is a byte
  array, its fields taken out by offset, as many programs did. It also asks DOS its version ($30),
  the current drive ($19) and directory ($47), the free space ($36), reads a file back by
  handle ($3D, $42, $3F), changes an attribute ($43), and deletes what it made ($41, RmDir). }
program MsDosDirList;

uses Dos;

const
  DtaAttr = 21; DtaTime = 22; DtaDate = 24; DtaSize = 26; DtaName = 30;

var
  R: Registers;
  Dta: array[0..42] of Byte;
  Spec, Path: string;
  Buffer: array[0..63] of Char;
  Handle: Word;
  I, Count: Integer;
  Year, Month, Day, DayOfWeek: Word;

procedure Check(const What: string);
begin
  if R.Flags and FCarry <> 0 then
    Writeln(What, ' failed: DOS error ', R.AX);
end;

{ An ASCIIZ copy of S in Buffer, for DS:DX }
procedure Asciiz(const S: string);
var
  K: Integer;
begin
  for K := 1 to Length(S) do
    Buffer[K - 1] := S[K];
  Buffer[Length(S)] := #0;
end;

procedure MakeFile(const Name: string; Size: Integer);
var
  K: Integer;
begin
  Asciiz(Name);
  R.AH := $3C;
  R.CX := 0;
  R.DS := Seg(Buffer);
  R.DX := Ofs(Buffer);
  MsDos(R);
  Check('create ' + Name);
  Handle := R.AX;
  for K := 0 to 63 do
    Buffer[K] := Chr(Ord('a') + K mod 26);
  R.AH := $40;
  R.BX := Handle;
  R.CX := Size;
  R.DS := Seg(Buffer);
  R.DX := Ofs(Buffer);
  MsDos(R);
  Check('write');
  if R.AX <> Size then
    Writeln('wrote ', R.AX, ' bytes of ', Size);
  R.AH := $3E;
  R.BX := Handle;
  MsDos(R);
  Check('close');
end;

function WordAt(Ofs: Integer): Word;
begin
  WordAt := Dta[Ofs] + Word(Dta[Ofs + 1]) shl 8;
end;

function FoundName: string;
var
  S: string;
  K: Integer;
begin
  S := '';
  K := DtaName;
  while (K <= 42) and (Dta[K] <> 0) do
  begin
    S := S + Chr(Dta[K]);
    Inc(K);
  end;
  FoundName := S;
end;

function AttrText(A: Byte): string;
var
  S: string[6];
begin
  S := '------';
  if A and ReadOnly <> 0 then S[1] := 'r';
  if A and Hidden <> 0 then S[2] := 'h';
  if A and SysFile <> 0 then S[3] := 's';
  if A and VolumeID <> 0 then S[4] := 'v';
  if A and Directory <> 0 then S[5] := 'd';
  if A and Archive <> 0 then S[6] := 'a';
  AttrText := S;
end;

begin
  R.AH := $30;
  MsDos(R);
  Writeln('DOS version ', R.AL, '.', R.AH div 10, R.AH mod 10);
  R.AH := $19;
  MsDos(R);
  Writeln('current drive ', Chr(Ord('A') + R.AL), ':');
  MkDir('LISTDEMO');
  Asciiz('LISTDEMO');
  R.AH := $3B; { change directory }
  R.DS := Seg(Buffer);
  R.DX := Ofs(Buffer);
  MsDos(R);
  Check('chdir');
  R.AH := $47;
  R.DL := 0;
  R.DS := Seg(Buffer);
  R.SI := Ofs(Buffer);
  MsDos(R);
  Check('getcwd');
  Path := '';
  I := 0;
  while Buffer[I] <> #0 do
  begin
    Path := Path + Buffer[I];
    Inc(I);
  end;
  Writeln('current directory \', Path);
  MakeFile('README.TXT', 40);
  MakeFile('points.dat', 12);
  MakeFile('A Long File Name.text', 7);
  MkDir('SUB');
  { set the disk transfer area, then find first and next }
  R.AH := $1A;
  R.DS := Seg(Dta);
  R.DX := Ofs(Dta);
  MsDos(R);
  Spec := '*.*';
  Asciiz(Spec);
  R.AH := $4E;
  R.CX := Directory;
  R.DS := Seg(Buffer);
  R.DX := Ofs(Buffer);
  MsDos(R);
  GetDate(Year, Month, Day, DayOfWeek);
  Count := 0;
  while R.Flags and FCarry = 0 do
  begin
    Inc(Count);
    Writeln(FoundName: 13, WordAt(DtaSize) + Longint(WordAt(DtaSize + 2)) shl 16: 6, ' ',
      AttrText(Dta[DtaAttr]), ' this year: ', WordAt(DtaDate) shr 9 + 1980 = Year);
    R.AH := $4F;
    MsDos(R);
  end;
  Writeln(Count, ' entries; the search ended with DOS error ', R.AX);
  { open, seek, read by handle }
  Asciiz('README.TXT');
  R.AX := $3D00; { open for reading }
  R.DS := Seg(Buffer);
  R.DX := Ofs(Buffer);
  MsDos(R);
  Check('open');
  Handle := R.AX;
  R.AX := $4200; { seek from the start }
  R.BX := Handle;
  R.CX := 0;
  R.DX := 26;
  MsDos(R);
  Writeln('seek to ', R.AX);
  R.AH := $3F;
  R.BX := Handle;
  R.CX := 10;
  R.DS := Seg(Buffer);
  R.DX := Ofs(Buffer);
  MsDos(R);
  Write('read ', R.AX, ' bytes: ');
  for I := 0 to R.AX - 1 do
    Write(Buffer[I]);
  Writeln;
  R.AH := $3E;
  R.BX := Handle;
  MsDos(R);
  { attributes }
  Asciiz('POINTS.DAT');
  R.AX := $4301;
  R.CX := ReadOnly;
  R.DS := Seg(Buffer);
  R.DX := Ofs(Buffer);
  MsDos(R);
  R.AX := $4300;
  MsDos(R);
  Writeln('POINTS.DAT is read-only: ', R.CX and ReadOnly <> 0);
  R.AX := $4301;
  R.CX := Archive;
  MsDos(R);
  { free space of the current drive }
  R.AH := $36;
  R.DL := 0;
  MsDos(R);
  Writeln('free space known: ', R.AX <> $FFFF, ', bytes per sector ', R.CX);
  { clean up: delete the files, leave and remove the folders }
  for I := 1 to 3 do
  begin
    case I of
      1: Asciiz('README.TXT');
      2: Asciiz('POINTS.DAT');
      3: Asciiz('ALONGF~1.TEX'); { the short name DOS shows for the long one }
    end;
    R.AH := $41;
    R.DS := Seg(Buffer);
    R.DX := Ofs(Buffer);
    MsDos(R);
    Check('delete');
  end;
  RmDir('SUB');
  ChDir('..');
  RmDir('LISTDEMO');
  Writeln('cleaned up: ', DiskFree(0) > 0);
end.
