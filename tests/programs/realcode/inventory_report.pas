{ fpc: same }
program InventoryReport;
{ Month-end stock report of a hardware shop, 1993 style: the parts live in one TCollection
  of objects with a virtual Value; the report walks it with ForEach and local far
  procedures that print lines and add up totals in the caller's variables, once per
  category, then overall. }

uses Objects;

type
  PPart = ^TPart;
  TPart = object(TObject)
    Code: String[6];
    Descr: String[22];
    Category: Char;
    OnHand: Integer;
    UnitCost: Longint;   { in cents }
    constructor Init(ACode, ADescr: String; ACat: Char; AQty: Integer; ACost: Longint);
    function Value: Longint; virtual;
  end;

  { kits are valued with a 15% assembly surcharge }
  PKit = ^TKit;
  TKit = object(TPart)
    Pieces: Integer;
    constructor Init(ACode, ADescr: String; AQty, APieces: Integer; ACost: Longint);
    function Value: Longint; virtual;
  end;

constructor TPart.Init(ACode, ADescr: String; ACat: Char; AQty: Integer; ACost: Longint);
begin
  inherited Init;
  Code := ACode;
  Descr := ADescr;
  Category := ACat;
  OnHand := AQty;
  UnitCost := ACost;
end;

function TPart.Value: Longint;
begin
  Value := OnHand * UnitCost;
end;

constructor TKit.Init(ACode, ADescr: String; AQty, APieces: Integer; ACost: Longint);
begin
  inherited Init(ACode, ADescr, 'K', AQty, ACost);
  Pieces := APieces;
end;

function TKit.Value: Longint;
begin
  Value := (inherited Value) * 115 div 100;
end;

function Money(Cents: Longint): String;
var
  S, C: String;
begin
  Str(Cents div 100, S);
  Str(Cents mod 100 + 100, C);
  Money := S + '.' + Copy(C, 2, 2);
end;

var
  Stock: PCollection;

procedure CategoryReport(Cat: Char; Title: String; var Grand: Longint);
var
  Lines: Integer;
  Total: Longint;
  LowStock: Integer;

  procedure ReportPart(P: PPart); far;
  begin
    if P^.Category = Cat then
    begin
      Inc(Lines);
      Write('  ', P^.Code, '  ', P^.Descr, '':23 - Length(P^.Descr), P^.OnHand:5,
        Money(P^.UnitCost):9, Money(P^.Value):11);
      if P^.OnHand < 10 then
      begin
        Write('  *reorder*');
        Inc(LowStock);
      end;
      Writeln;
      Total := Total + P^.Value;
    end;
  end;

begin
  Lines := 0;
  Total := 0;
  LowStock := 0;
  Writeln(Title);
  Stock^.ForEach(@ReportPart);
  Writeln('  ', Lines, ' items, ', LowStock, ' to reorder', '':22, Money(Total):11);
  Writeln;
  Grand := Grand + Total;
end;

procedure KitSummary;
var
  Pieces: Longint;

  procedure CountPieces(P: PPart); far;
  begin
    if TypeOf(P^) = TypeOf(TKit) then
      Inc(Pieces, Longint(PKit(P)^.Pieces) * P^.OnHand);
  end;

begin
  Pieces := 0;
  Stock^.ForEach(@CountPieces);
  Writeln('Loose pieces held in kits: ', Pieces);
end;

var
  Grand: Longint;

begin
  Stock := New(PCollection, Init(16, 8));
  with Stock^ do
  begin
    Insert(New(PPart, Init('H-1001', 'Claw hammer 16oz', 'H', 24, 1295)));
    Insert(New(PPart, Init('H-1002', 'Ball pein hammer', 'H', 6, 1450)));
    Insert(New(PPart, Init('F-2010', 'Wood screws #8 x 1"', 'F', 140, 4)));
    Insert(New(PPart, Init('F-2011', 'Hex bolt 3/8 x 2', 'F', 75, 31)));
    Insert(New(PPart, Init('P-3100', 'PVC elbow 1/2"', 'P', 8, 89)));
    Insert(New(PKit, Init('K-9001', 'Plumber starter kit', 4, 12, 3995)));
    Insert(New(PPart, Init('H-1003', 'Rubber mallet', 'H', 11, 899)));
    Insert(New(PKit, Init('K-9002', 'Picture hanging kit', 30, 25, 650)));
    Insert(New(PPart, Init('P-3101', 'Copper pipe 10ft', 'P', 17, 1875)));
  end;
  Writeln('STOCK VALUATION - END OF MONTH');
  Writeln;
  Grand := 0;
  CategoryReport('H', 'HAND TOOLS', Grand);
  CategoryReport('F', 'FASTENERS', Grand);
  CategoryReport('P', 'PLUMBING', Grand);
  CategoryReport('K', 'KITS', Grand);
  Writeln('Total stock value: ', Money(Grand));
  KitSummary;
  Dispose(Stock, Done);
end.
