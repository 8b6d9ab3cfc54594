{ fpc: same }
{ SORTANY.PAS - one sort routine for arrays of any record type, in the
  style of the library routines of the late 80s: the array is an untyped
  VAR parameter, the element size and a comparison function are passed in,
  elements are swapped with Move through a scratch buffer on the heap, and
  the array is reached through a typecast to an array of bytes.  The same
  routine sorts a table on the heap, reached through an untyped pointer. }
program SortAny;

type
  TBytes = array[0..65519] of byte;
  CompareFunc = function(var A, B): integer;

  Part = record
    Code: string[6];
    Stock: integer;
  end;

  Town = record
    Name: string[10];
    People: longint;
    Area: word;
  end;

const
  NParts = 6;
  NTowns = 5;

type
  TownArray = array[1..NTowns] of Town;

var
  Parts: array[1..NParts] of Part;
  Towns: Pointer;
  I: integer;

procedure SortBlock(var Base; Count, Size: word; Less: CompareFunc);
var
  Tmp: Pointer;
  I, J: word;
begin
  GetMem(Tmp, Size);
  for I := 0 to Count - 2 do
    for J := Count - 1 downto I + 1 do
      if Less(TBytes(Base)[J * Size], TBytes(Base)[(J - 1) * Size]) < 0 then
      begin
        Move(TBytes(Base)[J * Size], Tmp^, Size);
        Move(TBytes(Base)[(J - 1) * Size], TBytes(Base)[J * Size], Size);
        Move(Tmp^, TBytes(Base)[(J - 1) * Size], Size);
      end;
  FreeMem(Tmp, Size);
end;

function ByCode(var A, B): integer; far;
begin
  if Part(A).Code < Part(B).Code then ByCode := -1
  else if Part(A).Code > Part(B).Code then ByCode := 1
  else ByCode := 0;
end;

function ByStockDown(var A, B): integer; far;
begin
  ByStockDown := Part(B).Stock - Part(A).Stock;
end;

function ByDensity(var A, B): integer; far;
var DA, DB: longint;
begin
  DA := Town(A).People div Town(A).Area;
  DB := Town(B).People div Town(B).Area;
  if DA < DB then ByDensity := -1 else if DA > DB then ByDensity := 1 else ByDensity := 0;
end;

procedure SetPart(N: integer; const C: string; S: integer);
begin
  Parts[N].Code := C; Parts[N].Stock := S;
end;

procedure SetTown(N: integer; const Name: string; P: longint; A: word);
begin
  TownArray(Towns^)[N].Name := Name;
  TownArray(Towns^)[N].People := P;
  TownArray(Towns^)[N].Area := A;
end;

procedure ShowParts(const Title: string);
begin
  Write(Title: 10, ':');
  for I := 1 to NParts do Write(' ', Parts[I].Code, '=', Parts[I].Stock);
  Writeln;
end;

begin
  SetPart(1, 'B-220', 14); SetPart(2, 'A-101', 3); SetPart(3, 'C-007', 41);
  SetPart(4, 'A-017', 3); SetPart(5, 'B-119', 27); SetPart(6, 'A-230', 9);
  ShowParts('as given');
  SortBlock(Parts, NParts, SizeOf(Part), ByCode);
  ShowParts('by code');
  SortBlock(Parts, NParts, SizeOf(Part), ByStockDown);
  ShowParts('by stock');

  GetMem(Towns, NTowns * SizeOf(Town));
  SetTown(1, 'Ashby', 11200, 14); SetTown(2, 'Brill', 1890, 9);
  SetTown(3, 'Chard', 13000, 31); SetTown(4, 'Dunster', 820, 7);
  SetTown(5, 'Eye', 2150, 3);
  SortBlock(Towns^, NTowns, SizeOf(Town), ByDensity);
  for I := 1 to NTowns do
    with TownArray(Towns^)[I] do
      Writeln(Name: 10, People: 7, Area: 4, People div Area: 6);
  FreeMem(Towns, NTowns * SizeOf(Town));
end.
