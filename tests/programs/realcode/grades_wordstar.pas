{ fpc: differs - Free Pascal rejects control characters other than tab, form feed and NUL between tokens; Turbo Pascal takes them for blanks }
{ GRADES.PAS - typed in WordStar, which left its print-control codes in the
  file: ^B (bold) and ^S (underline) around words of the comments, and a few
  between tokens where the cursor went back over them; ^_ soft hyphens and
  ^^ (#30) at the ends of lines.  Turbo Pascal's compiler takes every
  byte below #32 for a blank, so the file compiles as it is. }
program Grades;

const
  Names: array[1..4] of string[8] = ('Anna', 'Bert', 'Carla', 'Dirk');
  Marks: array[1..4, 1..3] of byte = ((12, 15, 9), (7, 11, 14), (18, 16, 17), (10, 10, 10));

var
  I, J, Sum: integer;
  Best: integer;

function Grade(Avg: integer): char;
begin
  if Avg >= 16 then Grade := 'A'
  else ifAvg >= 13 then Grade := 'B'
  else if Avg >=10 then Grade := 'C'
  else Grade := 'D';
end;

begin
  Best := 0;
  Writeln('Name      1   2   3   avg');
  for I := 1 to 4 do
  begin
    Write(Names[I]: 8);
    Sum := 0;
    for J := 1 to 3 do
    begin
      Write(Marks[I, J]: 4);
      Sum := Sum + Marks[I, J];
    end;
    Writeln(Sum div 3: 6, '  ', Grade(Sum div 3));
    if Sum > Best then Best := Sum;
  end;
  Writeln('best total: ', Best);
end.
