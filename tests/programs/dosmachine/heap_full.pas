{ fpc: differs - the heap's size is the DOS machine's (ROOPL_HEAP); FPC grows its heap as it likes }
{ A program that fills the heap, as DOS programs found out how much data fit: it allocates
  blocks while MaxAvail allows, frees them, then allocates without looking and ends in run-time
  error 203 (heap overflow) at the New. The test gives the program a heap of 640 KB
  (heap_full.env), as a PC had at most. }
program HeapFull;

type
  PBlock = ^TBlock;
  TBlock = record
    Data: array[1..16000] of Byte;
    Next: PBlock;
  end;

var
  Head, P: PBlock;
  Count: Integer;
  Before: Longint;

begin
  Before := MemAvail;
  Writeln('room for a block at the start: ', Before > SizeOf(TBlock));
  Head := nil;
  Count := 0;
  while MaxAvail > SizeOf(TBlock) + 64 do
  begin
    New(P);
    P^.Next := Head;
    Head := P;
    Inc(Count);
  end;
  Writeln('blocks while MaxAvail allowed: ', (Count >= 30) and (Count <= 40));
  while Head <> nil do
  begin
    P := Head^.Next;
    Dispose(Head);
    Head := P;
  end;
  Writeln('all memory back: ', MemAvail = Before);
  repeat
    New(P);
    P^.Next := Head;
    Head := P;
  until False;
end.
