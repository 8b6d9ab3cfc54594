{ fpc: differs - TP's TStreamRec holds VmtLink as a word (Ofs(TypeOf(T)^)) and writes 16-bit counts; Free Pascal's holds a pointer and writes 32-bit ones }
program objunit_putget;
{ Put and Get of a registered hierarchy, saved polymorphically in a collection: each object
  comes back as the type it was (TypeOf), through its own Load; a nil item; the byte
  format (the ObjType word, then what Store writes); Put of an unregistered type
  (stPutError) and Get of an unknown ObjType (stGetError, ErrorInfo the ObjType). }
uses Objects;

type
  PShape = ^TShape;
  TShape = object(TObject)
    X, Y: Integer;
    constructor Init(AX, AY: Integer);
    constructor Load(var S: TStream);
    procedure Store(var S: TStream);
    function Area: Longint; virtual;
    function Kind: String; virtual;
  end;

  PBox = ^TBox;
  TBox = object(TShape)
    W, H: Integer;
    constructor Init(AX, AY, AW, AH: Integer);
    constructor Load(var S: TStream);
    procedure Store(var S: TStream);
    function Area: Longint; virtual;
    function Kind: String; virtual;
  end;

  PLabel = ^TLabel;
  TLabel = object(TShape)
    Text: PString;
    constructor Init(AX, AY: Integer; AText: String);
    constructor Load(var S: TStream);
    procedure Store(var S: TStream);
    destructor Done; virtual;
    function Kind: String; virtual;
  end;

  { never registered }
  PSecret = ^TSecret;
  TSecret = object(TShape)
    function Kind: String; virtual;
  end;

const
  RShape: TStreamRec = (ObjType: 100; VmtLink: Ofs(TypeOf(TShape)^);
    Load: @TShape.Load; Store: @TShape.Store);
  RBox: TStreamRec = (ObjType: 101; VmtLink: Ofs(TypeOf(TBox)^);
    Load: @TBox.Load; Store: @TBox.Store);
  RLabel: TStreamRec = (ObjType: 102; VmtLink: Ofs(TypeOf(TLabel)^);
    Load: @TLabel.Load; Store: @TLabel.Store);

constructor TShape.Init(AX, AY: Integer);
begin
  inherited Init;
  X := AX;
  Y := AY;
end;

constructor TShape.Load(var S: TStream);
begin
  S.Read(X, SizeOf(X));
  S.Read(Y, SizeOf(Y));
end;

procedure TShape.Store(var S: TStream);
begin
  S.Write(X, SizeOf(X));
  S.Write(Y, SizeOf(Y));
end;

function TShape.Area: Longint;
begin
  Area := 0;
end;

function TShape.Kind: String;
begin
  Kind := 'point';
end;

constructor TBox.Init(AX, AY, AW, AH: Integer);
begin
  inherited Init(AX, AY);
  W := AW;
  H := AH;
end;

constructor TBox.Load(var S: TStream);
begin
  inherited Load(S);
  S.Read(W, SizeOf(W));
  S.Read(H, SizeOf(H));
end;

procedure TBox.Store(var S: TStream);
begin
  inherited Store(S);
  S.Write(W, SizeOf(W));
  S.Write(H, SizeOf(H));
end;

function TBox.Area: Longint;
begin
  Area := Longint(W) * H;
end;

function TBox.Kind: String;
begin
  Kind := 'box';
end;

constructor TLabel.Init(AX, AY: Integer; AText: String);
begin
  inherited Init(AX, AY);
  Text := NewStr(AText);
end;

constructor TLabel.Load(var S: TStream);
begin
  inherited Load(S);
  Text := S.ReadStr;
end;

procedure TLabel.Store(var S: TStream);
begin
  inherited Store(S);
  S.WriteStr(Text);
end;

destructor TLabel.Done;
begin
  DisposeStr(Text);
  inherited Done;
end;

function TLabel.Kind: String;
begin
  Kind := 'label "' + Text^ + '"';
end;

function TSecret.Kind: String;
begin
  Kind := 'secret';
end;

procedure ShowAll(C: PCollection);

  procedure ShowOne(P: PShape); far;
  begin
    if P = nil then
      Writeln('  (nil)')
    else
      Writeln('  ', P^.Kind, ' at ', P^.X, ',', P^.Y, ' area ', P^.Area,
        ' box? ', TypeOf(P^) = TypeOf(TBox));
  end;

begin
  C^.ForEach(@ShowOne);
end;

procedure Dump(var S: TMemoryStream);
var
  B: Byte;
  I: Longint;
const
  Hex: array[0..15] of Char = '0123456789ABCDEF';
begin
  S.Seek(0);
  for I := 1 to S.GetSize do
  begin
    S.Read(B, 1);
    Write(Hex[B shr 4], Hex[B and 15], ' ');
    if I mod 16 = 0 then
      Writeln;
  end;
  Writeln;
end;

var
  Pic, Back: PCollection;
  S: TMemoryStream;
  P: PObject;
  W: Word;

begin
  RegisterObjects;
  RegisterType(RShape);
  RegisterType(RBox);
  RegisterType(RLabel);

  Pic := New(PCollection, Init(4, 4));
  Pic^.Insert(New(PBox, Init(1, 2, 30, 40)));
  Pic^.Insert(New(PLabel, Init(5, 6, 'Hi')));
  Pic^.Insert(nil);
  Pic^.Insert(New(PShape, Init(-1, 7)));
  Writeln('saved:');
  ShowAll(Pic);

  S.Init(0, 0);
  S.Put(Pic);
  Writeln('stream of ', S.GetSize, ' bytes, status ', S.Status);
  Dump(S);
  S.Seek(0);
  Back := PCollection(S.Get);
  Writeln('loaded ', Back^.Count, ' items (limit ', Back^.Limit, ', delta ', Back^.Delta, '):');
  ShowAll(Back);
  Dispose(Back, Done);

  { Put of a type nobody registered }
  S.Seek(0);
  S.Truncate;
  P := New(PSecret, Init(0, 0));
  S.Put(P);
  Writeln('Put unregistered: status ', S.Status, ', error info set ', S.ErrorInfo <> 0,
    ', size ', S.GetSize);
  Dispose(P, Done);

  { Get of an ObjType nobody registered }
  S.Reset;
  S.Seek(0);
  W := 4242;
  S.Write(W, SizeOf(W));
  S.Seek(0);
  P := S.Get;
  Writeln('Get unknown: nil ', P = nil, ', status ', S.Status, ', info ', S.ErrorInfo);
  S.Done;
  Dispose(Pic, Done);
end.
