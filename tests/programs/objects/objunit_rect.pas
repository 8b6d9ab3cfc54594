{ fpc: same }
program objunit_rect;
{ TPoint and TRect as Turbo Vision's views use them: Assign, Copy, Move, Grow, Intersect,
  Union, Contains (the right and bottom edges are outside), Equals, Empty; Grow and
  Intersect leave an empty rectangle as (0,0)-(0,0). }
uses Objects;

procedure Show(const Name: String; var R: TRect);
begin
  Writeln(Name, ': (', R.A.X, ',', R.A.Y, ')-(', R.B.X, ',', R.B.Y, ') empty=', R.Empty);
end;

var
  Screen, Win, Dlg, Tmp: TRect;
  P: TPoint;

begin
  Screen.Assign(0, 0, 80, 25);
  Win.Assign(10, 5, 50, 20);
  Show('screen', Screen);
  Show('window', Win);
  Dlg.Copy(Win);
  Dlg.Grow(-5, -3);
  Show('dialog inside', Dlg);
  Dlg.Move(40, 10);
  Show('dialog moved', Dlg);
  Tmp.Copy(Dlg);
  Tmp.Intersect(Screen);
  Show('visible part', Tmp);
  Tmp.Copy(Win);
  Tmp.Union(Dlg);
  Show('both', Tmp);
  Tmp.Copy(Win);
  Tmp.Intersect(Dlg);
  Show('overlap', Tmp);
  Tmp.Assign(0, 0, 100, 100);
  Tmp.Intersect(Win);
  Writeln('window again: ', Tmp.Equals(Win), ', screen: ', Tmp.Equals(Screen));
  Tmp.Copy(Win);
  Tmp.Grow(-30, 0);
  Show('shrunk to nothing', Tmp);
  Tmp.Assign(5, 5, 2, 9);
  Show('inverted', Tmp);
  P.X := 10; P.Y := 5;
  Write('(10,5) in window ', Win.Contains(P));
  P.X := 50;
  Write(', (50,5) ', Win.Contains(P));
  P.X := 49; P.Y := 19;
  Writeln(', (49,19) ', Win.Contains(P));
end.
