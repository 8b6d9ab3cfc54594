{ fpc: same }
{ CALENDAR.PAS - prints month calendars and the day of the week of some
  dates.  Written on the school's machines in 1989: every procedure uses
  the global counters Day, Week and M, and the date strings are built in
  the function result (DateStr[3] := '/' ...). }
program Calendar;

const
  MonthName: array[1..12] of string[9] = ('January', 'February', 'March', 'April', 'May',
    'June', 'July', 'August', 'September', 'October', 'November', 'December');
  DayName: array[0..6] of string[3] = ('Sun', 'Mon', 'Tue', 'Wed', 'Thu', 'Fri', 'Sat');

var
  Day, Week, M, Mon: integer;

function Leap(Y: integer): boolean;
begin
  Leap := (Y mod 4 = 0) and ((Y mod 100 <> 0) or (Y mod 400 = 0));
end;

function DaysIn(Mon, Y: integer): integer;
begin
  case Mon of
    2: if Leap(Y) then DaysIn := 29 else DaysIn := 28;
    4, 6, 9, 11: DaysIn := 30;
  else
    DaysIn := 31;
  end;
end;

{ 0 = Sunday; counts the days from 1 January 1901, a Tuesday }
function WeekDay(D, Mon, Y: integer): integer;
var Total: longint; Yr: integer;
begin
  Total := 0;
  for Yr := 1901 to Y - 1 do
    if Leap(Yr) then Total := Total + 366 else Total := Total + 365;
  for M := 1 to Mon - 1 do Total := Total + DaysIn(M, Y);
  Total := Total + D - 1;
  WeekDay := (Total + 2) mod 7;
end;

function DateStr(D, Mon, Y: integer): string;
  procedure Two(At, N: integer);
  begin
    DateStr[At] := Chr(Ord('0') + N div 10);
    DateStr[At + 1] := Chr(Ord('0') + N mod 10);
  end;
begin
  DateStr[0] := #8;
  Two(1, D); DateStr[3] := '/';
  Two(4, Mon); DateStr[6] := '/';
  Two(7, Y mod 100);
end;

procedure PrintMonth(Mon, Y: integer);
var First, Last: integer;
begin
  Writeln('   ', MonthName[Mon], ' ', Y);
  for Day := 0 to 6 do Write(Copy(DayName[Day], 1, 2): 3);
  Writeln;
  First := WeekDay(1, Mon, Y);
  Last := DaysIn(Mon, Y);
  Week := 0;
  for Day := 1 to First do Write('   ');
  Week := First;
  for Day := 1 to Last do
  begin
    Write(Day: 3);
    Inc(Week);
    if Week = 7 then begin Writeln; Week := 0; end;
  end;
  if Week <> 0 then Writeln;
end;

begin
  PrintMonth(2, 1992);
  PrintMonth(10, 1991);
  Writeln(DateStr(7, 2, 92), ' was a ', DayName[WeekDay(7, 2, 1992)]);
  Writeln(DateStr(25, 12, 1999), ' is a ', DayName[WeekDay(25, 12, 1999)]);
  Writeln(DateStr(29, 2, 2000), ' is a ', DayName[WeekDay(29, 2, 2000)]);
  { not M: WeekDay counts with it }
  for Mon := 1 to 12 do
    if WeekDay(13, Mon, 1992) = 5 then Writeln('Friday 13th in ', MonthName[Mon], ' 1992');
end.
