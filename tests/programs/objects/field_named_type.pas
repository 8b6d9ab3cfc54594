{ fpc: same }
{ Fields named as their types, the way TP code often names them (Color: Color), in objects:
  the methods' parameters and results of those types, a descendant that adds more, and a
  virtual method returning the type. }
program FieldNamedType;

type
  Color = (Red, Green, Blue);
  Style = (Solid, Dashed);
  Point = record
    X, Y: integer;
  end;

  Pen = object
    Color: Color;
    Width: integer;
    constructor Init(C: Color; W: integer);
    function Shade: Color; virtual;
    procedure Swap(var Other: Color);
  end;

  StyledPen = object(Pen)
    Style: Style;
    Point: Point;
    constructor Init(C: Color; S: Style);
    function Shade: Color; virtual;
    function At: Point;
  end;

constructor Pen.Init(C: Color; W: integer);
begin
  Color := C;
  Width := W;
end;

function Pen.Shade: Color;
begin
  Shade := Color;
end;

procedure Pen.Swap(var Other: Color);
var
  Old: integer;
begin
  Old := Ord(Color);
  Color := Other;
  Other := Blue;
  if Old = 0 then
    Other := Red;
end;

constructor StyledPen.Init(C: Color; S: Style);
begin
  Pen.Init(C, 1);
  Style := S;
  Point.X := 3;
  Point.Y := 4;
end;

function StyledPen.Shade: Color;
begin
  if Style = Dashed then
    Shade := Succ(Color)
  else
    Shade := Color;
end;

function StyledPen.At: Point;
begin
  At := Point;
end;

var
  P: Pen;
  S: StyledPen;
  C: Color;

begin
  P.Init(Blue, 2);
  S.Init(Red, Dashed);
  C := Green;
  P.Swap(C);
  Writeln(Ord(P.Shade), ' ', Ord(C), ' ', P.Width);
  Writeln(Ord(S.Shade), ' ', Ord(S.Style), ' ', S.At.X, ' ', S.At.Y);
end.
