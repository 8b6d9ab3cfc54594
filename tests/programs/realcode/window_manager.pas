{ fpc: same }
program WindowManager;
{ The layout logic of a text-mode window manager, the kind every Turbo Vision clone of 1991
  had: windows are objects with a TRect, kept front to back in a TCollection (AtInsert
  brings one to the front, AtDelete and AtFree close one); a mouse click is tested with
  Contains through FirstThat; what a window covers of another comes from Intersect, the
  area to redraw from Union. }

uses Objects;

type
  PWin = ^TWin;
  TWin = object(TObject)
    Title: String[12];
    Bounds: TRect;
    constructor Init(ATitle: String; X1, Y1, X2, Y2: Integer);
    function Area: Integer;
  end;

constructor TWin.Init(ATitle: String; X1, Y1, X2, Y2: Integer);
begin
  inherited Init;
  Title := ATitle;
  Bounds.Assign(X1, Y1, X2, Y2);
end;

function TWin.Area: Integer;
begin
  if Bounds.Empty then
    Area := 0
  else
    Area := (Bounds.B.X - Bounds.A.X) * (Bounds.B.Y - Bounds.A.Y);
end;

var
  Desk: TCollection;   { index 0 is the front window }
  ScreenRect: TRect;

procedure ShowDesk(const What: String);
var
  N: Integer;

  procedure ShowWin(W: PWin); far;
  begin
    Inc(N);
    with W^.Bounds do
      Write('  ', N, '. ', W^.Title, ' (', A.X, ',', A.Y, ')-(', B.X, ',', B.Y, ')');
    Writeln(' area ', W^.Area);
  end;

begin
  Writeln(What, ':');
  N := 0;
  Desk.ForEach(@ShowWin);
end;

function WindowAt(X, Y: Integer): PWin;
var
  P: TPoint;

  function Hit(W: PWin): Boolean; far;
  begin
    Hit := W^.Bounds.Contains(P);
  end;

begin
  P.X := X;
  P.Y := Y;
  WindowAt := Desk.FirstThat(@Hit);
end;

procedure Click(X, Y: Integer);
var
  W: PWin;
  I: Integer;
begin
  W := WindowAt(X, Y);
  Write('click at ', X, ',', Y, ': ');
  if W = nil then
    Writeln('desktop')
  else
  begin
    I := Desk.IndexOf(W);
    if I = 0 then
      Writeln(W^.Title, ' (already in front)')
    else
    begin
      Desk.AtDelete(I);
      Desk.AtInsert(0, W);
      Writeln(W^.Title, ' comes to the front');
    end;
  end;
end;

procedure Covered;
var
  Front: PWin;

  procedure Check(W: PWin); far;
  var
    R: TRect;
  begin
    if W <> Front then
    begin
      R.Copy(W^.Bounds);
      R.Intersect(Front^.Bounds);
      if not R.Empty then
        Writeln('  ', Front^.Title, ' hides ', (R.B.X - R.A.X) * (R.B.Y - R.A.Y),
          ' cells of ', W^.Title);
    end;
  end;

begin
  Front := Desk.At(0);
  Desk.ForEach(@Check);
end;

procedure MoveWin(Title: String; DX, DY: Integer);
var
  W: PWin;
  Dirty, Clipped: TRect;

  function Named(P: PWin): Boolean; far;
  begin
    Named := P^.Title = Title;
  end;

begin
  W := Desk.FirstThat(@Named);
  if W = nil then
    Exit;
  Dirty.Copy(W^.Bounds);
  W^.Bounds.Move(DX, DY);
  Dirty.Union(W^.Bounds);
  Clipped.Copy(Dirty);
  Clipped.Intersect(ScreenRect);
  with Clipped do
    Writeln('moved ', Title, '; redraw (', A.X, ',', A.Y, ')-(', B.X, ',', B.Y, ')',
      ', clipped: ', not Clipped.Equals(Dirty));
end;

begin
  ScreenRect.Assign(0, 0, 80, 25);
  Desk.Init(5, 5);
  Desk.Insert(New(PWin, Init('Editor', 0, 1, 60, 20)));
  Desk.Insert(New(PWin, Init('Clipboard', 40, 5, 78, 15)));
  Desk.Insert(New(PWin, Init('Calculator', 50, 12, 72, 22)));
  Desk.AtInsert(0, New(PWin, Init('Help', 10, 3, 35, 10)));
  ShowDesk('desktop');
  Covered;
  Click(12, 4);
  Click(55, 14);
  Click(79, 24);
  Click(45, 6);
  ShowDesk('after the clicks');
  Covered;
  MoveWin('Calculator', 10, 5);
  MoveWin('Help', -5, 2);
  Desk.AtFree(Desk.Count - 1);
  ShowDesk('after closing the back window');
  Desk.Done;
end.
