{ fpc: same }
program LibrarySearch;
{ The lending desk of a school library: a catalogue in a TCollection, searched with
  FirstThat and LastThat and local far functions that read the search key, a date and a
  counter from the procedure that asks. }

uses Objects;

type
  PBook = ^TBook;
  TBook = object(TObject)
    Title: PString;
    Author: PString;
    Year: Integer;
    OnLoan: Boolean;
    DueDay: Integer;   { day of the year the loan ends }
    constructor Init(ATitle, AAuthor: String; AYear: Integer);
    destructor Done; virtual;
    procedure Lend(Day: Integer);
  end;

constructor TBook.Init(ATitle, AAuthor: String; AYear: Integer);
begin
  inherited Init;
  Title := NewStr(ATitle);
  Author := NewStr(AAuthor);
  Year := AYear;
end;

destructor TBook.Done;
begin
  DisposeStr(Title);
  DisposeStr(Author);
  inherited Done;
end;

procedure TBook.Lend(Day: Integer);
begin
  OnLoan := True;
  DueDay := Day + 14;
end;

var
  Catalogue: PCollection;

procedure ByAuthor(Name: String);
var
  Looked: Integer;
  First, Last: PBook;

  function Wrote(B: PBook): Boolean; far;
  begin
    Inc(Looked);
    Wrote := B^.Author^ = Name;
  end;

begin
  Looked := 0;
  First := Catalogue^.FirstThat(@Wrote);
  Last := Catalogue^.LastThat(@Wrote);
  Write(Name, ': ');
  if First = nil then
    Writeln('nothing in the catalogue (', Looked, ' books looked at)')
  else if First = Last then
    Writeln('only "', First^.Title^, '"')
  else
    Writeln('first "', First^.Title^, '", last "', Last^.Title^, '"');
end;

procedure OldestBefore(Limit: Integer);
var
  B: PBook;

  function OlderThan(Book: PBook): Boolean; far;
  begin
    OlderThan := Book^.Year < Limit;
  end;

begin
  B := Catalogue^.LastThat(@OlderThan);
  if B <> nil then
    Writeln('Last book added from before ', Limit, ': ', B^.Title^, ' (', B^.Year, ')')
  else
    Writeln('No book from before ', Limit);
end;

procedure Overdue(Today: Integer);
var
  Count: Integer;
  B: PBook;

  function IsLate(Book: PBook): Boolean; far;
  begin
    IsLate := Book^.OnLoan and (Book^.DueDay < Today);
  end;

  procedure Remind(Book: PBook); far;
  begin
    if IsLate(Book) then
    begin
      Inc(Count);
      Writeln('  reminder: "', Book^.Title^, '" was due on day ', Book^.DueDay);
    end;
  end;

begin
  Writeln('Day ', Today, ':');
  B := Catalogue^.FirstThat(@IsLate);
  if B = nil then
    Writeln('  nothing overdue')
  else
  begin
    Count := 0;
    Catalogue^.ForEach(@Remind);
    Writeln('  ', Count, ' overdue, the first on the shelf list is "', B^.Title^, '"');
  end;
end;

function Find(const Title: String): PBook;

  function Named(B: PBook): Boolean; far;
  begin
    Named := B^.Title^ = Title;
  end;

begin
  Find := Catalogue^.FirstThat(@Named);
end;

begin
  Catalogue := New(PCollection, Init(10, 10));
  with Catalogue^ do
  begin
    Insert(New(PBook, Init('Treasure Island', 'Stevenson', 1883)));
    Insert(New(PBook, Init('The Hobbit', 'Tolkien', 1937)));
    Insert(New(PBook, Init('Kidnapped', 'Stevenson', 1886)));
    Insert(New(PBook, Init('Charlotte''s Web', 'White', 1952)));
    Insert(New(PBook, Init('Matilda', 'Dahl', 1988)));
    Insert(New(PBook, Init('The Black Arrow', 'Stevenson', 1888)));
    Insert(New(PBook, Init('Danny the Champion', 'Dahl', 1975)));
  end;
  ByAuthor('Stevenson');
  ByAuthor('Dahl');
  ByAuthor('White');
  ByAuthor('Austen');
  OldestBefore(1900);
  OldestBefore(1950);
  OldestBefore(1800);
  Find('The Hobbit')^.Lend(40);
  Find('Matilda')^.Lend(50);
  Find('Kidnapped')^.Lend(61);
  Overdue(45);
  Overdue(66);
  Overdue(80);
  Dispose(Catalogue, Done);
end.
