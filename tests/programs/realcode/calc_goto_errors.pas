{ fpc: same }
{ CALC.PAS - a four-function calculator for lines like "12 + 3 * 4".
  The scanner is a state machine written with GOTO, as in the FORTRAN
  program it was ported from; errors jump to the label on the empty
  statement before the procedure's END.  Precedence: * and / first. }
program Calc;

var
  Line: string;
  LineNo: integer;

procedure Evaluate(const S: string);
label
  Start, InNumber, Operator, Error, 99;
var
  P, Sign: integer;
  Num, Term, Sum: longint;
  Op, Pending: char;
  Msg: string[30];
begin
  P := 1; Sum := 0; Term := 0; Pending := '+'; Op := '*';
  Term := 1; Msg := '';
Start:
  while (P <= Length(S)) and (S[P] = ' ') do Inc(P);
  if P > Length(S) then
  begin
    Msg := 'number expected at the end';
    goto Error;
  end;
  Sign := 1;
  if S[P] = '-' then begin Sign := -1; Inc(P); end;
  if not (S[P] in ['0'..'9']) then
  begin
    Msg := 'number expected at ' + S[P];
    goto Error;
  end;
  Num := 0;
InNumber:
  Num := Num * 10 + Ord(S[P]) - Ord('0');
  Inc(P);
  if (P <= Length(S)) and (S[P] in ['0'..'9']) then goto InNumber;
  Num := Num * Sign;
  { apply the pending multiplicative operator }
  case Op of
    '*': Term := Term * Num;
    '/': begin
           if Num = 0 then
           begin
             Msg := 'division by zero';
             goto Error;
           end;
           Term := Term div Num;
         end;
  end;
Operator:
  while (P <= Length(S)) and (S[P] = ' ') do Inc(P);
  if P > Length(S) then
  begin
    if Pending = '+' then Sum := Sum + Term else Sum := Sum - Term;
    Writeln(S, ' = ', Sum);
    goto 99;
  end;
  case S[P] of
    '*', '/': Op := S[P];
    '+', '-':
      begin
        if Pending = '+' then Sum := Sum + Term else Sum := Sum - Term;
        Pending := S[P]; Op := '*'; Term := 1;
      end;
  else
    begin
      Msg := 'unknown operator ' + S[P];
      goto Error;
    end;
  end;
  Inc(P);
  goto Start;
Error:
  Writeln(S, ' : error, ', Msg, ' (column ', P, ')');
99:
end;

begin
  LineNo := 0;
  while not Eof do
  begin
    Readln(Line);
    Inc(LineNo);
    if Line <> '' then Evaluate(Line);
  end;
  Writeln(LineNo, ' lines');
end.
