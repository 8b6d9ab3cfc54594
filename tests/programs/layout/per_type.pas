{ fpc: differs - Free Pascal's real is an 8-byte double; Turbo Pascal's is the 6-byte real whose values and bytes this program shows }
{ Records and arrays whose bytes a program sees and those whose bytes it never sees hold the
  same values: every real is TP's 6-byte real, whatever roopc keeps it in. A sample table
  used only by value, a log record written to a `file of`, fields and elements handed to var
  parameters, an array handed to an open array, a with statement, records reached through
  pointers (New, and GetMem with SizeOf), and one record seen through an untyped pointer. }
program PerType;

type
  Sample = record
    Time: integer;
    Value: real;
    Count: longint;
  end;
  Samples = array[1..5] of Sample;
  LogEntry = record
    Id: word;
    Reading: real;
  end;
  Totals = record
    Sum: real;
    N: integer;
  end;
  Weights = array[1..4] of real;
  PSample = ^Sample;
  Cell = record
    Load: real;
    Cycles: longint;
  end;
  PCell = ^Cell;

var
  S: Samples;
  T: Totals;
  W: Weights;
  Log: file of LogEntry;
  E: LogEntry;
  P: PSample;
  C: PCell;
  Any: pointer;
  Raw: array[0..5] of byte;
  i: integer;

procedure Bump(var X: real; By: real);
begin
  X := X + By;
end;

procedure Twice(var N: integer);
begin
  N := 2 * N;
end;

function Sum(const A: array of real): real;
var
  k: integer;
  r: real;
begin
  r := 0;
  for k := 0 to High(A) do
    r := r + A[k];
  Sum := r;
end;

begin
  for i := 1 to 5 do
  begin
    S[i].Time := i * 10;
    S[i].Value := i / 10;
    S[i].Count := LongInt(i) * 100000;
  end;
  { a real field of a record nothing sees as bytes is still a 6-byte real: 1/3 as TP keeps
    it (the file below compares it with a record that is written as bytes), and 1e-39 below
    the smallest 6-byte real is 0 }
  S[2].Value := 1 / 3;
  S[3].Value := 1e-39;
  Writeln('1e-39 stored: ', S[3].Value:0:1);
  Writeln('Count sum: ', S[4].Count + S[5].Count);

  { fields and elements given to var parameters }
  T.Sum := 0;
  T.N := 3;
  Bump(T.Sum, 0.1);
  Bump(T.Sum, 0.2);
  Twice(T.N);
  Writeln('Sum: ', T.Sum:0:6, ', N = ', T.N);
  with T do
  begin
    Bump(Sum, 1 / 3);
    Twice(N);
  end;
  Writeln('Sum: ', T.Sum:0:6, ', N = ', T.N);

  { an array given to an open array }
  for i := 1 to 4 do
    W[i] := 1 / i;
  Writeln('Sum of weights: ', Sum(W):0:6);

  { a record written to a typed file and read back }
  Assign(Log, 'PERTYPE.DAT');
  Rewrite(Log);
  for i := 1 to 3 do
  begin
    E.Id := i;
    E.Reading := S[i].Value;
    Write(Log, E);
  end;
  Writeln('Log: ', FileSize(Log), ' records of ', SizeOf(LogEntry), ' bytes');
  Seek(Log, 1);
  Read(Log, E);
  Writeln('Entry ', E.Id, ' equals its sample: ', E.Reading = S[2].Value);
  E.Reading := E.Reading * 3;
  S[2].Value := S[2].Value * 3;
  Writeln('Three times it, the same: ', E.Reading = S[2].Value);
  Close(Log);
  Erase(Log);

  { through pointers: New, and GetMem sized by SizeOf }
  New(P);
  P^ := S[4];
  P^.Value := P^.Value + 0.05;
  Writeln('P^: ', P^.Time, ' ', P^.Value:0:6, ' ', P^.Count);
  Dispose(P);
  GetMem(C, SizeOf(Cell));
  C^.Load := 2.5;
  C^.Cycles := 70000;
  Writeln('Cell is ', SizeOf(Cell), ' bytes: ', C^.Load:0:1, ' ', C^.Cycles);
  { the same record through an untyped pointer, and its first six bytes: the real }
  Any := C;
  Writeln('Through a pointer: ', PCell(Any)^.Cycles);
  Move(C^, Raw, 6);
  Write('Bytes of 2.5:');
  for i := 0 to 5 do
    Write(' ', Raw[i]);
  Writeln;
  FreeMem(C, SizeOf(Cell));
end.
