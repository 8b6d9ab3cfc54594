{ fpc: same }
{ ROMAN.PAS - Roman numerals both ways, for the chapter headings of the
  club's yearbook.  ToRoman builds its result a character at a time in the
  function result itself (Result[Len] := ..., Result[0] := Chr(Len));
  FromRoman checks its input and leaves through GOTO on a bad numeral. }
program Roman;

const
  Values: array[1..13] of integer = (1000, 900, 500, 400, 100, 90, 50, 40, 10, 9, 5, 4, 1);
  Symbols: array[1..13] of string[2] = ('M', 'CM', 'D', 'CD', 'C', 'XC', 'L', 'XL', 'X', 'IX', 'V', 'IV', 'I');

var
  N, Back: integer;
  S: string[20];
  Ok: boolean;

function ToRoman(N: integer): string;
var I, K, Len: integer;
begin
  Len := 0;
  for I := 1 to 13 do
    while N >= Values[I] do
    begin
      for K := 1 to Length(Symbols[I]) do
      begin
        Inc(Len);
        ToRoman[Len] := Symbols[I][K];
      end;
      N := N - Values[I];
    end;
  ToRoman[0] := Chr(Len);
end;

function Digit(C: char): integer;
begin
  case UpCase(C) of
    'I': Digit := 1;   'V': Digit := 5;   'X': Digit := 10;
    'L': Digit := 50;  'C': Digit := 100; 'D': Digit := 500;
    'M': Digit := 1000;
  else
    Digit := 0;
  end;
end;

function FromRoman(const S: string; var Ok: boolean): integer;
label Bad;
var I, V, Total: integer;
begin
  Ok := False;
  FromRoman := 0;
  Total := 0;
  if S = '' then goto Bad;
  for I := 1 to Length(S) do
  begin
    V := Digit(S[I]);
    if V = 0 then goto Bad;
    if (I < Length(S)) and (V < Digit(S[I + 1])) then Total := Total - V
    else Total := Total + V;
  end;
  { only the canonical spelling counts }
  if ToRoman(Total) <> S then goto Bad;
  FromRoman := Total;
  Ok := True;
Bad:
end;

begin
  for N := 1 to 12 do Write(ToRoman(N), ' ');
  Writeln;
  Writeln(ToRoman(1987), ' ', ToRoman(1992), ' ', ToRoman(3888), ' [', ToRoman(0), ']');
  S := 'MCMXCII';
  Back := FromRoman(S, Ok);
  Writeln(S, ' = ', Back, ' ', Ok);
  S := 'IIII';
  Back := FromRoman(S, Ok);
  Writeln(S, ' = ', Back, ' ', Ok);
  S := 'MXMV';
  Back := FromRoman(S, Ok);
  Writeln(S, ' = ', Back, ' ', Ok);
  S := 'XLII';
  Back := FromRoman(S, Ok);
  Writeln(S, ' = ', Back, ' ', Ok);
  Back := FromRoman('', Ok);
  Writeln('empty = ', Back, ' ', Ok);
  for N := 1 to 3999 do
    if FromRoman(ToRoman(N), Ok) <> N then Writeln('round trip fails at ', N);
  Writeln('round trip checked');
end.
