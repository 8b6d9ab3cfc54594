{ fpc: differs - TP's TStreamRec holds VmtLink as a word (Ofs(TypeOf(T)^)); Free Pascal's holds a pointer, so the registration records do not compile there }
program DrawingFile;
{ A drawing of mixed figures saved polymorphically and drawn again: TFigure and its
  descendants (lines, boxes, text) are registered stream types, each with its Load and
  Store calling the ancestor's first; the drawing is a TCollection Put to PICTURE.DRW
  through a TDosStream. Reading it back gives each figure its own type again, and a
  virtual Draw paints it on a character canvas. }

uses Objects;

const
  W = 40;
  H = 12;

type
  TCanvas = array[0..H - 1] of String[W];

  PFigure = ^TFigure;
  TFigure = object(TObject)
    Origin: TPoint;
    Ink: Char;
    constructor Init(X, Y: Integer; AInk: Char);
    constructor Load(var S: TStream);
    procedure Store(var S: TStream);
    procedure Draw(var C: TCanvas); virtual;
    function Name: String; virtual;
  end;

  PLine = ^TLine;
  TLine = object(TFigure)
    Target: TPoint;
    constructor Init(X1, Y1, X2, Y2: Integer; AInk: Char);
    constructor Load(var S: TStream);
    procedure Store(var S: TStream);
    procedure Draw(var C: TCanvas); virtual;
    function Name: String; virtual;
  end;

  PBox = ^TBox;
  TBox = object(TFigure)
    Frame: TRect;
    constructor Init(X1, Y1, X2, Y2: Integer; AInk: Char);
    constructor Load(var S: TStream);
    procedure Store(var S: TStream);
    procedure Draw(var C: TCanvas); virtual;
    function Name: String; virtual;
  end;

  PCaption = ^TCaption;
  TCaption = object(TFigure)
    Text: PString;
    constructor Init(X, Y: Integer; AText: String);
    constructor Load(var S: TStream);
    procedure Store(var S: TStream);
    destructor Done; virtual;
    procedure Draw(var C: TCanvas); virtual;
    function Name: String; virtual;
  end;

const
  RFigure: TStreamRec = (ObjType: 300; VmtLink: Ofs(TypeOf(TFigure)^);
    Load: @TFigure.Load; Store: @TFigure.Store);
  RLine: TStreamRec = (ObjType: 301; VmtLink: Ofs(TypeOf(TLine)^);
    Load: @TLine.Load; Store: @TLine.Store);
  RBox: TStreamRec = (ObjType: 302; VmtLink: Ofs(TypeOf(TBox)^);
    Load: @TBox.Load; Store: @TBox.Store);
  RCaption: TStreamRec = (ObjType: 303; VmtLink: Ofs(TypeOf(TCaption)^);
    Load: @TCaption.Load; Store: @TCaption.Store);

procedure Plot(var C: TCanvas; X, Y: Integer; Ch: Char);
begin
  if (X >= 0) and (X < W) and (Y >= 0) and (Y < H) then
    C[Y][X + 1] := Ch;
end;

constructor TFigure.Init(X, Y: Integer; AInk: Char);
begin
  inherited Init;
  Origin.X := X;
  Origin.Y := Y;
  Ink := AInk;
end;

constructor TFigure.Load(var S: TStream);
begin
  S.Read(Origin.X, SizeOf(Integer));
  S.Read(Origin.Y, SizeOf(Integer));
  S.Read(Ink, SizeOf(Ink));
end;

procedure TFigure.Store(var S: TStream);
begin
  S.Write(Origin.X, SizeOf(Integer));
  S.Write(Origin.Y, SizeOf(Integer));
  S.Write(Ink, SizeOf(Ink));
end;

procedure TFigure.Draw(var C: TCanvas);
begin
  Plot(C, Origin.X, Origin.Y, Ink);
end;

function TFigure.Name: String;
begin
  Name := 'point';
end;

constructor TLine.Init(X1, Y1, X2, Y2: Integer; AInk: Char);
begin
  inherited Init(X1, Y1, AInk);
  Target.X := X2;
  Target.Y := Y2;
end;

constructor TLine.Load(var S: TStream);
begin
  inherited Load(S);
  S.Read(Target.X, SizeOf(Integer));
  S.Read(Target.Y, SizeOf(Integer));
end;

procedure TLine.Store(var S: TStream);
begin
  inherited Store(S);
  S.Write(Target.X, SizeOf(Integer));
  S.Write(Target.Y, SizeOf(Integer));
end;

procedure TLine.Draw(var C: TCanvas);
var
  I, Steps, DX, DY: Integer;
