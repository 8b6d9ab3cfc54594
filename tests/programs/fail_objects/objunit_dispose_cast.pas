{ error-at: 26, 27 }
program ObjunitDisposeCast;
{ Dispose takes a pointer variable; a typecast of one is a variable too (TP's variable
  typecast, as in Turbo Vision's `Dispose(PItem(Item))`), but not a typecast of a function's
  result or of an expression. }
uses Objects;

type
  PRec = ^TRec;
  TRec = record
    A: Integer;
  end;

var
  Kept: PRec;

function Latest: Pointer;
begin
  Latest := Kept;
end;

var
  P: Pointer;

begin
  Dispose(PRec(Latest));
  Dispose(PRec(nil));
  New(Kept);
  P := Kept;
  Dispose(PRec(P));
end.
