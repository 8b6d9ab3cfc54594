{ error-at: 10 }
program ForCounterElement;
{ an array element at a constant index is a valid FOR counter in TP 7, one
  at a variable index is not (TP 7 error 97) }
var
  Idx: array[1..2] of integer;
  K: integer;
begin
  for Idx[1] := 1 to 3 do Writeln(Idx[1]);
  for Idx[K] := 1 to 10 do
    Writeln(Idx[K]);
end.
