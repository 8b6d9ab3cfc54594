{ fpc: differs - Free Pascal's Objects unit has no TEmsStream }
program objunit_emsstream;
{ TEmsStream: TP kept it in expanded memory in 16 KB pages; here the pages are ordinary
  memory, with the same interface: Init(MinSize, MaxSize) (MaxSize is for DPMI: a real-mode
  stream grows as it is written), PageCount, Seek, Truncate, Read past the end, and the
  CopyFrom of a whole stream into another. }
uses Objects;

var
  E: TEmsStream;
  M: TMemoryStream;
  Buf: array[1..1000] of Byte;
  I, Blocks: Integer;
  Sum, L: Longint;

begin
  E.Init(20000, 40000);
  Writeln('init: status ', E.Status, ' pages ', E.PageCount, ' size ', E.GetSize,
    ' handle set ', E.Handle <> $FFFF);
  for I := 1 to SizeOf(Buf) do
    Buf[I] := I mod 256;
  for Blocks := 1 to 60 do
    E.Write(Buf, SizeOf(Buf));
  Writeln('wrote 60 blocks of 1000: status ', E.Status, ', pages ', E.PageCount,
    ', size ', E.GetSize);
  E.Read(L, SizeOf(L));
  Writeln('read at the end: status ', E.Status, ', value ', L);
  E.Reset;
  E.Seek(16380);
  E.Read(L, SizeOf(L));
  Writeln('longint across the first page boundary: ', L);
  E.Seek(25000);
  E.Truncate;
  Writeln('truncated: size ', E.GetSize, ' pages ', E.PageCount);
  M.Init(0, 4096);
  E.Seek(0);
  M.CopyFrom(E, E.GetSize);
  Writeln('copied into memory: ', M.GetSize, ' bytes, status ', M.Status);
  M.Seek(0);
  Sum := 0;
  while M.GetPos < M.GetSize do
  begin
    M.Read(Buf, SizeOf(Buf));
    for I := 1 to SizeOf(Buf) do
      Inc(Sum, Buf[I]);
  end;
  Writeln('sum of the bytes ', Sum);
  M.Done;
  E.Done;
end.
