{ error-at: 12, 13 }
program ProcAddressAssignBad;
{ "@P := Ptr" sets a procedural variable from a pointer; it needs a
  procedural variable on the left and a pointer on the right }
type
  Proc = procedure;
var
  P: Proc;
  N: integer;
  Ptr: Pointer;
begin
  @P := 5;
  @N := Ptr;
  @P := Ptr;
end.
