{ fpc: differs - Free Pascal's Graph unit needs a display, and the run-time error message is the project's; the picture drawn before the error is kept (rterr_in_graphics.png) }
program RtErr_In_Graphics;
{$R+}
uses Graph;

var
  Gd, Gm, I: Integer;
  Heights: array[1..5] of Integer;

begin
  Gd := Detect;
  InitGraph(Gd, Gm, '');
  for I := 1 to 5 do
    Heights[I] := I * 40;
  I := 0;
  repeat
    Inc(I);
    SetFillStyle(SolidFill, I);
    Bar(I * 60, 400 - Heights[I], I * 60 + 40, 400);
  until False;
end.
