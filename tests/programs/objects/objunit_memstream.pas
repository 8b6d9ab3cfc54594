{ fpc: same }
program objunit_memstream;
{ TMemoryStream: Write and Read of values and buffers across its blocks (a 16-byte block size
  here), Seek, GetPos, GetSize, Truncate, WriteStr/ReadStr (a length byte, nil for ''),
  StrWrite/StrRead (a word length, nil for an empty PChar), CopyFrom into a second stream,
  and what reading past the end does: stReadError, a zero-filled buffer, GetPos -1, the
  StreamError procedure called, until Reset. }
uses Objects;

var
  Errors: Integer;

procedure Report(var S: TStream); far;
begin
  Inc(Errors);
  Writeln('  StreamError: status ', S.Status, ' info ', S.ErrorInfo);
end;

procedure ShowState(const What: String; var S: TStream);
begin
  Writeln(What, ': pos ', S.GetPos, ' size ', S.GetSize, ' status ', S.Status);
end;

const
  Handler: Pointer = @Report; { a routine's address in a typed constant }

var
  S, T: TMemoryStream;
  I, N: Integer;
  L: Longint;
  W: Word;
  B: array[1..40] of Byte;
  Sum: Longint;
  P: PString;
  Line: String;
  C: PChar;
  Text: array[0..9] of Char;

begin
  S.Init(0, 16);
  ShowState('new', S);
  for I := 1 to 10 do
    S.Write(I, SizeOf(I));
  L := 123456789;
  S.Write(L, SizeOf(L));
  ShowState('after 11 values', S);
  for I := 1 to 40 do
    B[I] := I * 3;
  S.Write(B, SizeOf(B));
  ShowState('after the buffer', S);
  S.Seek(0);
  Sum := 0;
  for I := 1 to 10 do
  begin
    S.Read(N, SizeOf(N));
    Inc(Sum, N);
  end;
  S.Read(L, SizeOf(L));
  Writeln('sum ', Sum, ', longint ', L);
  FillChar(B, SizeOf(B), 0);
  S.Read(B, SizeOf(B));
  Writeln('B[1] ', B[1], ' B[17] ', B[17], ' B[40] ', B[40]);
  S.Seek(6);
  S.Read(N, SizeOf(N));
  Writeln('at 6: ', N, ', pos now ', S.GetPos);

  { overwrite in the middle, then cut the stream there }
  S.Seek(4);
  N := -1;
  S.Write(N, SizeOf(N));
  S.Seek(4);
  S.Read(W, SizeOf(W));
  Writeln('overwritten word: ', W);
  S.Seek(8);
  S.Truncate;
  ShowState('truncated at 8', S);

  { strings }
  S.Seek(S.GetSize);
  Line := 'Turbo Vision';
  S.WriteStr(@Line);
  S.WriteStr(nil);
  Text[0] := 'O'; Text[1] := 'b'; Text[2] := 'j'; Text[3] := #0;
  S.StrWrite(@Text);
  S.StrWrite(nil);
  ShowState('after the strings', S);
  S.Seek(8);
  P := S.ReadStr;
  Writeln('ReadStr: ', P^, ' (', Length(P^), ')');
  DisposeStr(P);
  P := S.ReadStr;
  Writeln('ReadStr of nil gives nil: ', P = nil);
  C := S.StrRead;
  Writeln('StrRead: ', Chr(PByteArray(C)^[0]), Chr(PByteArray(C)^[1]), Chr(PByteArray(C)^[2]),
    ' ', PByteArray(C)^[3]);
  FreeMem(C, 4);
  C := S.StrRead;
  Writeln('StrRead of nil gives nil: ', C = nil);

  { a copy of the first 8 bytes into another stream }
  T.Init(100, 0);
  S.Seek(0);
  T.CopyFrom(S, 8);
  ShowState('copy', T);
  T.Seek(0);
  T.Read(N, SizeOf(N));
  Writeln('copied first value ', N);

  { past the end: an error, zeros, and the stream stops until Reset }
  StreamError := Handler;
  T.Seek(6);
  L := -1;
  T.Read(L, SizeOf(L));
  Writeln('read past the end: ', L, ', status ', T.Status);
  ShowState('in error', T);
  T.Write(N, SizeOf(N));
  T.Reset;
  ShowState('after Reset', T);
  Writeln('errors reported ', Errors);
  T.Done;
  S.Done;
end.
