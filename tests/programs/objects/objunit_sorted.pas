{ fpc: differs - Free Pascal's Objects declares Compare and Search's index with its 32-bit Sw_Integer, so TP's Integer overrides do not compile there }
program objunit_sorted;
{ TSortedCollection: an order of the program's own (Compare on KeyOf), Insert keeping it,
  Search, IndexOf, and Duplicates (an equal key is left out, or inserted before the equal
  ones); TStringCollection (PString items, DisposeStr) and TStrCollection (PChar items). }
uses Objects;

type
  PEntry = ^TEntry;
  TEntry = record
    Word: String[15];
    Count: Integer;
  end;

  { entries sorted by their count, then by the word }
  PByCount = ^TByCount;
  TByCount = object(TSortedCollection)
    function Compare(Key1, Key2: Pointer): Integer; virtual;
    procedure FreeItem(Item: Pointer); virtual;
  end;

  { entries sorted by their word: KeyOf gives the word }
  PByWord = ^TByWord;
  TByWord = object(TSortedCollection)
    function Compare(Key1, Key2: Pointer): Integer; virtual;
    function KeyOf(Item: Pointer): Pointer; virtual;
    procedure FreeItem(Item: Pointer); virtual;
  end;

function TByCount.Compare(Key1, Key2: Pointer): Integer;
var
  A, B: PEntry;
begin
  A := Key1;
  B := Key2;
  if A^.Count < B^.Count then Compare := -1
  else if A^.Count > B^.Count then Compare := 1
  else if A^.Word < B^.Word then Compare := -1
  else if A^.Word > B^.Word then Compare := 1
  else Compare := 0;
end;

procedure TByCount.FreeItem(Item: Pointer);
begin
  Dispose(PEntry(Item));
end;

function TByWord.Compare(Key1, Key2: Pointer): Integer;
begin
  if PString(Key1)^ < PString(Key2)^ then Compare := -1
  else if PString(Key1)^ > PString(Key2)^ then Compare := 1
  else Compare := 0;
end;

function TByWord.KeyOf(Item: Pointer): Pointer;
begin
  KeyOf := @PEntry(Item)^.Word;
end;

procedure TByWord.FreeItem(Item: Pointer);
begin
  { the entries belong to the other collection }
end;

function NewEntry(const W: String; N: Integer): PEntry;
var
  E: PEntry;
begin
  New(E);
  E^.Word := W;
  E^.Count := N;
  NewEntry := E;
end;

function MakePChar(const S: String): PChar;
var
  P: PChar;
begin
  GetMem(P, Length(S) + 1);
  if Length(S) > 0 then
    Move(S[1], P^, Length(S));
  PByteArray(P)^[Length(S)] := 0;
  MakePChar := P;
end;

function PCharText(P: PChar): String;
var
  S: String;
  I: Integer;
begin
  S := '';
  I := 0;
  while PByteArray(P)^[I] <> 0 do
  begin
    S := S + Chr(PByteArray(P)^[I]);
    Inc(I);
  end;
  PCharText := S;
end;

const
  Words: array[1..8] of String[8] =
    ('the', 'cat', 'sat', 'on', 'the', 'mat', 'the', 'end');

var
  ByCount: TByCount;
  ByWord: TByWord;
  Names: TStringCollection;
  Strs: TStrCollection;
  E: PEntry;
  Key: String;
  I, At: Integer;
  Found: Boolean;
  P: PString;
  C: PChar;

begin
  ByCount.Init(4, 4);
  ByWord.Init(4, 4);
  for I := 1 to 8 do
  begin
    Key := Words[I];
    if ByWord.Search(@Key, At) then
      Inc(PEntry(ByWord.At(At))^.Count)
    else
      ByWord.AtInsert(At, NewEntry(Key, 1));
  end;
  Write('by word:');
  for I := 0 to ByWord.Count - 1 do
    with PEntry(ByWord.At(I))^ do
      Write(' ', Word, '=', Count);
  Writeln;
  for I := 0 to ByWord.Count - 1 do
    ByCount.Insert(ByWord.At(I));
  Write('by count:');
  for I := 0 to ByCount.Count - 1 do
    with PEntry(ByCount.At(I))^ do
      Write(' ', Word, '=', Count);
  Writeln;
  Key := 'mat';
  Found := ByWord.Search(@Key, At);
  Writeln('Search mat: ', Found, ' at ', At);
  Key := 'dog';
  Found := ByWord.Search(@Key, At);
  Writeln('Search dog: ', Found, ' at ', At);
  E := ByWord.At(2);
  Writeln('IndexOf ', E^.Word, ': ', ByCount.IndexOf(E), ' and ', ByWord.IndexOf(E));

  { Duplicates off: an entry with a key already there is not inserted }
  E := NewEntry('sat', 1);
  ByCount.Insert(E);
  Writeln('count after a duplicate: ', ByCount.Count);
  { Duplicates on: inserted before the equal ones; IndexOf finds the item itself }
  ByCount.Duplicates := True;
  ByCount.Insert(E);
  Write('with duplicates:');
  for I := 0 to ByCount.Count - 1 do
    with PEntry(ByCount.At(I))^ do
      Write(' ', Word, '=', Count);
  Writeln;
  Writeln('IndexOf the new sat: ', ByCount.IndexOf(E), ', the old one: ',
    ByCount.IndexOf(ByWord.At(4)));
  ByWord.Done;
  ByCount.Done;

  Names.Init(5, 5);
  Names.Insert(NewStr('Wirth'));
  Names.Insert(NewStr('Kahn'));
  Names.Insert(NewStr('Hejlsberg'));
  { a name already there is not inserted: it stays the program's to dispose of }
  P := NewStr('Kahn');
  At := Names.Count;
  Names.Insert(P);
  if Names.Count = At then
    DisposeStr(P);
  Names.Insert(NewStr('Anders'));
  Write('names:');
  for I := 0 to Names.Count - 1 do
    Write(' ', PString(Names.At(I))^);
  Writeln(' (', Names.Count, ')');
  Key := 'Kahn';
  Writeln('Kahn at ', Names.IndexOf(@Key));
  Names.Done;

  Strs.Init(5, 5);
  Strs.Insert(MakePChar('zebra'));
  Strs.Insert(MakePChar('ant'));
  Strs.Insert(MakePChar('Zebra'));
  C := MakePChar('ant');
  At := Strs.Count;
  Strs.Insert(C);
  if Strs.Count = At then
    FreeMem(C, 4);
  Strs.Insert(MakePChar('bee'));
  Write('strs:');
  for I := 0 to Strs.Count - 1 do
    Write(' ', PCharText(Strs.At(I)));
  Writeln(' (', Strs.Count, ')');
  Strs.Done;
end.
