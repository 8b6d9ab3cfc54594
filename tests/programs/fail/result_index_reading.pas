{ error-at: 11 }
program ResultIndexReading;
{ Inside a string function F, "F[I] := C" assigns a character of the
  result; in an expression, F is a call (TP), so reading F[I] in a function
  with parameters lacks its arguments }
function Stars(N: integer): string;
var I: integer;
begin
  for I := 1 to N do Stars[I] := '*';
  Stars[0] := Chr(N);
  if Stars[1] = '*' then Writeln('starred');
end;

begin
  Writeln(Stars(3));
end.
