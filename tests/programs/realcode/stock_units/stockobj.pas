{ The stock objects of a small warehouse program: a unit of its own on top of Objects, as
  Turbo Vision applications split theirs. The unit registers its types in RegisterStock
  (called by the program, as Turbo Vision's RegisterViews is) and offers a report routine
  that walks a collection with a far local procedure of its own. }
unit StockObj;

interface

uses Objects;

type
  PItem = ^TItem;
  TItem = object(TObject)
    Name: PString;
    Qty: Integer;
    constructor Init(AName: String; AQty: Integer);
    constructor Load(var S: TStream);
    procedure Store(var S: TStream);
    destructor Done; virtual;
    function Describe: String; virtual;
  end;

  PPerishable = ^TPerishable;
  TPerishable = object(TItem)
    BestBefore: Word;   { day number }
    constructor Init(AName: String; AQty: Integer; ABest: Word);
    constructor Load(var S: TStream);
    procedure Store(var S: TStream);
    function Describe: String; virtual;
  end;

  PShelf = ^TShelf;
  TShelf = object(TCollection)
    Code: String[4];
    constructor Init(ACode: String);
    constructor Load(var S: TStream);
    procedure Store(var S: TStream);
  end;

const
  RItem: TStreamRec = (ObjType: 700; VmtLink: Ofs(TypeOf(TItem)^);
    Load: @TItem.Load; Store: @TItem.Store);
  RPerishable: TStreamRec = (ObjType: 701; VmtLink: Ofs(TypeOf(TPerishable)^);
    Load: @TPerishable.Load; Store: @TPerishable.Store);
  RShelf: TStreamRec = (ObjType: 702; VmtLink: Ofs(TypeOf(TShelf)^);
    Load: @TShelf.Load; Store: @TShelf.Store);

procedure RegisterStock;
procedure Report(Shelf: PShelf; Today: Word);

implementation

function IntStr(N: Longint): String;
var
  S: String;
begin
  Str(N, S);
  IntStr := S;
end;

constructor TItem.Init(AName: String; AQty: Integer);
begin
  inherited Init;
  Name := NewStr(AName);
  Qty := AQty;
end;

constructor TItem.Load(var S: TStream);
begin
  Name := S.ReadStr;
  S.Read(Qty, SizeOf(Qty));
end;

procedure TItem.Store(var S: TStream);
begin
  S.WriteStr(Name);
  S.Write(Qty, SizeOf(Qty));
end;

destructor TItem.Done;
begin
  DisposeStr(Name);
  inherited Done;
end;

function TItem.Describe: String;
begin
  Describe := Name^ + ' x' + IntStr(Qty);
end;

constructor TPerishable.Init(AName: String; AQty: Integer; ABest: Word);
begin
  inherited Init(AName, AQty);
  BestBefore := ABest;
end;

constructor TPerishable.Load(var S: TStream);
begin
  inherited Load(S);
  S.Read(BestBefore, SizeOf(BestBefore));
end;

procedure TPerishable.Store(var S: TStream);
begin
  inherited Store(S);
  S.Write(BestBefore, SizeOf(BestBefore));
end;

function TPerishable.Describe: String;
begin
  Describe := inherited Describe + ', best before day ' + IntStr(BestBefore);
end;

constructor TShelf.Init(ACode: String);
begin
  inherited Init(8, 8);
  Code := ACode;
end;

constructor TShelf.Load(var S: TStream);
begin
  inherited Load(S);
  S.Read(Code, SizeOf(Code));
end;

procedure TShelf.Store(var S: TStream);
begin
  inherited Store(S);
  S.Write(Code, SizeOf(Code));
end;

procedure RegisterStock;
begin
  RegisterType(RItem);
  RegisterType(RPerishable);
  RegisterType(RShelf);
end;

procedure Report(Shelf: PShelf; Today: Word);
var
  Expired: Integer;

  procedure Line(P: PItem); far;
  begin
    Write('  ', P^.Describe);
    if (TypeOf(P^) = TypeOf(TPerishable)) and (PPerishable(P)^.BestBefore < Today) then
    begin
      Write('  EXPIRED');
      Inc(Expired);
    end;
    Writeln;
  end;

begin
  Expired := 0;
  Writeln('Shelf ', Shelf^.Code, ':');
  Shelf^.ForEach(@Line);
  if Expired > 0 then
    Writeln('  ', Expired, ' item(s) to throw away');
end;

end.
