{ fpc: same }
{ PAYROLL.PAS - weekly pay slips.  The counters I, J and K are the program's
  globals, used by every procedure: Turbo Pascal 7 accepts a global variable
  as the control variable of a FOR loop inside a procedure (only Delphi
  later asked for a local one).  Rows is a typed constant used the same way. }
program Payroll;

const
  NStaff = 4;
  NDays = 5;
  Rows: integer = 0;          { a typed constant: a variable with a start value }

type
  Staff = record
    Name: string[12];
    Rate: integer;            { pence per hour }
    Hours: array[1..NDays] of byte;
  end;

const
  DayName: array[1..NDays] of string[3] = ('Mon', 'Tue', 'Wed', 'Thu', 'Fri');

var
  People: array[1..NStaff] of Staff;
  I, J, K: integer;
  Grand: longint;

procedure Setup;
const
  Names: array[1..NStaff] of string[12] = ('Baker', 'Chandler', 'Fletcher', 'Mason');
  Rates: array[1..NStaff] of integer = (450, 520, 395, 610);
begin
  for I := 1 to NStaff do
  begin
    People[I].Name := Names[I];
    People[I].Rate := Rates[I];
    for J := 1 to NDays do
      People[I].Hours[J] := 4 + (I * 7 + J * J) mod 6;
  end;
end;

function WeekHours(var S: Staff): integer;
var Total: integer;
begin
  Total := 0;
  for K := 1 to NDays do
    Total := Total + S.Hours[K];
  WeekHours := Total;
end;

procedure Ruler;
begin
  for K := 1 to 44 do Write('-');
  Writeln;
  Inc(Rows);
end;

procedure Heading;
begin
  Write('Name        ');
  for J := 1 to NDays do Write(DayName[J]: 4);
  Writeln('  Hrs     Pay');
  Ruler;
end;

procedure Slip(N: integer);
var Pay: longint;
begin
  with People[N] do
  begin
    Write(Name, '': 12 - Length(Name));
    for J := 1 to NDays do Write(Hours[J]: 4);
    Pay := longint(WeekHours(People[N])) * Rate;
    Writeln(WeekHours(People[N]): 5, Pay div 100: 6, '.', Pay mod 100 div 10, Pay mod 10);
    Grand := Grand + Pay;
  end;
end;

{ Rows counts the ruler lines; a loop over it counts them again }
procedure CountRulers;
var Seen: integer;
begin
  Seen := 0;
  for Rows := 1 to Rows do Inc(Seen);
  Writeln('rulers drawn: ', Seen);
end;

begin
  Grand := 0;
  Setup;
  Heading;
  for I := 1 to NStaff do
    Slip(I);
  Ruler;
  Writeln('Total': 37, Grand div 100: 4, '.', Grand mod 100 div 10, Grand mod 10);
  CountRulers;
end.
