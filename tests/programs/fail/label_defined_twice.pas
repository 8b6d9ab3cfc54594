{ error-at: 12 }
program LabelDefinedTwice;
{ a label marks one statement of its block (TP 7 error 81) }
label 10;
var I: integer;
begin
  I := 0;
10:
  Inc(I);
  if I < 3 then goto 10;
  repeat
    10: Dec(I);
  until I = 0;
end.
