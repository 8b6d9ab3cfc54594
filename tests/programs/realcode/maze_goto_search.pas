{ fpc: same }
{ MAZE.PAS - finds a path through a maze by depth-first search with an
  explicit stack, the way it was done before recursion was trusted: GOTO
  out of the nested loops when the exit is found, GOTO back to the top to
  try the next maze, labels inside REPEAT, IF and CASE. }
program MazeSearch;

label
  NextMaze, Found, 10, 20, 99;

const
  W = 9; H = 7;
  NMazes = 3;
  Mazes: array[1..NMazes, 1..H] of string[W] = (
    ('#########',
     '#S  #   #',
     '# # # # #',
     '# #   # #',
     '# ##### #',
     '#      E#',
     '#########'),
    ('#########',
     '#S#     #',
     '# # ### #',
     '# #   # #',
     '# ### # #',
     '#   #  E#',
     '#########'),
    ('#########',
     '#S  #   #',
     '### # # #',
     '#     # #',
     '# ##### #',
     '#   #  E#',
     '#########'));

type
  Cell = record X, Y: integer end;

var
  Grid: array[1..H] of string[W];
  Stack: array[1..W * H] of Cell;
  Top, M, X, Y, D, Steps, Tries: integer;
  Start: Cell;
  Dx: array[0..3] of integer;
  Dy: array[0..3] of integer;

begin
  Dx[0] := 1; Dy[0] := 0; Dx[1] := 0; Dy[1] := 1;
  Dx[2] := -1; Dy[2] := 0; Dx[3] := 0; Dy[3] := -1;
  M := 0;
NextMaze:
  Inc(M);
  if M > NMazes then goto 99;
  for Y := 1 to H do Grid[Y] := Mazes[M, Y];
  { find the start }
  for Y := 1 to H do
    for X := 1 to W do
      if Grid[Y][X] = 'S' then
      begin
        Start.X := X; Start.Y := Y;
        goto 10;
      end;
10:
  Top := 1; Stack[1] := Start; Steps := 0; Tries := 0;
  repeat
    X := Stack[Top].X; Y := Stack[Top].Y;
    Inc(Tries);
    D := 0;
  20:
    if D <= 3 then
    begin
      case Grid[Y + Dy[D]][X + Dx[D]] of
        'E': begin
               Inc(Top); Stack[Top].X := X + Dx[D]; Stack[Top].Y := Y + Dy[D];
               goto Found;
             end;
        ' ': begin
               Grid[Y + Dy[D]][X + Dx[D]] := '.';
               Inc(Top); Stack[Top].X := X + Dx[D]; Stack[Top].Y := Y + Dy[D];
               Inc(Steps);
             end;
      else
        begin
          Inc(D);
          goto 20;
        end;
      end;
    end
    else
    begin
      Grid[Y][X] := 'x';     { a dead end: back up }
      Dec(Top);
    end;
  until Top = 0;
  Writeln('maze ', M, ': no way out after ', Tries, ' tries');
  goto NextMaze;
Found:
  Writeln('maze ', M, ': out in ', Top - 1, ' moves (', Steps, ' cells visited, ', Tries, ' tries)');
  for Y := 1 to H do Writeln('  ', Grid[Y]);
  goto NextMaze;
99:
  Writeln('done');
end.
