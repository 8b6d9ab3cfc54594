{ error-at: 16, 17 }
{ warning-at: 14, 15, 16, 17 }
{ warning-text: 'Port' reaches no I/O port in a native executable }
{ Port and PortW elements may be read and assigned, not passed as variables (TP's rule); every
  use warns that a native executable has no I/O ports. }
program MachinePortVarParam;

var
  B: Byte;

procedure Bump(var X: Byte); begin Inc(X) end;

begin
  B := Port[$60];
  Port[$61] := B or 3;
  Bump(Port[$61]);
  Inc(Port[$61]);
end.
