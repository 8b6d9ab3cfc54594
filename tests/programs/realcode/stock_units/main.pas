{ fpc: differs - TP's TStreamRec holds VmtLink as a word (Ofs(TypeOf(T)^)); Free Pascal's holds a pointer, so the registration records do not compile there }
program StockUnits;
{ The warehouse program over its unit StockObj: it fills two shelves, saves the store room
  (a TCollection of shelves of items, three levels of Put) to STOCK.DAT, and a later run of
  the stock-taking reads it back whole, moves an item between shelves and reports. }

uses Objects, StockObj;

var
  Room: PCollection;
  A, B: PShelf;
  F: TBufStream;
  P: PItem;

procedure ReportAll(Today: Word);

  procedure OneShelf(S: PShelf); far;
  begin
    Report(S, Today);
  end;

begin
  Writeln('--- day ', Today, ' ---');
  Room^.ForEach(@OneShelf);
end;

function FindShelf(const Code: String): PShelf;

  function HasCode(S: PShelf): Boolean; far;
  begin
    HasCode := S^.Code = Code;
  end;

begin
  FindShelf := Room^.FirstThat(@HasCode);
end;

begin
  RegisterObjects;
  RegisterStock;

  Room := New(PCollection, Init(4, 4));
  A := New(PShelf, Init('A1'));
  A^.Insert(New(PItem, Init('Tin opener', 12)));
  A^.Insert(New(PPerishable, Init('Milk 1l', 30, 104)));
  A^.Insert(New(PPerishable, Init('Yoghurt', 24, 110)));
  B := New(PShelf, Init('B7'));
  B^.Insert(New(PItem, Init('Light bulb 60W', 50)));
  B^.Insert(New(PPerishable, Init('Bread', 8, 101)));
  Room^.Insert(A);
  Room^.Insert(B);
  ReportAll(100);

  F.Init('STOCK.DAT', stCreate, 256);
  F.Put(Room);
  Writeln('saved: ', F.GetSize, ' bytes, status ', F.Status);
  F.Done;
  Dispose(Room, Done);

  F.Init('STOCK.DAT', stOpenRead, 256);
  Room := PCollection(F.Get);
  Writeln('loaded: ', Room^.Count, ' shelves, status ', F.Status);
  F.Done;
  A := FindShelf('A1');
  B := FindShelf('B7');
  P := A^.At(1);
  A^.Delete(P);
  B^.Insert(P);
  if FindShelf('C3') = nil then
    Writeln('no shelf C3');
  ReportAll(105);
  Dispose(Room, Done);
end.
