{ fpc: differs - Free Pascal's Objects declares Compare with its 32-bit Sw_Integer result, so TP's Integer override does not compile there }
program WordFrequency;
{ Counts the words of a text read from standard input: a TSortedCollection of word records
  keyed on the word finds each word with Search; a second sorted collection, ordered by
  count with Duplicates on, gives the frequency table; a TStringCollection holds the words
  seen once. }

uses Objects;

type
  PWordRec = ^TWordRec;
  TWordRec = record
    Count: Integer;
    Text: String[30];
  end;

  PWordList = ^TWordList;
  TWordList = object(TSortedCollection)
    function KeyOf(Item: Pointer): Pointer; virtual;
    function Compare(Key1, Key2: Pointer): Integer; virtual;
    procedure FreeItem(Item: Pointer); virtual;
  end;

  PByCount = ^TByCount;
  TByCount = object(TSortedCollection)
    function Compare(Key1, Key2: Pointer): Integer; virtual;
    procedure FreeItem(Item: Pointer); virtual;
  end;

function TWordList.KeyOf(Item: Pointer): Pointer;
begin
  KeyOf := @PWordRec(Item)^.Text;
end;

function TWordList.Compare(Key1, Key2: Pointer): Integer;
begin
  if PString(Key1)^ < PString(Key2)^ then Compare := -1
  else if PString(Key1)^ = PString(Key2)^ then Compare := 0
  else Compare := 1;
end;

procedure TWordList.FreeItem(Item: Pointer);
var
  W: PWordRec;
begin
  W := Item;
  Dispose(W);
end;

{ most frequent first; equal counts in any order, as Duplicates allows }
function TByCount.Compare(Key1, Key2: Pointer): Integer;
begin
  Compare := PWordRec(Key2)^.Count - PWordRec(Key1)^.Count;
end;

procedure TByCount.FreeItem(Item: Pointer);
begin
  { the records belong to the word list }
end;

var
  Words: TWordList;
  ByCount: TByCount;
  Once: TStringCollection;
  Line, W: String;
  I, At, Total: Integer;
  R: PWordRec;

procedure AddWord(const S: String);
var
  Key: String;
begin
  Key := S;
  Inc(Total);
  if Words.Search(@Key, At) then
    Inc(PWordRec(Words.At(At))^.Count)
  else
  begin
    New(R);
    R^.Count := 1;
    R^.Text := S;
    Words.AtInsert(At, R);
  end;
end;

procedure ShowTop(N: Integer);
var
  Rank: Integer;

  procedure ShowOne(R: PWordRec); far;
  begin
    Inc(Rank);
    if Rank <= N then
      Writeln(Rank:3, '. ', R^.Text, '':14 - Length(R^.Text), R^.Count:3);
  end;

begin
  Rank := 0;
  ByCount.ForEach(@ShowOne);
end;

procedure CollectOnce;

  procedure Take(R: PWordRec); far;
  begin
    if R^.Count = 1 then
      Once.Insert(NewStr(R^.Text));
  end;

begin
  Words.ForEach(@Take);
end;

begin
  Words.Init(50, 25);
  ByCount.Init(50, 25);
  ByCount.Duplicates := True;
  Once.Init(50, 25);
  Total := 0;
  while not Eof do
  begin
    Readln(Line);
    W := '';
    for I := 1 to Length(Line) + 1 do
      if (I <= Length(Line)) and (UpCase(Line[I]) in ['A'..'Z', '''']) then
      begin
        if Line[I] in ['A'..'Z'] then
          W := W + Chr(Ord(Line[I]) + 32)
        else
          W := W + Line[I];
      end
      else if W <> '' then
      begin
        AddWord(W);
        W := '';
      end;
  end;
  Writeln(Total, ' words, ', Words.Count, ' different');
  for I := 0 to Words.Count - 1 do
    ByCount.Insert(Words.At(I));
  ShowTop(8);
  CollectOnce;
  Write('used once (', Once.Count, '):');
  for I := 0 to Once.Count - 1 do
  begin
    if I mod 8 = 0 then
    begin
      Writeln;
      Write('  ');
    end;
    Write(PString(Once.At(I))^, ' ');
  end;
  Writeln;
  Once.Done;
  ByCount.Done;
  Words.Done;
end.
