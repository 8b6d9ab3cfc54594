{ fpc: same }
program PtrUntypedDeref;
{ P^ of an untyped Pointer is a variable of no type: TP lets it go to untyped parameters
  (FillChar, Move, BlockRead, BlockWrite, a routine's own var parameter) and be typecast,
  the way buffers from GetMem were handled. }
type
  TBuf = array[1..8] of Byte;
  PInt = ^Integer;

var
  P, Q: Pointer;
  F: file;
  N, I: Word;
  Sum: Longint;

procedure Total(var Data; Count: Word; var S: Longint);
var
  K: Word;
begin
  S := 0;
  for K := 1 to Count do
    S := S + TBuf(Data)[K];
end;

procedure Fill(var Data; Count: Word);
var
  K: Word;
begin
  for K := 1 to Count do
    TBuf(Data)[K] := K * 10;
end;

begin
  GetMem(P, 8);
  GetMem(Q, 8);
  FillChar(P^, 8, 7);
  Move(P^, Q^, 8);
  Total(Q^, 8, Sum);
  Writeln('sum after FillChar and Move: ', Sum);
  Fill(P^, 8);
  Writeln('TBuf(P^)[3] = ', TBuf(P^)[3]);
  Integer(Q^) := -300;
  Writeln('Integer(Q^) = ', Integer(Q^), ', PInt(Q)^ = ', PInt(Q)^);
  Assign(F, 'ptrdrf.tmp');
  Rewrite(F, 1);
  BlockWrite(F, P^, 8, N);
  Close(F);
  FillChar(Q^, 8, 0);
  Reset(F, 1);
  BlockRead(F, Q^, 8, N);
  Close(F);
  Erase(F);
  Write('read back', N:2, ' bytes:');
  for I := 1 to 8 do
    Write(' ', TBuf(Q^)[I]);
  Writeln;
  FreeMem(P, 8);
  FreeMem(Q, 8);
end.
