{ fpc: differs - Keep ends the program here; DOS would keep it resident }
{ A memory-resident program's start: it hooks the timer, says so, and calls Keep. Under DOS
  the program stayed in memory with its handler running; here it ends with Keep's exit code,
  without running its exit procedures (TP's Keep does not run them either), and a note on
  standard error. }
program KeepResident;

uses Dos;

var
  Ticks: Longint;
  OldExit: Pointer;

procedure Tick; interrupt;
begin
  Inc(Ticks);
end;

{$F+}
procedure Goodbye;
begin
  ExitProc := OldExit;
  Writeln('exit procedure ran');
end;
{$F-}

begin
  OldExit := ExitProc;
  ExitProc := @Goodbye;
  SetIntVec($1C, @Tick);
  Writeln('clock installed, staying resident');
  Keep(0);
  Writeln('never reached');
end.
