{ fpc: same }
program objunit_dosstream;
{ TDosStream and TBufStream on a file: stCreate, stOpenRead, stOpen, Write, Read, Seek,
  GetPos, GetSize, Truncate; opening a missing file (stInitError, ErrorInfo the DOS error
  2); a buffered stream switching between reading, writing and seeking, and Flush. }
uses Objects;

type
  TRec = record
    Code: Integer;
    Price: Longint;
    Name: String[10];
  end;

procedure ShowState(const What: String; var S: TStream);
begin
  Writeln(What, ': pos ', S.GetPos, ' size ', S.GetSize, ' status ', S.Status);
end;

var
  D: TDosStream;
  B: TBufStream;
  R: TRec;
  I: Integer;
  N: Longint;
  Ch: Char;
  Line: String;

begin
  D.Init('parts.dat', stCreate);
  ShowState('created', D);
  for I := 1 to 5 do
  begin
    R.Code := I * 100;
    R.Price := I * 1250;
    Str(I, R.Name);
    R.Name := 'part ' + R.Name;
    D.Write(R.Code, SizeOf(R.Code));
    D.Write(R.Price, SizeOf(R.Price));
    D.Write(R.Name, SizeOf(R.Name));
  end;
  ShowState('written', D);
  D.Done;

  D.Init('parts.dat', stOpenRead);
  ShowState('reopened', D);
  D.Seek(3 * 17);
  D.Read(R.Code, SizeOf(R.Code));
  D.Read(R.Price, SizeOf(R.Price));
  D.Read(R.Name, SizeOf(R.Name));
  Writeln('record 4: ', R.Code, ' ', R.Price, ' ', R.Name);
  ShowState('after record 4', D);
  D.Done;

  D.Init('parts.dat', stOpen);
  D.Seek(2 * 17);
  D.Truncate;
  ShowState('cut to 2 records', D);
  D.Done;

  D.Init('missing.dat', stOpenRead);
  Writeln('missing: status ', D.Status, ' info ', D.ErrorInfo);
  D.Done;

  { a buffered stream of characters: an 8-byte buffer, reads and writes mixed }
  B.Init('text.dat', stCreate, 8);
  Line := 'The quick brown fox jumps over the lazy dog';
  for I := 1 to Length(Line) do
    B.Write(Line[I], 1);
  ShowState('buffered, written', B);
  B.Seek(4);
  Line := '';
  for I := 1 to 5 do
  begin
    B.Read(Ch, 1);
    Line := Line + Ch;
  end;
  Writeln('read "', Line, '" pos ', B.GetPos);
  Ch := 'Q';
  B.Seek(4);
  B.Write(Ch, 1);
  B.Seek(16);
  Line := '';
  for I := 1 to 3 do
  begin
    B.Read(Ch, 1);
    Line := Line + Ch;
  end;
  Writeln('read "', Line, '"');
  Ch := '!';
  B.Seek(B.GetSize);
  B.Write(Ch, 1);
  B.Flush;
  ShowState('flushed', B);
  B.Done;

  B.Init('text.dat', stOpenRead, 16);
  Line := '';
  N := B.GetSize;
  for I := 1 to N do
  begin
    B.Read(Ch, 1);
    Line := Line + Ch;
  end;
  Writeln(Line);
  ShowState('read all', B);
  B.Read(Ch, 1);
  Writeln('one more: status ', B.Status);
  B.Done;
end.
