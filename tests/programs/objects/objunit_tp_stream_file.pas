{ fpc: differs - Free Pascal's TCollection.Store writes 32-bit counts; the bytes here are the 16-bit ones TP 7 wrote }
program objunit_tp_stream_file;
{ A stream file as a TP 7 program wrote it reads back, and Put writes the very same bytes:
  the ObjType word, TCollection's Count, Limit and Delta (16-bit integers), each item as Put
  writes it (a registered object: its ObjType word and what its Store writes; a string of a
  TStringCollection: a length byte and the characters), then TSortedCollection's Duplicates
  byte. The bytes below are a TStringCollection (ObjType 51, limit 10, delta 5) holding three
  words, followed by a TCollection (ObjType 50) of two registered TEntry objects and a nil. }
uses Objects;

type
  PEntry = ^TEntry;
  TEntry = object(TObject)
    Code: Word;
    Name: PString;
    Stock: Longint;
    constructor Load(var S: TStream);
    procedure Store(var S: TStream);
    destructor Done; virtual;
  end;

const
  REntry: TStreamRec = (ObjType: 2000; VmtLink: Ofs(TypeOf(TEntry)^);
    Load: @TEntry.Load; Store: @TEntry.Store);

  TPBytes: array[1..63] of Byte = (
    $33, $00, $03, $00, $0A, $00, $05, $00,            { TStringCollection: 3 of 10, +5 }
    $05, $61, $70, $70, $6C, $65,                      { 'apple' }
    $03, $66, $69, $67,                                { 'fig' }
    $04, $70, $65, $61, $72,                           { 'pear' }
    $00,                                               { Duplicates = False }
    $32, $00, $03, $00, $04, $00, $04, $00,            { TCollection: 3 of 4, +4 }
    $D0, $07, $E9, $03, $06, $48, $61, $6D, $6D, $65, $72, $10, $27, $00, $00,
                                                       { TEntry 1001 'Hammer' 10000 }
    $D0, $07, $EA, $03, $05, $54, $6F, $6E, $67, $73, $FF, $FF, $FF, $FF,
                                                       { TEntry 1002 'Tongs' -1 }
    $00, $00);                                         { nil }

constructor TEntry.Load(var S: TStream);
begin
  S.Read(Code, SizeOf(Code));
  Name := S.ReadStr;
  S.Read(Stock, SizeOf(Stock));
end;

procedure TEntry.Store(var S: TStream);
begin
  S.Write(Code, SizeOf(Code));
  S.WriteStr(Name);
  S.Write(Stock, SizeOf(Stock));
end;

destructor TEntry.Done;
begin
  DisposeStr(Name);
  inherited Done;
end;

procedure ShowEntry(P: PEntry);
begin
  if P = nil then
    Writeln('  nil')
  else
    Writeln('  ', P^.Code, ' ', P^.Name^, ' ', P^.Stock);
end;

var
  F: file;
  S: TBufStream;
  M: TMemoryStream;
  Words: PStringCollection;
  Tools: PCollection;
  I: Integer;
  B: Byte;
  Same: Boolean;

begin
  RegisterObjects;
  RegisterType(REntry);

  { the file as TP wrote it }
  Assign(F, 'STOCK.STM');
  Rewrite(F, 1);
  BlockWrite(F, TPBytes, SizeOf(TPBytes));
  Close(F);

  S.Init('stock.stm', stOpenRead, 512);
  Words := PStringCollection(S.Get);
  Tools := PCollection(S.Get);
  Writeln('read: status ', S.Status, ', at ', S.GetPos, ' of ', S.GetSize);
  S.Done;
  Write('words (', Words^.Count, ' of ', Words^.Limit, ', delta ', Words^.Delta, '):');
  for I := 0 to Words^.Count - 1 do
    Write(' ', PString(Words^.At(I))^);
  Writeln;
  Writeln('tools (', Tools^.Count, '):');
  for I := 0 to Tools^.Count - 1 do
    ShowEntry(Tools^.At(I));

  { and back: the same bytes }
  M.Init(0, 0);
  M.Put(Words);
  M.Put(Tools);
  Writeln('written: ', M.GetSize, ' bytes');
  M.Seek(0);
  Same := M.GetSize = SizeOf(TPBytes);
  for I := 1 to SizeOf(TPBytes) do
  begin
    M.Read(B, 1);
    if B <> TPBytes[I] then
      Same := False;
  end;
  Writeln('the same bytes as TP: ', Same);
  M.Done;
  Dispose(Words, Done);
  Dispose(Tools, Done);
end.
