{ error-at: 12, 13, 14 }
program UntypedDerefValue;
{ P^ of an untyped pointer is a variable without a type: it goes to untyped
  parameters (Move, FillChar, BlockRead...) and typecasts (Word(P^)), but it
  has no value to write, assign or compare }
var
  P: Pointer;
  W: word;
begin
  GetMem(P, 4);
  FillChar(P^, 4, 0);
  Writeln(P^);
  W := P^;
  if P^ = 0 then W := 1;
  W := Word(P^);
  FreeMem(P, 4);
end.
