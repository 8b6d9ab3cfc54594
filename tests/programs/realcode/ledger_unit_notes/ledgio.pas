unit LedgIO;
{ entries of the cash book and the shared line counter }

interface

const
  MaxEntries = 20;

type
  Entry = record
    Text: string[18];
    Amount: longint;        { pence; negative for payments }
  end;

var
  Entries: array[1..MaxEntries] of Entry;
  NEntries: integer;
  Row: integer;             { the current line of any listing }

function Pounds(P: longint): string;

implementation

function Pounds(P: longint): string;
var S, T: string[12]; Neg: boolean;
begin
  Neg := P < 0;
  if Neg then P := -P;
  Str(P div 100, S);
  Str(P mod 100 + 100, T);
  if Neg then S := '-' + S;
  Pounds := S + '.' + Copy(T, 2, 2);
end;

begin
  NEntries := 0;
end.
Unit history: LEDGIO 1.0 (c) the club's treasurer, "don't touch
