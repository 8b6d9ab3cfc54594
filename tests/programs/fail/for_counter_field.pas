{ error-at: 18, 20, 22 }
program ForCounterField;
{ TP 7 takes a field of a variable for a FOR control variable (its address
  is fixed), but not a field reached through a pointer, directly or by
  WITH, nor one of a VAR parameter: TP's code generator needed a variable
  it could address directly (error 97, invalid FOR control variable). }
type
  Cursor = record
    Row, Col: integer;
  end;
  PCursor = ^Cursor;
var
  C: Cursor;
  P: PCursor;

procedure Move(var Where: Cursor);
begin
  for Where.Row := 1 to 3 do Writeln(Where.Row);
  with P^ do
    for Col := 1 to 3 do Writeln(Col);
  New(P);
  for P^.Row := 1 to 3 do Writeln(P^.Row);
  for C.Col := 1 to 2 do Writeln(C.Col);      { a global's field: fine }
end;

begin
  Move(C);
end.
