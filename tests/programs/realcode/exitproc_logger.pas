{ fpc: same }
{ LOGGER.PAS - a unit-less version of the club's "exit logger": an exit
  procedure, chained in with the classic SaveExit/ExitProc idiom, prints a
  summary however the program ends (here: a Halt from deep inside).  A
  procedural variable remembers which report to print; it is tested and
  set through @, the way TP code did it. }
program Logger;

type
  Report = procedure;

var
  SaveExit: Pointer;
  Final: Report;
  Lines, Errors: integer;

procedure Brief; far;
begin
  Writeln('summary: ', Lines, ' lines, ', Errors, ' errors');
end;

procedure Full; far;
begin
  Writeln('summary: ', Lines, ' lines read');
  Writeln('         ', Errors, ' errors found');
  if Errors > 0 then Writeln('         exit code ', ExitCode);
end;

{$F+}
procedure LogExit;
begin
  ExitProc := SaveExit;        { the next exit procedure in the chain runs after us }
  if @Final <> nil then Final;
  Writeln('log closed');
end;
{$F-}

procedure Check(const S: string);
var I: integer;
begin
  Inc(Lines);
  for I := 1 to Length(S) do
    if not (S[I] in ['0'..'9', ' ']) then
    begin
      Inc(Errors);
      Writeln('line ', Lines, ': bad character ''', S[I], ''' at ', I);
      if Errors = 3 then
      begin
        Writeln('too many errors');
        Halt(2);
      end;
      Exit;
    end;
end;

begin
  SaveExit := ExitProc;
  ExitProc := @LogExit;
  @Final := nil;
  Lines := 0; Errors := 0;
  Check('12 34 56');
  Check('7 8 9');
  @Final := @Brief;
  Check('10 x 11');
  Check('12 13');
  if Errors > 0 then @Final := @Full;
  Check('14 15 ?');
  Check('16 17 18');
  Check('1-9');
  Writeln('not reached');
end.
