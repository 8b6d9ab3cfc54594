{ error-at: 8 }
program InlineMachineCode;
{ TP 7's inline directive: the routine's body is machine code (here CLI and STI).
  roopc says so once, at the directive; the routine is not reported again as a
  forward declaration that was never defined. }
var
  N: Integer;
procedure DisableInterrupts; inline($FA);
procedure EnableInterrupts; begin end;
begin
  N := 1;
  DisableInterrupts;
  EnableInterrupts;
  Writeln(N);
end.
