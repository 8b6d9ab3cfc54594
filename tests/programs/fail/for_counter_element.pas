{ error-at: 7 }
program ForCounterElement;
{ an array element is no FOR control variable (TP 7 error 97) }
var
  Idx: array[1..2] of integer;
begin
  for Idx[1] := 1 to 10 do
    Writeln(Idx[1]);
end.
