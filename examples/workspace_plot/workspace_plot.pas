program WorkspacePlot;
{ ROOPL example - the robot's workspace and the path of its tool, drawn with Graph while the
  arm moves.

  A PUMA 560 carries a 100 mm pen along its flange's z axis.  Two views are drawn first: the
  top view (x to the right, y up) and the side view (the distance from the base axis to the
  right, z up), each with the region the wrist centre can reach (the arm's 432 mm upper arm
  and 432 mm forearm, the 150 mm shoulder offset) and the table.  Then the pen tip is taken
  round a square and a circle on the table, pen down, and lifted between them; after each
  motion the controller has confirmed, the tool stands on the segment's frame, which the
  program reads back with Homogeneous_to_Euler (ROOPL has no other way to ask for the pose)
  and plots in both views: a line from the previous point in the motion's colour (yellow pen
  up, green the square, red the circle) and a small cross.  Run it with ROOPL_GRAPH=path.png
  to keep the picture as a file (the default is a window, or workspace_plot.png when there
  is no display). }

uses
  crt, graph, roopl;

const
  UpperArm = 431.8;     { mm, PUMA 560 link lengths }
  Forearm = 431.8;
  Shoulder = 150.05;    { the shoulder offset }
  TableZ = -100.0;      { the table's surface, mm below the shoulder }
  Corners = 4;
  CirclePoints = 12;
  Scale = 0.17;         { pixels per mm }

type
  View = record
    X0, Y0: Integer;    { the screen point of the view's origin }
    Title: string[20];
  end;

var
  Pen: frame;           { A6T: flange to pen tip }
  Seg: segment;
  Top, Side: View;
  GraphDriver, GraphMode: Integer;
  LastTop, LastSide: PointType;
  First: Boolean;
  Moves: Integer;
  i: Integer;
  a: real;

procedure Stop;
begin
  CloseGraph;
  Seg.WriteError;
  Seg.QuitRobot(Pen);
  halt(1);
end;

{ The screen point of a position in mm. }
procedure ToScreen(var V: View; H, Vert: real; var P: PointType);
begin
  P.X := V.X0 + Round(H * Scale);
  P.Y := V.Y0 - Round(Vert * Scale);
end;

procedure Frame_(var V: View; X1, Y1, X2, Y2: Integer);
begin
  SetColor(DarkGray);
  Rectangle(X1, Y1, X2, Y2);
  SetColor(LightGray);
  SetTextJustify(CenterText, TopText);
  OutTextXY((X1 + X2) div 2, Y1 + 4, V.Title);
end;

procedure DrawWorkspace;
var
  P, Q: PointType;
  Reach: real;
begin
  SetBkColor(Black);
  ClearDevice;
  SetTextStyle(TriplexFont, HorizDir, 2);
  SetColor(White);
  SetTextJustify(CenterText, TopText);
  OutTextXY(GetMaxX div 2, 4, 'PUMA 560 workspace and tool path');
  SetTextStyle(DefaultFont, HorizDir, 1);

  Top.X0 := 165; Top.Y0 := 260; Top.Title := 'top view (x, y)';
  Side.X0 := 350; Side.Y0 := 250; Side.Title := 'side view (r, z)';
  Frame_(Top, 5, 50, 325, 470);
  Frame_(Side, 330, 50, 634, 470);

  { top view: the wrist centre stays between the shoulder offset and the arm's full reach }
  Reach := Sqrt(Sqr(UpperArm + Forearm) + Sqr(Shoulder));
  SetFillStyle(CloseDotFill, Blue);
  SetColor(LightBlue);
  FillEllipse(Top.X0, Top.Y0, Round(Reach * Scale), Round(Reach * Scale));
  SetFillStyle(SolidFill, Black);
  FillEllipse(Top.X0, Top.Y0, Round(Shoulder * Scale), Round(Shoulder * Scale));
  SetColor(DarkGray);
  Line(Top.X0 - 155, Top.Y0, Top.X0 + 155, Top.Y0);
  Line(Top.X0, Top.Y0 - 155, Top.X0, Top.Y0 + 155);

  { side view: a disc about the shoulder, cut by the base axis; the table below }
  SetFillStyle(CloseDotFill, Blue);
  SetColor(LightBlue);
  Sector(Side.X0, Side.Y0, 270, 90, Round((UpperArm + Forearm) * Scale),
    Round((UpperArm + Forearm) * Scale));
  ToScreen(Side, 0, TableZ, P);
  ToScreen(Side, 1500, TableZ, Q);
  SetColor(Brown);
  SetLineStyle(SolidLn, 0, ThickWidth);
  Line(P.X, P.Y, Side.X0 + 280, Q.Y);
  SetLineStyle(SolidLn, 0, NormWidth);
  SetColor(DarkGray);
  Line(Side.X0, 60, Side.X0, 460);
  SetColor(LightGray);
  SetTextJustify(LeftText, TopText);
  OutTextXY(Side.X0 + 190, P.Y + 6, 'table');
  OutTextXY(12, 455, 'blue: the wrist centre''s reach');
end;

{ Plots the tool where the controller says it is, in both views. }
procedure Plot(Colour: Word);
var
  px, py, pz, fi, theta, psi: real;
  T, S: PointType;
begin
  Seg.Homogeneous_to_Euler(px, py, pz, fi, theta, psi);
  Writeln('motion ', Moves:2, ': tool at (', px:6:1, ',', py:7:1, ',', pz:6:1, ')');
  ToScreen(Top, px, py, T);
  ToScreen(Side, Sqrt(Sqr(px) + Sqr(py)), pz, S);
  SetColor(Colour);
  if not First then
  begin
    Line(LastTop.X, LastTop.Y, T.X, T.Y);
    Line(LastSide.X, LastSide.Y, S.X, S.Y);
  end;
  SetColor(White);
  Line(T.X - 2, T.Y, T.X + 2, T.Y);
  Line(T.X, T.Y - 2, T.X, T.Y + 2);
  Line(S.X - 2, S.Y, S.X + 2, S.Y);
  Line(S.X, S.Y - 2, S.X, S.Y + 2);
  LastTop := T;
  LastSide := S;
  First := False;
end;

{ Moves the pen tip to (x, y, z), pointing down, and plots where it got to. }
procedure MoveTo_(x, y, z: real; Motion: MotionType; Colour: Word);
begin
  Seg.SetLocation(x, y, z, 0, PI, 0);
  Seg.SetSegmentType(Motion);
  Seg.AttractPumaTool(Pen);
  if Seg.ErrorOccurred then Stop;
  Inc(Moves);
  Plot(Colour);
end;

begin
  Writeln('ROOPL workspace plot');
  Pen.Create(0, 0, 100, 0, 0, 0);
  Seg.Create(400, 0, 100, 0, PI, 0, PTP_JointInterpolated_NoSensors, 1);
  GraphDriver := Detect;
  InitGraph(GraphDriver, GraphMode, 'C:\TP\BGI');
  if GraphResult <> grOk then
  begin
    Writeln('Graphics error: ', GraphErrorMsg(GraphResult));
    halt(1);
  end;
  DrawWorkspace;

  Seg.InitRobot(Pen);
  if Seg.ErrorOccurred then Stop;
  First := True;
  Moves := 0;
  { above the table, then the square with the pen down, joint-interpolated moves (a straight
    line out of the upright READY position would crawl through the wrist singularity) }
  MoveTo_(300, -300, TableZ + 100, PTP_JointInterpolated_NoSensors, Yellow);
  MoveTo_(300, -300, TableZ, PTP_JointInterpolated_NoSensors, Yellow);
  MoveTo_(300, 300, TableZ, PTP_JointInterpolated_NoSensors, LightGreen);
  MoveTo_(700, 300, TableZ, PTP_JointInterpolated_NoSensors, LightGreen);
  MoveTo_(700, -300, TableZ, PTP_JointInterpolated_NoSensors, LightGreen);
  MoveTo_(300, -300, TableZ, PTP_JointInterpolated_NoSensors, LightGreen);
  MoveTo_(300, -300, TableZ + 100, PTP_JointInterpolated_NoSensors, Yellow);
  { a circle of 150 mm about (500, 0), pen down }
  MoveTo_(650, 0, TableZ + 100, PTP_JointInterpolated_NoSensors, Yellow);
  for i := 0 to CirclePoints do
  begin
    a := 2 * PI * i / CirclePoints;
    MoveTo_(500 + 150 * Cos(a), 150 * Sin(a), TableZ, PTP_JointInterpolated_NoSensors,
      LightRed);
  end;
  MoveTo_(650, 0, TableZ + 150, PTP_JointInterpolated_NoSensors, Yellow);
  Seg.QuitRobot(Pen);
  SetColor(White);
  SetTextJustify(RightText, BottomText);
  OutTextXY(GetMaxX - 10, GetMaxY - 6, 'done');
  Writeln(Moves, ' motions plotted');
  if KeyPressed then ;
  CloseGraph;
end.
