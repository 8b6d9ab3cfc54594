{ error-at: 14, 16 }
program ForCounterField;
{ TP 7: the control variable of a FOR loop is a variable identifier; a
  field (also one reached through WITH) or an array element is rejected
  (error 97, invalid FOR control variable). }
type
  Cursor = record
    Row, Col: integer;
  end;
var
  C: Cursor;
  Cells: array[1..3] of integer;
begin
  for C.Row := 1 to 3 do Writeln(C.Row);
  with C do
    for Col := 1 to 3 do Writeln(Col);
  Cells[1] := 0;
end.
