{ fpc: same }
{ BOXES.PAS - draws framed boxes of text into a character buffer and prints
  it.  The loops count with fields of the cursor record and with the first
  element of the corner table, as this program's author liked to: Turbo
  Pascal 7 takes any variable with a fixed address for a FOR counter, a
  record's field (also under WITH) or an element at a constant index. }
program Boxes;

const
  W = 30; H = 9;

type
  Cursor = record
    Row, Col: integer;
  end;
  Box = record
    Top, Left, Bottom, Right: integer;
    Title: string[12];
  end;

var
  Screen: array[1..H] of string[W];
  Cur: Cursor;
  Corner: array[1..2] of integer;
  AllBoxes: array[1..3] of Box;
  B: integer;

procedure Clear;
begin
  for Cur.Row := 1 to H do
  begin
    Screen[Cur.Row][0] := Chr(W);
    for Cur.Col := 1 to W do Screen[Cur.Row][Cur.Col] := ' ';
  end;
end;

procedure Frame(var X: Box);
begin
  with X do
  begin
    for Cur.Col := Left + 1 to Right - 1 do
    begin
      Screen[Top][Cur.Col] := '-';
      Screen[Bottom][Cur.Col] := '-';
    end;
    for Cur.Row := Top + 1 to Bottom - 1 do
    begin
      Screen[Cur.Row][Left] := '|';
      Screen[Cur.Row][Right] := '|';
    end;
    Screen[Top][Left] := '+'; Screen[Top][Right] := '+';
    Screen[Bottom][Left] := '+'; Screen[Bottom][Right] := '+';
    { the title, centred on the top line }
    Corner[2] := Left + (Right - Left + 1 - Length(Title)) div 2;
    for Corner[1] := 1 to Length(Title) do
      Screen[Top][Corner[2] + Corner[1] - 1] := Title[Corner[1]];
  end;
end;

procedure Define(N, T, L, Bo, R: integer; const S: string);
begin
  with AllBoxes[N] do
  begin
    Top := T; Left := L; Bottom := Bo; Right := R; Title := S;
  end;
end;

begin
  Clear;
  Define(1, 1, 1, 9, 30, ' MAIN ');
  Define(2, 3, 3, 7, 14, 'IN');
  Define(3, 3, 17, 8, 28, 'OUT');
  for B := 1 to 3 do Frame(AllBoxes[B]);
  { a tick mark in each inner box, counting with a field under WITH }
  with Cur do
    for Row := 4 to 6 do
      Screen[Row][5 + (Row - 4) * 2] := '*';
  for Cur.Row := 1 to H do Writeln(Screen[Cur.Row]);
end.
