{ error-at: 19, 20, 21, 22, 23, 24, 25, 26 }
{ With $X- the extended syntax is off: no null-terminated string rules, no function call
  as a statement }
{$X-}
program XMinus;

var
  P: PChar;
  A: array[0..9] of Char;
  C: Char;

function Twice(N: Integer): Integer;
begin
  Twice := 2 * N;
end;

begin
  P := @A;
  P := 'literal';
  P := A;
  P := P + 1;
  C := P[1];
  Inc(P);
  Writeln(P);
  A := 'short';
  Twice(3);
end.
