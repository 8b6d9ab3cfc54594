{ error-at: 11, 14, 17, 22, 31 }
{ TP 7's interrupt procedures: a procedure at the outermost level whose parameters, if any,
  are the register pseudo-parameters Flags, CS, IP, AX, BX, CX, DX, SI, DI, DS, ES, BP of type
  Word in this order, leading ones left out. Not a function, not nested, not called directly. }
program InterruptProcedureHeading;

var
  Ticks: Longint;

{ an ordinary parameter }
procedure Counter(Step: Integer); interrupt;
begin Inc(Ticks, Step) end;
{ registers, but not the tail of the list }
procedure Adder(AX, BX: Word); interrupt;
begin AX := AX + BX end;
{ a function }
function Status: Word; interrupt;
begin Status := 0 end;

procedure Outer;
  { nested }
  procedure Inner; interrupt;
  begin end;
begin
end;

procedure Tick; interrupt;
begin Inc(Ticks) end;

begin
  Tick;
end.
