{ fpc: same }
{ SESSLOG - the logging unit of a 1992 point-of-sale program, folded into one file: the log
  is appended to when it exists and created otherwise, every line carries a sequence number,
  and the exit procedure closes the log only when it is still open (TextRec(Log).Mode), also
  after a run-time error. The main program runs three "sessions", each opening and closing
  the log, then prints the log back. }
program SessLog;

uses Dos;

var
  Log: Text;
  Seq: Integer;
  SaveExit: Pointer;

function LogOpen: Boolean;
begin
  LogOpen := (TextRec(Log).Mode = fmOutput) or (TextRec(Log).Mode = fmInOut);
end;

procedure OpenLog;
begin
  Assign(Log, 'SALES.LOG');
  {$I-}
  Append(Log);
  {$I+}
  if IOResult <> 0 then
  begin
    Rewrite(Log);
    Writeln(Log, '--- log created');
  end;
end;

procedure LogLine(const Msg: string);
begin
  if not LogOpen then
    OpenLog;
  Inc(Seq);
  Writeln(Log, Seq: 4, ' ', Msg);
end;

procedure CloseLog;
begin
  if LogOpen then
  begin
    Writeln(Log, '--- closed after ', Seq, ' lines');
    Close(Log);
  end;
end;

{$F+}
procedure LogExit;
begin
  ExitProc := SaveExit;
  if ExitCode <> 0 then
    LogLine('stopped with exit code ' + Chr(Ord('0') + ExitCode));
  CloseLog;
end;
{$F-}

procedure Session(const Clerk: string; Sales: Integer);
var
  I: Integer;
  S: string;
begin
  LogLine('session of ' + Clerk);
  for I := 1 to Sales do
  begin
    Str(I * 125, S);
    LogLine('  sale ' + S + ' cents');
  end;
  CloseLog;
  Writeln(Clerk, ': log open after the session: ', LogOpen);
end;

procedure PrintLog;
var
  Line: string;
begin
  Assign(Log, 'SALES.LOG');
  Reset(Log);
  Writeln('log is open for input: ', TextRec(Log).Mode = fmInput);
  while not Eof(Log) do
  begin
    Readln(Log, Line);
    Writeln('> ', Line);
  end;
  Close(Log);
end;

begin
  Seq := 0;
  SaveExit := ExitProc;
  ExitProc := @LogExit;
  Assign(Log, 'SALES.LOG');
  {$I-}
  Erase(Log);
  {$I+}
  if IOResult = 0 then
    Writeln('old log removed');
  Writeln('log open at the start: ', LogOpen);
  Session('MARY', 2);
  Session('TOM', 1);
  Session('ANN', 0);
  PrintLog;
  LogLine('run ends with the log left open');
  Halt(3);
end.
