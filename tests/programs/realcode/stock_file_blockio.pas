{ fpc: same }
{ STOCK.PAS - the parts store's stock file: fixed-size records written with
  BlockWrite and read back in one go into a table on the heap, reached
  through an untyped pointer (BlockRead(F, Table^, N)).  Records are then
  looked at through typecasts of that pointer (TStock(Table^)[I]) and a
  single record is re-read in place with Seek. }
program Stock;

type
  Part = record
    Code: array[1..6] of char;
    Qty: integer;
    Price: integer;       { pence }
  end;
  TStock = array[1..1000] of Part;

const
  NParts = 7;
  Codes: array[1..NParts] of string[6] = ('BOLT10', 'NUT10', 'WASH10', 'BOLT12', 'NUT12',
                                           'PIN4', 'CLIP');
var
  F: file;
  Table: Pointer;
  One: Part;
  I, K, Got: integer;
  Value: longint;

procedure MakeFile;
var P: Part; I, K: integer;
begin
  Assign(F, 'STOCK.DAT');
  Rewrite(F, SizeOf(Part));
  for I := 1 to NParts do
  begin
    FillChar(P, SizeOf(P), ' ');
    for K := 1 to Length(Codes[I]) do P.Code[K] := Codes[I][K];
    P.Qty := I * 37 mod 50;
    P.Price := 5 + I * 3;
    BlockWrite(F, P, 1);
  end;
  Close(F);
end;

begin
  MakeFile;
  Assign(F, 'STOCK.DAT');
  Reset(F, SizeOf(Part));
  Writeln('records in file: ', FileSize(F));
  GetMem(Table, FileSize(F) * SizeOf(Part));
  BlockRead(F, Table^, FileSize(F), Got);
  Writeln('read ', Got);
  Value := 0;
  for I := 1 to Got do
    with TStock(Table^)[I] do
    begin
      Write(Code, Qty: 5, Price: 5);
      if Qty < 10 then Write('  reorder');
      Writeln;
      Value := Value + longint(Qty) * Price;
    end;
  Writeln('stock value ', Value div 100, '.', Value mod 100 div 10, Value mod 10);
  { change one record on disk and read it back alone }
  TStock(Table^)[4].Qty := 99;
  Seek(F, 3);
  BlockWrite(F, TStock(Table^)[4], 1);
  Seek(F, 3);
  BlockRead(F, One, 1);
  Writeln('record 4 now: ', One.Code, ' ', One.Qty);
  K := 0;
  for I := 1 to Got do
    if TStock(Table^)[I].Code[1] = 'B' then Inc(K);
  Writeln(K, ' kinds of bolt');
  FreeMem(Table, NParts * SizeOf(Part));
  Close(F);
  Erase(F);
end.
