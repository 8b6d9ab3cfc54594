{ error-at: 13, 14, 15, 16, 17 }
{ TP 7's pointer arithmetic, indexing and Inc/Dec are for character pointers only }
program TypedPointerArith;

var
  P: ^Integer;
  Q: Pointer;
  A: array[1..4] of Integer;
  I: Integer;

begin
  P := @A;
  P := P + 1;
  Q := Q + 1;
  I := P[2];
  Inc(P);
  I := P - P;
end.
