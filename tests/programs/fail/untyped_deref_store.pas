{ error-at: 9, 10 }
program UntypedDerefStore;
{ P^ of an untyped pointer has no type: it cannot be read or assigned as a value }
var
  P: Pointer;
  I: Integer;
begin
  GetMem(P, 2);
  I := P^;
  P^ := I;
end.
