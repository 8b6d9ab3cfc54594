{ fpc: same }
{ LIFE.PAS - Conway's game of life on a small torus, printed every few
  generations until the pattern repeats or dies out.  The board routines
  share the program's global counters R and C as their loop variables, and
  the main loop leaves with GOTO as soon as a generation equals one seen
  before (a period is found). }
program Life;

label
  Stable, Finished;

const
  Rows = 8; Cols = 10;
  MaxGen = 40;
  History = 6;

type
  Board = array[1..Rows, 1..Cols] of boolean;

var
  Cur, Next: Board;
  Past: array[1..History] of Board;
  R, C, Gen, Back, Alive: integer;

procedure Clear(var B: Board);
begin
  for R := 1 to Rows do
    for C := 1 to Cols do
      B[R, C] := False;
end;

procedure Put(const Rows_: string; Top, Left: integer);   { '#' marks a live cell }
var K, Line: integer;
begin
  Line := Top; C := Left;
  for K := 1 to Length(Rows_) do
    if Rows_[K] = '/' then begin Inc(Line); C := Left end
    else
    begin
      if Rows_[K] = '#' then begin Cur[Line, C] := True; Inc(Alive) end;
      Inc(C);
    end;
end;

function Neighbours(Y, X: integer): integer;
var DY, DX, N: integer;
begin
  N := 0;
  for DY := -1 to 1 do
    for DX := -1 to 1 do
      if ((DY <> 0) or (DX <> 0)) and
         Cur[(Y + DY + Rows - 1) mod Rows + 1, (X + DX + Cols - 1) mod Cols + 1] then Inc(N);
  Neighbours := N;
end;

procedure Step;
var N: integer;
begin
  Alive := 0;
  for R := 1 to Rows do
    for C := 1 to Cols do
    begin
      N := Neighbours(R, C);
      Next[R, C] := (N = 3) or (Cur[R, C] and (N = 2));
      if Next[R, C] then Inc(Alive);
    end;
  Cur := Next;
end;

procedure Show;
begin
  Writeln('generation ', Gen, ', ', Alive, ' alive');
  for R := 1 to Rows do
  begin
    Write('  ');
    for C := 1 to Cols do
      if Cur[R, C] then Write('#') else Write('.');
    Writeln;
  end;
end;

function Same(var A, B: Board): boolean;
begin
  Same := False;
  for R := 1 to Rows do
    for C := 1 to Cols do
      if A[R, C] <> B[R, C] then Exit;
  Same := True;
end;

procedure Run(const Pattern: string; Top, Left: integer);
begin
  Clear(Cur);
  Alive := 0;
  Put(Pattern, Top, Left);
  Gen := 0;
  Show;
  while Gen < MaxGen do
  begin
    Past[Gen mod History + 1] := Cur;
    Step;
    Inc(Gen);
    if Alive = 0 then
    begin
      Show;
      Writeln('died out');
      Exit;
    end;
    for Back := 1 to History do
      if (Gen - Back >= 0) and Same(Cur, Past[(Gen - Back) mod History + 1]) then
      begin
        Show;
        Writeln('period ', Back, ' from generation ', Gen - Back);
        Exit;
      end;
  end;
  Writeln('no period within ', MaxGen);
end;

begin
  Run('###', 4, 4);                        { blinker }
  Run('.#/..#/###', 2, 2);                 { glider }
  Run('##/#', 3, 3);                       { becomes a block }
  Run('#/.#/..#', 1, 1);                   { dies }
  goto Finished;
Stable:
  Writeln('never printed');
Finished:
  Writeln('end of runs');
end.