begin
  DX := Target.X - Origin.X;
  DY := Target.Y - Origin.Y;
  Steps := Abs(DX);
  if Abs(DY) > Steps then Steps := Abs(DY);
  if Steps = 0 then Steps := 1;
  for I := 0 to Steps do
    Plot(C, Origin.X + Round(I * DX / Steps), Origin.Y + Round(I * DY / Steps), Ink);
end;

function TLine.Name: String;
begin
  Name := 'line';
end;

constructor TBox.Init(X1, Y1, X2, Y2: Integer; AInk: Char);
begin
  inherited Init(X1, Y1, AInk);
  Frame.Assign(X1, Y1, X2, Y2);
end;

constructor TBox.Load(var S: TStream);
begin
  inherited Load(S);
  S.Read(Frame.A.X, SizeOf(Integer));
  S.Read(Frame.A.Y, SizeOf(Integer));
  S.Read(Frame.B.X, SizeOf(Integer));
  S.Read(Frame.B.Y, SizeOf(Integer));
end;

procedure TBox.Store(var S: TStream);
begin
  inherited Store(S);
  S.Write(Frame.A.X, SizeOf(Integer));
  S.Write(Frame.A.Y, SizeOf(Integer));
  S.Write(Frame.B.X, SizeOf(Integer));
  S.Write(Frame.B.Y, SizeOf(Integer));
end;

procedure TBox.Draw(var C: TCanvas);
var
  X, Y: Integer;
begin
  for X := Frame.A.X to Frame.B.X - 1 do
  begin
    Plot(C, X, Frame.A.Y, Ink);
    Plot(C, X, Frame.B.Y - 1, Ink);
  end;
  for Y := Frame.A.Y to Frame.B.Y - 1 do
  begin
    Plot(C, Frame.A.X, Y, Ink);
    Plot(C, Frame.B.X - 1, Y, Ink);
  end;
end;

function TBox.Name: String;
begin
  Name := 'box';
end;

constructor TCaption.Init(X, Y: Integer; AText: String);
begin
  inherited Init(X, Y, ' ');
  Text := NewStr(AText);
end;

constructor TCaption.Load(var S: TStream);
begin
  inherited Load(S);
  Text := S.ReadStr;
end;

procedure TCaption.Store(var S: TStream);
begin
  inherited Store(S);
  S.WriteStr(Text);
end;

destructor TCaption.Done;
begin
  DisposeStr(Text);
  inherited Done;
end;

procedure TCaption.Draw(var C: TCanvas);
var
  I: Integer;
begin
  if Text <> nil then
    for I := 1 to Length(Text^) do
      Plot(C, Origin.X + I - 1, Origin.Y, Text^[I]);
end;

function TCaption.Name: String;
begin
  Name := 'caption';
end;

procedure Render(Pic: PCollection);
var
  Canvas: TCanvas;
  Y: Integer;

  procedure DrawOne(F: PFigure); far;
  begin
    F^.Draw(Canvas);
  end;

begin
  for Y := 0 to H - 1 do
  begin
    Canvas[Y][0] := Chr(W);
    FillChar(Canvas[Y][1], W, '.');
  end;
  Pic^.ForEach(@DrawOne);
  for Y := 0 to H - 1 do
    Writeln(Canvas[Y]);
end;

procedure ListFigures(Pic: PCollection);
var
  N: Integer;

  procedure ListOne(F: PFigure); far;
  begin
    Inc(N);
    Write(N, ':', F^.Name, ' ');
  end;

begin
  N := 0;
  Pic^.ForEach(@ListOne);
  Writeln;
end;

var
  Pic: PCollection;
  F: TDosStream;

begin
  RegisterObjects;
  RegisterType(RFigure);
  RegisterType(RLine);
  RegisterType(RBox);
  RegisterType(RCaption);

  Pic := New(PCollection, Init(8, 4));
  Pic^.Insert(New(PBox, Init(0, 0, 40, 12, '#')));
  Pic^.Insert(New(PLine, Init(2, 2, 20, 9, '*')));
  Pic^.Insert(New(PLine, Init(37, 2, 25, 10, '+')));
  Pic^.Insert(New(PFigure, Init(30, 3, 'o')));
  Pic^.Insert(New(PCaption, Init(14, 1, ' ROOPL 1992 ')));
  ListFigures(Pic);

  F.Init('PICTURE.DRW', stCreate);
  F.Put(Pic);
  Writeln('saved ', F.GetSize, ' bytes');
  F.Done;
  Dispose(Pic, Done);

  F.Init('picture.drw', stOpenRead);
  Pic := PCollection(F.Get);
  Writeln('loaded, status ', F.Status);
  F.Done;
  ListFigures(Pic);
  Render(Pic);
  Dispose(Pic, Done);
end.
