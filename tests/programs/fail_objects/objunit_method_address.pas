{ error-at: 48, 49, 50, 51, 52 }
program ObjunitMethodAddress;
{ @T.M gives the code of a method or constructor for a stream registration record, whose
  Load and Store take the stream: a constructor or procedure method with no parameter or
  one var, const or pointer parameter. Not a function, not two parameters, not a field, not
  a method the type does not have; and Ofs(TypeOf(T)^) needs a type with a VMT. }
uses Objects;

type
  PThing = ^TThing;
  TThing = object(TObject)
    Size: Integer;
    constructor Load(var S: TStream);
    procedure Store(var S: TStream);
    function Weight: Integer;
    procedure Resize(W, H: Integer);
  end;

  TPlain = object
    X: Integer;
  end;

constructor TThing.Load(var S: TStream);
begin
  S.Read(Size, SizeOf(Size));
end;

procedure TThing.Store(var S: TStream);
begin
  S.Write(Size, SizeOf(Size));
end;

function TThing.Weight: Integer;
begin
  Weight := Size;
end;

procedure TThing.Resize(W, H: Integer);
begin
  Size := W * H;
end;

var
  R: TStreamRec;

begin
  R.Load := @TThing.Load;
  R.Store := @TThing.Weight;
  R.Store := @TThing.Resize;
  R.Store := @TThing.Size;
  R.Store := @TThing.Save;
  R.VmtLink := Ofs(TypeOf(TPlain)^);
  R.ObjType := 1;
end.
