{ fpc: same }
{ STRUTIL.PAS - the string routines every TP programmer wrote for himself.
  They build their result in place: Result[I] := C for each character and
  Result[0] := Chr(N) for its length, the fastest way in Turbo Pascal
  (no temporary strings, no concatenation). }
program StrUtil;

function UpStr(S: string): string;
var I: integer;
begin
  for I := 1 to Length(S) do
    UpStr[I] := UpCase(S[I]);
  UpStr[0] := S[0];
end;

function Replicate(C: char; N: byte): string;
var I: byte;
begin
  for I := 1 to N do Replicate[I] := C;
  Replicate[0] := Chr(N);
end;

function HexW(W: word): string;
const Digits: array[0..15] of char = '0123456789ABCDEF';
var I: integer;
begin
  HexW[0] := #4;
  for I := 4 downto 1 do
  begin
    HexW[I] := Digits[W and $F];
    W := W shr 4;
  end;
end;

function Reverse(const S: string): string;
var I, N: integer;
begin
  N := Length(S);
  Reverse[0] := Chr(N);
  for I := 1 to N do Reverse[N + 1 - I] := S[I];
end;

{ trailing blanks off, by shortening the result's length byte }
function RTrim(S: string): string;
var N: integer;
begin
  RTrim := S;
  N := Length(S);
  while (N > 0) and (S[N] = ' ') do Dec(N);
  RTrim[0] := Chr(N);
end;

{ the digits of N with a comma every three, built from the right }
function Commas(N: longint): string;
var Digits: string[12]; I, J, Len: integer;
begin
  Str(N, Digits);
  Len := Length(Digits) + (Length(Digits) - 1) div 3;
  Commas[0] := Chr(Len);
  J := Length(Digits);
  for I := Len downto 1 do
    if (Len - I) mod 4 = 3 then
      Commas[I] := ','
    else
    begin
      Commas[I] := Digits[J];
      Dec(J);
    end;
end;

{ a nested routine writing its enclosing function's result }
function Centre(const S: string; Width: integer): string;
  procedure PutAt(P: integer; C: char);
  begin
    Centre[P] := C;
  end;
var I, Left: integer;
begin
  Centre[0] := Chr(Width);
  for I := 1 to Width do PutAt(I, '.');
  Left := (Width - Length(S)) div 2;
  for I := 1 to Length(S) do PutAt(Left + I, S[I]);
end;

begin
  Writeln('[', UpStr('Turbo Pascal 7.0'), ']');
  Writeln('[', Replicate('=', 20), ']');
  Writeln('[', HexW(0), '] [', HexW(48879), '] [', HexW($1F2E), ']');
  Writeln('[', Reverse('stressed'), '] [', Reverse(''), ']');
  Writeln('[', RTrim('name    '), '] [', RTrim('    '), ']');
  Writeln('[', Commas(7), '] [', Commas(1234), '] [', Commas(1000000), '] [', Commas(123456789), ']');
  Writeln('[', Centre('MENU', 12), ']');
  Writeln(Length(Replicate('-', 255)), ' ', Length(UpStr('')));
end.
