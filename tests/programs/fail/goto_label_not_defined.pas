{ error-at: 10 }
program GotoLabelNotDefined;
{ a GOTO to a label that the block declares but never puts on a statement
  (TP 7 error 82, undefined label in preceding statement part); a label
  that is declared and never used is fine }
label Done, Unused;
var I: integer;
begin
  for I := 1 to 10 do
    if I * I > 20 then goto Done;
  Writeln('no square above 20');
end.
