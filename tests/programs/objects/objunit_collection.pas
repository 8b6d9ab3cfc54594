{ fpc: differs - Free Pascal 3.2.2's TCollection.Pack scans up to Limit, not Count, and keeps stale items past the end }
program objunit_collection;
{ TCollection's list operations: Init's limit and delta, growth by Delta, Insert, At,
  AtInsert, AtDelete, AtPut, IndexOf, Delete, Pack, SetLimit, DeleteAll, and the freeing
  ones (Free, AtFree, FreeAll, FreeItem through Dispose(.., Done)). }
uses Objects;

type
  PItem = ^TItem;
  TItem = object(TObject)
    Id: Integer;
    constructor Init(AId: Integer);
    destructor Done; virtual;
  end;

var
  Disposed: Integer;

constructor TItem.Init(AId: Integer);
begin
  inherited Init;
  Id := AId;
end;

destructor TItem.Done;
begin
  Inc(Disposed);
  inherited Done;
end;

procedure Dump(const Title: String; var C: TCollection);
var
  I: Integer;
begin
  Write(Title, ' (', C.Count, '/', C.Limit, '):');
  for I := 0 to C.Count - 1 do
    if C.At(I) = nil then
      Write(' nil')
    else
      Write(' ', PItem(C.At(I))^.Id);
  Writeln;
end;

var
  C, Keep: TCollection;
  P, Q: PItem;
  I: Integer;

begin
  C.Init(2, 3);
  Dump('empty', C);
  for I := 1 to 6 do
    C.Insert(New(PItem, Init(I * 10)));
  Dump('six', C);
  C.AtInsert(0, New(PItem, Init(5)));
  C.AtInsert(3, New(PItem, Init(25)));
  C.AtInsert(C.Count, New(PItem, Init(99)));
  Dump('inserted', C);
  P := C.At(3);
  Writeln('IndexOf 25: ', C.IndexOf(P), '  IndexOf nil: ', C.IndexOf(nil));
  C.AtDelete(3);
  Dispose(P, Done);
  P := C.At(0);
  C.Delete(P);
  Dump('deleted two', C);
  Dispose(P, Done); { Delete only takes the item out }
  Q := New(PItem, Init(77));
  P := C.At(1);
  C.AtPut(1, Q);
  Dispose(P, Done);
  P := C.At(2);
  C.AtPut(2, nil);
  Dispose(P, Done);
  P := C.At(4);
  C.AtPut(4, nil);
  Dispose(P, Done);
  Dump('with nils', C);
  C.Pack;
  Dump('packed', C);
  C.SetLimit(1);
  Dump('SetLimit(1)', C);
  C.SetLimit(40);
  Dump('SetLimit(40)', C);
  C.Free(C.At(0));
  C.AtFree(C.Count - 1);
  Dump('freed two', C);
  Writeln('disposed so far ', Disposed);
  { DeleteAll forgets the items without freeing them: here another collection has them }
  Keep.Init(4, 4);
  for I := 0 to C.Count - 1 do
    Keep.Insert(C.At(I));
  C.DeleteAll;
  Dump('DeleteAll', C);
  Dump('kept', Keep);
  Keep.Done;
  C.Insert(New(PItem, Init(1)));
  C.Insert(New(PItem, Init(2)));
  C.FreeAll;
  Dump('FreeAll', C);
  C.Insert(New(PItem, Init(3)));
  C.Done;
  Writeln('disposed in all ', Disposed);
end.
