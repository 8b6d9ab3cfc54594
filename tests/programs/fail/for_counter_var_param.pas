{ error-at: 8, 16 }
program ForCounterVarParam;
{ A global is a valid FOR counter inside a procedure (TP 7), but a VAR
  parameter is not, nor is a local of the enclosing procedure (Free
  Pascal's TP mode rejects both, as TP 7 did). }
procedure Count(var N: integer);
begin
  for N := 1 to 3 do Write(N);
end;

procedure Outer;
var K: integer;

  procedure Inner;
  begin
    for K := 1 to 3 do Write(K);
  end;

begin
  Inner;
end;

var G: integer;
begin
  Count(G);
  Outer;
end.
