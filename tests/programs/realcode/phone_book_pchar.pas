{ fpc: same }
{ PHONES - a small phone book kept in a typed file whose records hold their names as
  null-terminated strings (zero-based character arrays, so the file can be shared with a C
  program, as the manual of the time suggested). Entries are added, sorted in memory with
  StrIComp, searched with StrPos after StrUpper, and one is changed in place with Seek. }
program Phones;

uses Strings;

type
  TName = array[0..23] of Char;
  TNumber = array[0..15] of Char;
  TEntry = record
    Name: TName;
    Number: TNumber;
    Calls: Word;
  end;

const
  FileName = 'PHONES.DAT';
  MaxEntries = 20;

var
  Book: file of TEntry;
  List: array[1..MaxEntries] of TEntry;
  Count: Integer;

procedure AddEntry(Name, Number: PChar; Calls: Word);
var
  E: TEntry;
begin
  FillChar(E, SizeOf(E), 0);
  StrLCopy(E.Name, Name, SizeOf(E.Name) - 1);
  StrLCopy(E.Number, Number, SizeOf(E.Number) - 1);
  E.Calls := Calls;
  Write(Book, E);
end;

procedure LoadAll;
begin
  Reset(Book);
  Count := 0;
  while not Eof(Book) and (Count < MaxEntries) do
  begin
    Inc(Count);
    Read(Book, List[Count]);
  end;
  Close(Book);
end;

procedure SortByName;
var
  I, J: Integer;
  T: TEntry;
begin
  for I := 1 to Count - 1 do
    for J := I + 1 to Count do
      if StrIComp(List[I].Name, List[J].Name) > 0 then
      begin
        T := List[I];
        List[I] := List[J];
        List[J] := T;
      end;
end;

procedure Show(const Title: string);
var
  I: Integer;
begin
  Writeln(Title);
  for I := 1 to Count do
    with List[I] do
      Writeln('  ', Name, '': SizeOf(TName) - StrLen(Name), Number, '': 16 - StrLen(Number), Calls: 3);
end;

procedure Search(Part: PChar);
var
  I, Found: Integer;
  Key, Upper: TName;
begin
  StrLCopy(Key, Part, SizeOf(Key) - 1);
  StrUpper(Key);
  Found := 0;
  Write('search "', Part, '":');
  for I := 1 to Count do
  begin
    StrCopy(Upper, List[I].Name);
    StrUpper(Upper);
    if StrPos(Upper, Key) <> nil then
    begin
      Write(' ', List[I].Name);
      Inc(Found);
    end;
  end;
  if Found = 0 then
    Write(' nothing');
  Writeln;
end;

procedure CountCall(Name: PChar);
var
  E: TEntry;
  Pos: Longint;
begin
  Reset(Book);
  Pos := 0;
  while not Eof(Book) do
  begin
    Read(Book, E);
    if StrIComp(E.Name, Name) = 0 then
    begin
      Inc(E.Calls);
      Seek(Book, Pos);
      Write(Book, E);
      Break;
    end;
    Inc(Pos);
  end;
  Close(Book);
end;

begin
  Assign(Book, FileName);
  Rewrite(Book);
  AddEntry('Schmidt, Anna', '030 555 1234', 3);
  AddEntry('adams, john', '+1 617 555 0101', 12);
  AddEntry('Kowalski, Piotr', '022 555 98 76', 0);
  AddEntry('Borland International', '408 431 1000', 7);
  AddEntry('a name that is far too long for the field', '1', 1);
  Close(Book);
  LoadAll;
  Writeln(Count, ' entries, ', SizeOf(TEntry), ' bytes each');
  SortByName;
  Show('sorted:');
  Search('ski');
  Search('AN');
  Search('xyz');
  CountCall('KOWALSKI, PIOTR');
  CountCall('Kowalski, Piotr');
  LoadAll;
  Show('after two calls to Kowalski:');
end.
