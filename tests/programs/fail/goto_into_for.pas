{ error-at: 10, 17 }
program GotoIntoFor;
{ Jumping into a FOR or WITH statement from outside it: Turbo Pascal
  compiled it and left the loop's limit (or the WITH record) undefined;
  roopc reports it at the GOTO, since C++ cannot jump past the loop's
  set-up.  Jumping out of them, and within them, is fine. }
label Inside, InWith, Out;
var I: integer; R: record A, B: integer end;
begin
  goto Inside;
  for I := 1 to 3 do
  begin
Inside:
    Writeln(I);
    if I = 2 then goto Out;
  end;
  goto InWith;
  with R do
  begin
InWith:
    A := 1;
  end;
Out:
end.
