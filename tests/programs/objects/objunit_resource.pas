{ fpc: same }
program objunit_resource;
{ TResourceFile: named objects in a stream file (Put, Get, Count, KeyAt in key order,
  Delete, Flush), read back after the file is closed and opened again, and SwitchTo a new
  stream with Pack (only the live objects are copied). }
uses Objects;

procedure ShowIndex(var R: TResourceFile);
var
  I: Integer;
begin
  Write(R.Count, ' resources:');
  for I := 0 to R.Count - 1 do
    Write(' ', R.KeyAt(I));
  Writeln;
end;

procedure ShowWords(P: PObject);
var
  C: PStringCollection;
  I: Integer;
begin
  if P = nil then
  begin
    Writeln('  (none)');
    Exit;
  end;
  C := PStringCollection(P);
  Write('  ');
  for I := 0 to C^.Count - 1 do
    Write(PString(C^.At(I))^, ' ');
  Writeln;
  Dispose(C, Done);
end;

function Words(const A, B, C: String): PStringCollection;
var
  W: PStringCollection;
begin
  W := New(PStringCollection, Init(3, 1));
  W^.Insert(NewStr(A));
  W^.Insert(NewStr(B));
  W^.Insert(NewStr(C));
  Words := W;
end;

{ Put stores a copy in the stream: the collection itself is the program's to dispose of }
procedure PutWords(var R: TResourceFile; const Key, A, B, C: String);
var
  W: PStringCollection;
begin
  W := Words(A, B, C);
  R.Put(W, Key);
  Dispose(W, Done);
end;

var
  Res: TResourceFile;
  Old: PStream;
  Size1, Size2: Longint;

begin
  RegisterObjects;

  Res.Init(New(PBufStream, Init('app.res', stCreate, 256)));
  PutWords(Res, 'COLORS', 'red', 'green', 'blue');
  PutWords(Res, 'WINDS', 'north', 'south', 'east');
  PutWords(Res, 'NUMBERS', 'one', 'two', 'three');
  ShowIndex(Res);
  Res.Done;

  Res.Init(New(PBufStream, Init('app.res', stOpen, 256)));
  ShowIndex(Res);
  Writeln('WINDS:');
  ShowWords(Res.Get('WINDS'));
  Writeln('SHAPES:');
  ShowWords(Res.Get('SHAPES'));
  Res.Delete('COLORS');
  PutWords(Res, 'NUMBERS', 'x', 'y', 'z');
  ShowIndex(Res);
  Size1 := Res.Stream^.GetSize;
  Old := Res.SwitchTo(New(PBufStream, Init('packed.res', stCreate, 256)), True);
  Dispose(Old, Done);
  Res.Flush;
  Size2 := Res.Stream^.GetSize;
  Writeln('packed file is smaller: ', Size2 < Size1);
  Res.Done;

  Res.Init(New(PBufStream, Init('packed.res', stOpenRead, 256)));
  ShowIndex(Res);
  Writeln('NUMBERS:');
  ShowWords(Res.Get('NUMBERS'));
  Writeln('COLORS:');
  ShowWords(Res.Get('COLORS'));
  Res.Done;
end.
