{ fpc: differs - Free Pascal's FindFirst for Linux matches *.* only against names that have a dot (not README, not the SOURCE directory); DOS matches every name }
{ DIRSORT - a DIR replacement that sorts: FindFirst/FindNext collect the entries of a
  directory (sub-directories too), the list is sorted by extension then name as DIR /OE did,
  and printed in DIR's columns with FSplit's name and extension, the size or <DIR>, and the
  date and time unpacked from the DOS time stamp. The program builds its sample directory
  first, stamping each file with a date by SetFTime. }
program DirSort;

uses Dos;

const
  MaxFiles = 50;

type
  TItem = record
    Name: NameStr;
    Ext: ExtStr;
    Size: Longint;
    Time: Longint;
    IsDir: Boolean;
  end;

var
  Items: array[1..MaxFiles] of TItem;
  Count: Integer;

procedure MakeFile(const Name: string; Bytes: Word; Day, Hour: Word);
var
  F: file;
  DT: DateTime;
  T: Longint;
  B: array[1..512] of Byte;
begin
  FillChar(B, SizeOf(B), Ord('x'));
  Assign(F, Name);
  Rewrite(F, 1);
  while Bytes > 0 do
    if Bytes > SizeOf(B) then
    begin
      BlockWrite(F, B, SizeOf(B));
      Dec(Bytes, SizeOf(B));
    end
    else
    begin
      BlockWrite(F, B, Bytes);
      Bytes := 0;
    end;
  DT.Year := 1993; DT.Month := 6; DT.Day := Day;
  DT.Hour := Hour; DT.Min := 15; DT.Sec := 0;
  PackTime(DT, T);
  SetFTime(F, T);
  Close(F);
end;

procedure Collect(const Mask: string);
var
  SR: SearchRec;
  D: DirStr;
begin
  Count := 0;
  FindFirst(Mask, AnyFile, SR);
  while (DosError = 0) and (Count < MaxFiles) do
  begin
    if (SR.Name <> '.') and (SR.Name <> '..') then
    begin
      Inc(Count);
      with Items[Count] do
      begin
        FSplit(SR.Name, D, Name, Ext);
        IsDir := SR.Attr and Directory <> 0;
        if IsDir then
          Size := 0
        else
          Size := SR.Size;
        Time := SR.Time;
      end;
    end;
    FindNext(SR);
  end;
end;

function Before(const A, B: TItem): Boolean;
begin
  if A.IsDir <> B.IsDir then
    Before := A.IsDir
  else if A.Ext <> B.Ext then
    Before := A.Ext < B.Ext
  else
    Before := A.Name < B.Name;
end;

procedure Sort;
var
  I, J: Integer;
  T: TItem;
begin
  for I := 2 to Count do
  begin
    T := Items[I];
    J := I - 1;
    while (J >= 1) and Before(T, Items[J]) do
    begin
      Items[J + 1] := Items[J];
      Dec(J);
    end;
    Items[J + 1] := T;
  end;
end;

function Two(N: Word): string;
var
  S: string[2];
begin
  Str(N: 2, S);
  if S[1] = ' ' then
    S[1] := '0';
  Two := S;
end;

procedure List;
var
  I, Files: Integer;
  Total: Longint;
  DT: DateTime;
  E: ExtStr;
begin
  Files := 0;
  Total := 0;
  for I := 1 to Count do
    with Items[I] do
    begin
      E := Copy(Ext, 2, 3);
      Write(Name, '': 9 - Length(Name), E, '': 4 - Length(E));
      if IsDir then
        Write('<DIR>': 10)
      else
      begin
        Write(Size: 10);
        Inc(Files);
        Inc(Total, Size);
      end;
      if not IsDir then
      begin
        UnpackTime(Time, DT);
        Write('  ', Two(DT.Month), '-', Two(DT.Day), '-', Two(DT.Year mod 100), '  ',
          DT.Hour: 2, ':', Two(DT.Min));
      end;
      Writeln;
    end;
  Writeln(Files: 9, ' file(s) ', Total: 10, ' bytes');
end;

begin
  MkDir('DIRTEST');
  MkDir('DIRTEST\SOURCE');
  MakeFile('DIRTEST\README', 1200, 1, 8);
  MakeFile('DIRTEST\MAIN.PAS', 5321, 12, 10);
  MakeFile('DIRTEST\UTIL.PAS', 877, 3, 14);
  MakeFile('DIRTEST\MAIN.EXE', 20480, 12, 11);
  MakeFile('DIRTEST\NOTES.TXT', 64, 30, 23);
  MakeFile('DIRTEST\A.TXT', 0, 2, 9);
  Collect('DIRTEST\*.*');
  Sort;
  Writeln(' Directory of DIRTEST');
  Writeln;
  List;
  Collect('DIRTEST\*.PAS');
  Writeln(Count, ' Pascal sources');
end.
